#include "geometry/quadric.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "geometry/bounds_properties.hpp"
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

// A quadric that does not depend on some axis is a solid swept along it: an infinite
// cylinder is bounded across its axis, a slab between two parallel planes along one axis.
TEST(Quadric, CylinderAndSlabAreBoundedAcrossTheirAxes) {
  const Bounds3 cyl = Quadric({1, 0, 1}, {0, 0, 0}, {0, 0, 0}, -0.09 * 0.09).bounds();  // the golf tee's stem
  EXPECT_NEAR(cyl.lo.x, -0.09, 1e-9);  // with the 1e-9 relative slack for the roots' rounding
  EXPECT_NEAR(cyl.hi.x, 0.09, 1e-9);
  EXPECT_NEAR(cyl.lo.z, -0.09, 1e-9);
  EXPECT_NEAR(cyl.hi.z, 0.09, 1e-9);
  EXPECT_LE(cyl.lo.x, -0.09);
  EXPECT_GE(cyl.hi.z, 0.09);
  EXPECT_EQ(cyl.lo.y, -inf);
  EXPECT_EQ(cyl.hi.y, inf);
  // (x − 2)² + z²/4 ≤ 1, with an xz term that tilts the ellipse: x² − 4x + z²/4 + xz/4 + 3.
  const Quadric tilted({1, 0, 0.25}, {0, 0.25, 0}, {-4, 0, 0}, 3);
  const Bounds3 tb = tilted.bounds();
  EXPECT_TRUE(std::isfinite(tb.lo.x) && std::isfinite(tb.hi.z));
  EXPECT_EQ(tb.hi.y, inf);
  const Bounds3 slab = Quadric({0, 0, 1}, {0, 0, 0}, {0, 0, 0}, -4).bounds();  // −2 ≤ z ≤ 2
  EXPECT_NEAR(slab.lo.z, -2, 1e-8);
  EXPECT_NEAR(slab.hi.z, 2, 1e-8);
  EXPECT_EQ(slab.hi.x, inf);
  EXPECT_EQ(slab.lo.y, -inf);
  // Turned about its own axis the cylinder stays bounded across it; tilted, only the axis
  // that the tilt leaves alone stays bounded.
  const Bounds3 turned = Quadric({1, 0, 1}, {0, 0, 0}, {0, 0, 0}, -1, Transform::rotate_degrees({0, 30, 0})).bounds();
  EXPECT_NEAR(turned.hi.x, std::cos(std::numbers::pi / 6) + std::sin(std::numbers::pi / 6), 1e-8);  // the box of the turned box
  EXPECT_EQ(turned.hi.y, inf);
  const Bounds3 leaning = Quadric({1, 0, 1}, {0, 0, 0}, {0, 0, 0}, -1, Transform::rotate_degrees({30, 0, 0})).bounds();
  EXPECT_NEAR(leaning.hi.x, 1, 1e-8);
  EXPECT_EQ(leaning.hi.z, inf);
  EXPECT_EQ(leaning.lo.y, -inf);
  // Not bounded: the outside of a cylinder, a paraboloid (y appears, linearly), a
  // hyperbolic cylinder, and a cylinder written with an xy term that couples y in.
  EXPECT_TRUE(Quadric({1, 0, 1}, {0, 0, 0}, {0, 0, 0}, -1, {}, /*inverted=*/true).bounds().is_infinite());
  EXPECT_TRUE(Quadric({1, 0, 1}, {0, 0, 0}, {0, -1, 0}, 0).bounds().is_infinite());
  EXPECT_TRUE(Quadric({1, 0, -1}, {0, 0, 0}, {0, 0, 0}, -1).bounds().is_infinite());
  EXPECT_TRUE(Quadric({1, 1, 1}, {2, 0, 0}, {0, 0, 0}, -1).bounds().is_infinite());  // (x + y)² + z² ≤ 1
  // No solid at all: x² + z² + 1 ≤ 0.
  EXPECT_TRUE(Quadric({1, 0, 1}, {0, 0, 0}, {0, 0, 0}, 1).bounds().empty());
}

TEST(Quadric, BoundsHoldTheSolid) {
  struct Case {
    Vec3 abc, def, ghi;
    double j;
  };
  const Case cases[] = {
      {{1, 0, 1}, {0, 0, 0}, {0, 0, 0}, -0.81},       // cylinder along y
      {{1, 0, 0.25}, {0, 0.25, 0}, {-4, 0, 0}, 3},    // tilted elliptic cylinder, off-centre
      {{0, 2, 0}, {0, 0, 0}, {0, 1, 0}, -1},          // slab in y, off-centre
      {{2, 1, 3}, {0.8, -0.6, 0.5}, {0.4, -1, 0.6}, -2},  // ellipsoid
      {{1, -1, 1}, {0, 0, 0}, {0, 0, 0}, -0.5},       // hyperboloid (unbounded)
  };
  const Bounds3 sample{Vec3(-3), Vec3(3)};
  unsigned seed = 70;
  for (const Case& c : cases)
    for (const bool inverted : {false, true})
      for (const Transform& placed : {Transform(), Transform::rotate_degrees({0, 35, 0}).then(Transform::translate({0.5, 1, -0.5})),
                                      Transform::rotate_degrees({20, 0, 10}), Transform::scale({1.5, 0.5, 2})}) {
        const Quadric q(c.abc, c.def, c.ghi, c.j, placed, inverted);
        EXPECT_GT(testing::check_bounds_hold_the_solid(q, sample, ++seed, 4000), 10);
      }
}

// Within a box (a slab between two planes, or a finite box), the box solid_bounds_within
// gives holds every point of the solid in the box — for separable quadrics, plain, inverted,
// turned or scaled — and for a hyperboloid between two planes it is the one POV-Ray 3.7's
// min_extent/max_extent give (chess2.pov's pawn: ±1.346 across y from 2.5 to 5.5).
TEST(Quadric, SolidBoundsWithinABoxHoldTheSolidThere) {
  struct Case {
    Vec3 abc, ghi;
    double j;
  };
  const Case cases[] = {
      {{1, -1, 1}, {0, 0, 0}, -1},      // hyperboloid of one sheet about y
      {{1, -1, 1}, {0, 0, 0}, 1},       // of two sheets
      {{1, -0.4, 1}, {0.3, 0, 0}, 0},   // a cone, off the axis
      {{1, 0, 1}, {0, -1, 0}, 0},       // paraboloid
      {{0, 0, 1}, {0.5, 0, 0}, -0.25},  // parabolic cylinder
      {{-1, -1, 1}, {0, 0, 0}, 0.5},    // hyperboloid about z, the other way round
  };
  const Bounds3 boxes[] = {
      {Vec3(-inf, -1.5, -inf), Vec3(inf, 2, inf)},  // a slab in y
      {Vec3(-inf, -inf, -0.5), Vec3(inf, inf, 1)},  // in z
      {Vec3(-2, -1, -inf), Vec3(1, 3, inf)},        // a column
      {Vec3(-1, -2, -3), Vec3(2, 1, 0.5)},          // finite
  };
  std::mt19937_64 rng(91);
  std::uniform_real_distribution<double> u(0, 1);
  int met = 0;
  for (const Case& c : cases)
    for (const bool inverted : {false, true})
      for (const Transform& placed : {Transform(), Transform::scale({0.5, 1, 0.5}).then(Transform::translate({0, 5, 1})),
                                      Transform::rotate_degrees({0, 90, 0}), Transform::rotate_degrees({20, 30, 0})})
        for (const Bounds3& box : boxes) {
          const Quadric q(c.abc, {0, 0, 0}, c.ghi, c.j, placed, inverted);
          const Bounds3 within = q.solid_bounds_within(box);
          // Points of the box (within ±40 along its open axes) inside the solid.
          int inside = 0;
          for (int n = 0; n < 20000; ++n) {
            Vec3 p;
            for (int i = 0; i < 3; ++i) {
              const double lo = std::max(box.lo[i], -40.0), hi = std::min(box.hi[i], 40.0);
              p[i] = lo + u(rng) * (hi - lo);
            }
            if (!q.inside(p)) continue;
            ++inside;
            ASSERT_TRUE(testing::in_box(within, p, 0)) << p.x << " " << p.y << " " << p.z;
          }
          met += inside > 0;
        }
  EXPECT_GE(met, 185);  // of 192 cases: most boxes meet their solid (a moved one may miss it)
  const Quadric pawn({1, -1, 1}, {0, 0, 0}, {0, 0, 0}, -1,
                     Transform::translate({0, 5, 0}).then(Transform::scale({0.5, 1, 0.5})));
  const Bounds3 slab{Vec3(-inf, 2.5, -inf), Vec3(inf, 5.5, inf)};
  const Bounds3 b = pawn.solid_bounds_within(slab);
  const double r = 0.5 * std::sqrt(1 + 2.5 * 2.5);  // at y = 2.5, 2.5 below the waist
  for (int i : {0, 2}) {
    EXPECT_NEAR(b.lo[i], -r, 1e-8);
    EXPECT_NEAR(b.hi[i], r, 1e-8);
  }
  EXPECT_EQ(b.lo.y, 2.5);
  EXPECT_EQ(b.hi.y, 5.5);
  // A quadric with mixed terms keeps Shape's box: the slab itself.
  const Quadric mixed({1, -1, 1}, {0.5, 0, 0}, {0, 0, 0}, -1);
  EXPECT_FALSE(mixed.solid_bounds_within(slab).is_finite());
}

}  // namespace
}  // namespace solidray
