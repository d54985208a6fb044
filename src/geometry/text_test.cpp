#include "geometry/text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "geometry/bounds_properties.hpp"
#include "geometry/shape_properties.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// A closed polygon as straight pieces (control points at the chords' middles).
void polygon(Text::Glyph& g, const std::vector<std::pair<double, double>>& points) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto [x0, y0] = points[i];
    const auto [x2, y2] = points[(i + 1) % points.size()];
    g.push_back({x0, y0, 0.5 * (x0 + x2), 0.5 * (y0 + y2), x2, y2});
  }
}

// A square frame: |x|, |y| ≤ 1 without |x|, |y| < 0.5 (both contours drawn the same way
// round: the even-odd rule does not care).
Text::Glyph frame() {
  Text::Glyph g;
  polygon(g, {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}});
  polygon(g, {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}});
  return g;
}

// The arch 0 ≤ y ≤ 1 − (x − cx)²: one quadratic piece (the parabola, exactly) and its chord.
Text::Glyph arch(double cx) { return {{cx - 1, 0, cx, 2, cx + 1, 0}, {cx + 1, 0, cx, 0, cx - 1, 0}}; }

double frame_f(const Vec3& p) {
  const double outer = std::max(std::abs(p.x), std::abs(p.y)) - 1;
  const double hole = 0.5 - std::max(std::abs(p.x), std::abs(p.y));
  return std::max(outer, hole);
}
double arch_f(const Vec3& p, double cx) { return std::max(p.y - 1 + (p.x - cx) * (p.x - cx), -p.y); }
double slab_f(const Vec3& p, double lo, double hi) { return std::max(lo - p.z, p.z - hi); }

TEST(Text, AFrameByTheEvenOddRule) {
  const Text text({frame()}, 0.5);
  EXPECT_TRUE(text.inside({0.75, 0, 0.25}));
  EXPECT_FALSE(text.inside({0, 0, 0.25}));  // the hole
  EXPECT_FALSE(text.inside({0.75, 0, 0.75}));
  const auto front = text.intersect(Ray{{0.75, 0.1, -5}, {0, 0, 1}}, 0, inf);
  ASSERT_TRUE(front);
  EXPECT_DOUBLE_EQ(front->t, 5);
  EXPECT_NEAR(length(text.normal(Ray{{0.75, 0.1, -5}, {0, 0, 1}}, *front) - Vec3(0, 0, -1)), 0, 1e-12);
  EXPECT_FALSE(text.intersect(Ray{{0, 0, -5}, {0, 0, 1}}, 0, inf));  // through the hole
  // The hole's wall faces into the hole.
  const Ray out_of_hole{{0, 0.1, 0.25}, {1, 0, 0}};
  const auto inner = text.intersect(out_of_hole, 0, inf);
  ASSERT_TRUE(inner);
  EXPECT_DOUBLE_EQ(inner->t, 0.5);
  EXPECT_NEAR(length(text.normal(out_of_hole, *inner) - Vec3(-1, 0, 0)), 0, 1e-12);
  testing::check_shape_properties(text, [](const Vec3& p) { return std::max(frame_f(p), slab_f(p, 0, 0.5)); },
                                  {{Vec3(-1.3, -1.3, -0.2), Vec3(1.3, 1.3, 0.7)}, 6, 4000});
  EXPECT_THROW(Text({frame()}, 0), InputError);
}

TEST(Text, CurvedWallsAreMetExactly) {
  // Negative thickness: z from −0.3 to 0.
  const Text text({arch(0)}, -0.3);
  const Ray ray{{-3, 0.19, -0.1}, {1, 0, 0}};
  const auto hit = text.intersect(ray, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 3 - std::sqrt(0.81), 1e-12);
  testing::check_shape_properties(text, [](const Vec3& p) { return std::max(arch_f(p, 0), slab_f(p, -0.3, 0)); },
                                  {{Vec3(-1.1, -0.1, -0.4), Vec3(1.1, 1.1, 0.1)}, 5, 6000});
}

TEST(Text, GlyphsAreAUnion) {
  // Two glyphs apart: the spans of both, in order.
  const Text apart({frame(), arch(2.5)}, 1);
  auto f = [](const Vec3& p) { return std::max(std::min(frame_f(p), arch_f(p, 2.5)), slab_f(p, 0, 1)); };
  testing::check_shape_properties(apart, f, {{Vec3(-1.2, -1.2, -0.2), Vec3(3.6, 1.2, 1.2)}, 7, 6000});

  // The arch overlaps the frame's right side: solid where both are (the even-odd rule over
  // all contours would make a hole there).
  const Text text({frame(), arch(1.2)}, 1);
  EXPECT_TRUE(text.inside({0.8, 0.2, 0.5}));
  EXPECT_GT(testing::check_bounds_hold_the_solid(text, {Vec3(-2, -2, -1), Vec3(3, 2, 2)}, 8, 10000), 500);
  // Its nearest hit is the nearest of either glyph's, as for POV-Ray's union (whose surfaces
  // inside another object stay, for transparency), also from inside.
  const Text frame_alone({frame()}, 1), arch_alone({arch(1.2)}, 1);
  std::mt19937_64 rng(9);
  int inner = 0;
  for (int i = 0; i < 4000; ++i) {
    const Ray ray{Vec3(0.5, 0, 0.5) + testing::random_unit(rng) * (i % 2 ? 0.6 : 5), testing::random_unit(rng)};
    const auto hit = text.intersect(ray, 0, inf);
    const auto a = frame_alone.intersect(ray, 0, inf), b = arch_alone.intersect(ray, 0, inf);
    ASSERT_EQ(hit.has_value(), a || b);
    if (!hit) continue;
    const double nearest = std::min(a ? a->t : inf, b ? b->t : inf);
    ASSERT_DOUBLE_EQ(hit->t, nearest);
    const Vec3 n = text.normal(ray, *hit);
    const Vec3 expected = a && a->t == nearest ? frame_alone.normal(ray, *a) : arch_alone.normal(ray, *b);
    EXPECT_NEAR(length(n - expected), 0, 1e-9);
    const Vec3 p = ray.at(hit->t);
    if (frame_f(p) < -1e-6 || arch_f(p, 1.2) < -1e-6) ++inner;
  }
  EXPECT_GT(inner, 20);  // walls inside the other glyph were met
  // Spans of a ray along the string are disjoint and ordered: one through both glyphs.
  SpanList spans;
  text.spans(Ray{{-3, 0.3, 0.5}, {1, 0, 0}}, spans);
  // The frame's left bar, then the arch, which reaches into the hole and over the right bar.
  ASSERT_EQ(spans.size(), 2u);
  EXPECT_DOUBLE_EQ(spans[0].enter.t, 2);
  EXPECT_DOUBLE_EQ(spans[0].exit.t, 2.5);
  EXPECT_NEAR(spans[1].enter.t, 3 + 1.2 - std::sqrt(0.7), 1e-12);
  EXPECT_NEAR(spans[1].exit.t, 3 + 1.2 + std::sqrt(0.7), 1e-12);
}

TEST(Text, TransformedAndInvertedAsEveryShape) {
  const Transform t = Transform::scale(Vec3(2, 1, 0.5)).then(Transform::rotate_degrees(Vec3(20, 40, 10)));
  const Text text({arch(0), frame()}, 0.8, t, true);
  EXPECT_TRUE(text.bounds().is_infinite());
  testing::check_shape_properties(text,
                                  [&](const Vec3& w) {
                                    const Vec3 p = t.inverse_point(w);
                                    return -std::max(std::min(arch_f(p, 0), frame_f(p)), slab_f(p, 0, 0.8));
                                  },
                                  {{Vec3(-2.5), Vec3(2.5)}, 8, 4000, 1e-8});
}

TEST(Text, SpacesMarkTheirPlaceInTheBoundsOnly) {
  const Text::Glyph space = {{3, 0.5, 3, 0.5, 3, 0.5}};
  const Text text({{}, space}, 1);
  EXPECT_EQ(text.glyph_count(), 0u);
  EXPECT_TRUE(text.bounds().empty());
  EXPECT_FALSE(text.intersect(Ray{{0, 0, -5}, {0, 0, 1}}, 0, inf));
  // After an arch, a space at x = 3 widens the box (POV-Ray's max_extent of "A " does too).
  const Text arch_space({arch(0), space}, -1);
  EXPECT_EQ(arch_space.glyph_count(), 1u);
  const Bounds3 b = arch_space.bounds();
  EXPECT_DOUBLE_EQ(b.lo.x, -1);
  EXPECT_DOUBLE_EQ(b.hi.x, 3);
  EXPECT_DOUBLE_EQ(b.hi.y, 1);  // the arch's top: split there, its halves' control points lie on it
  EXPECT_DOUBLE_EQ(b.lo.z, -1);
  EXPECT_DOUBLE_EQ(b.hi.z, 0);
  EXPECT_FALSE(arch_space.inside({3, 0.5, -0.5}));
}

}  // namespace
}  // namespace solidray
