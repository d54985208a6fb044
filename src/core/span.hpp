#pragma once

#include <cstdint>
#include <vector>

namespace solidray {

class Shape;

// One end of a span: where the ray crosses the surface of `shape` at parameter t.
// `part` is shape-private (which face of a box, which cap of a cylinder) so that the
// normal of the winning hit can be computed afterwards without re-intersecting.
//
// Two conventions serve CSG (geometry/csg.hpp): `flip` says the solid's outward normal here
// is the opposite of shape->normal() (the end came from a subtracted or inverted solid;
// complementing a span list toggles it), and an end with no shape (nullptr) bounds the
// solid but lies on no surface (a cut made by clipped_by: the hole stays open), so no hit;
// primitives mark such ends with a negative part instead (see on_surface() in
// core/span_algebra.hpp).
struct SpanEnd {
  double t = 0;
  const Shape* shape = nullptr;
  std::int32_t part = 0;
  bool flip = false;
};

// An interval [enter.t, exit.t] of the ray inside a solid. enter.t may be −∞ (the ray
// starts inside) and exit.t +∞ (an unbounded solid such as a plane's half-space).
struct Span {
  SpanEnd enter;
  SpanEnd exit;
};

// Ordered, disjoint spans along one ray. Kept as a std::vector whose capacity is reused
// between rays (per-thread scratch), so the per-ray path does not allocate once warm.
using SpanList = std::vector<Span>;

}  // namespace solidray
