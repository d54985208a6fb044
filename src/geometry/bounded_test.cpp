#include "geometry/bounded.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "geometry/csg.hpp"
#include "geometry/csg_test_support.hpp"
#include "geometry/plane.hpp"
#include "geometry/sphere.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// The half-space y < 0 bounded by the unit sphere.
std::unique_ptr<Bounded> floor_in_ball() {
  return std::make_unique<Bounded>(std::make_unique<Plane>(Vec3(0, 1, 0), 0),
                                   testing::owned(std::make_unique<Sphere>(Vec3(0), 1)));
}

TEST(Bounded, ARayThatMeetsTheBoundSeesTheWholeObject) {
  // From (0, 2, -5) towards (0, 0, 2): the ray passes 0.55 from the centre, so it meets the
  // ball, and hits the floor at z = 2, outside the ball (POV-Ray draws it there too).
  const auto floor = floor_in_ball();
  const Ray ray{{0, 2, -5}, {0, -2, 7}};
  ASSERT_TRUE(floor->ray_meets_bounds(ray));
  const auto hit = floor->intersect(ray, 1e-9, inf);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(ray.at(hit->t).z, 2, 1e-12);
  SpanList spans;
  floor->spans(ray, spans);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_NEAR(spans[0].enter.t, hit->t, 1e-12);
}

TEST(Bounded, ARayThatMissesTheBoundSeesNothing) {
  // Towards (0, 0, -3): the floor is there, but the ray passes 1.2 from the ball's centre.
  const auto floor = floor_in_ball();
  const Ray ray{{0, 2, -5}, {0, -2, 2}};
  EXPECT_FALSE(floor->ray_meets_bounds(ray));
  EXPECT_FALSE(floor->intersect(ray, 1e-9, inf));
  SpanList spans;
  floor->spans(ray, spans);
  EXPECT_TRUE(spans.empty());
  // The body's own inside test is kept: the point is below the floor.
  EXPECT_TRUE(floor->inside({0, -1, -3}));
}

TEST(Bounded, TheBoundIsMetAheadOfTheOriginOnlyOrAroundIt) {
  const auto floor = floor_in_ball();
  // Starting inside the ball, upwards and away from the floor: the bound is met (the ray
  // starts inside it) but the floor is behind: no hit.
  EXPECT_TRUE(floor->ray_meets_bounds({{0, 0.5, 0}, {0, 1, 0}}));
  EXPECT_FALSE(floor->intersect({{0, 0.5, 0}, {0, 1, 0}}, 1e-9, inf));
  // Starting inside the ball, down through the floor at the origin... and far beyond it.
  EXPECT_TRUE(floor->intersect({{0, 0.5, 0}, {0, -1, 0}}, 1e-9, inf));
  // The ball behind the ray's start does not count: from (0, 2, -5) away from it, down
  // onto the floor at z = -7.
  const Ray away{{0, 2, -5}, {0, -1, -1}};
  EXPECT_FALSE(floor->ray_meets_bounds(away));
  EXPECT_FALSE(floor->intersect(away, 1e-9, inf));
  // However far ahead the bound is, it counts, and so does a window that ends before it.
  const Ray far{{0, 2, -50}, {0, -2, 50}};
  ASSERT_TRUE(floor->ray_meets_bounds(far));
  EXPECT_TRUE(floor->intersect(far, 1e-9, inf));
}

TEST(Bounded, EveryBoundMustBeMet) {
  Bounded floor(std::make_unique<Plane>(Vec3(0, 1, 0), 0),
                testing::owned(std::make_unique<Sphere>(Vec3(0), 1), std::make_unique<Sphere>(Vec3(0, 0, 3), 0.5)));
  // Meets the unit ball only.
  EXPECT_FALSE(floor.intersect({{0, 2, -5}, {0, -2, 5}}, 1e-9, inf));
  // Meets both: it grazes the unit ball at 0.77 from its centre on the way to (0, -0.2, 3).
  const Ray both{{0, 2, -5}, {0, -2.2, 8}};
  ASSERT_TRUE(floor.ray_meets_bounds(both));
  EXPECT_TRUE(floor.intersect(both, 1e-9, inf));
}

TEST(Bounded, AsACsgOperandItIsAbsentForRaysThatMissTheBound) {
  // union { floor-in-ball, a ball at (0, -0.5, -2.5) }: the ray towards (0, 0, -3) misses the
  // bound, so only the ball below the floor is there (the floor would hide it).
  auto floor = floor_in_ball();
  auto other = std::make_unique<Sphere>(Vec3(0, -0.5, -2.5), 0.25);
  const Shape* sphere = other.get();
  Csg u(CsgOperation::union_, testing::owned(std::move(floor), std::move(other)));
  const Ray ray{{0, 2, -5}, {0, -2, 2}};
  const auto hit = u.intersect(ray, 1e-9, inf);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->shape, sphere);
}

}  // namespace
}  // namespace solidray
