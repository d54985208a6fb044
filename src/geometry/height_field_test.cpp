#include "geometry/height_field.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.hpp"
#include "geometry/shape_properties.hpp"
#include "geometry/triangle.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

std::vector<std::uint16_t> random_samples(int w, int d, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> u(0, 65535);
  std::vector<std::uint16_t> s(static_cast<std::size_t>(w) * d);
  for (auto& v : s) v = static_cast<std::uint16_t>(u(rng));
  return s;
}

// The same surface as explicit triangles, for a brute-force reference.
std::vector<Triangle> triangles_of(const HeightFieldData& d, const Transform& placed) {
  std::vector<Triangle> out;
  auto p = [&](int i, int j) { return Vec3(double(i) / (d.width - 1), d.at(i, j), double(j) / (d.depth - 1)); };
  for (int j = 0; j + 1 < d.depth; ++j)
    for (int i = 0; i + 1 < d.width; ++i) {
      out.emplace_back(p(i, j), p(i + 1, j), p(i, j + 1), placed);
      out.emplace_back(p(i + 1, j), p(i + 1, j + 1), p(i, j + 1), placed);
    }
  return out;
}

TEST(HeightField, SamplesSitOnTheUnitSquareWithTheDiagonalFromXToZ) {
  // One raised corner (i, j) = (1, 1) of a 2 × 2 field: the diagonal runs from (1, 0) to
  // (0, 1), so the lower triangle is flat and the upper one rises to the corner.
  const auto d = HeightFieldData::from_samples(2, 2, {0, 0, 0, 65535}, false, 0);
  const HeightField hf(d);
  auto height = [&](double x, double z) {
    const auto hit = hf.intersect(Ray{{x, 5, z}, {0, -1, 0}}, 0, inf);
    return hit ? 5 - hit->t : -1.0;
  };
  EXPECT_DOUBLE_EQ(height(0.75, 0.25), 0);
  EXPECT_DOUBLE_EQ(height(0.25, 0.75), 0);
  EXPECT_NEAR(height(0.75, 0.75), 0.5 * 65535 / 65536.0, 1e-15);
  EXPECT_DOUBLE_EQ(hf.surface_height(1, 1), 65535 / 65536.0);
  // The upper triangle's normal: the gradient of y − (x + z − 1)·h.
  const Ray side{{-3, 0.5, 0.9}, {1, 0, 0}};
  const auto hit = hf.intersect(side, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(side.at(hit->t).x, 0.6 * 65536 / 65535.0 + (1 - 65536 / 65535.0) * 0.1, 1e-12);
  const Vec3 n = hf.normal(side, *hit);
  EXPECT_NEAR(n.x, n.z, 1e-12);
  EXPECT_NEAR(n.y, -n.x, 1e-4);
  EXPECT_THROW(HeightFieldData::from_samples(1, 5, {0, 0, 0, 0, 0}, false, 0), InputError);
}

// POV-Ray's solid: over the unit square below max(surface, water), with no floor; the walls
// and the water are no surface.
TEST(HeightField, IsASolidColumnWithTheWaterOnTop) {
  const auto d = HeightFieldData::from_samples(2, 2, {0, 0, 0, 65535}, false, 0.3);
  const HeightField hf(d);
  EXPECT_TRUE(hf.inside({0.9, 0.5, 0.9}));
  EXPECT_FALSE(hf.inside({0.9, 0.95, 0.9}));
  EXPECT_TRUE(hf.inside({0.1, 0.25, 0.1}));  // under the water
  EXPECT_FALSE(hf.inside({0.1, 0.35, 0.1}));
  EXPECT_TRUE(hf.inside({0.5, -100, 0.5}));
  EXPECT_FALSE(hf.inside({1.1, 0.1, 0.5}));
  // The water hides what lies below it.
  EXPECT_FALSE(hf.intersect(Ray{{0.6, 5, 0.6}, {0, -1, 0}}, 0, inf));
  EXPECT_TRUE(hf.intersect(Ray{{0.9, 5, 0.9}, {0, -1, 0}}, 0, inf));
  // A level ray under the water: inside from wall to wall, no surface.
  SpanList spans;
  hf.spans(Ray{{-1, 0.1, 0.1}, {1, 0, 0}}, spans);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_DOUBLE_EQ(spans[0].enter.t, 1);
  EXPECT_DOUBLE_EQ(spans[0].exit.t, 2);
  EXPECT_LT(spans[0].enter.part, 0);
  EXPECT_LT(spans[0].exit.part, 0);
  EXPECT_FALSE(hf.intersect(Ray{{-1, 0.1, 0.1}, {1, 0, 0}}, 0, inf));
  // A vertical ray from below: inside from −∞ to the surface.
  spans.clear();
  hf.spans(Ray{{0.9, -3, 0.9}, {0, 1, 0}}, spans);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_EQ(spans[0].enter.t, -inf);
  EXPECT_NEAR(spans[0].exit.t, 3 + 0.8 * 65535 / 65536.0, 1e-12);
  EXPECT_GE(spans[0].exit.part, 0);
}

// Seeded random rays at a rough 13 × 10 field (blocks of 8 cells, two of them partial),
// rotated and moved, against the brute-force nearest crossing of its 216 triangles above the
// water; spans() against inside(); a re-shot ray never finds the same crossing again.
TEST(HeightField, Properties) {
  for (const double water : {0.0, 0.4}) {
    const auto d = HeightFieldData::from_samples(13, 10, random_samples(13, 10, 5), false, water);
    const Transform placed =
        Transform::scale({4, 1.5, 3}).then(Transform::rotate_degrees({20, 30, 10})).then(Transform::translate({1, 2, 3}));
    const HeightField hf(d, placed);
    const auto reference = triangles_of(*d, placed);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    int hits = 0, checked = 0;
    SpanList spans;
    for (int k = 0; k < 4000; ++k) {
      const Vec3 target = placed.point({u(rng) * 1.2 - 0.1, u(rng) * 1.2 - 0.1, u(rng) * 1.2 - 0.1});
      const Vec3 origin = k % 3 == 0 ? placed.point({u(rng), u(rng) * 1.2 - 0.1, u(rng)})
                                     : target + 8 * testing::random_unit(rng);
      const Ray ray{origin, (target - origin) * (0.3 + u(rng))};
      double best = inf;
      for (const Triangle& t : reference)
        if (auto h = t.intersect(ray, 0, inf))
          if (h->t < best && placed.inverse_point(ray.at(h->t)).y >= water) best = h->t;
      const auto hit = hf.intersect(ray, 0, inf);
      const double scale = length(ray.direction);
      if (std::isfinite(best)) {
        ASSERT_TRUE(hit) << "missed ray " << k << " (reference t = " << best << ")";
        ASSERT_NEAR(hit->t * scale, best * scale, 1e-9) << "ray " << k;
        ++hits;
        // The flat normal is the triangle's.
        const Vec3 n = hf.normal(ray, *hit);
        EXPECT_NEAR(length(n), 1, 1e-12);
        const Vec3 p = ray.at(hit->t);
        const Vec3 e = 1e-7 * n;
        EXPECT_TRUE(!hf.inside(p + e) || hf.inside(p - e)) << "normal points inwards on ray " << k;
        ASSERT_FALSE(hf.intersect(ray, hit->t + 1e-7 / scale, inf) &&
                     std::abs(hf.intersect(ray, hit->t + 1e-7 / scale, inf)->t - hit->t) * scale < 1e-8);
      } else {
        ASSERT_FALSE(hit) << "hit where the reference finds nothing, ray " << k << " t = " << hit->t;
      }
      // spans() against inside() at random points away from the span ends.
      spans.clear();
      hf.spans(ray, spans);
      for (std::size_t s = 0; s + 1 < spans.size(); ++s) ASSERT_LE(spans[s].exit.t, spans[s + 1].enter.t);
      double first_surface = inf;
      for (const Span& s : spans)
        for (const SpanEnd& e : {s.enter, s.exit})
          if (e.part >= 0 && e.t > 0 && e.t < first_surface) first_surface = e.t;
      if (hit) {
        EXPECT_NEAR(first_surface * scale, hit->t * scale, 1e-9) << "ray " << k;
      } else {
        EXPECT_EQ(first_surface, inf) << "ray " << k;
      }
      for (int m = 0; m < 8; ++m) {
        const double t = u(rng) * 20 / scale;
        bool in_span = false, near_end = false;
        for (const Span& s : spans) {
          if (t > s.enter.t && t < s.exit.t) in_span = true;
          if (std::abs(t - s.enter.t) * scale < 1e-7 || std::abs(t - s.exit.t) * scale < 1e-7) near_end = true;
        }
        if (near_end) continue;
        ++checked;
        if (hf.inside(ray.at(t)) != in_span) {
          std::string list;
          for (const Span& s : spans) list += " [" + std::to_string(s.enter.t) + " " + std::to_string(s.exit.t) + "]";
          const Vec3 q = placed.inverse_point(ray.at(t));
          FAIL() << "ray " << k << " t " << t << " spans" << list << " object point " << q.x << " " << q.y << " " << q.z
                 << " top " << std::max(hf.surface_height(q.x, q.z), water) << " o " << ray.origin.x << " " << ray.origin.y << " " << ray.origin.z << " d " << ray.direction.x << " " << ray.direction.y << " " << ray.direction.z;
        }
      }
    }
    EXPECT_GT(hits, 1000);
    EXPECT_GT(checked, 20000);
  }
}

// Rays straight down through grid lines, vertices and diagonals of a 40 × 40 field (five
// blocks a side) never slip through.
TEST(HeightField, Watertight) {
  const auto d = HeightFieldData::from_samples(40, 40, random_samples(40, 40, 9), false, 0);
  const HeightField hf(d);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  int tested = 0;
  for (int k = 0; k < 20000; ++k) {
    // On a grid line in x or z, or on a cell diagonal, from a random slanted direction.
    double x = u(rng), z = u(rng);
    if (k % 3 == 0) x = std::round(x * 39) / 39;
    if (k % 3 == 1) z = std::round(z * 39) / 39;
    if (k % 3 == 2) {
      const double i = std::floor(x * 39), j = std::floor(z * 39), t = u(rng);
      x = (i + t) / 39;
      z = (j + 1 - t) / 39;
    }
    x = std::clamp(x, 1e-9, 1 - 1e-9);
    z = std::clamp(z, 1e-9, 1 - 1e-9);
    // Just under the surface: a ray from above must cross it before it gets there (aimed at
    // the surface itself, it may only graze a ridge).
    const Vec3 target(x, hf.surface_height(x, z) - 1e-9, z);
    const Vec3 dir = normalize(Vec3(u(rng) - 0.5, -1 - u(rng), u(rng) - 0.5));
    const Ray ray{target - 2 * dir, dir};
    // Only rays that start over the field: the column's walls are open (no surface).
    if (ray.origin.x < 0 || ray.origin.x > 1 || ray.origin.z < 0 || ray.origin.z > 1) continue;
    ++tested;
    const auto hit = hf.intersect(ray, 0, inf);
    ASSERT_TRUE(hit) << "slipped through at " << x << ", " << z << " k " << k << " dir " << dir.x << " " << dir.y << " " << dir.z;
    ASSERT_LE(hit->t, 2 + 1e-9) << "k " << k << " at " << x << ", " << z << " dir " << dir.x << " " << dir.y << " " << dir.z;
  }
  EXPECT_GT(tested, 8000);
}

// A tilted plane as a field: the smooth normals equal the flat ones (within POV-Ray's 16-bit
// quantisation) everywhere but nowhere differ in direction by more than 10⁻³.
TEST(HeightField, SmoothNormalsOfAPlaneAreFlat) {
  std::vector<std::uint16_t> s;
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 9; ++i) s.push_back(static_cast<std::uint16_t>(1000 + 400 * i + 700 * j));
  const HeightField flat(HeightFieldData::from_samples(9, 6, s, false, 0));
  const HeightField smooth(HeightFieldData::from_samples(9, 6, s, true, 0));
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < 200; ++k) {
    const Ray ray{{u(rng), 2, u(rng)}, {0, -1, 0}};
    const auto a = flat.intersect(ray, 0, inf), b = smooth.intersect(ray, 0, inf);
    ASSERT_TRUE(a && b);
    EXPECT_DOUBLE_EQ(a->t, b->t);
    EXPECT_NEAR(dot(flat.normal(ray, *a), smooth.normal(ray, *b)), 1, 1e-6);
  }
}

}  // namespace
}  // namespace solidray
