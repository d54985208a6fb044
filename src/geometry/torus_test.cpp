#include "geometry/torus.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <numbers>
#include <random>
#include <utility>
#include <string>

#include "core/error.hpp"
#include "geometry/bounds_properties.hpp"
#include "geometry/shape_properties.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// POV-Ray's torus quartic, and the exact signed distance to the torus (a 1-Lipschitz
// function, so marching by it never steps over the surface).
double torus_quartic(double R, double r, const Vec3& p) {
  const double s = dot(p, p) + R * R - r * r;
  return s * s - 4 * R * R * (p.x * p.x + p.z * p.z);
}
double torus_distance(double R, double r, const Vec3& p) {
  const double radial = std::sqrt(p.x * p.x + p.z * p.z) - R;
  return std::sqrt(radial * radial + p.y * p.y) - r;
}

TEST(Torus, LiesInTheXzPlaneAroundY) {
  const Torus t(2, 0.5);
  EXPECT_TRUE(t.inside({2, 0, 0}));
  EXPECT_TRUE(t.inside({0, 0, -2}));
  EXPECT_TRUE(t.inside({0, 0.4, 2}));
  EXPECT_FALSE(t.inside({0, 2, 0}));
  EXPECT_FALSE(t.inside({0, 0, 0}));  // the hole
  const Bounds3 b = t.bounds();
  EXPECT_NEAR(b.hi.x, 2.5, 1e-15);
  EXPECT_NEAR(b.hi.y, 0.5, 1e-15);
  EXPECT_NEAR(b.lo.z, -2.5, 1e-15);
}

TEST(Torus, HitFromOutsideAndTheNormal) {
  const Torus t(2, 0.5);
  const Ray ray{{-10, 0, 0}, {1, 0, 0}};
  const auto hit = t.intersect(ray, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 7.5, 1e-13);
  EXPECT_NEAR(t.normal(ray, *hit).x, -1, 1e-13);
  SpanList spans;
  t.spans(ray, spans);  // through both sides of the ring, across the hole
  ASSERT_EQ(spans.size(), 2u);
  EXPECT_NEAR(spans[0].exit.t, 8.5, 1e-13);
  EXPECT_NEAR(spans[1].enter.t, 11.5, 1e-13);
  EXPECT_NEAR(spans[1].exit.t, 12.5, 1e-13);
  const Ray down{{2, 5, 0}, {0, -2, 0}};  // from above onto the top of the tube
  const auto top = t.intersect(down, 0, inf);
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->t, 2.25, 1e-13);
  EXPECT_NEAR(t.normal(down, *top).y, 1, 1e-13);
}

TEST(Torus, FromInsideTheTubeThroughTheHoleAndMisses) {
  const Torus t(2, 0.5);
  const auto inside = t.intersect({{2, 0, 0}, {0, 0, 1}}, 0, inf);  // inside the tube
  ASSERT_TRUE(inside);
  EXPECT_NEAR(inside->t, std::sqrt(2.5 * 2.5 - 4), 1e-12);
  EXPECT_FALSE(t.intersect({{0, 5, 0}, {0, -1, 0}}, 0, inf));      // down the axis, through the hole
  EXPECT_FALSE(t.intersect({{0.5, 5, 0.5}, {0, -1, 0}}, 0, inf));  // through the hole off-axis
  EXPECT_FALSE(t.intersect({{-10, 0.6, 0}, {1, 0, 0}}, 0, inf));   // just above the tube
  EXPECT_FALSE(t.intersect({{10, 0, 0}, {1, 0, 0}}, 0, inf));      // behind the eye
  EXPECT_FALSE(t.intersect({{-10, 0, 0}, {1, 0, 0}}, 0, 7));       // before t_max
}

// The hole early-out (both ends of the slab chord inside the cylinder ρ < R − r) must not
// eat rays that dip into the tube: steep rays through points just outside the inner
// equator (ρ = R − r + δ, y = 0) hit it at every tilt and azimuth, vertical ones just
// inside it (ρ = R − r − δ) miss; and the spans agree.
TEST(Torus, SteepRaysBesideTheInnerEquator) {
  const double R = 2, r = 0.5;
  const Torus t(R, r);
  SpanList spans;
  for (int k = 0; k < 64; ++k) {
    const double phi = 0.1 + k * 0.7, tilt = 0.02 * (k % 8);
    const Vec3 radial(std::cos(phi), 0, std::sin(phi));
    const Vec3 along(-std::sin(phi), 0, std::cos(phi));
    for (double delta : {1e-3, 1e-6}) {
      for (int side : {+1, -1}) {
        const Vec3 q = (R - r + side * delta) * radial;
        // Mostly along y, leaning along the equator's tangent (so ρ grows away from q on both
        // sides) or towards the axis.
        const Vec3 dir = normalize(Vec3(0, 1, 0) + tilt * ((k & 1) ? along : -radial));
        const Ray ray{q - 5 * dir, dir};
        const auto hit = t.intersect(ray, 0, inf);
        spans.clear();
        t.spans(ray, spans);
        if (side > 0) {
          ASSERT_TRUE(hit) << "k=" << k << " delta=" << delta;
          EXPECT_LT(hit->t, 5.0);
          EXPECT_FALSE(spans.empty());
        } else if (tilt == 0) {  // straight up through the hole: a clean miss
          EXPECT_FALSE(hit) << "k=" << k << " delta=" << delta;
          EXPECT_TRUE(spans.empty());
        }
      }
    }
  }
}

TEST(Torus, TangentAndGrazingRays) {
  const Torus t(2, 0.5);
  // Tangent to the top of the tube, y = 0.5: it touches the ring circle, no volume.
  SpanList spans;
  t.spans({{-10, 0.5, 0}, {1, 0, 0}}, spans);
  for (const Span& s : spans) EXPECT_LT(s.exit.t - s.enter.t, 1e-6);
  // Tangent to the outer equator, z = 2.5: touches at one point.
  spans.clear();
  t.spans({{-10, 0, 2.5}, {1, 0, 0}}, spans);
  for (const Span& s : spans) EXPECT_LT(s.exit.t - s.enter.t, 1e-6);
  // Just inside the top: a short chord 2√(0.5² − 0.499²) long around x = ±2.
  spans.clear();
  t.spans({{-10, 0.499, 0}, {1, 0, 0}}, spans);
  ASSERT_EQ(spans.size(), 2u);
  const double half = std::sqrt(2 * std::sqrt(0.25 - 0.499 * 0.499) * 2);  // rough: the ring is curved
  EXPECT_GT(spans[0].exit.t - spans[0].enter.t, 0);
  EXPECT_LT(spans[0].exit.t - spans[0].enter.t, 2 * half);
  for (const Span& s : spans)
    for (double x : {s.enter.t, s.exit.t}) EXPECT_NEAR(torus_distance(2, 0.5, Vec3(-10 + x, 0.499, 0)), 0, 1e-9);
  // Tangent to the inner equator from inside the hole, z = 1.5.
  spans.clear();
  t.spans({{-10, 0, 1.5}, {1, 0, 0}}, spans);
  ASSERT_GE(spans.size(), 1u);  // crosses the ring's far parts; touches at x = 0
  for (const Span& s : spans)
    for (double x : {s.enter.t, s.exit.t}) EXPECT_NEAR(torus_distance(2, 0.5, Vec3(-10 + x, 0, 1.5)), 0, 1e-7);
}

TEST(Torus, ErrorsAndSturmFlag) {
  EXPECT_THROW(Torus(0, 1), InputError);
  EXPECT_THROW(Torus(1, -1), InputError);
  EXPECT_TRUE(Torus(1, 0.2, true).sturm());
}

TEST(Torus, InverseIsTheOutside) {
  const Torus t(2, 0.5, false, {}, true);
  EXPECT_TRUE(t.inside({0, 0, 0}));
  EXPECT_FALSE(t.inside({2, 0, 0}));
  const Ray ray{{-10, 0, 0}, {1, 0, 0}};
  const auto hit = t.intersect(ray, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(t.normal(ray, *hit).x, 1, 1e-13);
}

TEST(Torus, Properties) {
  const Torus t(1.5, 0.4);
  testing::check_shape_properties(t, [](const Vec3& p) { return torus_quartic(1.5, 0.4, p); },
                                  {t.bounds(), 10, 20000, 1e-9, 61});
}

TEST(Torus, PropertiesWithSturm) {
  const Torus t(1.5, 0.4, true);
  testing::check_shape_properties(t, [](const Vec3& p) { return torus_quartic(1.5, 0.4, p); },
                                  {t.bounds(), 10, 20000, 1e-9, 62});
}

TEST(Torus, PropertiesWhenRotatedScaledAndTranslated) {
  const Transform m = Transform::scale({1, 2, 0.5})
                          .then(Transform::rotate_degrees({60, 20, -35}))
                          .then(Transform::translate({5, -3, 2}));
  const Torus t(1, 0.3, false, m);
  testing::check_shape_properties(t, [&](const Vec3& p) { return torus_quartic(1, 0.3, m.inverse_point(p)); },
                                  {t.bounds(), 20, 20000, 1e-9, 63});
}

TEST(Torus, PropertiesOfAThinAndOfASelfIntersectingTorus) {
  const Torus thin(3, 0.05);
  testing::check_shape_properties(thin, [](const Vec3& p) { return torus_distance(3, 0.05, p); },
                                  {thin.bounds(), 10, 20000, 1e-9, 64});
  // R < r: the quartic also has the inner lemon-shaped surface, hidden inside the solid.
  const Torus spindle(0.5, 1);
  testing::check_shape_properties(spindle, [](const Vec3& p) { return torus_distance(0.5, 1, p); },
                                  {spindle.bounds(), 10, 20000, 1e-9, 65});
}

// ---------------------------------------------------------------------------------------
// One million seeded rays against an independent reference.

// Every crossing of the surface along o + s·u (u unit) within [s_lo, s_hi], by marching on
// the exact distance: a step of |d| cannot pass the surface; the minimum step `h` lets the
// march cross it, and a sign change is refined by bisection. Crossing pairs closer than h
// (a graze) may be missed; a crossing is otherwise never missed.
int reference_crossings(double R, double r, const Vec3& o, const Vec3& u, double s_lo, double s_hi, double h,
                        double* out, int capacity) {
  int n = 0;
  double s = s_lo;
  double d = torus_distance(R, r, o + s * u);
  for (int step = 0; step < 100000 && s < s_hi; ++step) {
    const double next = std::min(s + std::max(std::abs(d), h), s_hi);
    const double d_next = torus_distance(R, r, o + next * u);
    if ((d < 0) != (d_next < 0)) {
      double a = s, b = next;
      const bool a_negative = d < 0;
      for (int k = 0; k < 60; ++k) {
        const double m = 0.5 * (a + b);
        if ((torus_distance(R, r, o + m * u) < 0) == a_negative)
          a = m;
        else
          b = m;
      }
      if (n < capacity) out[n++] = 0.5 * (a + b);
    }
    s = next;
    d = d_next;
    if (next >= s_hi) break;
  }
  return n;
}

struct RayBatchResult {
  int rays = 0, hits = 0, reference_crossings = 0, off_surface = 0, missed = 0, extra = 0;
  double worst_distance = 0;
  std::string first_problems;  // the first few failing rays, for the failure message

  void problem(int& counter, const char* what, const Ray& ray, double t) {
    ++counter;
    if (off_surface + missed + extra > 8) return;
    char line[256];
    std::snprintf(line, sizeof line, "%s at t=%.17g on ray {{%.17g,%.17g,%.17g},{%.17g,%.17g,%.17g}}\n", what, t,
                  ray.origin.x, ray.origin.y, ray.origin.z, ray.direction.x, ray.direction.y, ray.direction.z);
    first_problems += line;
  }
};

// Shoots `count` seeded rays of four kinds (from afar, from inside the bounds, grazing,
// through the hole), checks that every span end lies on the surface and that the nearest
// hit is the first span end past the origin; for the first `reference_count` rays also
// compares all crossings with reference_crossings.
RayBatchResult shoot_random_rays(const Torus& torus, int count, int reference_count, unsigned seed) {
  const double R = torus.major_radius(), r = torus.minor_radius(), outer = R + r;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  RayBatchResult result;
  SpanList spans;
  constexpr double h = 1e-5;
  for (int i = 0; i < count; ++i) {
    Vec3 origin, dir;
    switch (i % 4) {
      case 0: {  // from afar, at a point of the bounds
        origin = uniform(3, 10) * outer * testing::random_unit(rng);
        dir = Vec3(uniform(-outer, outer), uniform(-r, r), uniform(-outer, outer)) - origin;
        break;
      }
      case 1: {  // from anywhere in the bounds (in the tube, in the hole, beside it)
        origin = Vec3(uniform(-outer, outer), uniform(-r, r), uniform(-outer, outer));
        dir = testing::random_unit(rng);
        break;
      }
      case 2: {  // grazing: along a tangent of a random surface point, nudged in or out
        const double phi = uniform(0, 2 * std::numbers::pi), theta = uniform(0, 2 * std::numbers::pi);
        const Vec3 radial(std::cos(phi), 0, std::sin(phi));
        const Vec3 n = std::cos(theta) * radial + Vec3(0, std::sin(theta), 0);
        const Vec3 q = R * radial + r * n;
        Vec3 tangent = normalize(cross(n, testing::random_unit(rng)));
        origin = q + uniform(-1e-3, 1e-3) * r * n - uniform(1, 3) * outer * tangent;
        dir = tangent;
        break;
      }
      default: {  // through the hole, steeply
        origin = Vec3(uniform(-0.5, 0.5) * R, uniform(2, 5) * outer, uniform(-0.5, 0.5) * R);
        dir = Vec3(uniform(-R, R), 0, uniform(-R, R)) - origin;
        break;
      }
    }
    const Ray ray{origin, normalize(dir) * uniform(0.2, 3)};  // t must not depend on |dir|
    const double len = length(ray.direction);
    ++result.rays;
    spans.clear();
    torus.spans(ray, spans);
    double first = inf;
    for (const Span& s : spans)
      for (const SpanEnd& e : {s.enter, s.exit}) {
        const double dist = std::abs(torus_distance(R, r, ray.at(e.t)));
        result.worst_distance = std::max(result.worst_distance, dist);
        if (dist > 1e-8 * outer) result.problem(result.off_surface, "span end off the surface", ray, e.t);
        if (e.t > 0 && e.t < first) first = e.t;
      }
    const auto hit = torus.intersect(ray, 0, inf);
    if (hit) ++result.hits;
    if (hit.has_value() != std::isfinite(first) || (hit && std::abs(hit->t - first) > 1e-12 * (1 + first)))
      result.problem(result.missed, "intersect() and spans() disagree", ray, hit ? hit->t : first);

    if (i >= reference_count) continue;
    // The reference over the bounding sphere's chord, in unit steps s = t·|dir|.
    const Vec3 unit = ray.direction / len;
    const double b = dot(ray.origin, unit), c = dot(ray.origin, ray.origin) - outer * outer * 1.0001;
    const double disc = b * b - c;
    if (disc <= 0) continue;
    double crossings[16];
    const int nc =
        reference_crossings(R, r, ray.origin, unit, -b - std::sqrt(disc), -b + std::sqrt(disc), h, crossings, 16);
    result.reference_crossings += nc;
    // Every reference crossing is a span end of the torus, except the two ends of a graze
    // shallower than the march's resolution (closer than 10·h), which either may keep.
    for (int k = 0; k < nc; ++k) {
      const bool graze = (k > 0 && crossings[k] - crossings[k - 1] < 10 * h) ||
                         (k + 1 < nc && crossings[k + 1] - crossings[k] < 10 * h);
      bool found = false;
      for (const Span& s : spans)
        for (const SpanEnd& e : {s.enter, s.exit})
          if (std::abs(e.t * len - crossings[k]) < 1e-7 * outer) found = true;
      if (!found && !graze) result.problem(result.missed, "missed a reference crossing", ray, crossings[k] / len);
    }
    // And every span end is a reference crossing (or a graze the march stepped over).
    for (const Span& s : spans)
      for (const SpanEnd& e : {s.enter, s.exit}) {
        bool found = false;
        for (int k = 0; k < nc; ++k)
          if (std::abs(e.t * len - crossings[k]) < 1e-7 * outer) found = true;
        if (!found && s.exit.t - s.enter.t > 10 * h / len)
          result.problem(result.extra, "span end not in the reference", ray, e.t);
      }
  }
  return result;
}

TEST(Torus, AMillionRandomRaysHitTheSurfaceAndMissNothing) {
  const auto start = std::chrono::steady_clock::now();
  const Torus torus(1, 0.35);
  const RayBatchResult res = shoot_random_rays(torus, 1000000, 200000, 71);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(res.off_surface, 0) << "worst |distance| " << res.worst_distance;
  EXPECT_EQ(res.missed, 0) << res.first_problems;
  EXPECT_EQ(res.extra, 0) << res.first_problems;
  EXPECT_GT(res.hits, res.rays / 4);
  EXPECT_GT(res.reference_crossings, 200000);
  std::printf("torus: %d rays, %d hits, %d reference crossings, worst |distance| %.3g, %.2f s\n", res.rays, res.hits,
              res.reference_crossings, res.worst_distance, seconds);
}

TEST(Torus, RandomRaysOnAThinTorusWithSturm) {
  const Torus torus(2, 0.1, true);
  const RayBatchResult res = shoot_random_rays(torus, 100000, 100000, 72);
  EXPECT_EQ(res.off_surface, 0) << "worst |distance| " << res.worst_distance;
  EXPECT_EQ(res.missed, 0) << res.first_problems;
  EXPECT_EQ(res.extra, 0) << res.first_problems;
  EXPECT_GT(res.hits, res.rays / 10);
}

TEST(Torus, RandomRaysOnAThinTorusWithTheClosedForm) {
  const Torus torus(2, 0.1);
  const RayBatchResult res = shoot_random_rays(torus, 200000, 100000, 73);
  EXPECT_EQ(res.off_surface, 0) << "worst |distance| " << res.worst_distance;
  EXPECT_EQ(res.missed, 0) << res.first_problems;
  EXPECT_EQ(res.extra, 0) << res.first_problems;
}

// The nearest-hit search (first_quartic_root) against the independent Sturm path (all
// roots, then spans) of the same torus, on seeded rays: from afar, grazing the tube
// (tangent at a random surface point, nudged in or out by 1e-6…1e-3 of r, so that a
// crossing pair is at least ~1e-3·r long and both paths must see it), exactly and nearly
// along the axis through the tube, and shadow-like rays leaving a surface point
// (t_min = 1e-9). Both must agree on hit or miss, and on t within 1e-9·(1 + t).
TEST(Torus, NearestHitAgreesWithSturm) {
  for (const auto& [R, r] : {std::pair{1.0, 0.35}, std::pair{2.0, 0.1}, std::pair{1.0, 0.9}}) {
    const Torus fast(R, r), sturm(R, r, true);
    const double outer = R + r;
    std::mt19937_64 rng(81);
    std::uniform_real_distribution<double> u(0, 1);
    auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
    int hits = 0, misses = 0;
    for (int i = 0; i < 200000; ++i) {
      Vec3 origin, dir;
      double t_min = 0;
      const double phi = uniform(0, 2 * std::numbers::pi), theta = uniform(0, 2 * std::numbers::pi);
      const Vec3 radial(std::cos(phi), 0, std::sin(phi));
      const Vec3 n = std::cos(theta) * radial + Vec3(0, std::sin(theta), 0);
      const Vec3 q = R * radial + r * n;  // a surface point, n its normal
      switch (i % 5) {
        case 0:  // from afar
          origin = uniform(2, 10) * outer * testing::random_unit(rng);
          dir = Vec3(uniform(-outer, outer), uniform(-r, r), uniform(-outer, outer)) - origin;
          break;
        case 1: {  // grazing
          const Vec3 tangent = normalize(cross(n, testing::random_unit(rng)));
          const double nudge = (u(rng) < 0.5 ? -1 : 1) * std::pow(10.0, uniform(-6, -3)) * r;
          origin = q + nudge * n - uniform(1, 3) * outer * tangent;
          dir = tangent;
          break;
        }
        case 2: {  // along the axis, through the tube (exactly, or tilted by up to 1e-3)
          const double rho = uniform(R - r, R + r);
          origin = Vec3(rho * std::cos(phi), (u(rng) < 0.5 ? -1 : 1) * uniform(1.5, 5) * outer, rho * std::sin(phi));
          dir = Vec3(0, origin.y > 0 ? -1 : 1, 0);
          if (i % 10 == 7) dir = dir + Vec3(uniform(-1e-3, 1e-3), 0, uniform(-1e-3, 1e-3));
          break;
        }
        case 3:  // shadow-like: from a surface point, outwards (and through the torus again)
          origin = q;
          dir = testing::random_unit(rng);
          if (dot(dir, n) < 0) dir = -dir;
          t_min = 1e-9;
          break;
        default:  // from inside the tube
          origin = R * radial + uniform(0, 0.99) * r * n;
          dir = testing::random_unit(rng);
          break;
      }
      const Ray ray{origin, normalize(dir) * uniform(0.2, 3)};
      const auto a = fast.intersect(ray, t_min, inf), b = sturm.intersect(ray, t_min, inf);
      ASSERT_EQ(a.has_value(), b.has_value())
          << "R=" << R << " r=" << r << " i=" << i << " t=" << (a ? a->t : b->t) << " origin " << origin.x << ","
          << origin.y << "," << origin.z << " dir " << ray.direction.x << "," << ray.direction.y << ","
          << ray.direction.z;
      if (!a) {
        ++misses;
        continue;
      }
      ++hits;
      ASSERT_NEAR(a->t, b->t, 1e-9 * (1 + b->t)) << "R=" << R << " r=" << r << " i=" << i;
      EXPECT_NEAR(torus_distance(R, r, ray.at(a->t)), 0, 1e-9 * outer);
    }
    EXPECT_GT(hits, 50000);
    EXPECT_GT(misses, 10000);
  }
}

// The box of a turned torus is the sum of its circle's and its tube's boxes: tight.
TEST(Torus, BoundsAreTightUnderRotation) {
  const Transform t = Transform::scale({1.5, 0.7, 1.2}).then(Transform::rotate_degrees({20, 35, -10})).then(Transform::translate({1, -2, 3}));
  const double R = 1.3, r = 0.4, pi = std::numbers::pi;
  const Torus torus(R, r, false, t);
  testing::expect_tight_box(torus.bounds(), testing::parametric_samples([&](double u, double v) {
    const double a = 2 * pi * u, b = 2 * pi * v;
    return t.point(Vec3((R + r * std::cos(b)) * std::cos(a), r * std::sin(b), (R + r * std::cos(b)) * std::sin(a)));
  }), 1e-3);
}

}  // namespace
}  // namespace solidray
