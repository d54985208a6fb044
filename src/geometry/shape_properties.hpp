#pragma once
// The seeded property tests every primitive passes (DESIGN.md "Quality bars"). A test
// gives the shape, its implicit function f (f < 0 inside, in world space) and a box to
// aim random rays at; the checks are the same for every primitive.

#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "geometry/shape.hpp"

namespace solidray::testing {

using ImplicitFunction = std::function<double(const Vec3&)>;

inline Vec3 finite_difference_gradient(const ImplicitFunction& f, const Vec3& p, double h) {
  return {(f(p + Vec3(h, 0, 0)) - f(p - Vec3(h, 0, 0))) / (2 * h), (f(p + Vec3(0, h, 0)) - f(p - Vec3(0, h, 0))) / (2 * h),
          (f(p + Vec3(0, 0, h)) - f(p - Vec3(0, 0, h))) / (2 * h)};
}

struct PropertyOptions {
  Bounds3 aim;                // rays are aimed at random points of this box
  double start_distance = 10; // and start this far from its centre, in random directions
  int rays = 20000;
  double surface_tolerance = 1e-9;  // |f(hit)| relative to the gradient's length
  unsigned seed = 1;
};

inline Vec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  return normalize(Vec3(n(rng), n(rng), n(rng)));
}

// Checks on many seeded random rays: hits lie on the surface; a ray re-shot from just past
// a hit does not find the same root; the normal matches the finite-difference gradient;
// inside() agrees with the spans; the nearest hit is the first span boundary past t_min.
inline void check_shape_properties(const Shape& shape, const ImplicitFunction& f, const PropertyOptions& o) {
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> u(0, 1);
  auto random_in = [&](const Bounds3& b) {
    return Vec3(b.lo.x + u(rng) * (b.hi.x - b.lo.x), b.lo.y + u(rng) * (b.hi.y - b.lo.y), b.lo.z + u(rng) * (b.hi.z - b.lo.z));
  };
  int hits = 0, misses = 0, failures = 0;
  SpanList spans;
  for (int i = 0; i < o.rays && failures < 10; ++i) {
    const Vec3 target = random_in(o.aim);
    // Half the rays start far outside; half start inside the aim box (often inside the solid).
    const Vec3 origin = (i % 2 == 0) ? o.aim.centre() + o.start_distance * random_unit(rng) : random_in(o.aim);
    Vec3 dir = target - origin;
    if (length_squared(dir) < 1e-12) dir = random_unit(rng);
    // Unnormalised directions on purpose: t must not depend on the direction's length.
    const Ray ray{origin, dir * (0.25 + 2 * u(rng))};
    const double scale = length(ray.direction);

    spans.clear();
    shape.spans(ray, spans);
    for (std::size_t k = 0; k + 1 < spans.size(); ++k)
      if (!(spans[k].exit.t <= spans[k + 1].enter.t)) {
        ADD_FAILURE() << "spans out of order on ray " << i;
        ++failures;
      }
    // inside() agrees with the spans at points between the span ends.
    for (int k = 0; k < 8; ++k) {
      const double t = u(rng) * 3 * o.start_distance / scale;
      bool in_span = false, near_end = false;
      for (const Span& s : spans) {
        if (t > s.enter.t && t < s.exit.t) in_span = true;
        if (std::abs(t - s.enter.t) * scale < 1e-7 || std::abs(t - s.exit.t) * scale < 1e-7) near_end = true;
      }
      if (!near_end && shape.inside(ray.at(t)) != in_span) {
        ADD_FAILURE() << "inside() disagrees with spans() at t=" << t << " on ray " << i;
        ++failures;
      }
    }

    const auto hit = shape.intersect(ray, 0.0, std::numeric_limits<double>::infinity());
    // The nearest hit is the first finite span end past the origin.
    double first = std::numeric_limits<double>::infinity();
    for (const Span& s : spans)
      for (double t : {s.enter.t, s.exit.t})
        if (t > 0 && std::isfinite(t) && t < first) first = t;
    if (!hit) {
      ++misses;
      if (std::isfinite(first) && first * scale > 1e-9) {
        ADD_FAILURE() << "intersect() missed a span boundary at t=" << first << " on ray " << i;
        ++failures;
      }
      continue;
    }
    ++hits;
    if (std::abs(hit->t - first) > 1e-9 * (1 + first)) {
      ADD_FAILURE() << "intersect() t=" << hit->t << " but the first span boundary is at " << first;
      ++failures;
    }
    const Vec3 p = ray.at(hit->t);
    const double feature = std::max(1.0, max_component(abs(p)));
    const Vec3 gradient = finite_difference_gradient(f, p, 1e-6 * feature);
    if (std::abs(f(p)) > o.surface_tolerance * length(gradient) * feature) {
      ADD_FAILURE() << "hit not on the surface: f=" << f(p) << " on ray " << i;
      ++failures;
    }
    const Vec3 n = shape.normal(ray, *hit);
    if (length_squared(gradient) > 0 && dot(n, normalize(gradient)) < 1 - 1e-6) {
      ADD_FAILURE() << "normal (" << n.x << "," << n.y << "," << n.z << ") differs from the gradient on ray " << i;
      ++failures;
    }
    // Re-shooting from just past the hit must not find the same root again.
    const double past = hit->t + 1e-7 * feature / scale;
    if (const auto again = shape.intersect(ray, past, std::numeric_limits<double>::infinity())) {
      if (std::abs(again->t - hit->t) * scale < 1e-8 * feature) {
        ADD_FAILURE() << "re-shot ray found the same root again on ray " << i;
        ++failures;
      }
    }
  }
  EXPECT_GT(hits, o.rays / 20) << "too few rays hit: the test would prove little";
  EXPECT_GT(misses + hits, 0);
}

}  // namespace solidray::testing
