#include "geometry/sphere.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "geometry/bounds_properties.hpp"
#include "geometry/shape_properties.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

TEST(Sphere, HitFromOutside) {
  const Sphere s({0, 0, 5}, 1);
  const auto hit = s.intersect({{0, 0, 0}, {0, 0, 1}}, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 4);
  const Vec3 n = s.normal({{0, 0, 0}, {0, 0, 1}}, *hit);
  EXPECT_NEAR(n.z, -1, 1e-15);
}

TEST(Sphere, HitFromInsideIsTheFarWall) {
  const Sphere s({0, 0, 0}, 2);
  const auto hit = s.intersect({{0, 0, 0}, {1, 0, 0}}, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 2);
  EXPECT_TRUE(s.inside({0.5, 0.5, 0.5}));
  EXPECT_FALSE(s.inside({1.5, 1.5, 0}));
}

TEST(Sphere, MissAndBehindTheEye) {
  const Sphere s({0, 0, 5}, 1);
  EXPECT_FALSE(s.intersect({{0, 2, 0}, {0, 0, 1}}, 0, inf));   // passes above
  EXPECT_FALSE(s.intersect({{0, 0, 0}, {0, 0, -1}}, 0, inf));  // sphere behind the eye
  EXPECT_FALSE(s.intersect({{0, 0, 0}, {0, 0, 1}}, 0, 3.9));    // beyond t_max
}

TEST(Sphere, TangentRayHasNoVolume) {
  const Sphere s({0, 1, 5}, 1);
  SpanList spans;
  s.spans({{0, 0, 0}, {0, 0, 1}}, spans);
  EXPECT_TRUE(spans.empty());
}

TEST(Sphere, SpansAreEnterThenExit) {
  const Sphere s({0, 0, 5}, 1);
  SpanList spans;
  s.spans({{0, 0, 0}, {0, 0, 2}}, spans);  // t is in units of the direction's length
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_DOUBLE_EQ(spans[0].enter.t, 2);
  EXPECT_DOUBLE_EQ(spans[0].exit.t, 3);
}

TEST(Sphere, InverseIsTheOutside) {
  const Sphere s({0, 0, 5}, 1, {}, true);
  EXPECT_FALSE(s.inside({0, 0, 5}));
  EXPECT_TRUE(s.inside({0, 0, 0}));
  SpanList spans;
  s.spans({{0, 0, 0}, {0, 0, 1}}, spans);
  ASSERT_EQ(spans.size(), 2u);
  EXPECT_EQ(spans[0].enter.t, -inf);
  EXPECT_DOUBLE_EQ(spans[0].exit.t, 4);
  EXPECT_DOUBLE_EQ(spans[1].enter.t, 6);
  EXPECT_EQ(spans[1].exit.t, inf);
  // The normal of an inverted solid points into the original sphere.
  const auto hit = s.intersect({{0, 0, 0}, {0, 0, 1}}, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(s.normal({{0, 0, 0}, {0, 0, 1}}, *hit).z, 1, 1e-15);
}

TEST(Sphere, FarAwaySphereIsHitPrecisely) {
  // A unit sphere 1e6 units away: the stable discriminant keeps the hit on the surface.
  const Sphere s({0, 0, 1e6}, 1);
  const auto hit = s.intersect({{0, 0.5, 0}, {0, 0, 1}}, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 1e6 - std::sqrt(0.75), 1e-9);
}

TEST(Sphere, Properties) {
  const Vec3 c{0.5, -1, 2};
  const double r = 1.5;
  const Sphere s(c, r);
  auto f = [&](const Vec3& p) { return length_squared(p - c) - r * r; };
  testing::check_shape_properties(s, f, {{c - Vec3(r), c + Vec3(r)}});
}

TEST(Sphere, PropertiesOfATransformedEllipsoid) {
  // An ellipsoid: the unit sphere scaled (3, 1, 0.5), rotated, translated.
  const Transform t = Transform::scale({3, 1, 0.5}).then(Transform::rotate_degrees({20, 35, -10})).then(
      Transform::translate({1, 2, 3}));
  const Sphere s({0, 0, 0}, 1, t);
  auto f = [&](const Vec3& p) { return length_squared(t.inverse_point(p)) - 1; };
  testing::check_shape_properties(s, f, {s.bounds(), 20, 20000, 1e-9, 2});
}

TEST(Sphere, PropertiesOfATinySphere) {
  const Sphere s({1e-3, 0, 0}, 1e-4);
  auto f = [&](const Vec3& p) { return (length_squared(p - Vec3(1e-3, 0, 0)) - 1e-8) * 1e8; };
  testing::check_shape_properties(s, f, {s.bounds(), 1e-3, 10000, 1e-9, 3});
}

// intersect(), spans() and normal() take a shortcut for spheres that are only scaled
// uniformly and moved (the inverse transform k·p + b instead of the full matrix), and
// intersect() and spans() agree exactly; for a shifted and scaled sphere the shortcut gives
// the very bits of the matrix (TransformedShape::normal and, for the inverted one, the
// generic spans). A turned sphere takes the shortcut unturned: the same to rounding.
TEST(Sphere, UniformShortcutGivesTheSameBitsAsTheMatrix) {
  std::mt19937_64 rng(21);
  const Sphere plain({1.5, -2, 0.25}, 0.7, Transform::scale(Vec3(3)).then(Transform::translate({-4, 1, 2})));
  const Sphere turned({1.5, -2, 0.25}, 0.7, Transform::rotate_degrees({10, 20, 30}));
  const Sphere hollow({1.5, -2, 0.25}, 0.7, Transform::translate({-4, 1, 2}), true);
  int hits = 0;
  SpanList spans;
  for (const Sphere* s : {&plain, &turned, &hollow}) {
    const Vec3 centre = s->bounds().centre();
    for (int i = 0; i < 5000; ++i) {
      const Vec3 origin = centre + testing::random_unit(rng) * 8.0;
      const Vec3 target = centre + testing::random_unit(rng) * 2.0;
      const Ray ray{origin, (target - origin) * (0.3 + (i % 7))};
      const auto hit = s->intersect(ray, 0, inf);
      spans.clear();
      s->spans(ray, spans);
      double first = inf;
      for (const Span& sp : spans)
        for (const SpanEnd& e : {sp.enter, sp.exit})
          if (e.t > 0 && e.t < first) first = e.t;
      ASSERT_EQ(hit.has_value(), first < inf) << i;
      if (!hit) continue;
      ++hits;
      EXPECT_EQ(hit->t, first) << i;  // exactly: the same operations
      const Vec3 n = s->normal(ray, *hit), general = s->TransformedShape::normal(ray, *hit);
      if (s == &turned) {  // unturned in object space: the same to rounding
        SpanList by_matrix;
        s->TransformedShape::spans(ray, by_matrix);
        ASSERT_EQ(by_matrix.size(), spans.size());
        EXPECT_NEAR(by_matrix[0].enter.t, spans[0].enter.t, 1e-13 * std::abs(spans[0].enter.t));
        EXPECT_NEAR(by_matrix[0].exit.t, spans[0].exit.t, 1e-13 * std::abs(spans[0].exit.t));
        EXPECT_NEAR(length(n - general), 0, 1e-14);
        continue;
      }
      EXPECT_EQ(n.x, general.x) << i;
      EXPECT_EQ(n.y, general.y) << i;
      EXPECT_EQ(n.z, general.z) << i;
    }
  }
  EXPECT_GT(hits, 2000);
}

// The box of a rotated ellipsoid is the ellipsoid's own box, not the turned cube's.
TEST(Sphere, BoundsAreTightUnderRotation) {
  const Transform t = Transform::scale({1.5, 0.7, 1.2}).then(Transform::rotate_degrees({20, 35, -10})).then(Transform::translate({1, -2, 3}));
  const Sphere s({0.5, 0, -1}, 2, t);
  const double pi = std::numbers::pi;
  testing::expect_tight_box(s.bounds(), testing::parametric_samples([&](double u, double v) {
    const double theta = pi * u, phi = 2 * pi * v;
    return t.point(Vec3(0.5, 0, -1) + 2 * Vec3(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)));
  }), 1e-3);
}

}  // namespace
}  // namespace solidray

namespace solidray {
namespace {

// interior_texture's side (seen_from_inside): a ray from outside meets the outside, one from
// the centre the inside; `inverse` and a CSG flip swap them.
TEST(Sphere, SeenFromInsideWhereTheRayRunsAlongTheOutwardNormal) {
  const Ray from_outside{{0, 0, -5}, {0, 0, 1}}, from_centre{{0, 0, 0}, {0, 0, 1}};
  for (const bool inverted : {false, true}) {
    const Sphere s({0, 0, 0}, 1, Transform{}, inverted);
    const auto outer = s.intersect(from_outside, 0, inf), inner = s.intersect(from_centre, 0, inf);
    ASSERT_TRUE(outer && inner);
    EXPECT_EQ(seen_from_inside(from_outside, *outer), inverted);
    EXPECT_EQ(seen_from_inside(from_centre, *inner), !inverted);
    Hit flipped = *outer;
    flipped.flip = true;
    EXPECT_EQ(seen_from_inside(from_outside, flipped), !inverted);
  }
}

}  // namespace
}  // namespace solidray
