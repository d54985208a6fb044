// mesh2 and obj_mesh: parsing into shared MeshData, and building them into Mesh shapes that
// the Embree scene draws as native, instanced triangles.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "accel/embree_scene.hpp"
#include "core/error.hpp"
#include "scene/parser.hpp"
#include "scene/scene.hpp"
#include "scene/parser_test_support.hpp"

namespace solidray {
namespace {

namespace fs = std::filesystem;

const MeshDesc& mesh_of(const SceneDescription& s, std::size_t i) { return std::get<MeshDesc>(s.objects.at(i).primitive); }

TEST(ParserMesh2, VerticesNormalsFacesAndInsideVector) {
  const auto scene = parse(R"(
    mesh2 {
      vertex_vectors { 4, <0, 0, 0>, <1, 0, 0>, <0, 1, 0>, <0, 0, 1> }
      normal_vectors { 4, -x-y-z, x, y, z }
      uv_vectors { 2, <0, 0>, <1, 1> }
      texture_list { 1, texture { pigment { rgb x } } }
      face_indices { 4, <0, 2, 1>, <0, 1, 3>, 0, <0, 3, 2>, <1, 2, 3> }
      normal_indices { 4, <0, 2, 1>, <0, 1, 3>, <0, 3, 2>, <1, 2, 3> }
      uv_indices { 4, <0, 0, 1>, <1, 1, 1>, <0, 1, 0>, <1, 0, 0> }
      inside_vector <1, 2, 3>
      pigment { rgb 1 } translate x
    })");
  ASSERT_EQ(scene.objects.size(), 1u);
  const MeshData& m = *mesh_of(scene, 0).data;
  EXPECT_EQ(m.vertex_count(), 4u);
  EXPECT_EQ(m.triangle_count(), 4u);
  EXPECT_EQ(m.normal_indices.size(), 12u);
  ASSERT_TRUE(m.inside_vector);
  EXPECT_EQ(*m.inside_vector, Vec3(1, 2, 3));
  EXPECT_EQ(m.uvs, (std::vector<float>{0, 0, 1, 1}));
  EXPECT_EQ(m.uv_indices, (std::vector<std::uint32_t>{0, 0, 1, 1, 1, 1, 0, 1, 0, 1, 0, 0}));
  // One texture index for the second face only: the others keep the object's texture.
  constexpr std::uint32_t own = MeshData::own_texture;
  EXPECT_EQ(m.texture_indices, (std::vector<std::uint32_t>{own, own, own, 0, 0, 0, own, own, own, own, own, own}));
  EXPECT_EQ(m.texture_count, 1u);
  ASSERT_TRUE(mesh_of(scene, 0).textures);
  EXPECT_EQ(mesh_of(scene, 0).textures->size(), 1u);
  EXPECT_TRUE(scene.warnings.empty());
}

// Three texture indices give a texture per vertex; without uv_indices, as many uv_vectors as
// vertices are indexed by the faces. POV-Ray's errors: an index past the texture_list, two
// indices, uv_vectors that do not match the vertices without uv_indices.
TEST(ParserMesh2, TextureListPerFaceAndPerVertexAndUvVectors) {
  const auto scene = parse(R"(
    #declare Red = texture { pigment { rgb x } }
    mesh2 {
      vertex_vectors { 4, <0, 0, 0>, <1, 0, 0>, <0, 1, 0>, <1, 1, 0> }
      uv_vectors { 4, <0, 0>, <1, 0>, <0, 1>, <1, 1> }
      texture_list { 3, texture { Red }, texture { pigment { rgb y } }, texture { pigment { rgb z } } }
      face_indices { 2, <0, 1, 2>, 0, 1, 2, <1, 3, 2>, 2 }
    })");
  const MeshDesc& mesh = mesh_of(scene, 0);
  EXPECT_EQ(mesh.data->texture_indices, (std::vector<std::uint32_t>{0, 1, 2, 2, 2, 2}));
  EXPECT_EQ(mesh.data->uv_indices, mesh.data->indices);
  ASSERT_TRUE(mesh.textures);
  EXPECT_EQ(mesh.textures->size(), 3u);
  EXPECT_EQ((*mesh.textures)[0].pigment.colors[0].rgb, Color(1, 0, 0));
  const char* vertices = "vertex_vectors { 3, <0, 0, 0>, <1, 0, 0>, <0, 1, 0> } ";
  EXPECT_THROW(parse(std::string("mesh2 { ") + vertices + "face_indices { 1, <0, 1, 2>, 0 } }"), InputError);
  EXPECT_THROW(parse(std::string("mesh2 { ") + vertices +
                     "texture_list { 1, texture { } } face_indices { 1, <0, 1, 2>, 1 } }"),
               InputError);
  EXPECT_THROW(parse(std::string("mesh2 { ") + vertices +
                     "texture_list { 2, texture { }, texture { } } face_indices { 1, <0, 1, 2>, 0, 1 } }"),
               InputError);
  EXPECT_THROW(parse(std::string("mesh2 { ") + vertices + "uv_vectors { 2, <0, 0>, <1, 1> } face_indices { 1, <0, 1, 2> } }"),
               InputError);
  EXPECT_THROW(parse(std::string("mesh2 { ") + vertices +
                     "uv_vectors { 2, <0, 0>, <1, 1> } face_indices { 1, <0, 1, 2> } uv_indices { 1, <0, 1, 2> } }"),
               InputError);
}

// mesh { DeclaredMesh modifiers } copies the declared mesh (sharing its buffers), with the
// declared transform and texture, and applies the new modifiers after them.
TEST(ParserMesh2, AMeshBlockCanNameADeclaredMesh) {
  const auto scene = parse(
      "#declare M = mesh { triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> } translate x pigment { rgb 1 } }\n"
      "mesh { M translate y }\n"
      "mesh { M }\n");
  ASSERT_EQ(scene.objects.size(), 2u);
  EXPECT_EQ(mesh_of(scene, 0).data, mesh_of(scene, 1).data);
  EXPECT_EQ(scene.objects[0].world_from_object.point({0, 0, 0}), Vec3(1, 1, 0));
  EXPECT_EQ(scene.objects[1].world_from_object.point({0, 0, 0}), Vec3(1, 0, 0));
  EXPECT_EQ(scene.objects[0].loc.line, 2);
  EXPECT_TRUE(scene.objects[0].texture);
  InputError e = parse_error("#declare S = sphere { 0, 1 }\nmesh { S }");
  EXPECT_TRUE(contains(e.what(), "'S' is not a mesh")) << e.what();
  e = parse_error("mesh { Nowhere }");
  EXPECT_TRUE(contains(e.what(), "Nowhere")) << e.what();
}

// uv_vectors and textures of single mesh triangles (texture { Declared } or texture_list
// { A B C }, a texture per corner) and a bicubic_patch's uv_vectors, in POV-Ray's syntax.
TEST(ParserMesh2, UvVectorsAndTexturesOfTrianglesAndPatches) {
  const auto scene = parse(R"(
    #declare A = texture { pigment { rgb x } }
    #declare B = texture { pigment { rgb y } }
    mesh {
      triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> }
      triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> uv_vectors <0, 0.5>, <1, 0>, <0, 1> texture { A } }
      smooth_triangle { <0, 0, 1>, z, <1, 0, 1>, z, <0, 1, 1>, z uv_vectors <0, 0>, <1, 0>, <0, 1> texture { } }
      triangle { <0, 0, 2>, <1, 0, 2>, <0, 1, 2> texture_list { B A B } }
    }
    bicubic_patch {
      type 1 u_steps 4 v_steps 4
      uv_vectors <0, 0> <1, 0> <1, 1> <0, 1>
      <0, 0, 0>, <1, 0, 0>, <2, 0, 0>, <3, 0, 0>, <0, 1, 0>, <1, 1, 1>, <2, 1, 1>, <3, 1, 0>,
      <0, 2, 0>, <1, 2, 1>, <2, 2, 1>, <3, 2, 0>, <0, 3, 0>, <1, 3, 0>, <2, 3, 0>, <3, 3, 0>
    })");
  ASSERT_EQ(scene.objects.size(), 2u);
  const MeshDesc& mesh = mesh_of(scene, 0);
  const MeshData& m = *mesh.data;
  EXPECT_EQ(m.triangle_count(), 4u);
  EXPECT_TRUE(scene.warnings.empty());
  // The first triangle, before any with uv_vectors, and the last get the uv (0, 0).
  ASSERT_EQ(m.uv_indices.size(), 12u);
  for (int k : {0, 1, 2, 9, 10, 11}) {
    EXPECT_EQ(m.uvs[2 * m.uv_indices[k]], 0.0f);
    EXPECT_EQ(m.uvs[2 * m.uv_indices[k] + 1], 0.0f);
  }
  EXPECT_EQ(m.uvs[2 * m.uv_indices[3] + 1], 0.5f);
  // A declared texture is one entry however often it is used; one written out is its own.
  constexpr std::uint32_t own = MeshData::own_texture;
  EXPECT_EQ(m.texture_indices, (std::vector<std::uint32_t>{own, own, own, 0, 0, 0, 1, 1, 1, 2, 0, 2}));
  ASSERT_TRUE(mesh.textures);
  EXPECT_EQ(mesh.textures->size(), 3u);
  const auto& patch = std::get<CopyOnWrite<BicubicPatchDesc>>(scene.objects[1].primitive);
  EXPECT_EQ(patch->uv_corners[2], Vec3(1, 1, 0));
  EXPECT_THROW(parse("mesh { triangle { 0, x, y uv_vectors <0, 0>, <1, 0> } }"), InputError);
  EXPECT_THROW(parse("mesh { triangle { 0, x, y texture_list { Nowhere } } }"), InputError);
}

TEST(ParserMesh2, CountsAndIndicesAreChecked) {
  EXPECT_THROW(parse("mesh2 { vertex_vectors { 3, 0, x } face_indices { 1, <0, 1, 2> } }"), InputError);
  EXPECT_THROW(parse("mesh2 { vertex_vectors { 3, 0, x, y } face_indices { 1, <0, 1, 3> } }"), InputError);
  EXPECT_THROW(parse("mesh2 { vertex_vectors { 3, 0, x, y } }"), InputError);
  EXPECT_THROW(parse("mesh2 { vertex_vectors { 3, 0, x, y } face_indices { 2, <0, 1, 2> } }"), InputError);
}

// Plain literal vectors in mesh2 lists are read by a fast path (parser_meshes.cpp); anything
// else must fall back to the expression parser and give what it always gave.
TEST(ParserMesh2, LiteralVectorsAndExpressionsGiveTheSameMesh) {
  const auto scene = parse(R"(
    #declare V = <0, 1, 0>;
    #macro Corner() <1, 1, 1> #end
    mesh2 {
      vertex_vectors { 9,
        <0, 0, 0>, <-1.5, +2, 1e-1>,  // literals, signs, an exponent
        <2, 3>,                       // two components: z is 0
        <1, 2, 3> * 2,                // an operator after the '>'
        <4, 5, 6>.y,                  // a component: a float for all three
        <1, V.y, 3>,                  // an identifier inside
        Corner(),                     // a macro call
        #if (1) <7, 8, 9> #else <0, 0, 0> #end,
        <- 1, 2, 3 + 1>
      }
      face_indices { 3, <0, 1, 2>, <0, 2 + 1, 4>, <6, 7, 8> }
    })");
  const MeshData& m = *mesh_of(scene, 0).data;
  ASSERT_EQ(m.vertex_count(), 9u);
  const Vec3 expected[] = {{0, 0, 0}, {-1.5, 2, 0.1}, {2, 3, 0}, {2, 4, 6}, {5, 5, 5},
                           {1, 1, 3}, {1, 1, 1},      {7, 8, 9}, {-1, 2, 4}};
  for (std::uint32_t i = 0; i < 9; ++i) {
    EXPECT_FLOAT_EQ(m.vertex(i).x, expected[i].x) << i;
    EXPECT_FLOAT_EQ(m.vertex(i).y, expected[i].y) << i;
    EXPECT_FLOAT_EQ(m.vertex(i).z, expected[i].z) << i;
  }
  EXPECT_EQ(m.triangle_count(), 3u);
}

// After a face and a comma, a vector identifier is the next face, not a texture index:
// shapes.inc's height-field macros write `face_indices { N, F1+A, F2+A, … }`.
TEST(ParserMesh2, AVectorIdentifierAfterAFaceIsTheNextFace) {
  const auto scene = parse(R"(
    #declare F1 = <0, 1, 2>;
    #declare F2 = <1, 3, 2>;
    #declare A = 0;
    #declare T = 0;
    mesh2 {
      vertex_vectors { 4, <0, 0, 0>, <1, 0, 0>, <0, 1, 0>, <1, 1, 0> }
      texture_list { 1, texture { pigment { rgb 1 } } }
      face_indices { 3, F1+A, F2+A, <0, 1, 3>, T }
    })");
  const MeshData& m = *mesh_of(scene, 0).data;
  ASSERT_EQ(m.triangle_count(), 3u);
  EXPECT_EQ(m.indices[3], 1u);
  EXPECT_EQ(m.indices[4], 3u);
}

TEST(ParserMesh2, LiteralFaceIndicesAreRangeCheckedWhereTheyStand) {
  try {
    parse("mesh2 {\n vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> }\n face_indices { 2, <0,1,2>,\n   <0,1,3> }\n}");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 4u);
    EXPECT_EQ(e.loc().column, 4u);
    EXPECT_EQ(std::string(e.what()), "a mesh2 face index 3 is out of range (0 to 2)");
  }
  // A count that says more entries than the list holds.
  EXPECT_THROW(parse("mesh2 { vertex_vectors { 4, <0,0,0>, <1,0,0>, <0,1,0> } face_indices { 1, <0,1,2> } }"),
               InputError);
}

TEST(ParserMesh2, DeclaredOnceUsedTwiceSharesOneBufferAndOneEmbreeScene) {
  const auto scene = parse(R"(
    #declare M = mesh2 { vertex_vectors { 3, 0, x, y } face_indices { 1, <0, 1, 2> } }
    object { M pigment { rgb 1 } }
    object { M translate z pigment { rgb 0.5 } }
    mesh { triangle { 0, x, y } translate -z })");
  ASSERT_EQ(scene.objects.size(), 3u);
  EXPECT_EQ(mesh_of(scene, 0).data.get(), mesh_of(scene, 1).data.get());
  const Scene built = build_scene(scene);
  ASSERT_TRUE(built.accel);
  EXPECT_EQ(built.accel->native_instance_count(), 3u);
  EXPECT_EQ(built.accel->native_mesh_count(), 2u);
  const auto hit = built.accel->closest_hit(Ray{{0.2, 0.2, 5}, {0, 0, -1}}, 0, 1e9);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 4);  // the translated instance at z = 1
}

TEST(ParserObjMesh, ReadsAnObjFileInTheScenesFolderOnly) {
  const fs::path dir = fs::temp_directory_path() / ("solidray_obj_test_" + std::to_string(::getpid()));
  fs::create_directories(dir / "scene");
  {
    std::ofstream obj(dir / "scene" / "quad.obj");
    obj << "# a unit quad and a triangle with normals\n"
           "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 -1\n"
           "f 1 2 3 4\nf 1//1 2//1 3//1\n";
    std::ofstream outside(dir / "outside.obj");
    outside << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    std::ofstream pov(dir / "scene" / "scene.pov");
    pov << "obj_mesh { \"quad.obj\" pigment { rgb 1 } }\n";
    std::ofstream bad(dir / "scene" / "bad.pov");
    bad << "obj_mesh { \"../outside.obj\" }\n";
  }
  const auto scene = parse_scene_file(dir / "scene" / "scene.pov", {});
  ASSERT_EQ(scene.objects.size(), 1u);
  const MeshData& m = *mesh_of(scene, 0).data;
  EXPECT_EQ(m.vertex_count(), 4u);
  EXPECT_EQ(m.triangle_count(), 3u);  // the quad as a fan of two, and the triangle
  EXPECT_EQ(m.normal_indices.size(), 9u);
  EXPECT_THROW(parse_scene_file(dir / "scene" / "bad.pov", {}), InputError);
  ParseOptions allowed;
  allowed.allowed_paths = {dir};
  EXPECT_EQ(parse_scene_file(dir / "scene" / "bad.pov", allowed).objects.size(), 1u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace solidray
