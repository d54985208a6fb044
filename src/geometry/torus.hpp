#pragma once

#include "geometry/shape.hpp"

namespace solidray {

// torus { major, minor [sturm] }: POV-Ray's torus, in object space centred at the origin,
// lying in the x-z plane around the y axis:
//   surface (x² + y² + z² + R² − r²)² − 4R²(x² + z²) = 0,
//   solid   (√(x² + z²) − R)² + y² ≤ r²,
// placed by world_from_object (the object's transforms).
//
// The ray is rewritten before the quartic is formed: its origin moves to its closest
// approach to the centre and its direction is normalised, so the quartic's coefficients
// and roots are O(R + r) whatever the ray's start and length; rays that miss the bounding
// sphere (radius R + r) or the slab |y| ≤ r cost no quartic. The roots come from
// solve_quartic (closed form, Newton-polished) or, with `sturm`, from Sturm sequences over
// the part of the ray inside the bounds. Spans are the gaps between consecutive roots
// whose midpoint is inside the solid, so a double root, a pair lost to rounding or a
// hidden inner surface (R < r) never breaks the inside/outside bookkeeping. intersect()
// needs only the first crossing past t_min: for R > r (the quartic is negative exactly
// inside the tube, so crossings are its sign changes) and without `sturm` it takes
// first_quartic_root over the chord's part in (t_min, t_max), a few Newton steps instead
// of all four roots; otherwise, and where that search is undecided, the first span end.
class Torus final : public TransformedShape {
 public:
  Torus(double major_radius, double minor_radius, bool sturm = false, const Transform& world_from_object = {},
        bool inverted = false);

  Bounds3 bounds() const override;
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;

  double major_radius() const { return major_; }
  double minor_radius() const { return minor_; }
  bool sturm() const { return sturm_; }

 protected:
  Vec3 object_normal(const Vec3& p, std::int32_t part) const override;
  bool object_inside(const Vec3& p) const override;
  void object_spans(const Ray& object_ray, SpanList& out) const override;
  bool object_uv(const Vec3& p, std::int32_t part, Vec3& uv) const override;

 private:
  // An object-space ray in the quartic's frame: s = t·|d| − s0 measures unit length from
  // the ray's closest approach p to the centre along the unit direction u; [s_lo, s_hi] is
  // the part inside the bounding sphere and the slab; c the monic quartic in s.
  struct Chord {
    Vec3 p, u;
    double s0, len, inv_len, s_lo, s_hi;
    double c[5];
  };
  // False when the ray cannot meet the solid (outside the bounds, or through the hole).
  bool chord(const Ray& r, Chord& out) const;
  // The solid spans (at most two) along the chord, ascending, in the ray's t; returns how many.
  int solid_spans(const Chord& ch, double enter[2], double exit[2]) const;

  double major_, minor_;
  bool sturm_;
};

}  // namespace solidray
