#include "scene/mesh_camera.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "scene/camera.hpp"
#include "scene/parser_test_support.hpp"

namespace solidray {
namespace {

void expect_near(const Vec3& a, const Vec3& b, double eps = 1e-6) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
  EXPECT_NEAR(a.z, b.z, eps);
}

// The camera of a scene text.
Camera camera_of(const std::string& text) {
  const SceneDescription scene = parse(text);
  EXPECT_TRUE(scene.camera.has_value());
  return camera_from_povray(scene.camera.value_or(CameraDesc{}));
}

// A mesh of `n` small faces, face k with corners (k, 0, 0), (k + 1, 0, 0), (k, 1, 0): its
// centroid is (k + ⅓, ⅓, 0) and POV-Ray's outside −(b − a) × (c − a) is −z.
std::string row_of_faces(int n, const std::string& name = "M") {
  std::string s = "#declare " + name + " = mesh {\n";
  for (int k = 0; k < n; ++k)
    s += "  triangle { <" + std::to_string(k) + ",0,0>, <" + std::to_string(k + 1) + ",0,0>, <" +
         std::to_string(k) + ",1,0> }\n";
  return s + "}\n";
}

Vec3 centroid(int k) { return {k + 1.0 / 3, 1.0 / 3, 0}; }

TEST(MeshCamera, Distribution0RaysLeaveFaceCentroidsAlongTheOutsideNormal) {
  const Camera c = camera_of(row_of_faces(5) + "camera { mesh_camera { 1 0 mesh { M } } }");
  ASSERT_EQ(c.projection, Projection::mesh);
  EXPECT_FALSE(c.needs_pixel_rays());  // one plain ray a pixel: the packet path draws it
  // A 4×3 image: the top two rows take the first row of faces (POV-Ray's row quirk), the
  // third row the faces from 4 on; pixels past the last face have no ray.
  const int expected[3][4] = {{0, 1, 2, 3}, {0, 1, 2, 3}, {4, -1, -1, -1}};
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i) {
      Ray r;
      const bool has = c.ray_through(i + 0.5, j + 0.5, 4, 3, r);
      ASSERT_EQ(has, expected[j][i] >= 0) << i << "," << j;
      if (!has) continue;
      expect_near(r.origin, centroid(expected[j][i]));
      expect_near(r.direction, {0, 0, -1}, 1e-12);
    }
  // Anywhere in the pixel: the same face (antialiasing samples do not move the ray).
  Ray a, b;
  ASSERT_TRUE(c.ray_through(2.01, 1.99, 4, 3, a));
  ASSERT_TRUE(c.ray_through(2.99, 1.01, 4, 3, b));
  expect_near(a.origin, b.origin, 0);
}

TEST(MeshCamera, LocationZOffsetsAlongTheNormalAndDirectionZReverses) {
  const std::string mesh = row_of_faces(2);
  // Offset 0.5 along N = −z; the x and y of location and direction are not used.
  Camera c = camera_of(mesh + "camera { mesh_camera { 1 0 mesh { M } } location <3, 2, 0.5> direction <1, 1, 0.1> }");
  Ray r = c.ray_through(0.5, 0.5, 2, 1).value();
  expect_near(r.origin, centroid(0) + Vec3(0, 0, -0.5));
  expect_near(r.direction, {0, 0, -1});
  // Reversed rays keep the offset along N: baking's `location <0,0,0.01> direction -z`
  // starts outside the face and looks back at it.
  c = camera_of(mesh + "camera { mesh_camera { 1 0 mesh { M } } location <0, 0, 0.5> direction <0, 0, -1> }");
  r = c.ray_through(1.5, 0.5, 2, 1).value();
  expect_near(r.origin, centroid(1) + Vec3(0, 0, -0.5));
  expect_near(r.direction, {0, 0, 1});
  // Both numbers are taken after look_at and the camera's transformations.
  c = camera_of(mesh + "camera { mesh_camera { 1 0 mesh { M } } location <0, 0, 0.5> rotate 180*y }");
  r = c.ray_through(0.5, 0.5, 2, 1).value();
  expect_near(r.origin, centroid(0) + Vec3(0, 0, 0.5));
  expect_near(r.direction, {0, 0, 1});
  c = camera_of(mesh + "camera { mesh_camera { 1 0 mesh { M } } location <0, 0, 0.5> look_at <0, 0, 0.1> }");
  expect_near(c.ray_through(0.5, 0.5, 2, 1).value().direction, {0, 0, 1});
}

TEST(MeshCamera, MeshTransformationsCarryTheNormalByTheInverseTranspose) {
  const std::string mesh = row_of_faces(1);
  // A mirror does not turn the normal over.
  Camera c = camera_of(mesh + "camera { mesh_camera { 1 0 mesh { M scale <-1, 1, 1> } } }");
  Ray r = c.ray_through(0.5, 0.5, 1, 1).value();
  expect_near(r.origin, {-1.0 / 3, 1.0 / 3, 0});
  expect_near(r.direction, {0, 0, -1});
  // A shear tilting the plane z = 0 into z = x/2: the ray runs along that plane's normal.
  c = camera_of(mesh + "camera { mesh_camera { 1 0 mesh { M matrix <1,0,0.5, 0,1,0, 0,0,1, 0,0,0> } } }");
  r = c.ray_through(0.5, 0.5, 1, 1).value();
  expect_near(r.origin, {1.0 / 3, 1.0 / 3, 1.0 / 6});
  expect_near(r.direction, normalize(Vec3(0.5, 0, -1)));
}

TEST(MeshCamera, Distribution0TakesRayKFromMeshK) {
  const Camera c = camera_of(row_of_faces(6) + row_of_faces(2, "N") +
                             "camera { mesh_camera { 2 0 mesh { M } mesh { N translate <0, 0, 5> } } }");
  ASSERT_TRUE(c.mesh);
  EXPECT_EQ(c.mesh->rays_per_pixel(), 2);
  EXPECT_TRUE(c.needs_pixel_rays());
  Ray r;
  ASSERT_TRUE(c.mesh->ray(0, 1.5, 0.5, 3, 2, r));
  expect_near(r.origin, centroid(1));
  ASSERT_TRUE(c.mesh->ray(1, 1.5, 0.5, 3, 2, r));
  expect_near(r.origin, centroid(1) + Vec3(0, 0, 5));
  // Pixel 2 is past the second mesh's faces: only the first mesh's ray.
  EXPECT_TRUE(c.mesh->ray(0, 2.5, 0.5, 3, 2, r));
  EXPECT_FALSE(c.mesh->ray(1, 2.5, 0.5, 3, 2, r));
}

TEST(MeshCamera, Distribution1SumsTheMeshesIntoOneList) {
  const Camera c = camera_of(row_of_faces(2) + row_of_faces(3, "N") +
                             "camera { mesh_camera { 1 1 mesh { M } mesh { N translate <0, 0, 5> } } }");
  // A 4×2 image's pixels 0–3 (both rows): faces 0, 1 of M, then 0, 1 of N.
  Ray r;
  ASSERT_TRUE(c.ray_through(1.5, 1.5, 4, 2, r));
  expect_near(r.origin, centroid(1));
  ASSERT_TRUE(c.ray_through(3.5, 0.5, 4, 2, r));
  expect_near(r.origin, centroid(1) + Vec3(0, 0, 5));
  // POV-Ray 3.7 draws one ray a pixel here whatever rays_per_pixel says (with a warning).
  const SceneDescription scene = parse(row_of_faces(2) + "camera { mesh_camera { 3 1 mesh { M } } }");
  EXPECT_EQ(scene.warnings.size(), 1u);
  EXPECT_EQ(camera_from_povray(*scene.camera).mesh->rays_per_pixel(), 1);
}

TEST(MeshCamera, Distribution2CutsTheImageIntoOneBandPerMesh) {
  const std::string meshes = row_of_faces(20);
  const Camera c = camera_of(meshes +
                             "camera { mesh_camera { 1 2 mesh { M } mesh { M translate <0, 0, 1> } "
                             "mesh { M translate <0, 0, 2> } } }");
  // 7 columns, 3 meshes: bands [0, 2), [2, 5), [5, 7) (mesh ⌊(i + ½)·3/7⌋); the face is
  // row·⌊7/3⌋ + i, the column counted from the image's left edge.
  const int mesh_of[7] = {0, 0, 1, 1, 1, 2, 2};
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 7; ++i) {
      const Ray r = c.ray_through(i + 0.5, j + 0.5, 7, 3).value();
      const int row = std::max(j - 1, 0);
      expect_near(r.origin, centroid(row * 2 + i) + Vec3(0, 0, mesh_of[i]));
    }
}

// A 4×4 square at z = 0 with uv = its xy mapped to [0, 1]², two faces; vertex normals
// tilted out of the square's corners.
const char* uv_square =
    "#declare Q = mesh2 {\n"
    "  vertex_vectors { 4, <-2,-2,0>, <2,-2,0>, <2,2,0>, <-2,2,0> }\n"
    "  normal_vectors { 4, <-1,-1,-2>, <1,-1,-2>, <1,1,-2>, <-1,1,-2> }\n"
    "  uv_vectors { 4, <0,0>, <1,0>, <1,1>, <0,1> }\n"
    "  face_indices { 2, <0,1,2>, <0,2,3> }\n"
    "}\n";

TEST(MeshCamera, Distribution3MapsPixelsThroughTheUvMap) {
  const Camera c = camera_of(std::string(uv_square) + "camera { mesh_camera { 1 3 mesh { Q } } }");
  // u = X/8, v = 1 − Y/6 with X = min(px − ½, 6.5), Y = max(py − ½, ½) in an 8×6 image.
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 8; ++i) {
      const Ray r = c.ray_through(i + 0.5, j + 0.5, 8, 6).value();
      const double u = std::min(double(i), 6.5) / 8, v = 1 - std::max(double(j), 0.5) / 6;
      expect_near(r.origin, {-2 + 4 * u, -2 + 4 * v, 0}, 1e-9);
      expect_near(r.direction, {0, 0, -1}, 1e-12);  // flat without smooth: the face's N
    }
  // Left of u = 0 there is no face: no ray (an antialiasing sample left of the first centre).
  EXPECT_FALSE(c.ray_through(0.3, 2.5, 8, 6).has_value());
}

TEST(MeshCamera, Distribution3SmoothMixesTheVertexNormals) {
  const Camera c =
      camera_of(std::string(uv_square) + "camera { mesh_camera { 1 3 mesh { Q } smooth } location <0, 0, 2> }");
  // Pixel (0, 0) of 4×4: uv (0, 0.875), the point (−2, 1.5, 0) of face 1 (corners 0, 2, 3)
  // at weights 0.125, 0, 0.875: normal ∝ (−1, 0.75, −2), the offset along it too.
  const Ray r = c.ray_through(0.5, 0.5, 4, 4).value();
  const Vec3 n = normalize(Vec3(-1, 0.75, -2));
  expect_near(r.direction, n, 1e-9);
  expect_near(r.origin, Vec3(-2, 1.5, 0) + 2 * n, 1e-9);
}

TEST(MeshCamera, Distribution3TakesTheFirstFaceHoldingThePoint) {
  // Two faces cover the same uv triangle at different depths: the first one wins; only the
  // first mesh is looked at.
  const std::string text =
      "#declare T = mesh2 {\n"
      "  vertex_vectors { 6, <0,0,0>, <1,0,0>, <0,1,0>, <0,0,3>, <1,0,3>, <0,1,3> }\n"
      "  uv_vectors { 3, <0,0>, <1,0>, <0,1> }\n"
      "  face_indices { 2, <0,1,2>, <3,4,5> }\n"
      "  uv_indices { 2, <0,1,2>, <0,1,2> }\n"
      "}\n"
      "camera { mesh_camera { 1 3 mesh { T } mesh { Q } } }";
  const Camera c = camera_of(std::string(uv_square) + text);
  Ray r;
  ASSERT_TRUE(c.ray_through(1.5, 3.5, 4, 4, r));  // uv (0.25, 0.25)
  expect_near(r.origin, {0.25, 0.25, 0}, 1e-9);
  EXPECT_FALSE(c.ray_through(3.5, 0.5, 4, 4, r));  // uv (0.625, 0.875): outside T, Q not used
}

TEST(MeshCamera, UvGridFindsWhatAScanOfEveryFaceFinds) {
  // A uv map of many small faces, some overlapping: the grid's answer at random points is
  // the first face in order that holds the point.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0, 1);
  auto data = std::make_shared<MeshData>();
  const int faces = 300;
  for (int k = 0; k < faces; ++k) {
    const double u = unit(rng), v = unit(rng), s = 0.02 + 0.1 * unit(rng);
    for (int corner = 0; corner < 3; ++corner) {
      const double cu = u + (corner == 1 ? s : 0), cv = v + (corner == 2 ? s : 0);
      data->add_vertex({cu, cv, double(k)});  // z tells the faces apart
      data->uvs.insert(data->uvs.end(), {float(cu), float(cv)});
      data->indices.push_back(std::uint32_t(3 * k + corner));
      data->uv_indices.push_back(std::uint32_t(3 * k + corner));
    }
  }
  data->finish();
  MeshCamera::Settings settings;
  settings.distribution = 3;
  const MeshCamera camera(settings, {{data, Transform{}}});
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const double u = unit(rng) * 1.2 - 0.1, v = unit(rng) * 1.2 - 0.1;
    int expected = -1;
    for (int k = 0; k < faces && expected < 0; ++k) {
      const float* uv = &data->uvs[6 * std::size_t(k)];
      const double s = (u - uv[0]) / (uv[2] - uv[0]), t = (v - uv[1]) / (uv[5] - uv[1]);
      if (s >= -1e-9 && t >= -1e-9 && s + t <= 1 + 1e-9) expected = k;
    }
    // The pixel of uv (u, v) in a 100×100 image, away from the clamped column and row.
    Ray r;
    const bool found = camera.ray(0, u * 100 + 0.5, (1 - v) * 100 + 0.5, 100, 100, r);
    if (u * 100 > 98.5 || (1 - v) * 100 < 0.5) continue;
    ASSERT_EQ(found, expected >= 0) << u << " " << v;
    if (!found) continue;
    ++hits;
    EXPECT_NEAR(r.origin.z, expected, 1e-9);
  }
  EXPECT_GT(hits, 500);
}

TEST(MeshCamera, MaxDistance) {
  const std::string mesh = row_of_faces(1);
  Camera c = camera_of(mesh + "camera { mesh_camera { 1 0 0.5 mesh { M } } }");
  EXPECT_EQ(c.mesh->max_distance(), 0.5);
  EXPECT_TRUE(c.needs_pixel_rays());
  c = camera_of(mesh + "camera { mesh_camera { 1 0 1e-12 mesh { M } } }");  // ≤ POV-Ray's EPSILON: none
  EXPECT_EQ(c.mesh->max_distance(), 0);
}

TEST(MeshCamera, ParseErrorsAsPovRays) {
  const std::string mesh = row_of_faces(1);
  // The whole diagnostic, "test.pov:LINE:COLUMN: error: …".
  auto error_of = [&](const std::string& camera) { return format_error(parse_error(mesh + camera)); };
  EXPECT_TRUE(contains(error_of("camera { mesh_camera { 0 0 mesh { M } } }"), "1 to 1000000 rays per pixel"));
  EXPECT_TRUE(contains(error_of("camera { mesh_camera { 1 4 mesh { M } } }"), "no mesh_camera distribution type 4"));
  EXPECT_TRUE(contains(error_of("camera { mesh_camera { 2 0 mesh { M } } }"), "at most one ray per pixel per mesh"));
  EXPECT_TRUE(contains(error_of("camera { mesh_camera { 2 2 mesh { M } mesh { M } } }"), "takes 1 ray per pixel"));
  EXPECT_TRUE(contains(error_of("camera { mesh_camera { 1 0 mesh { M } smooth } }"), "only be used with mesh_camera distribution 3"));
  EXPECT_TRUE(contains(error_of("camera { mesh_camera { 1 0 } }"), "mesh or mesh2"));
  EXPECT_TRUE(contains(error_of("camera { mesh_camera { 1 0 sphere { 0, 1 } } }"), "mesh or mesh2"));
  EXPECT_TRUE(contains(error_of("camera { mesh_camera { 1, 0 mesh { M } } }"), "test.pov:4:25: error"));
  const std::string angle = error_of("camera { mesh_camera { 1 0 mesh { M } } angle 30 }");
  EXPECT_TRUE(contains(angle, "test.pov:4:41: error: a mesh_camera takes no angle")) << angle;
  // A mesh without uv_vectors makes distribution 3 black: a warning.
  EXPECT_EQ(parse(mesh + "camera { mesh_camera { 1 3 mesh { M } } }").warnings.size(), 1u);
  // mesh2 { Name } names a declared mesh as mesh { Name } does.
  EXPECT_TRUE(parse(mesh + "camera { mesh_camera { 1 0 mesh2 { M } } }").warnings.empty());
}

}  // namespace
}  // namespace solidray
