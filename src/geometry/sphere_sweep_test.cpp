#include "geometry/sphere_sweep.hpp"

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
using Kind = SphereSweep::Kind;

const std::vector<SphereSweep::Sphere> linear3 = {{{-1, 0, 0}, 0.3}, {{0.5, 0.8, 0}, 0.6}, {{1.5, -0.5, 0.3}, 0.2}};
const std::vector<SphereSweep::Sphere> wave5 = {
    {{-2, 0, 0}, 0.3}, {{-1, 1, 0}, 0.5}, {{0, -0.5, 0.5}, 0.2}, {{1, 0.8, 0}, 0.6}, {{2, 0, 0}, 0.3}};

// The spline written out again from its basis functions, independently of the shape's power
// basis: the centre and radius of the moving sphere on segment i at s.
struct Moving {
  Vec3 c;
  double r;
};
Moving spline_at(Kind kind, const std::vector<SphereSweep::Sphere>& p, int i, double s) {
  double w[4];
  int count = 4;
  if (kind == Kind::linear_spline) {
    w[0] = 1 - s, w[1] = s, count = 2;
  } else if (kind == Kind::b_spline) {
    w[0] = (1 - s) * (1 - s) * (1 - s) / 6, w[1] = (3 * s * s * s - 6 * s * s + 4) / 6;
    w[2] = (-3 * s * s * s + 3 * s * s + 3 * s + 1) / 6, w[3] = s * s * s / 6;
  } else {
    w[0] = 0.5 * (-s * s * s + 2 * s * s - s), w[1] = 0.5 * (3 * s * s * s - 5 * s * s + 2);
    w[2] = 0.5 * (-3 * s * s * s + 4 * s * s + s), w[3] = 0.5 * (s * s * s - s * s);
  }
  Moving m{{0, 0, 0}, 0};
  for (int k = 0; k < count; ++k) {
    m.c = m.c + w[k] * p[static_cast<std::size_t>(i + k)].centre;
    m.r += w[k] * p[static_cast<std::size_t>(i + k)].radius;
  }
  return m;
}

// min over the segments and s of |x − c(s)| − |r(s)|: dense samples, then golden sections
// around the best few (|x − c| − r is smooth in s, so the minimum is found to ~1e-15).
double sweep_distance(Kind kind, const std::vector<SphereSweep::Sphere>& p, const Vec3& x) {
  const int segments = static_cast<int>(p.size()) - (kind == Kind::linear_spline ? 1 : 3);
  auto g = [&](int i, double s) {
    const Moving m = spline_at(kind, p, i, s);
    return length(x - m.c) - std::abs(m.r);
  };
  double best = inf;
  constexpr int samples = 200;
  for (int i = 0; i < segments; ++i) {
    double v[samples + 1];
    for (int k = 0; k <= samples; ++k) v[k] = g(i, double(k) / samples);
    for (int k = 0; k <= samples; ++k) {
      if (k > 0 && v[k - 1] < v[k]) continue;
      if (k < samples && v[k + 1] < v[k]) continue;
      double a = std::max(0.0, double(k - 1) / samples), b = std::min(1.0, double(k + 1) / samples);
      for (int it = 0; it < 100; ++it) {
        const double m1 = a + (b - a) * 0.381966, m2 = b - (b - a) * 0.381966;
        if (g(i, m1) < g(i, m2)) b = m2; else a = m1;
      }
      best = std::min({best, v[k], g(i, 0.5 * (a + b))});
    }
  }
  return best;
}

// trace() points and normals POV-Ray 3.7 gave for the three sweeps (L: linear3, B and C:
// wave5 as b_spline and cubic_spline): origin, direction, whether it hits, point, normal.
struct Traced {
  char kind;
  Vec3 origin, direction;
  bool hit;
  Vec3 point, normal;
};
const Traced traced[] = {
#include "sphere_sweep_test_traces.inc"
};

TEST(SphereSweep, MeetsPovRaysTracePoints) {
  const SphereSweep l(Kind::linear_spline, linear3), b(Kind::b_spline, wave5), c(Kind::cubic_spline, wave5);
  for (const Traced& t : traced) {
    const SphereSweep& s = t.kind == 'L' ? l : t.kind == 'B' ? b : c;
    const Ray ray{t.origin, t.direction};
    SCOPED_TRACE(::testing::Message() << t.kind << " from " << t.origin.x << "," << t.origin.y << "," << t.origin.z);
    const auto hit = s.intersect(ray, 0, inf);
    ASSERT_EQ(bool(hit), t.hit);
    if (!hit) continue;
    const Vec3 p = ray.at(hit->t), n = s.normal(ray, *hit);
    EXPECT_NEAR(length(p - t.point), 0, 2e-7);
    EXPECT_NEAR(length(n - t.normal), 0, 2e-6);
  }
}

TEST(SphereSweep, Properties) {
  const Transform t = Transform::rotate_degrees({20, 0, 35}).then(Transform::translate({0.5, -0.2, 0.3}));
  for (Kind kind : {Kind::linear_spline, Kind::b_spline, Kind::cubic_spline}) {
    SCOPED_TRACE(int(kind));
    const auto& points = kind == Kind::linear_spline ? linear3 : wave5;
    const SphereSweep sweep(kind, points, t);
    testing::check_shape_properties(
        sweep, [&](const Vec3& world) { return sweep_distance(kind, points, t.inverse_point(world)); },
        {sweep.bounds(), 6, 3000});
  }
}

// Long sweeps go through the hierarchy over their segments: a helix of 40 spheres (39 straight
// segments) and of 30 (27 Catmull–Rom ones), with the same checks.
TEST(SphereSweep, LongSweepsThroughTheHierarchy) {
  for (Kind kind : {Kind::linear_spline, Kind::cubic_spline}) {
    SCOPED_TRACE(int(kind));
    std::vector<SphereSweep::Sphere> helix;
    const int n = kind == Kind::linear_spline ? 40 : 30;
    for (int i = 0; i < n; ++i)
      helix.push_back({{std::cos(0.5 * i), 0.08 * i - 1.2, std::sin(0.5 * i)}, 0.12 + 0.05 * std::sin(0.7 * i)});
    const SphereSweep sweep(kind, helix);
    testing::check_shape_properties(sweep, [&](const Vec3& p) { return sweep_distance(kind, helix, p); },
                                    {sweep.bounds(), 6, 1500});
  }
}

// A linear segment is two spheres and the cone that touches both: the ray along the axis
// meets the bigger end sphere's far side, one across meets the cone at its tangent distance.
TEST(SphereSweep, LinearSegmentIsSpheresAndTangentCone) {
  const SphereSweep s(Kind::linear_spline, {{{0, 0, 0}, 1}, {{4, 0, 0}, 0.5}});
  auto hit_x = [&](const Ray& r) { return r.at(s.intersect(r, 0, inf)->t); };
  EXPECT_NEAR(hit_x(Ray{{-5, 0, 0}, {1, 0, 0}}).x, -1, 1e-12);
  EXPECT_NEAR(hit_x(Ray{{9, 0, 0}, {-1, 0, 0}}).x, 4.5, 1e-12);
  // The cone touching both spheres: its side's outward normal n = (sin α, cos α) with
  // sin α = (1 − 0.5)/4 (the radius drop over the length), so the side is n·x = 1.
  const double sa = 0.125, ca = std::sqrt(1 - sa * sa);
  const double y2 = (1 - 2 * sa) / ca;
  EXPECT_NEAR(hit_x(Ray{{2, 5, 0}, {0, -1, 0}}).y, y2, 1e-12);
  EXPECT_TRUE(s.inside({2, y2 - 1e-9, 0}));
  EXPECT_FALSE(s.inside({2, y2 + 1e-9, 0}));
}

TEST(SphereSweep, TooFewSpheresAreAnError) {
  EXPECT_THROW(SphereSweep(Kind::linear_spline, {{{0, 0, 0}, 1}}), InputError);
  EXPECT_THROW(SphereSweep(Kind::b_spline, {linear3.begin(), linear3.end()}), InputError);
  EXPECT_THROW(SphereSweep(Kind::cubic_spline, {linear3.begin(), linear3.end()}), InputError);
}

// Far misses and rays beside the tube miss; a straight b_spline (collinear, evenly spaced
// points: cubic terms of 1e-17) is a cylinder with round ends.
TEST(SphereSweep, MissesAndStraightSplines) {
  const SphereSweep c(Kind::cubic_spline, wave5);
  EXPECT_FALSE(c.intersect(Ray{{0, 5, 3}, {0, -1, 0}}, 0, inf));
  EXPECT_FALSE(c.intersect(Ray{{-10, 3, 0}, {1, 0, 0}}, 0, inf));
  const SphereSweep straight(Kind::b_spline, {{{0.1, 0, 0}, 0.5}, {{0.2, 0, 0}, 0.5}, {{0.3, 0, 0}, 0.5}, {{0.4, 0, 0}, 0.5}, {{0.5, 0, 0}, 0.5}});
  const auto h = straight.intersect(Ray{{0.3, 5, 0}, {0, -1, 0}}, 0, inf);
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 4.5, 1e-12);
  const auto end = straight.intersect(Ray{{-5, 0, 0}, {1, 0, 0}}, 0, inf);
  ASSERT_TRUE(end);
  EXPECT_NEAR(end->t, 5 + 0.2 - 0.5, 1e-12);
}

// A constant-radius straight segment: 4a′²D − D′² is a perfect square whose discriminant can
// round below 0 (this ray, from POV-Ray's portfolio/allobjects.pov, made a crack).
TEST(SphereSweep, ConstantRadiusSegmentsKeepTheirDoubleStationaryPoint) {
  const Transform t = Transform::scale(Vec3(0.3)).then(Transform::translate({1.1, 1.2, 1}));
  const SphereSweep s(Kind::linear_spline, {{{-5, -5, 0}, 0.1}, {{-5, 5, 0}, 1}, {{5, -5, 0}, 1}, {{5, 5, 0}, 0.1}}, t);
  for (int px = 134; px <= 138; ++px) {
    const Ray ray{{0, 0, -6}, {-0.5 + (px + 0.5) / 200, 0.5 - (199 - px + 0.5) / 200, 1}};
    const auto hit = s.intersect(ray, 0, inf);
    ASSERT_TRUE(hit) << px;
    // On the tube of radius 1 around the middle segment (object space).
    const Vec3 p = t.inverse_point(ray.at(hit->t));
    EXPECT_NEAR(std::sqrt((p.x + p.y) * (p.x + p.y) / 2 + p.z * p.z), 1, 1e-9) << px;
  }
}

// In CSG: a sphere cut out of the sweep leaves a hole whose wall is the sphere's.
TEST(SphereSweep, WorksInCsg) {
  std::vector<std::unique_ptr<Shape>> children;
  children.push_back(std::make_unique<SphereSweep>(Kind::linear_spline, std::vector<SphereSweep::Sphere>{{{-2, 0, 0}, 0.5}, {{2, 0, 0}, 0.5}}));
  children.push_back(std::make_unique<Sphere>(Vec3{0, 0.5, 0}, 0.3));
  const Csg d(CsgOperation::difference, std::move(children));
  const auto h = d.intersect(Ray{{0, 5, 0}, {0, -1, 0}}, 0, inf);
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 5 - 0.2, 1e-12);
  EXPECT_FALSE(d.inside({0, 0.4, 0}));
  EXPECT_TRUE(d.inside({0, 0.1, 0}));
  EXPECT_TRUE(d.inside({1, 0.4, 0}));
}

}  // namespace
}  // namespace solidray
