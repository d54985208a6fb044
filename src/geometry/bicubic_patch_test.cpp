#include "geometry/bicubic_patch.hpp"

#include <gtest/gtest.h>

#include <random>

#include "core/error.hpp"
#include "geometry/shape_properties.hpp"
#include "geometry/triangle.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

std::array<Vec3, 16> flat_square() {
  std::array<Vec3, 16> c;
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) c[static_cast<std::size_t>(4 * row + col)] = Vec3(col, 0, row);
  return c;
}

// A wavy patch over [−1.5, 1.5]² with heights that fold it (not a height field in every
// direction), and an interior control point pulled sideways.
std::array<Vec3, 16> wavy() {
  const double h[16] = {0, 1, -1, 0.5, 1, -2, 2.5, 0, -0.5, 2, -1.5, 1, 0.3, -1, 1, 0};
  std::array<Vec3, 16> c;
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col)
      c[static_cast<std::size_t>(4 * row + col)] = Vec3(col - 1.5, h[4 * row + col], row - 1.5);
  c[5].x += 0.6;
  c[10].z -= 0.7;
  return c;
}

TEST(BicubicPatch, FlatPatchIsTheSquare) {
  const BicubicPatch p(flat_square());
  const Ray ray{{1.2, 5, 2.1}, {0, -2, 0}};
  const auto hit = p.intersect(ray, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 2.5, 1e-12);
  const Vec3 n = p.normal(ray, *hit);
  EXPECT_NEAR(std::abs(n.y), 1, 1e-12);
  EXPECT_FALSE(p.intersect({{3.1, 5, 1}, {0, -1, 0}}, 0, inf));
  EXPECT_TRUE(p.intersect({{3, 5, 3}, {0, -1, 0}}, 0, inf));  // the corner P16
  EXPECT_FALSE(p.intersect(ray, 0, 2));
  EXPECT_FALSE(p.inside({1, 0, 1}));
  SpanList spans;
  p.spans(ray, spans);
  EXPECT_TRUE(spans.empty());
  const Bounds3 b = p.bounds();
  EXPECT_NEAR(b.hi.x, 3, 1e-6);
  EXPECT_NEAR(b.lo.z, 0, 1e-6);
}

TEST(BicubicPatch, PassesThroughTheCornersAndInterpolatesSmoothly) {
  const BicubicPatch p(wavy());
  const auto c = wavy();
  EXPECT_EQ(p.point(0, 0), c[0]);
  EXPECT_EQ(p.point(1, 0), c[3]);
  EXPECT_EQ(p.point(0, 1), c[12]);
  EXPECT_EQ(p.point(1, 1), c[15]);
  EXPECT_THROW(BicubicPatch({Vec3(0, 0, std::nan(""))}), InputError);
}

// Against a dense tessellation (the same surface as 2·128² triangles) on seeded random rays:
// every ray that clearly hits the tessellation hits the patch at nearly the same t; hits lie
// on the patch (a surface point P(u, v) within 1e-9); normals match ∂P/∂u × ∂P/∂v; a ray
// re-shot from just past a hit does not find it again; misses agree away from the edges.
TEST(BicubicPatch, MatchesADenseTessellation) {
  const Transform placed = Transform::rotate_degrees({20, 30, 10}).then(Transform::translate({0.5, -1, 2}));
  const BicubicPatch patch(wavy(), placed);
  const BicubicPatch local(wavy());
  constexpr int n = 128;
  std::vector<Vec3> grid((n + 1) * (n + 1));
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      grid[static_cast<std::size_t>(i * (n + 1) + j)] = placed.point(local.point(i / double(n), j / double(n)));
  std::vector<Triangle> triangles;
  triangles.reserve(2 * n * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Vec3 a = grid[static_cast<std::size_t>(i * (n + 1) + j)],
                 b = grid[static_cast<std::size_t>((i + 1) * (n + 1) + j)];
      const Vec3 c = grid[static_cast<std::size_t>((i + 1) * (n + 1) + j + 1)],
                 d = grid[static_cast<std::size_t>(i * (n + 1) + j + 1)];
      triangles.emplace_back(a, b, c);
      triangles.emplace_back(a, c, d);
    }
  std::mt19937_64 rng(91);
  std::uniform_real_distribution<double> u(0, 1);
  const Bounds3 box = patch.bounds();
  int hits = 0, disagreements = 0;
  const int rays = 3000;
  for (int k = 0; k < rays; ++k) {
    const Vec3 target(box.lo.x + u(rng) * (box.hi.x - box.lo.x), box.lo.y + u(rng) * (box.hi.y - box.lo.y),
                      box.lo.z + u(rng) * (box.hi.z - box.lo.z));
    const Vec3 origin = box.centre() + 12 * testing::random_unit(rng);
    const Ray ray{origin, (target - origin) * (0.25 + 2 * u(rng))};
    double t_ref = inf;
    for (const Triangle& t : triangles)
      if (auto h = t.intersect(ray, 0, t_ref)) t_ref = h->t;
    const auto hit = patch.intersect(ray, 0, inf);
    const double scale = length(ray.direction);
    if (std::isfinite(t_ref) != bool(hit)) {
      ++disagreements;  // only at the edges and silhouettes, where the tessellation is off
      continue;
    }
    if (!hit) continue;
    ++hits;
    // The tessellation's chords lie within ~(1/128)²·|P''| of the surface.
    EXPECT_NEAR(hit->t * scale, t_ref * scale, 2e-2) << "ray " << k;
    // On the surface: the hit maps back to a patch point.
    const Vec3 p = placed.inverse_point(ray.at(hit->t));
    double best = inf, bu = 0, bv = 0;
    for (int i = 0; i <= 64; ++i)
      for (int j = 0; j <= 64; ++j) {
        const double d = length_squared(local.point(i / 64.0, j / 64.0) - p);
        if (d < best) best = d, bu = i / 64.0, bv = j / 64.0;
      }
    // Refine the closest grid point by Gauss–Newton.
    for (int it = 0; it < 20; ++it) {
      Vec3 q, pu, pv;
      local.evaluate(bu, bv, q, pu, pv);
      const Vec3 r = p - q;
      const double a = dot(pu, pu), b = dot(pu, pv), c = dot(pv, pv), det = a * c - b * b;
      bu = std::clamp(bu + (c * dot(pu, r) - b * dot(pv, r)) / det, 0.0, 1.0);
      bv = std::clamp(bv + (a * dot(pv, r) - b * dot(pu, r)) / det, 0.0, 1.0);
    }
    Vec3 q, pu, pv;
    local.evaluate(bu, bv, q, pu, pv);
    EXPECT_LT(length(q - p), 1e-9) << "hit not on the patch, ray " << k;
    const Vec3 expected = normalize(placed.normal(cross(pu, pv)));
    EXPECT_GT(std::abs(dot(patch.normal(ray, *hit), expected)), 1 - 1e-9) << "ray " << k;
    if (auto again = patch.intersect(ray, hit->t + 1e-7 / scale, inf)) {
      EXPECT_GT((again->t - hit->t) * scale, 1e-8) << "re-shot ray found the same root, ray " << k;
    }
  }
  EXPECT_GT(hits, rays / 5);
  EXPECT_LT(disagreements, rays / 200) << "hits: " << hits;
}


// The parabolic arch y = 1 − x², −1 ≤ x ≤ 1, 0 ≤ z ≤ 2, exactly (the parabola's quadratic
// Bézier net elevated to a cubic one), hit by rays that graze its crest: each enters and leaves
// within a short stretch, often inside one leaf, where Newton may converge to either root. The
// hit must be the nearer root (a leaf with a silhouette is split until it is unambiguous).
TEST(BicubicPatch, GrazingRayFindsTheNearerRoot) {
  std::array<Vec3, 16> c;
  const double xs[4] = {-1, -1.0 / 3, 1.0 / 3, 1}, ys[4] = {0, 4.0 / 3, 4.0 / 3, 0};
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) c[static_cast<std::size_t>(4 * row + col)] = Vec3(xs[col], ys[col], 2.0 * row / 3);
  const BicubicPatch arch(c);
  EXPECT_NEAR(arch.point(0.3, 0.5).y, 1 - std::pow(2 * 0.3 - 1, 2), 1e-15);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  int checked = 0;
  for (int k = 0; k < 4000; ++k) {
    // Through a point just below the crest near x0, along the tangent there tilted a little.
    const double x0 = 1.6 * u(rng) - 0.8, z0 = 0.2 + 1.6 * u(rng);
    const Vec3 target(x0, 1 - x0 * x0 - 0.002 * u(rng), z0);
    const Vec3 tangent = normalize(Vec3(1, -2 * x0, 0.3 * (u(rng) - 0.5)));
    const Vec3 origin = target - 3 * tangent;
    const Ray ray{origin, tangent};
    // y = 1 − x² along the ray: a t² + b t + c = 0.
    const double a = tangent.x * tangent.x, b = 2 * origin.x * tangent.x + tangent.y,
                 cc = origin.x * origin.x + origin.y - 1;
    const double disc = b * b - 4 * a * cc;
    if (!(disc > 0)) continue;
    double expected = inf;
    bool near_edge = false;
    for (double t : {(-b - std::sqrt(disc)) / (2 * a), (-b + std::sqrt(disc)) / (2 * a)}) {
      const Vec3 p = ray.at(t);
      if (std::abs(std::abs(p.x) - 1) < 1e-6 || std::abs(p.z) < 1e-6 || std::abs(p.z - 2) < 1e-6) near_edge = true;
      if (t > 0 && std::abs(p.x) <= 1 && p.z >= 0 && p.z <= 2 && t < expected) expected = t;
    }
    if (near_edge || disc < 1e-14) continue;
    ++checked;
    const auto hit = arch.intersect(ray, 0, inf);
    ASSERT_EQ(bool(hit), std::isfinite(expected)) << "ray " << k;
    if (hit) {
      // Newton stops 1e-11 from the ray's planes; along a grazing ray that is a larger error in t.
      EXPECT_NEAR(hit->t, expected, 1e-7) << "ray " << k << ", chord " << std::sqrt(disc) / a;
    }
  }
  EXPECT_GT(checked, 3000);
}

}  // namespace
}  // namespace solidray
