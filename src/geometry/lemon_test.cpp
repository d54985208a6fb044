#include "geometry/lemon.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "geometry/csg.hpp"
#include "geometry/shape_properties.hpp"
#include "geometry/sphere.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

struct LemonCase {
  Vec3 base;
  double base_radius;
  Vec3 cap;
  double cap_radius, inner;
};

// The lemon's function written again from its definition: in the axis frame scaled by the
// length L, the circle through (a, 0) and (c, 1) with centre (−d, h), d ≥ 0, found here by
// bisection on d: (a + d)² + h² = R² with h = (1 − (a − c)(a + c + 2d))/2 from the second point.
double lemon_function(const LemonCase& l, const Vec3& p) {
  const Vec3 axis = l.cap - l.base;
  const double L = length(axis);
  const Vec3 w = axis / L;
  const double z = dot(p - l.base, w) / L, rho = length(p - l.base - dot(p - l.base, w) * w) / L;
  const double a = l.base_radius / L, c = l.cap_radius / L, R = l.inner / L;
  auto h_of = [&](double d) { return (1 - (a - c) * (a + c + 2 * d)) / 2; };
  auto excess = [&](double d) { return (a + d) * (a + d) + h_of(d) * h_of(d) - R * R; };
  double lo = 0, hi = R + 1;
  for (int i = 0; i < 200; ++i) (excess(0.5 * (lo + hi)) < 0 ? lo : hi) = 0.5 * (lo + hi);
  const double d = 0.5 * (lo + hi), h = h_of(d);
  return L * std::max({std::hypot(rho + d, z - h) - R, -z, z - 1});
}

const LemonCase cases[] = {{{0, 0, 0}, 0.5, {0, 1, 0}, 0.5, 1},
                           {{-1, -1, 0}, 0, {1, 1, 0.5}, 0, 2.5},
                           {{0.2, 0, 0.1}, 0.3, {0.2, 0, 1.5}, 0.1, 1.2},
                           {{0, 0, 0}, 0.6, {0, 0.5, 0}, 0.2, 5}};

TEST(Lemon, Properties) {
  const Transform t = Transform::rotate_degrees({20, 0, 35}).then(Transform::translate({0.5, -0.2, 0.3}));
  for (const LemonCase& l : cases) {
    SCOPED_TRACE(::testing::Message() << l.base_radius << " " << l.cap_radius << " " << l.inner);
    const Lemon lemon(l.base, l.base_radius, l.cap, l.cap_radius, l.inner, false, t);
    EXPECT_FALSE(lemon.used_minimal_radius());
    testing::check_shape_properties(
        lemon, [&](const Vec3& world) { return lemon_function(l, t.inverse_point(world)); }, {lemon.bounds(), 6, 4000});
  }
}

// The end circles lie on the side; the widest circle of the symmetric lemon is at mid-height,
// at R − d with d from (0.5 + d)² + 0.5² = 1.
TEST(Lemon, EndCirclesAndBulge) {
  const Lemon lemon({0, 0, 0}, 0.5, {0, 1, 0}, 0.5, 1, false);
  const double d = std::sqrt(0.75) - 0.5;
  const auto bulge = lemon.intersect(Ray{{-5, 0.5, 0}, {1, 0, 0}}, 0, inf);
  ASSERT_TRUE(bulge);
  EXPECT_NEAR(bulge->t, 5 - (1 - d), 1e-12);
  const auto end = lemon.intersect(Ray{{-5, 1e-9, 0}, {1, 0, 0}}, 0, inf);
  ASSERT_TRUE(end);
  EXPECT_NEAR(end->t, 4.5, 1e-7);
  // The flat end: straight down onto the cap disc.
  const auto top = lemon.intersect(Ray{{0.2, 5, 0.1}, {0, -1, 0}}, 0, inf);
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->t, 4, 1e-12);
  EXPECT_NEAR(length(lemon.normal(Ray{{0.2, 5, 0.1}, {0, -1, 0}}, *top) - Vec3(0, 1, 0)), 0, 1e-12);
  EXPECT_TRUE(lemon.inside({0.6, 0.5, 0}));
  EXPECT_FALSE(lemon.inside({0.6, 0.05, 0}));
}

// `open`: the end discs bound the solid but are no surface — a ray along the axis meets nothing.
TEST(Lemon, OpenEndsAreNoSurface) {
  const Lemon open({0, 0, 0}, 0.5, {0, 1, 0}, 0.5, 1, true);
  EXPECT_FALSE(open.intersect(Ray{{0, 5, 0}, {0, -1, 0}}, 0, inf));
  EXPECT_TRUE(open.inside({0, 0.5, 0}));
  // Through the side it is still hit.
  EXPECT_TRUE(open.intersect(Ray{{-5, 0.5, 0}, {1, 0, 0}}, 0, inf));
}

// The documentation's rule: an inner radius too small is replaced by the smallest, whose
// circle's centre lies on the axis (equal radii: √(r² + (L/2)²)); the lemon is then a
// spherical segment.
TEST(Lemon, TooSmallInnerRadiusBecomesTheMinimum) {
  const Lemon l({0, 0, 0}, 0.5, {0, 1, 0}, 0.5, 0.2, false);
  EXPECT_TRUE(l.used_minimal_radius());
  EXPECT_NEAR(l.inner_radius(), std::sqrt(0.25 + 0.25), 1e-15);
  const auto h = l.intersect(Ray{{-5, 0.5, 0}, {1, 0, 0}}, 0, inf);
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 5 - std::sqrt(0.5), 1e-12);
  EXPECT_THROW(Lemon({0, 0, 0}, 0.5, {0, 0, 0}, 0.5, 1, false), InputError);
  EXPECT_THROW(Lemon({0, 0, 0}, -0.5, {0, 1, 0}, 0.5, 1, false), InputError);
}

TEST(Lemon, WorksInCsg) {
  std::vector<std::unique_ptr<Shape>> children;
  children.push_back(std::make_unique<Lemon>(Vec3{0, 0, 0}, 0.5, Vec3{0, 1, 0}, 0.5, 1, false));
  children.push_back(std::make_unique<Sphere>(Vec3{0, 1, 0}, 0.3));
  const Csg d(CsgOperation::difference, std::move(children));
  const auto h = d.intersect(Ray{{0, 5, 0}, {0, -1, 0}}, 0, inf);
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 5 - 0.7, 1e-12);
  EXPECT_FALSE(d.inside({0, 0.9, 0}));
  EXPECT_TRUE(d.inside({0, 0.5, 0}));
}

}  // namespace
}  // namespace solidray
