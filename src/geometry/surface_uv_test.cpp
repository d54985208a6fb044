// The uv of each shape POV-Ray 3.7 uv-maps, at points whose uv POV-Ray's renders give
// (tests/scenes/uvmap.pov compares whole pictures): seams, poles, faces, segments.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "geometry/bicubic_patch.hpp"
#include "geometry/box.hpp"
#include "geometry/cylinder.hpp"
#include "geometry/lathe.hpp"
#include "geometry/mesh.hpp"
#include "geometry/sor.hpp"
#include "geometry/sphere.hpp"
#include "geometry/surface_uv.hpp"
#include "geometry/torus.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

void expect_uv(const Vec3& uv, double u, double v, const char* where) {
  EXPECT_NEAR(uv.x, u, 1e-9) << where;
  EXPECT_NEAR(uv.y, v, 1e-9) << where;
  EXPECT_EQ(uv.z, 0) << where;
}

// The uv where a world ray first meets the shape.
Vec3 uv_along(const Shape& shape, const Ray& ray) {
  const auto hit = shape.intersect(ray, 0, inf);
  EXPECT_TRUE(hit);
  return hit ? shape.uv_point(ray, *hit) : Vec3{-1, -1, -1};
}

TEST(SurfaceUv, SphereFromPoleToPoleAroundY) {
  expect_uv(sphere_uv({1, 0, 0}), 0, 0.5, "+x: the seam");
  expect_uv(sphere_uv({0, 0, 1}), 0.25, 0.5, "+z");
  expect_uv(sphere_uv({-1, 0, 0}), 0.5, 0.5, "-x");
  expect_uv(sphere_uv({0, 0, -1}), 0.75, 0.5, "-z: what the default camera sees");
  expect_uv(sphere_uv({0, 1, 0}), 0, 1, "north pole");
  expect_uv(sphere_uv({0, -1, 0}), 0, 0, "south pole");
  expect_uv(sphere_uv({0, 0.8, -0.6}), 0.75, 0.5 + std::asin(0.8) / M_PI, "latitude");
  // Just below the seam on the −z side: u close to 1, never 1 itself.
  const Vec3 below = sphere_uv({1, 0, -1e-12});
  EXPECT_GT(below.x, 0.999);
  EXPECT_LT(below.x, 1.0);
}

TEST(SurfaceUv, BoxIsPovRaysUnfoldedCross) {
  const Vec3 lo{-1, -1, -1}, hi{1, 1, 1};
  expect_uv(box_uv({0, 0, -1}, lo, hi, Box::kMinusZ), 0.875, 0.5, "-z centre");
  expect_uv(box_uv({-1, 1, -1}, lo, hi, Box::kMinusZ), 1.0, 2.0 / 3, "-z corner at -x, top");
  expect_uv(box_uv({0, 0, 1}, lo, hi, Box::kPlusZ), 0.375, 0.5, "+z centre");
  expect_uv(box_uv({1, 0, 0}, lo, hi, Box::kPlusX), 0.625, 0.5, "+x centre");
  expect_uv(box_uv({1, -1, 1}, lo, hi, Box::kPlusX), 0.5, 1.0 / 3, "+x meets +z");
  expect_uv(box_uv({-1, 0, 0}, lo, hi, Box::kMinusX), 0.125, 0.5, "-x centre");
  expect_uv(box_uv({-1, 0, -1}, lo, hi, Box::kMinusX), 0, 0.5, "-x meets -z at u = 0");
  expect_uv(box_uv({0, 1, 0}, lo, hi, Box::kPlusY), 0.375, 5.0 / 6, "top centre");
  expect_uv(box_uv({1, 1, 1}, lo, hi, Box::kPlusY), 0.5, 2.0 / 3, "top meets +z");
  expect_uv(box_uv({0, -1, 0}, lo, hi, Box::kMinusY), 0.375, 1.0 / 6, "bottom centre");
  expect_uv(box_uv({-1, -1, 1}, lo, hi, Box::kMinusY), 0.25, 1.0 / 3, "bottom meets +z");
  // A box of other proportions maps each face onto the same cell.
  expect_uv(box_uv({2, 0.5, 3}, {0, 0, 0}, {4, 1, 6}, Box::kMinusZ), 0.875, 0.5, "centre of a long box's -z");
}

TEST(SurfaceUv, TorusAroundTheRingAndTheTube) {
  const double R = 1;
  expect_uv(torus_uv({-1.4, 0, 0}, R), 0, 0.5, "outer equator at -x: both seams' start");
  expect_uv(torus_uv({0, 0, 1.4}, R), 0.25, 0.5, "+z");
  expect_uv(torus_uv({1.4, 0, 0}, R), 0.5, 0.5, "+x");
  expect_uv(torus_uv({0, 0, -1.4}, R), 0.75, 0.5, "-z");
  expect_uv(torus_uv({0, 0.4, -1}, R), 0.75, 0.75, "top of the tube");
  expect_uv(torus_uv({0, -0.4, -1}, R), 0.75, 0.25, "bottom of the tube");
  expect_uv(torus_uv({0, 0, -0.6}, R), 0.75, 1.0, "inner equator");
}

TEST(SurfaceUv, ShapesGiveObjectSpaceUvThroughTheirTransforms) {
  // A sphere of radius 2 turned 90° about y: the uv at the world point (0, 0, −2) is the
  // object-space point's, a quarter turn from the unturned sphere's ¾.
  const Transform turn = Transform::rotate_degrees({0, 90, 0});
  const Sphere sphere({0, 0, 0}, 2, turn);
  const Vec3 turned = uv_along(sphere, Ray{{0, 0, -5}, {0, 0, 1}});
  expect_uv(turned, sphere_uv(turn.inverse_point({0, 0, -2}) * 0.5).x, 0.5, "turned sphere");
  const double turn_apart = std::abs(turned.x - 0.75);  // around the circle, u wraps at 1
  EXPECT_NEAR(std::min(turn_apart, 1 - turn_apart), 0.25, 1e-9);
  const Sphere moved({1, 2, 3}, 0.5);
  expect_uv(uv_along(moved, Ray{{1, 2, -5}, {0, 0, 1}}), 0.75, 0.5, "moved sphere");
  const Box box({0, 0, 0}, {2, 2, 2}, Transform::translate({-1, -1, -1}));
  expect_uv(uv_along(box, Ray{{0, 5, 0}, {0, -1, 0}}), 0.375, 5.0 / 6, "box top from above");
  const Torus torus(1, 0.25, false, Transform::scale({2, 2, 2}));
  expect_uv(uv_along(torus, Ray{{0, 5, -2}, {0, -1, 0}}), 0.75, 0.75, "scaled torus from above");
  // Shapes without a parametrisation: POV-Ray's world x and y.
  const Cylinder cylinder({0, -1, 0}, {0, 1, 0}, 1, false, Transform::translate({0.3, 0.2, 0}));
  expect_uv(uv_along(cylinder, Ray{{0.5, 0.7, -5}, {0, 0, 1}}), 0.5, 0.7, "cylinder");
}

TEST(SurfaceUv, LatheAndSorFollowTheirSegments) {
  // The profile (0.5, 0) → (1, 0) → (1, 1) → (0.5, 2): three straight segments, v = (i + s)/3.
  const Lathe lathe({PlaneCurve::line(0.5, 0, 1, 0), PlaneCurve::line(1, 0, 1, 1), PlaneCurve::line(1, 1, 0.5, 2)});
  expect_uv(uv_along(lathe, Ray{{0, 0.25, -5}, {0, 0, 1}}), 0.75, (1 + 0.25) / 3, "second segment");
  expect_uv(uv_along(lathe, Ray{{5, 1.5, 0}, {-1, 0, 0}}), 0, (2 + 0.5) / 3, "third segment at +x");
  // sor through (1, 0), (0.8, 0.5), (0.6, 2): two segments of unequal height, each half of v.
  const Sor sor({{1, -1}, {1, 0}, {0.8, 0.5}, {0.6, 2}, {0.6, 3}}, false, false);
  const Vec3 low = uv_along(sor, Ray{{0, 0.25, -5}, {0, 0, 1}});
  expect_uv(low, 0.75, 0.25, "first segment: its height is half of v");
  expect_uv(uv_along(sor, Ray{{0, 1.25, -5}, {0, 0, 1}}), 0.75, 0.5 + 0.5 * 0.75 / 1.5, "second segment");
  // The caps: r/r_bottom below, 1 − r/r_top above (POV-Ray's disc mapping).
  expect_uv(uv_along(sor, Ray{{0.5, -5, 0}, {0, 1, 0}}), 0, 0.5, "bottom cap");
  expect_uv(uv_along(sor, Ray{{-0.3, 5, 0}, {0, -1, 0}}), 0.5, 0.5, "top cap");
}

TEST(SurfaceUv, BicubicPatchMapsItsParametersOntoTheCornerUvs) {
  std::array<Vec3, 16> flat;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) flat[4 * j + i] = {i / 3.0, j / 3.0, 0};
  BicubicPatch patch(flat);
  expect_uv(uv_along(patch, Ray{{0.25, 0.75, -1}, {0, 0, 1}}), 0.25, 0.75, "default corners");
  patch.set_uv_corners({Vec3{0.1, 0.2, 0}, Vec3{0.9, 0.2, 0}, Vec3{0.8, 0.7, 0}, Vec3{0.2, 0.9, 0}});
  const Vec3 uv = uv_along(patch, Ray{{0.2, 1.0 - 1e-9, -1}, {0, 0, 1}});
  EXPECT_NEAR(uv.x, 0.32, 1e-6);  // along the top edge, from <0.2, 0.9> to <0.8, 0.7>
  EXPECT_NEAR(uv.y, 0.86, 1e-6);
}

TEST(SurfaceUv, MeshInterpolatesItsVertexUvs) {
  auto triangle = [] {
    auto d = std::make_shared<MeshData>();
    for (const Vec3& v : {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}}) d->add_vertex(v);
    d->indices = {0, 1, 2};
    return d;
  };
  auto data = triangle(), plain = triangle();
  data->uvs = {0.1f, 0.1f, 0.9f, 0.1f, 0.1f, 0.9f};
  data->uv_indices = {0, 1, 2};
  data->finish();
  plain->finish();
  const Ray ray{{0.25, 0.5, -1}, {0, 0, 1}};
  const Vec3 uv = uv_along(Mesh(data), ray);
  EXPECT_NEAR(uv.x, 0.1 + 0.8 * 0.25, 1e-6);
  EXPECT_NEAR(uv.y, 0.1 + 0.8 * 0.5, 1e-6);
  expect_uv(uv_along(Mesh(plain), ray), 0, 0, "no uv_vectors: (0, 0)");
}

TEST(SurfaceUv, MeshPartMaterialsPerFaceAndPerVertex) {
  auto data = std::make_shared<MeshData>();
  for (const Vec3& v : {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{1, 1, 0}}) data->add_vertex(v);
  data->indices = {0, 1, 2, 1, 3, 2};
  data->texture_indices = {0, 1, 2, MeshData::own_texture, MeshData::own_texture, MeshData::own_texture};
  data->texture_count = 3;
  data->finish();
  Mesh mesh(data);
  mesh.attributes.material = 7;
  mesh.set_texture_materials({10, 11, 12});
  const Ray corner_ray{{0.25, 0.5, -1}, {0, 0, 1}};
  const auto hit = mesh.intersect(corner_ray, 0, inf);
  ASSERT_TRUE(hit);
  const Shape::PartMaterials blend = mesh.part_materials(corner_ray, *hit);
  ASSERT_EQ(blend.count, 3);
  EXPECT_EQ(blend.material[0], 10u);
  EXPECT_EQ(blend.material[2], 12u);
  EXPECT_NEAR(blend.weight[0], 0.25, 1e-9);
  EXPECT_NEAR(blend.weight[1], 0.25, 1e-9);
  EXPECT_NEAR(blend.weight[2], 0.5, 1e-9);
  const Ray own_ray{{0.8, 0.8, -1}, {0, 0, 1}};
  const Shape::PartMaterials own = mesh.part_materials(own_ray, *mesh.intersect(own_ray, 0, inf));
  ASSERT_EQ(own.count, 1);
  EXPECT_EQ(own.material[0], 7u);
}

}  // namespace
}  // namespace solidray
