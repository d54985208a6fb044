#include "geometry/plane.hpp"

#include <gtest/gtest.h>

#include <random>

#include "geometry/bounds_properties.hpp"
#include "geometry/shape_properties.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

TEST(Plane, HalfSpaceIsBelowTheNormal) {
  const Plane p({0, 1, 0}, -1);  // y = −1, solid below
  EXPECT_TRUE(p.inside({0, -2, 0}));
  EXPECT_FALSE(p.inside({0, 0, 0}));
  EXPECT_FALSE(p.bounds().is_finite());
}

// An axis-aligned half-space bounds one side of its axis (after its transform), so that the
// box of an intersection with it can be finite; any other orientation bounds nothing.
TEST(Plane, AxisAlignedHalfSpaceIsBoundedOnOneSide) {
  const Bounds3 below = Plane({0, 1, 0}, 0.75).bounds();  // y ≤ 0.75
  EXPECT_EQ(below.hi.y, 0.75);
  EXPECT_EQ(below.lo.y, -inf);
  EXPECT_EQ(below.lo.x, -inf);
  EXPECT_EQ(below.hi.x, inf);
  EXPECT_EQ(below.hi.z, inf);
  const Bounds3 above = Plane({0, -1, 0}, -0.25).bounds();  // −y ≤ −0.25: y ≥ 0.25
  EXPECT_EQ(above.lo.y, 0.25);
  EXPECT_EQ(above.hi.y, inf);
  const Bounds3 inverted = Plane({0, 1, 0}, 0.75, {}, true).bounds();  // y ≥ 0.75
  EXPECT_EQ(inverted.lo.y, 0.75);
  EXPECT_EQ(inverted.hi.y, inf);
  // x ≤ 1, scaled by 2 and moved by 3: x ≤ 5; rotated about x, still the same slab side.
  const Transform placed = Transform::scale(Vec3(2)).then(Transform::translate({3, -1, 4}));
  EXPECT_DOUBLE_EQ(Plane({1, 0, 0}, 1, placed).bounds().hi.x, 5);
  EXPECT_DOUBLE_EQ(Plane({1, 0, 0}, 1, Transform::rotate_degrees({30, 0, 0})).bounds().hi.x, 1);
  // A mirror turns the side: x ≤ 1 scaled by −1 is x ≥ −1.
  EXPECT_DOUBLE_EQ(Plane({1, 0, 0}, 1, Transform::scale({-1, 1, 1})).bounds().lo.x, -1);
  EXPECT_TRUE(Plane({1, 1, 0}, 0).bounds().is_infinite());
  EXPECT_TRUE(Plane({0, 1, 0}, 0, Transform::rotate_degrees({0, 0, 30})).bounds().is_infinite());
}

TEST(Plane, BoundsHoldTheHalfSpace) {
  const Bounds3 sample{Vec3(-3), Vec3(3)};
  unsigned seed = 40;
  for (const bool inverted : {false, true})
    for (const Transform& placed :
         {Transform(), Transform::translate({0.3, -0.7, 1.1}), Transform::scale({2, -0.5, 3}),
          Transform::rotate_degrees({90, 0, 0}), Transform::rotate_degrees({0, 25, 0}).then(Transform::translate({1, 2, 0}))})
      for (const Vec3& normal : {Vec3(0, 1, 0), Vec3(-1, 0, 0), Vec3(0, 0, 2), Vec3(1, -1, 0.5)}) {
        const Plane p(normal, 0.4, placed, inverted);
        EXPECT_GT(testing::check_bounds_hold_the_solid(p, sample, ++seed, 4000), 100);
      }
}

TEST(Plane, DistanceIsMeasuredAlongTheNormalisedNormal) {
  // plane { <0, 2, 0>, 1 } is y = 1 (POV-Ray normalises the normal and keeps d).
  const Plane p({0, 2, 0}, 1);
  const auto hit = p.intersect({{0, 5, 0}, {0, -1, 0}}, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 4);
}

TEST(Plane, HitsFromAboveAndBelowAndParallelMiss) {
  const Plane p({0, 1, 0}, 0);
  const auto above = p.intersect({{0, 2, 0}, {0, -1, 0}}, 0, inf);
  ASSERT_TRUE(above);
  EXPECT_DOUBLE_EQ(above->t, 2);
  EXPECT_DOUBLE_EQ(p.normal({{0, 2, 0}, {0, -1, 0}}, *above).y, 1);
  ASSERT_TRUE(p.intersect({{0, -2, 0}, {0, 1, 1}}, 0, inf));
  EXPECT_FALSE(p.intersect({{0, 2, 0}, {1, 0, 0}}, 0, inf));
  EXPECT_FALSE(p.intersect({{0, 2, 0}, {0, 1, 0}}, 0, inf));  // moving away
}

TEST(Plane, SpansOfAHalfSpace) {
  const Plane p({0, 1, 0}, 0);
  SpanList spans;
  p.spans({{0, 2, 0}, {0, -1, 0}}, spans);  // enters at t = 2, stays inside
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_DOUBLE_EQ(spans[0].enter.t, 2);
  EXPECT_EQ(spans[0].exit.t, inf);
  spans.clear();
  p.spans({{0, -2, 0}, {1, 0, 0}}, spans);  // parallel, inside all along
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_EQ(spans[0].enter.t, -inf);
  spans.clear();
  p.spans({{0, 2, 0}, {1, 0, 0}}, spans);  // parallel, outside
  EXPECT_TRUE(spans.empty());
}

TEST(Plane, Properties) {
  const Vec3 n = normalize(Vec3(1, 2, -0.5));
  const Plane p(n, 0.7);
  auto f = [&](const Vec3& q) { return dot(n, q) - 0.7; };
  testing::check_shape_properties(p, f, {{Vec3(-2), Vec3(2)}});
}

TEST(Plane, PropertiesWhenRotatedAndTranslated) {
  const Transform t = Transform::rotate_degrees({0, 0, 30}).then(Transform::translate({0, 3, 0}));
  const Plane p({0, 1, 0}, 0, t);
  auto f = [&](const Vec3& q) { return t.inverse_point(q).y; };
  testing::check_shape_properties(p, f, {{Vec3(-2), Vec3(5)}, 10, 20000, 1e-9, 5});
}

// intersect() works on the world-space plane equation; spans() on the object-space one.
// Under a sheared, non-uniformly scaled, rotated and translated transform both must give
// the same crossing for every ray, and the crossing must lie on the transformed plane.
TEST(Plane, WorldSpaceIntersectAgreesWithTheObjectSpaceSpans) {
  const Transform t = Transform::scale({2, 0.5, 3})
                          .then(Transform::rotate_degrees({20, -35, 50}))
                          .then(Transform::translate({1, -4, 2.5}));
  const Vec3 n = normalize(Vec3(0.3, 1, -0.2));
  const Plane p(n, 1.5, t);
  std::mt19937_64 rng(11);
  int hits = 0;
  SpanList spans;
  for (int i = 0; i < 2000; ++i) {
    const Ray ray{testing::random_unit(rng) * 8.0, testing::random_unit(rng) * (0.5 + (i % 5))};
    const auto hit = p.intersect(ray, 0, inf);
    spans.clear();
    p.spans(ray, spans);
    double crossing = inf;
    for (const Span& s : spans)
      for (const SpanEnd& e : {s.enter, s.exit})
        if (std::isfinite(e.t) && e.t > 0) crossing = std::min(crossing, e.t);
    ASSERT_EQ(hit.has_value(), std::isfinite(crossing)) << i;
    if (!hit) continue;
    ++hits;
    EXPECT_NEAR(hit->t, crossing, 1e-12 * (1 + crossing)) << i;
    EXPECT_NEAR(dot(n, t.inverse_point(ray.at(hit->t))), 1.5, 1e-11) << i;
  }
  EXPECT_GT(hits, 500);
}

// normal() returns the world normal computed once; it must be the very bits the general
// TransformedShape::normal computes at each hit, for a plain, a transformed and an
// inverted plane.
TEST(Plane, PrecomputedNormalIsTheGeneralOne) {
  const Transform t = Transform::scale({2, 0.5, 3}).then(Transform::rotate_degrees({20, -35, 50}));
  const Plane plain({0, 1, 0}, 0);
  const Plane turned(Vec3(0.3, 1, -0.2), 1.5, t);
  const Plane inverted(Vec3(0.3, 1, -0.2), 1.5, t, true);
  std::mt19937_64 rng(12);
  int hits = 0;
  for (const Plane* p : {&plain, &turned, &inverted})
    for (int i = 0; i < 500; ++i) {
      const Ray ray{testing::random_unit(rng) * 8.0, testing::random_unit(rng)};
      const auto hit = p->intersect(ray, 0, inf);
      if (!hit) continue;
      ++hits;
      const Vec3 general = p->TransformedShape::normal(ray, *hit);
      const Vec3 n = p->normal(ray, *hit);
      EXPECT_EQ(n.x, general.x);
      EXPECT_EQ(n.y, general.y);
      EXPECT_EQ(n.z, general.z);
    }
  EXPECT_GT(hits, 300);
  EXPECT_LT(inverted.normal({}, {}).y, 0);  // the inverse's outward side is the other one
}

}  // namespace
}  // namespace solidray
