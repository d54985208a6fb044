#include "geometry/superellipsoid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "geometry/shape_properties.hpp"
#include "geometry/sphere.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// The surface equation's left side minus 1, in world space.
testing::ImplicitFunction level_of(double e, double n, const Transform& t = {}) {
  return [=](const Vec3& world) {
    const Vec3 p = t.inverse_point(world);
    const double s = std::pow(std::abs(p.x), 2 / e) + std::pow(std::abs(p.y), 2 / e);
    return std::pow(s, e / n) + std::pow(std::abs(p.z), 2 / n) - 1;
  };
}

TEST(Superellipsoid, OneOneIsTheUnitSphere) {
  const Superellipsoid s(1, 1);
  const Sphere ball({0, 0, 0}, 1);
  std::mt19937_64 rng(3);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 origin = testing::random_unit(rng) * 4;
    const Ray aimed{origin, testing::random_unit(rng) * 1.1 - origin};
    const auto a = s.intersect(aimed, 0, inf), b = ball.intersect(aimed, 0, inf);
    ASSERT_EQ(a.has_value(), b.has_value()) << i;
    if (!a) continue;
    ++hits;
    EXPECT_NEAR(a->t, b->t, 1e-12 * (1 + b->t));
    EXPECT_NEAR(length(s.normal(aimed, *a) - ball.normal(aimed, *b)), 0, 1e-9);
  }
  EXPECT_GT(hits, 1000);
}

TEST(Superellipsoid, KnownPoints) {
  // e = n = 2 is the octahedron |x| + |y| + |z| ≤ 1.
  const Superellipsoid octahedron(2, 2);
  const auto h = octahedron.intersect(Ray{{-5, 0, 0}, {1, 0, 0}}, 0, inf);
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 4, 1e-12);
  const auto diagonal = octahedron.intersect(Ray{{2, 2, 2}, {-1, -1, -1}}, 0, inf);
  ASSERT_TRUE(diagonal);
  EXPECT_NEAR(diagonal->t, 2 - 1.0 / 3, 1e-12);
  EXPECT_NEAR(length(octahedron.normal(Ray{{2, 2, 2}, {-1, -1, -1}}, *diagonal) - normalize(Vec3(1, 1, 1))), 0, 1e-9);
  // A rounded box: flat faces at ±1, corners cut.
  const Superellipsoid box(0.1, 0.1);
  EXPECT_NEAR(box.intersect(Ray{{0.3, 0.2, -5}, {0, 0, 1}}, 0, inf)->t, 4, 1e-9);
  EXPECT_FALSE(box.intersect(Ray{{0.999, 0.999, -5}, {0, 0, 1}}, 0, inf));
  EXPECT_TRUE(box.inside({0.9, -0.9, 0.5}));
  EXPECT_FALSE(box.inside({0.99, 0.99, 0.99}));
  // A star (e = n = 3): the tips still reach the cube's faces; between them it is pinched.
  const Superellipsoid star(3, 3);
  EXPECT_NEAR(star.intersect(Ray{{0, 0, 5}, {0, 0, -1}}, 0, inf)->t, 4, 1e-12);
  EXPECT_FALSE(star.inside({0.5, 0.5, 0.5}));
  EXPECT_THROW(Superellipsoid(0, 1), InputError);
  EXPECT_THROW(Superellipsoid(1, -2), InputError);
}

TEST(Superellipsoid, Properties) {
  for (const auto& [e, n] : {std::pair{1.0, 1.0}, {0.25, 0.25}, {0.5, 1.5}, {2.0, 2.0}, {1.5, 0.3}, {0.05, 1.0}}) {
    SCOPED_TRACE(::testing::Message() << "e " << e << " n " << n);
    const Superellipsoid s(e, n);
    testing::check_shape_properties(s, level_of(e, n), {{Vec3(-1.2), Vec3(1.2)}, 8, 4000});
  }
  const Transform t = Transform::scale({2, 1, 0.5}).then(Transform::rotate_degrees({20, 35, -10})).then(
      Transform::translate({1, 2, 3}));
  const Superellipsoid turned(0.3, 0.7, t);
  testing::check_shape_properties(turned, level_of(0.3, 0.7, t), {turned.bounds(), 10, 4000});
}

TEST(Superellipsoid, StarsAreFoundPieceByPiece) {
  // (Stars spikier than these — n = 4 — have tips narrower than the property test's finite
  // difference step, which then misjudges the normal.)
  for (const auto& [e, n] : {std::pair{3.0, 3.0}, {2.5, 0.5}, {0.5, 2.5}}) {
    SCOPED_TRACE(::testing::Message() << "e " << e << " n " << n);
    const Superellipsoid s(e, n);
    testing::check_shape_properties(s, level_of(e, n), {{Vec3(-1.1), Vec3(1.1)}, 8, 3000});
  }
}

}  // namespace
}  // namespace solidray
