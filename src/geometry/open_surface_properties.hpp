#pragma once
// Property tests for shapes whose surface is only part of the boundary of their inside:
// a disc (inside = the half-space behind it) and open cylinders and cones (inside = the
// solid, surface = the tube). Their span ends on boundaries without a surface carry a
// negative part, so the shared check's "nearest hit = first span boundary" does not apply
// as written; here it becomes "nearest hit = first span boundary with part ≥ 0". All the
// other checks of testing::check_shape_properties are the same. `f` is the implicit
// function of the surface (for the hit-on-surface and normal checks).

#include "geometry/shape_properties.hpp"

namespace solidray::testing {

inline void check_open_surface_properties(const Shape& shape, const ImplicitFunction& f, const PropertyOptions& o) {
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> u(0, 1);
  auto random_in = [&](const Bounds3& b) {
    return Vec3(b.lo.x + u(rng) * (b.hi.x - b.lo.x), b.lo.y + u(rng) * (b.hi.y - b.lo.y),
                b.lo.z + u(rng) * (b.hi.z - b.lo.z));
  };
  constexpr double inf = std::numeric_limits<double>::infinity();
  int hits = 0, failures = 0;
  SpanList spans;
  for (int i = 0; i < o.rays && failures < 10; ++i) {
    const Vec3 target = random_in(o.aim);
    const Vec3 origin = (i % 2 == 0) ? o.aim.centre() + o.start_distance * random_unit(rng) : random_in(o.aim);
    Vec3 dir = target - origin;
    if (length_squared(dir) < 1e-12) dir = random_unit(rng);
    const Ray ray{origin, dir * (0.25 + 2 * u(rng))};
    const double scale = length(ray.direction);

    spans.clear();
    shape.spans(ray, spans);
    for (std::size_t k = 0; k + 1 < spans.size(); ++k)
      if (!(spans[k].exit.t <= spans[k + 1].enter.t)) {
        ADD_FAILURE() << "spans out of order on ray " << i;
        ++failures;
      }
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

    const auto hit = shape.intersect(ray, 0.0, inf);
    double first = inf;
    for (const Span& s : spans)
      for (const SpanEnd& e : {s.enter, s.exit})
        if (e.part >= 0 && e.t > 0 && std::isfinite(e.t) && e.t < first) first = e.t;
    if (!hit) {
      if (std::isfinite(first) && first * scale > 1e-9) {
        ADD_FAILURE() << "intersect() missed a surface span end at t=" << first << " on ray " << i;
        ++failures;
      }
      continue;
    }
    ++hits;
    if (std::abs(hit->t - first) > 1e-9 * (1 + first)) {
      ADD_FAILURE() << "intersect() t=" << hit->t << " but the first surface span end is at " << first;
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
    const double past = hit->t + 1e-7 * feature / scale;
    if (const auto again = shape.intersect(ray, past, inf)) {
      if (std::abs(again->t - hit->t) * scale < 1e-8 * feature) {
        ADD_FAILURE() << "re-shot ray found the same root again on ray " << i;
        ++failures;
      }
    }
  }
  EXPECT_GT(hits, o.rays / 20) << "too few rays hit: the test would prove little";
}

}  // namespace solidray::testing
