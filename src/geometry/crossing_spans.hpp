#pragma once
// Spans from a shape's surface crossings along a ray, for primitives whose crossings come
// from polynomial roots (blob, sor, prism): a root may be false (a closed-form solver's
// near-double root of a ray that only grazes the surface) or double (a tangent), so the
// inside is decided between crossings, at their midpoints, and an end is kept only where
// it changes.

#include <cstdint>
#include <optional>
#include <span>
#include <utility>

#include "geometry/shape.hpp"

namespace solidray {

// A crossing: its t and the part of the shape's surface there.
using Crossing = std::pair<double, std::int32_t>;

// Appends the spans of `shape` along `ray` that the sorted crossings bound, given
// inside(point) for points between them (before the first and after the last, outside).
template <class Inside>
void spans_from_crossings(const Shape* shape, const Ray& ray, std::span<const Crossing> t, Inside&& inside,
                          SpanList& out) {
  SpanEnd enter;
  bool in = false;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const bool next_in = i + 1 < t.size() && t[i + 1].first > t[i].first && inside(ray.at(0.5 * (t[i].first + t[i + 1].first)));
    if (next_in && !in) enter = {t[i].first, shape, t[i].second};
    if (!next_in && in) out.push_back({enter, {t[i].first, shape, t[i].second}});
    in = next_in;
  }
}

// The nearest span end in (t_min, t_max) that is a surface (part ≥ 0), as a hit of `shape`.
inline std::optional<Hit> first_surface_hit(const Shape* shape, std::span<const Span> spans, double t_min, double t_max) {
  for (const Span& s : spans)
    for (const SpanEnd* e : {&s.enter, &s.exit})
      if (e->part >= 0 && e->t > t_min && e->t < t_max) return Hit{e->t, shape, e->part};
  return std::nullopt;
}

}  // namespace solidray
