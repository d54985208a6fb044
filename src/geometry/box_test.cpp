#include "geometry/box.hpp"

#include <gtest/gtest.h>

#include "geometry/shape_properties.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// The box's implicit function: max over the axes of the distance outside each slab.
double box_f(const Vec3& lo, const Vec3& hi, const Vec3& p) {
  double f = -inf;
  for (int i = 0; i < 3; ++i) f = std::max({f, lo[i] - p[i], p[i] - hi[i]});
  return f;
}

TEST(Box, CornersAreSortedPerAxis) {
  const Box b({1, -1, 3}, {-1, 2, 0});
  EXPECT_EQ(b.lo(), Vec3(-1, -1, 0));
  EXPECT_EQ(b.hi(), Vec3(1, 2, 3));
  EXPECT_TRUE(b.inside({0, 0, 1}));
  EXPECT_FALSE(b.inside({0, 0, -0.1}));
}

TEST(Box, HitFromOutsideGivesTheFaceNormal) {
  const Box b({-1, -1, 4}, {1, 1, 6});
  const Ray ray{{0, 0, 0}, {0, 0, 1}};
  const auto hit = b.intersect(ray, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 4);
  EXPECT_EQ(hit->part, Box::kMinusZ);
  EXPECT_EQ(b.normal(ray, *hit), Vec3(0, 0, -1));
  const Ray side{{5, 0.5, 5}, {-2, 0, 0}};
  const auto side_hit = b.intersect(side, 0, inf);
  ASSERT_TRUE(side_hit);
  EXPECT_DOUBLE_EQ(side_hit->t, 2);
  EXPECT_EQ(b.normal(side, *side_hit), Vec3(1, 0, 0));
}

TEST(Box, HitFromInsideIsTheFarFace) {
  const Box b({-1, -2, -3}, {1, 2, 3});
  const Ray ray{{0, 0, 0}, {0, 1, 0}};
  const auto hit = b.intersect(ray, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 2);
  EXPECT_EQ(b.normal(ray, *hit), Vec3(0, 1, 0));
  SpanList spans;
  b.spans(ray, spans);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_DOUBLE_EQ(spans[0].enter.t, -2);
  EXPECT_DOUBLE_EQ(spans[0].exit.t, 2);
}

TEST(Box, MissBehindAndTangent) {
  const Box b({-1, -1, 4}, {1, 1, 6});
  EXPECT_FALSE(b.intersect({{0, 2, 0}, {0, 0, 1}}, 0, inf));   // passes above
  EXPECT_FALSE(b.intersect({{0, 0, 0}, {0, 0, -1}}, 0, inf));  // behind the eye
  EXPECT_FALSE(b.intersect({{0, 0, 0}, {0, 0, 1}}, 0, 3.9));   // beyond t_max
  // A ray that touches only a corner (or runs along an edge's tangent) meets no volume.
  SpanList spans;
  b.spans({{-2, 0, 4}, {1, -1, 0}}, spans);  // along the face z = 4, touching the edge at (−1,−1,4)
  EXPECT_TRUE(spans.empty());
  EXPECT_FALSE(b.intersect({{-2, 0, 4}, {1, -1, 0}}, 0, inf));
}

// POV-Ray draws a box with two equal corner coordinates as a rectangle (the Basic_Scenes
// template Orthographic_scene.pov shows a pattern on `box { <-0.5, -0.5, 0>, <0.5, 0.5, 0> }`).
TEST(Box, FlatBoxIsHitWhereTheRayCrossesItsPlane) {
  const Box b({-1, -1, 2}, {1, 1, 2});
  const Ray toward{{0.5, 0, 0}, {0, 0, 1}};
  const auto hit = b.intersect(toward, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 2);
  EXPECT_EQ(b.normal(toward, *hit), Vec3(0, 0, -1));
  const Ray back{{0, 0.5, 5}, {0, 0, -1}};
  const auto back_hit = b.intersect(back, 0, inf);
  ASSERT_TRUE(back_hit);
  EXPECT_DOUBLE_EQ(back_hit->t, 3);
  EXPECT_EQ(b.normal(back, *back_hit), Vec3(0, 0, 1));
  SpanList spans;
  b.spans(toward, spans);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_DOUBLE_EQ(spans[0].enter.t, 2);
  EXPECT_DOUBLE_EQ(spans[0].exit.t, 2);
  EXPECT_FALSE(b.intersect({{1.5, 0, 0}, {0, 0, 1}}, 0, inf));  // beside the rectangle
  EXPECT_FALSE(b.intersect(toward, 0, 1.5));                      // beyond t_max
}

TEST(Box, RayParallelToASlab) {
  const Box b({-1, -1, -1}, {1, 1, 1});
  EXPECT_FALSE(b.intersect({{0, 3, -5}, {0, 0, 1}}, 0, inf));  // outside the y slab
  const auto hit = b.intersect({{0.5, 0.5, -5}, {0, 0, 1}}, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 4);
}

TEST(Box, InverseIsTheOutside) {
  const Box b({-1, -1, 4}, {1, 1, 6}, {}, true);
  EXPECT_FALSE(b.inside({0, 0, 5}));
  EXPECT_TRUE(b.inside({0, 0, 0}));
  EXPECT_FALSE(b.bounds().is_finite());
  const Ray ray{{0, 0, 0}, {0, 0, 1}};
  const auto hit = b.intersect(ray, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_EQ(b.normal(ray, *hit), Vec3(0, 0, 1));
}

TEST(Box, Properties) {
  const Vec3 lo{-1, -0.5, 0.25}, hi{2, 1, 1.5};
  const Box b(hi, lo);
  testing::check_shape_properties(b, [&](const Vec3& p) { return box_f(lo, hi, p); },
                                  {{lo - Vec3(0.2), hi + Vec3(0.2)}});
}

TEST(Box, PropertiesWhenRotatedScaledAndTranslated) {
  const Vec3 lo{-1, -1, -1}, hi{1, 2, 0.5};
  const Transform t = Transform::scale({2, 0.5, 1.5})
                          .then(Transform::rotate_degrees({30, -40, 15}))
                          .then(Transform::translate({3, -1, 2}));
  const Box b(lo, hi, t);
  testing::check_shape_properties(b, [&](const Vec3& p) { return box_f(lo, hi, t.inverse_point(p)); },
                                  {b.bounds(), 20, 20000, 1e-9, 7});
}

TEST(Box, PropertiesWhenInverted) {
  const Vec3 lo{-1, -1, -1}, hi{1, 1, 1};
  const Box b(lo, hi, Transform::rotate_degrees({10, 20, 30}), true);
  const Transform t = b.world_from_object();
  testing::check_shape_properties(b, [&](const Vec3& p) { return -box_f(lo, hi, t.inverse_point(p)); },
                                  {Bounds3{Vec3(-2), Vec3(2)}, 10, 10000, 1e-9, 8});
}

}  // namespace
}  // namespace solidray
