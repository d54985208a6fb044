#pragma once

namespace solidray {

// POV-Ray 3.7 ignores whatever a shadow ray meets within 1e-3 scene units of either of its
// ends, the shaded point and the light. Measured with its renders: an opaque plane 0.00099
// from a point light, or from the lit floor, casts no shadow and one 0.00101 away does — the
// same with the light 10 or 1000 units away (an absolute distance, not a share of the ray),
// for planes, boxes, triangles and spheres, for filtering blockers, and for point, area and
// parallel lights; on an oblique ray the distance counts along the ray (the plane starts to
// shadow at 0.000707 = 0.001/√2 from a floor lit at 45°). So a light placed in a ceiling's
// plane (radiosity/cornell.pov) lights the room, and a ball resting on a floor throws no
// shadow within a millimetre of the contact.
inline constexpr double shadow_tolerance = 1e-3;

// The part of a shadow ray Ray{from, to − from} (the light at t = 1) where a crossing blocks
// or filters the light: t in (t_min, t_max), `length` = |to − from|. Empty when the ends lie
// within 2·shadow_tolerance of each other (also for a zero or NaN length): nothing blocks.
struct ShadowInterval {
  double t_min, t_max;
  bool empty() const { return !(t_min < t_max); }
};

inline ShadowInterval shadow_interval(double length) {
  const double margin = shadow_tolerance / length;
  return {margin, 1.0 - margin};
}

}  // namespace solidray
