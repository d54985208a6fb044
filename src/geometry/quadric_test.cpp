#include "geometry/quadric.hpp"

#include <gtest/gtest.h>

#include <random>

#include "geometry/shape_properties.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

TEST(Quadric, SphereAsAQuadric) {
  const Quadric q({1, 1, 1}, {0, 0, 0}, {0, 0, 0}, -1);  // x² + y² + z² − 1
  const Ray ray{{0, 0, -5}, {0, 0, 1}};
  const auto hit = q.intersect(ray, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 4);
  EXPECT_NEAR(q.normal(ray, *hit).z, -1, 1e-15);
  EXPECT_TRUE(q.inside({0.5, 0, 0}));
  EXPECT_FALSE(q.inside({1.5, 0, 0}));
  EXPECT_FALSE(q.intersect({{0, 0, 5}, {0, 0, 1}}, 0, inf));   // behind the eye
  EXPECT_FALSE(q.intersect({{0, 2, -5}, {0, 0, 1}}, 0, inf));  // miss
  SpanList spans;
  q.spans({{0, 1, -5}, {0, 0, 1}}, spans);  // tangent
  EXPECT_TRUE(spans.empty());
  const auto from_inside = q.intersect({{0, 0, 0}, {0, 2, 0}}, 0, inf);
  ASSERT_TRUE(from_inside);
  EXPECT_DOUBLE_EQ(from_inside->t, 0.5);
}

TEST(Quadric, MixedTermOrderIsXyXzYz) {
  // D = 1 multiplies xy: f = xy + 0.5 vanishes at (1, −0.5, anything), not at (1, 0, −0.5).
  const Quadric q({0, 0, 0}, {1, 0, 0}, {0, 0, 0}, 0.5);
  EXPECT_DOUBLE_EQ(q.object_value({1, -0.5, 7}), 0);
  const Quadric e({0, 0, 0}, {0, 1, 0}, {0, 0, 0}, 0);  // E xz
  EXPECT_DOUBLE_EQ(e.object_value({2, 5, 3}), 6);
  const Quadric f({0, 0, 0}, {0, 0, 1}, {0, 0, 0}, 0);  // F yz
  EXPECT_DOUBLE_EQ(f.object_value({2, 5, 3}), 15);
  const Quadric linear({0, 0, 0}, {0, 0, 0}, {1, 2, 3}, 4);  // G x + H y + I z + J
  EXPECT_DOUBLE_EQ(linear.object_value({1, 1, 1}), 10);
}

TEST(Quadric, MatrixConstructorMatchesTheCoefficients) {
  Matrix4 m;  // xᵀQx for x² + 2y² − z² + 3xy − 4z + 0.5, Q not symmetric on purpose
  m.m[0][0] = 1;
  m.m[1][1] = 2;
  m.m[2][2] = -1;
  m.m[0][1] = 3;   // Q01 + Q10 = 3
  m.m[2][3] = -4;  // Q23 + Q32 = −4
  m.m[3][3] = 0.5;
  const Quadric from_matrix(m);
  const Quadric from_coefficients({1, 2, -1}, {3, 0, 0}, {0, 0, -4}, 0.5);
  for (const Vec3& p : {Vec3(1, 2, 3), Vec3(-0.5, 0.25, 2), Vec3(0, 0, 0)})
    EXPECT_DOUBLE_EQ(from_matrix.object_value(p), from_coefficients.object_value(p));
}

TEST(Quadric, InfiniteCylinderAndItsAsymptoticRay) {
  const Quadric cyl({1, 0, 1}, {0, 0, 0}, {0, 0, 0}, -1);  // x² + z² ≤ 1, along y
  EXPECT_FALSE(cyl.bounds().is_finite());
  SpanList spans;
  cyl.spans({{0, 0, 0}, {0, 1, 0}}, spans);  // along the axis: inside everywhere
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_EQ(spans[0].enter.t, -inf);
  EXPECT_EQ(spans[0].exit.t, inf);
  EXPECT_FALSE(cyl.intersect({{0, 0, 0}, {0, 1, 0}}, 0, inf));
  spans.clear();
  cyl.spans({{2, 0, 0}, {0, 1, 0}}, spans);  // parallel outside: never inside
  EXPECT_TRUE(spans.empty());
}

TEST(Quadric, ConeRayParallelToTheSideHasOneRoot) {
  const Quadric cone({1, 1, -1}, {0, 0, 0}, {0, 0, 0}, 0);  // x² + y² ≤ z², both nappes
  // Direction (1, 0, 1) lies on the asymptotic cone: vᵀQv = 0, so the quadratic is linear.
  const Ray ray{{-1, 0, 0.5}, {1, 0, 1}};
  const auto hit = cone.intersect(ray, 0, inf);
  ASSERT_TRUE(hit);
  const Vec3 p = ray.at(hit->t);
  EXPECT_NEAR(p.x * p.x + p.y * p.y - p.z * p.z, 0, 1e-14);
  SpanList spans;
  cone.spans(ray, spans);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_EQ(spans[0].exit.t, inf);  // inside from then on
}

TEST(Quadric, ConeThroughBothNappes) {
  const Quadric cone({1, 1, -1}, {0, 0, 0}, {0, 0, 0}, 0);
  SpanList spans;
  cone.spans({{0, 0.5, -5}, {0, 0, 1}}, spans);  // along z, off the axis: lower nappe, gap, upper
  ASSERT_EQ(spans.size(), 2u);
  EXPECT_EQ(spans[0].enter.t, -inf);
  EXPECT_NEAR(spans[0].exit.t, 4.5, 1e-14);
  EXPECT_NEAR(spans[1].enter.t, 5.5, 1e-14);
  EXPECT_EQ(spans[1].exit.t, inf);
  const auto hit = cone.intersect({{0, 0.5, -5}, {0, 0, 1}}, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 4.5, 1e-14);
}

TEST(Quadric, FarAwayRayStaysPrecise) {
  const Quadric s({1, 1, 1}, {0, 0, 0}, {0, 0, 0}, -1);
  const auto hit = s.intersect({{0, 0.5, -1e7}, {0, 0, 1}}, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 1e7 - std::sqrt(0.75), 1e-8);
}

struct QuadricCase {
  const char* name;
  Vec3 abc, def, ghi;
  double j;
};

class QuadricProperties : public ::testing::TestWithParam<QuadricCase> {};

TEST_P(QuadricProperties, PlainAndTransformed) {
  const QuadricCase& c = GetParam();
  auto value = [&](const Vec3& p) {
    return c.abc.x * p.x * p.x + c.abc.y * p.y * p.y + c.abc.z * p.z * p.z + c.def.x * p.x * p.y + c.def.y * p.x * p.z +
           c.def.z * p.y * p.z + c.ghi.x * p.x + c.ghi.y * p.y + c.ghi.z * p.z + c.j;
  };
  const Quadric plain(c.abc, c.def, c.ghi, c.j);
  testing::check_shape_properties(plain, value, {{Vec3(-1.5), Vec3(1.5)}, 10, 20000, 1e-9, 51});
  const Transform t = Transform::scale({1.5, 0.75, 1})
                          .then(Transform::rotate_degrees({15, -30, 45}))
                          .then(Transform::translate({1, -2, 0.5}));
  const Quadric moved(c.abc, c.def, c.ghi, c.j, t);
  testing::check_shape_properties(moved, [&](const Vec3& p) { return value(t.inverse_point(p)); },
                                  {t.bounds({Vec3(-1.5), Vec3(1.5)}), 10, 20000, 1e-9, 52});
  const Quadric inverted(c.abc, c.def, c.ghi, c.j, t, true);
  testing::check_shape_properties(inverted, [&](const Vec3& p) { return -value(t.inverse_point(p)); },
                                  {t.bounds({Vec3(-1.5), Vec3(1.5)}), 10, 10000, 1e-9, 53});
}

INSTANTIATE_TEST_SUITE_P(
    Shapes, QuadricProperties,
    ::testing::Values(QuadricCase{"ellipsoid", {1, 4, 0.5}, {0.3, 0, 0}, {0, 0, 0}, -1},
                      QuadricCase{"cylinder", {1, 0, 1}, {0, 0, 0}, {0, 0, 0}, -0.8},
                      QuadricCase{"cone", {1, -0.5, 1}, {0, 0, 0}, {0, 0, 0}, 0},
                      QuadricCase{"hyperboloid_of_one_sheet", {1, -1, 1}, {0, 0, 0}, {0, 0, 0}, -0.5},
                      QuadricCase{"hyperboloid_of_two_sheets", {-1, 1, -1}, {0, 0, 0}, {0, 0, 0}, -0.3},
                      QuadricCase{"hyperbolic_paraboloid", {1, -1, 0}, {0, 0, 0}, {0, 0, -1}, 0},
                      QuadricCase{"paraboloid", {1, 0, 1}, {0, 0, 0}, {0, -1, 0}, 0},
                      QuadricCase{"rotated_by_mixed_terms", {1, 1, -1}, {0.5, -0.4, 0.7}, {0.1, 0.2, -0.3}, -0.2}),
    [](const ::testing::TestParamInfo<QuadricCase>& info) { return std::string(info.param.name); });


// An ellipsoid (the quadratic part positive definite) has finite bounds, tight: the extreme
// points of the surface along each axis touch the box. Its complement (inverse), hyperboloids,
// paraboloids and planes stay infinite; an inverted "negative" ellipsoid is bounded, and a
// quadric whose solid is empty has empty bounds.
TEST(Quadric, EllipsoidBoundsAreFiniteAndTight) {
  // A tilted ellipsoid: mixed terms, linear terms (off-centre) and placed by a transform.
  const Vec3 abc{2, 1, 3}, def{0.8, -0.6, 0.5}, ghi{0.4, -1, 0.6};
  const double j = -2;
  const Transform placed = Transform::rotate_degrees({10, 40, -20}).then(Transform::translate({3, -1, 2}));
  const Quadric q(abc, def, ghi, j, placed);
  const Bounds3 b = q.bounds();
  ASSERT_TRUE(b.is_finite());
  // Sample the surface densely (rays from the object-space centre's neighbourhood outwards).
  const Quadric local(abc, def, ghi, j);
  std::mt19937_64 rng(3);
  Bounds3 seen;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 origin = placed.point({-0.1, 0.5, -0.1});
    const Ray ray{origin, testing::random_unit(rng)};
    ASSERT_TRUE(q.inside(origin));
    const auto hit = q.intersect(ray, 0, inf);
    ASSERT_TRUE(hit);
    const Vec3 p = ray.at(hit->t);
    EXPECT_TRUE(b.contains(p)) << p.x << " " << p.y << " " << p.z;
    seen.grow(p);
  }
  // The box of the sampled points approaches the bounds (the world box of a rotated
  // object-space box is looser than the points', so compare in object space).
  const Bounds3 object_box = local.bounds();
  Bounds3 seen_local;
  std::mt19937_64 rng2(4);
  for (int i = 0; i < 200000; ++i) {
    const Ray ray{{-0.1, 0.5, -0.1}, testing::random_unit(rng2)};
    seen_local.grow(ray.at(local.intersect(ray, 0, inf)->t));
  }
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_LE(object_box.lo[axis], seen_local.lo[axis]);
    EXPECT_GE(object_box.hi[axis], seen_local.hi[axis]);
    EXPECT_NEAR(object_box.lo[axis], seen_local.lo[axis], 2e-2);
    EXPECT_NEAR(object_box.hi[axis], seen_local.hi[axis], 2e-2);
  }
  // Axis-aligned: x²/4 + y² + z²/9 = 1 about (1, 2, 3) is exactly [−1, 3] × [1, 3] × [0, 6].
  const Quadric e({0.25, 1, 1.0 / 9}, {0, 0, 0}, {-0.5, -4, -2.0 / 3}, 0.25 + 4 + 1 - 1);
  const Bounds3 eb = e.bounds();
  EXPECT_NEAR(eb.lo.x, -1, 1e-8);
  EXPECT_NEAR(eb.hi.x, 3, 1e-8);
  EXPECT_NEAR(eb.lo.y, 1, 1e-8);
  EXPECT_NEAR(eb.hi.y, 3, 1e-8);
  EXPECT_NEAR(eb.lo.z, 0, 1e-8);
  EXPECT_NEAR(eb.hi.z, 6, 1e-8);

  EXPECT_FALSE(Quadric(abc, def, ghi, j, {}, /*inverted=*/true).bounds().is_finite());  // all but the ellipsoid
  EXPECT_FALSE(Quadric({1, -1, 1}, {0, 0, 0}, {0, 0, 0}, -1).bounds().is_finite());   // hyperboloid
  EXPECT_FALSE(Quadric({1, 0, 1}, {0, 0, 0}, {0, -1, 0}, 0).bounds().is_finite());    // paraboloid
  EXPECT_FALSE(Quadric({-1, -1, -1}, {0, 0, 0}, {0, 0, 0}, 1).bounds().is_finite());  // outside a sphere
  const Quadric inside_out({-1, -1, -1}, {0, 0, 0}, {0, 0, 0}, 1, {}, /*inverted=*/true);  // the unit ball again
  EXPECT_NEAR(inside_out.bounds().hi.x, 1, 1e-8);
  EXPECT_TRUE(Quadric({1, 1, 1}, {0, 0, 0}, {0, 0, 0}, 1).bounds().empty());  // x² + y² + z² + 1 ≤ 0: nothing
}

}  // namespace
}  // namespace solidray
