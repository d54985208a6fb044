#include "geometry/plane.hpp"

#include <gtest/gtest.h>

#include <random>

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

}  // namespace
}  // namespace solidray
