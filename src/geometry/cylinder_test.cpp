#include "geometry/cylinder.hpp"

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

// The solid cylinder's implicit function (max of the tube's and the slab's), from base b to
// cap c with radius r.
double cylinder_f(const Vec3& b, const Vec3& c, double r, const Vec3& p) {
  const Vec3 axis = c - b;
  const double len = length(axis);
  const Vec3 w = axis / len;
  const double along = dot(p - b, w);
  const double radial = length(p - b - along * w);
  return std::max({radial - r, -along, along - len});
}

TEST(Cylinder, HitTheTubeAndTheCaps) {
  const Cylinder c({0, -1, 5}, {0, 1, 5}, 1);  // along y
  const Ray side{{0, 0, 0}, {0, 0, 1}};
  const auto hit = c.intersect(side, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 4);
  EXPECT_EQ(hit->part, Cylinder::kTube);
  const Vec3 n = c.normal(side, *hit);
  EXPECT_NEAR(n.z, -1, 1e-15);
  const Ray down{{0.5, 3, 5}, {0, -1, 0}};
  const auto top = c.intersect(down, 0, inf);
  ASSERT_TRUE(top);
  EXPECT_DOUBLE_EQ(top->t, 2);
  EXPECT_EQ(top->part, Cylinder::kTopCap);
  EXPECT_NEAR(c.normal(down, *top).y, 1, 1e-15);
  const Ray up{{0.5, -3, 5}, {0, 1, 0}};
  const auto base = c.intersect(up, 0, inf);
  ASSERT_TRUE(base);
  EXPECT_DOUBLE_EQ(base->t, 2);
  EXPECT_EQ(base->part, Cylinder::kBaseCap);
  EXPECT_NEAR(c.normal(up, *base).y, -1, 1e-15);
}

TEST(Cylinder, FromInsideMissBehindTangent) {
  const Cylinder c({0, 0, 0}, {0, 0, 4}, 2);
  const auto inside = c.intersect({{0, 0, 1}, {1, 0, 0}}, 0, inf);
  ASSERT_TRUE(inside);
  EXPECT_DOUBLE_EQ(inside->t, 2);
  EXPECT_TRUE(c.inside({1, 1, 1}));
  EXPECT_FALSE(c.inside({0, 0, 4.5}));
  EXPECT_FALSE(c.intersect({{3, 0, -1}, {0, 0, 1}}, 0, inf));  // parallel to the axis, outside
  EXPECT_FALSE(c.intersect({{0, 0, 10}, {0, 0, 1}}, 0, inf));  // behind the eye
  EXPECT_FALSE(c.intersect({{-5, 0, 5}, {1, 0, 0}}, 0, inf));  // beyond the cap plane
  SpanList spans;
  c.spans({{-5, 2, 1}, {1, 0, 0}}, spans);  // tangent to the tube
  EXPECT_TRUE(spans.empty());
  EXPECT_FALSE(c.intersect({{-5, 2, 1}, {1, 0, 0}}, 0, inf));
}

TEST(Cylinder, OpenHasNoCapsButIsStillSolidInside) {
  const Cylinder c({0, 0, 0}, {0, 0, 4}, 1, true);
  EXPECT_TRUE(c.open());
  // Straight through both open ends: no surface at all.
  EXPECT_FALSE(c.intersect({{0, 0, -5}, {0, 0, 1}}, 0, inf));
  // In through the open end, out through the tube wall (seen from inside).
  const Ray slanted{{0, 0, -1}, {0.5, 0, 1}};
  const auto hit = c.intersect(slanted, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 2);
  EXPECT_EQ(hit->part, Cylinder::kTube);
  // inside() treats it as solid, as POV-Ray does; the spans say so with open-cap ends.
  EXPECT_TRUE(c.inside({0, 0, 2}));
  SpanList spans;
  c.spans({{0, 0, -5}, {0, 0, 1}}, spans);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_DOUBLE_EQ(spans[0].enter.t, 5);
  EXPECT_EQ(spans[0].enter.part, Cylinder::kOpenBase);
  EXPECT_EQ(spans[0].exit.part, Cylinder::kOpenTop);
}

TEST(Cylinder, InvertedAndDegenerate) {
  const Cylinder c({0, 0, 0}, {1, 0, 0}, 1, false, {}, true);
  EXPECT_FALSE(c.inside({0.5, 0, 0}));
  EXPECT_FALSE(c.bounds().is_finite());
  EXPECT_THROW(Cylinder({1, 2, 3}, {1, 2, 3}, 1), InputError);
  EXPECT_THROW(Cylinder({0, 0, 0}, {0, 1, 0}, 0), InputError);
}

TEST(Cylinder, BoundsHoldTheCylinder) {
  const Cylinder c({1, 0, 0}, {1, 3, 0}, 0.5);
  const Bounds3 b = c.bounds();
  EXPECT_LE(b.lo.x, 0.5 + 1e-12);
  EXPECT_GE(b.hi.y, 3 - 1e-12);
  EXPECT_GE(b.hi.z, 0.5 - 1e-12);
}

TEST(Cylinder, Properties) {
  const Vec3 b{0.5, -1, 0.25}, cap{-0.5, 1.5, 1};
  const Cylinder c(b, cap, 0.75);
  testing::check_shape_properties(c, [&](const Vec3& p) { return cylinder_f(b, cap, 0.75, p); },
                                  {c.bounds(), 10, 20000, 1e-9, 31});
}

TEST(Cylinder, PropertiesWhenRotatedScaledAndTranslated) {
  const Vec3 b{0, 0, 0}, cap{0, 2, 0};
  const Transform t = Transform::scale({1, 2, 0.5})
                          .then(Transform::rotate_degrees({40, 10, 70}))
                          .then(Transform::translate({-2, 1, 3}));
  const Cylinder c(b, cap, 1, false, t);
  testing::check_shape_properties(c, [&](const Vec3& p) { return cylinder_f(b, cap, 1, t.inverse_point(p)); },
                                  {c.bounds(), 20, 20000, 1e-9, 32});
}

// Open: the caps are boundaries of the inside without a surface (see Disc's test).
TEST(Cylinder, OpenSurfaceProperties) {
  const Vec3 b{0, 0, -1}, cap{0.5, 0.5, 1};
  const Cylinder c(b, cap, 0.5, true, Transform::rotate_degrees({0, 30, 0}));
  const Transform t = Transform::rotate_degrees({0, 30, 0});
  auto tube = [&](const Vec3& p) {
    const Vec3 q = t.inverse_point(p);
    const Vec3 w = normalize(cap - b);
    return length(q - b - dot(q - b, w) * w) - 0.5;
  };
  testing::check_open_surface_properties(c, tube, {c.bounds(), 10, 20000, 1e-9, 33});
}

// The box of a slanted cylinder is the box of its two end discs: tight.
TEST(Cylinder, BoundsAreTightUnderRotation) {
  const Transform t = Transform::scale({1.5, 0.7, 1.2}).then(Transform::rotate_degrees({20, 35, -10})).then(Transform::translate({1, -2, 3}));
  const Vec3 base{1, 0.5, -1}, cap{-0.5, 2, 0.3};
  const double radius = 0.6, pi = std::numbers::pi;
  const Cylinder c(base, cap, radius, false, t);
  const Vec3 axis = normalize(cap - base);
  const Vec3 u = normalize(cross(axis, Vec3(0, 0, 1))), v = cross(axis, u);
  testing::expect_tight_box(c.bounds(), testing::parametric_samples([&](double s, double w) {
    const double a = 2 * pi * w;
    return t.point(base + s * (cap - base) + radius * (std::cos(a) * u + std::sin(a) * v));
  }), 1e-3);
}

}  // namespace
}  // namespace solidray
