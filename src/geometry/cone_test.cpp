#include "geometry/cone.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "geometry/bounds_properties.hpp"
#include "geometry/open_surface_properties.hpp"
#include "geometry/shape_properties.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// The truncated cone as the max of its side's and the end slab's functions. The side's
// function is the signed distance scaled by cos of the half-angle: radial − ρ(along).
double cone_f(const Vec3& b, double rb, const Vec3& c, double rc, const Vec3& p) {
  const Vec3 axis = c - b;
  const double len = length(axis);
  const Vec3 w = axis / len;
  const double along = dot(p - b, w);
  const double radial = length(p - b - along * w);
  const double rho = rb + (rc - rb) * along / len;
  return std::max({radial - rho, -along, along - len});
}

TEST(Cone, HitTheSideAndTheCaps) {
  // Base radius 2 at y = 0, apex-free cap radius 1 at y = 2, centred on (0, 0, 5).
  const Cone c({0, 0, 5}, 2, {0, 2, 5}, 1);
  const Ray side{{0, 1, 0}, {0, 0, 1}};  // at y = 1 the radius is 1.5
  const auto hit = c.intersect(side, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 3.5, 1e-14);
  EXPECT_EQ(hit->part, Cone::kTube);
  const Vec3 n = c.normal(side, *hit);
  EXPECT_NEAR(n.z, -2 / std::sqrt(5.0), 1e-14);  // the side leans in: slope 1/2
  EXPECT_NEAR(n.y, 1 / std::sqrt(5.0), 1e-14);
  const auto top = c.intersect({{0.5, 5, 5}, {0, -1, 0}}, 0, inf);
  ASSERT_TRUE(top);
  EXPECT_DOUBLE_EQ(top->t, 3);
  EXPECT_EQ(top->part, Cone::kTopCap);
  const auto base = c.intersect({{1.5, -5, 5}, {0, 1, 0}}, 0, inf);
  ASSERT_TRUE(base);
  EXPECT_DOUBLE_EQ(base->t, 5);
  EXPECT_EQ(base->part, Cone::kBaseCap);
  const auto past_the_cap = c.intersect({{1.5, 5, 5}, {0, -1, 0}}, 0, inf);  // outside the cap's rim
  ASSERT_TRUE(past_the_cap);
  EXPECT_NEAR(past_the_cap->t, 4, 1e-14);  // meets the side where the radius is 1.5
  EXPECT_EQ(past_the_cap->part, Cone::kTube);
}

TEST(Cone, PointedConeFromInsideBehindAndMiss) {
  const Cone c({0, 0, 0}, 1, {0, 0, 2}, 0);  // apex at z = 2
  EXPECT_TRUE(c.inside({0, 0, 1}));
  EXPECT_FALSE(c.inside({0.6, 0, 1}));
  EXPECT_FALSE(c.inside({0, 0, 2.1}));
  const auto from_inside = c.intersect({{0, 0, 1}, {1, 0, 0}}, 0, inf);
  ASSERT_TRUE(from_inside);
  EXPECT_NEAR(from_inside->t, 0.5, 1e-15);
  // The other nappe of the double cone, beyond the apex, is not part of the solid.
  EXPECT_FALSE(c.intersect({{-5, 0, 3}, {1, 0, 0}}, 0, inf));
  EXPECT_FALSE(c.intersect({{0, 0, 5}, {0, 0, 1}}, 0, inf));  // behind the eye
  // Down the axis through the apex.
  const auto apex = c.intersect({{0, 0, 5}, {0, 0, -1}}, 0, inf);
  ASSERT_TRUE(apex);
  EXPECT_NEAR(apex->t, 3, 1e-12);
}

TEST(Cone, TangentToTheSide) {
  // Side from (1, 0, 0) to (0, 0, 2) in the x-z plane; a ray along the side's outer line
  // shifted by y = 0 touches it; one at x = 1 along y touches the base rim.
  const Cone c({0, 0, 0}, 1, {0, 0, 2}, 0);
  SpanList spans;
  c.spans({{-5, 1, 0.5}, {1, 0, 0}}, spans);  // at z = 0.5 the radius is 0.75 < 1
  EXPECT_TRUE(spans.empty());
  c.spans({{-5, 0.75, 0.5}, {1, 0, 0}}, spans);  // exactly tangent
  EXPECT_TRUE(spans.empty() || spans[0].exit.t - spans[0].enter.t < 1e-7);
}

TEST(Cone, EqualRadiiIsACylinder) {
  const Cone c({0, 0, 0}, 1, {0, 0, 3}, 1);
  const auto hit = c.intersect({{-5, 0, 1}, {1, 0, 0}}, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 4);
  EXPECT_NEAR(c.normal({{-5, 0, 1}, {1, 0, 0}}, *hit).x, -1, 1e-15);
  // Nearly equal radii: the apex would be ~1e9 away, yet the hit is exact.
  const Cone nearly({0, 0, 0}, 1, {0, 0, 3}, 1 + 3e-9);
  const auto near_hit = nearly.intersect({{-5, 0, 1.5}, {1, 0, 0}}, 0, inf);
  ASSERT_TRUE(near_hit);
  EXPECT_NEAR(near_hit->t, 4 - 1.5e-9, 1e-15);
}

TEST(Cone, OpenConeAndErrors) {
  const Cone c({0, 0, 0}, 1, {0, 0, 2}, 0.5, true);
  EXPECT_FALSE(c.intersect({{0, 0, -5}, {0, 0, 1}}, 0, inf));  // through both open ends
  EXPECT_TRUE(c.inside({0, 0, 1}));
  EXPECT_THROW(Cone({0, 0, 0}, 0, {0, 0, 1}, 0), InputError);
  EXPECT_THROW(Cone({0, 0, 0}, -1, {0, 0, 1}, 1), InputError);
  EXPECT_THROW(Cone({0, 0, 1}, 1, {0, 0, 1}, 2), InputError);
}

TEST(Cone, Properties) {
  const Vec3 b{0.5, -1, 0.25}, cap{-0.5, 1.5, 1};
  const Cone c(b, 0.3, cap, 1.1);
  testing::check_shape_properties(c, [&](const Vec3& p) { return cone_f(b, 0.3, cap, 1.1, p); },
                                  {c.bounds(), 10, 20000, 1e-9, 41});
}

TEST(Cone, PropertiesOfAPointedConeTransformed) {
  const Vec3 b{0, 0, 0}, cap{0, 2, 0};
  const Transform t = Transform::scale({1, 2, 0.5})
                          .then(Transform::rotate_degrees({40, 10, 70}))
                          .then(Transform::translate({-2, 1, 3}));
  const Cone c(b, 1, cap, 0, false, t);
  testing::check_shape_properties(c, [&](const Vec3& p) { return cone_f(b, 1, cap, 0, t.inverse_point(p)); },
                                  {c.bounds(), 20, 20000, 1e-9, 42});
}

// (Seeds matter a little for shapes with edges: a hit within the finite-difference step of
// a rim sees the kink of the max() in the test's f. Seed 43 hits the rim 5e-7 away.)
TEST(Cone, PropertiesWithEqualRadii) {
  const Vec3 b{1, 0, 0}, cap{1, 0, 3};
  const Cone c(b, 0.5, cap, 0.5);
  testing::check_shape_properties(c, [&](const Vec3& p) { return cone_f(b, 0.5, cap, 0.5, p); },
                                  {c.bounds(), 10, 10000, 1e-9, 45});
}

TEST(Cone, OpenSurfaceProperties) {
  const Vec3 b{0, 0, -1}, cap{0.5, 0.5, 1};
  const Cone c(b, 1, cap, 0.25, true);
  auto side = [&](const Vec3& p) {
    const Vec3 axis = cap - b;
    const double len = length(axis);
    const Vec3 w = axis / len;
    const double along = dot(p - b, w);
    return length(p - b - along * w) - (1 + (0.25 - 1) * along / len);
  };
  testing::check_open_surface_properties(c, side, {c.bounds(), 10, 20000, 1e-9, 44});
}

// The box of a slanted cone is the box of its two end discs: tight.
TEST(Cone, BoundsAreTightUnderRotation) {
  const Transform t = Transform::scale({1.5, 0.7, 1.2}).then(Transform::rotate_degrees({20, 35, -10})).then(Transform::translate({1, -2, 3}));
  const Vec3 base{1, 0.5, -1}, cap{-0.5, 2, 0.3};
  const double r0 = 0.8, r1 = 0.3, pi = std::numbers::pi;
  const Cone c(base, r0, cap, r1, false, t);
  const Vec3 axis = normalize(cap - base);
  const Vec3 u = normalize(cross(axis, Vec3(0, 0, 1))), v = cross(axis, u);
  testing::expect_tight_box(c.bounds(), testing::parametric_samples([&](double s, double w) {
    const double a = 2 * pi * w, radius = r0 + s * (r1 - r0);
    return t.point(base + s * (cap - base) + radius * (std::cos(a) * u + std::sin(a) * v));
  }), 1e-3);
}

}  // namespace
}  // namespace solidray
