// uv_mapping in pigments, normals and textures: what the parser sets, how transformations
// move (or do not move) a uv-mapped pattern, and what the builder makes of mesh textures.
#include <gtest/gtest.h>

#include "geometry/mesh.hpp"
#include "scene/parser_test_support.hpp"
#include "scene/scene.hpp"

namespace solidray {
namespace {

const Texture& texture_of(const SceneDescription& s, std::size_t i) { return *s.objects.at(i).texture; }

TEST(UvMapping, PigmentNormalAndTextureLevelKeywords) {
  const auto scene = parse(R"(
    sphere { 0, 1 pigment { uv_mapping checker rgb 0 rgb 1 } }
    sphere { 0, 1 normal { bumps 0.5 uv_mapping } }
    sphere { 0, 1 texture { uv_mapping pigment { checker } normal { bumps } } }
    sphere { 0, 1 texture { checker texture { pigment { rgb 1 } } texture { pigment { rgb 0 } } uv_mapping } }
    sphere { 0, 1 pigment { checker } })");
  EXPECT_TRUE(texture_of(scene, 0).pigment.uv_mapping);
  EXPECT_FALSE(texture_of(scene, 0).normal.uv_mapping);
  EXPECT_TRUE(texture_of(scene, 1).normal.uv_mapping);
  EXPECT_TRUE(texture_of(scene, 2).pigment.uv_mapping);
  EXPECT_TRUE(texture_of(scene, 2).normal.uv_mapping);
  EXPECT_TRUE(texture_of(scene, 3).map_pattern.uv_mapping);
  EXPECT_TRUE(texture_of(scene, 3).pigment.uv_mapping);  // the blended pigment shadow rays see
  for (std::size_t i = 0; i < 4; ++i) EXPECT_TRUE(uses_uv_mapping(texture_of(scene, i))) << i;
  EXPECT_FALSE(uses_uv_mapping(texture_of(scene, 4)));
  EXPECT_TRUE(scene.warnings.empty());  // no "not supported" any more
}

// `uv_mapping` as an object modifier (portfolio/allobjects.pov's bicubic patches): the
// texture written after it is uv-mapped, and the object's later transformations leave it
// where it is; before it, POV-Ray refuses the keyword.
TEST(UvMapping, ObjectModifierMapsTheTextureAfterIt) {
  const auto scene = parse(R"(
    sphere { 0, 1 uv_mapping texture { pigment { checker scale 0.5 } normal { bumps } } scale 3 }
    sphere { 0, 1 uv_mapping pigment { checker } }
    sphere { 0, 1 uv_mapping })");
  EXPECT_TRUE(texture_of(scene, 0).pigment.uv_mapping);
  EXPECT_TRUE(texture_of(scene, 0).normal.uv_mapping);
  EXPECT_EQ(texture_of(scene, 0).pigment.world_from_pattern.point({1, 1, 0}), Vec3(0.5, 0.5, 0));
  EXPECT_TRUE(texture_of(scene, 1).pigment.uv_mapping);
  EXPECT_FALSE(scene.objects.at(2).texture);
  EXPECT_TRUE(scene.warnings.empty());
  const InputError e = parse_error("sphere { 0, 1 pigment { checker } uv_mapping }");
  EXPECT_TRUE(contains(e.what(), "'uv_mapping' must come before the object's texture")) << e.what();
  EXPECT_EQ(e.loc().line, 1u);
  EXPECT_EQ(e.loc().column, 35u);
}

// The pattern's own and its texture's transformations scale the uv map; the object's do not
// (POV-Ray 3.7: turning or scaling a uv-mapped sphere leaves its uv where it was).
TEST(UvMapping, ObjectTransformationsDoNotMoveAUvMappedPattern) {
  const auto scene = parse(R"(
    sphere { 0, 1 texture { pigment { uv_mapping checker scale 0.5 } scale 0.5 } scale 3 rotate y*40 translate x }
    sphere { 0, 1 texture { pigment { checker scale 0.5 } scale 0.5 } scale 3 })");
  const Pattern& uv = texture_of(scene, 0).pigment;
  EXPECT_EQ(uv.world_from_pattern.point({1, 1, 0}), Vec3(0.25, 0.25, 0));
  const Pattern& plain = texture_of(scene, 1).pigment;
  EXPECT_EQ(plain.world_from_pattern.point({1, 1, 0}), Vec3(0.75, 0.75, 0));
  // In a CSG, the parent's transformations are the object's too.
  const Scene built = build_scene(parse(R"(
    union { sphere { 0, 1 texture { pigment { uv_mapping checker scale 0.5 } } } sphere { x, 1 } scale 4 })"));
  ASSERT_FALSE(built.materials.empty());
  bool found = false;
  for (const Texture& t : built.materials)
    if (t.pigment.uv_mapping) {
      found = true;
      EXPECT_EQ(t.pigment.world_from_pattern.point({1, 1, 0}), Vec3(0.5, 0.5, 0));
    }
  EXPECT_TRUE(found);
  EXPECT_TRUE(built.uv_mapping);
  EXPECT_FALSE(build_scene(parse("sphere { 0, 1 pigment { checker } }")).uv_mapping);
}

TEST(UvMapping, MeshTexturesBecomeMaterialsOfTheirOwn) {
  const Scene built = build_scene(parse(R"(
    mesh2 {
      vertex_vectors { 4, <0, 0, 0>, <1, 0, 0>, <0, 1, 0>, <1, 1, 0> }
      texture_list { 2, texture { pigment { rgb x } }, texture { pigment { rgb y } } }
      face_indices { 2, <0, 1, 2>, 1, <1, 3, 2> }
      pigment { rgb z }
      translate z
    }
    mesh2 { vertex_vectors { 3, <0, 0, 0>, <1, 0, 0>, <0, 1, 0> } face_indices { 1, <0, 1, 2> } })"));
  ASSERT_EQ(built.shapes.size(), 2u);
  const Shape& mesh = *built.shapes[0];
  EXPECT_TRUE(mesh.attributes.part_materials);
  EXPECT_FALSE(built.shapes[1]->attributes.part_materials);
  const Ray ray{{0.25, 0.25, -1}, {0, 0, 1}};
  const auto hit = mesh.intersect(ray, 0, 10);
  ASSERT_TRUE(hit);
  const Shape::PartMaterials parts = mesh.part_materials(ray, *hit);
  ASSERT_EQ(parts.count, 1);
  EXPECT_EQ(built.materials[parts.material[0]].pigment.colors[0].rgb, Color(0, 1, 0));
  EXPECT_EQ(built.materials[mesh.attributes.material].pigment.colors[0].rgb, Color(0, 0, 1));
}

}  // namespace
}  // namespace solidray
