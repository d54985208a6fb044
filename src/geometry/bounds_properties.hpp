#pragma once
// The property every bounds() must have, for shapes whose box may be finite along some axes
// only: the box holds all of the solid and all of its surface. Embree culls a shape by its
// box and a CSG node culls its children by theirs, so a box that cuts off a sliver of solid
// or surface makes that sliver vanish (or, for a cutter, stop cutting).

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "geometry/shape.hpp"

namespace solidray::testing {

// Whether p lies in b grown by `slack` on every finite side.
inline bool in_box(const Bounds3& b, const Vec3& p, double slack) {
  for (int i = 0; i < 3; ++i)
    if (!(p[i] >= b.lo[i] - slack && p[i] <= b.hi[i] + slack)) return false;
  return true;
}

// Random points of `sample` that are inside the solid lie in shape.bounds(); so do the
// surface points of random rays through `sample` (every finite span end and every nearest
// hit). `slack` allows for the rounding of a hit point computed from t. Returns the number
// of inside points seen, so that a test can require the sample to have met the solid.
inline int check_bounds_hold_the_solid(const Shape& shape, const Bounds3& sample, unsigned seed, int points = 20000,
                                       double slack = 1e-9) {
  const Bounds3 box = shape.bounds();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  auto random_in = [&] {
    return Vec3(sample.lo.x + u(rng) * (sample.hi.x - sample.lo.x), sample.lo.y + u(rng) * (sample.hi.y - sample.lo.y),
                sample.lo.z + u(rng) * (sample.hi.z - sample.lo.z));
  };
  int inside = 0, failures = 0;
  SpanList spans;
  for (int i = 0; i < points && failures < 10; ++i) {
    const Vec3 p = random_in();
    if (shape.inside(p)) {
      ++inside;
      if (!in_box(box, p, 0)) {
        ADD_FAILURE() << "inside point " << p.x << " " << p.y << " " << p.z << " is outside the bounds";
        ++failures;
      }
    }
    // A ray through p towards another random point of the sample.
    const Vec3 q = random_in();
    if (length_squared(q - p) == 0) continue;
    const Ray ray{p, q - p};
    spans.clear();
    shape.spans(ray, spans);
    for (const Span& s : spans)
      for (const SpanEnd* e : {&s.enter, &s.exit}) {
        if (!std::isfinite(e->t) || !e->shape || e->part < 0) continue;  // not a surface point
        const Vec3 at = ray.at(e->t);
        if (!in_box(box, at, slack * (1 + max_component(abs(at))))) {
          ADD_FAILURE() << "surface point " << at.x << " " << at.y << " " << at.z << " is outside the bounds";
          ++failures;
        }
      }
    if (const auto hit = shape.intersect(ray, -1e30, 1e30)) {
      const Vec3 at = ray.at(hit->t);
      if (!in_box(box, at, slack * (1 + max_component(abs(at))))) {
        ADD_FAILURE() << "hit " << at.x << " " << at.y << " " << at.z << " is outside the bounds";
        ++failures;
      }
    }
  }
  return inside;
}

// A tight box: it holds every point of `surface` (samples of the shape's surface, a dense
// grid of its parameters) and each of its six sides comes within `tolerance` of one of them.
inline void expect_tight_box(const Bounds3& box, const std::vector<Vec3>& surface, double tolerance) {
  Bounds3 reached;
  for (const Vec3& p : surface) {
    EXPECT_TRUE(in_box(box, p, 1e-12 * (1 + max_component(abs(p))))) << p.x << " " << p.y << " " << p.z;
    reached.grow(p);
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(box.lo[i], reached.lo[i], tolerance) << "axis " << i;
    EXPECT_NEAR(box.hi[i], reached.hi[i], tolerance) << "axis " << i;
  }
}

// Samples f(u, v) on an n×n grid of [0, 1]², edges included.
template <class F>
std::vector<Vec3> parametric_samples(F&& f, int n = 400) {
  std::vector<Vec3> out;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) out.push_back(f(double(i) / n, double(j) / n));
  return out;
}

}  // namespace solidray::testing
