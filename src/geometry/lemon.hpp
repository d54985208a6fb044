#pragma once

#include "geometry/shape.hpp"

namespace solidray {

// POV-Ray 3.7.1's lemon { <base>, base_radius, <cap>, cap_radius, inner_radius [open] }, built
// from the POV-Ray 3.7.1 documentation (Debian's POV-Ray 3.7.0 has no lemon, so nothing here
// was measured): a solid of revolution about the axis from base to cap whose side is the arc
// of radius inner_radius through the two end circles, turned about the axis — the inner part
// of a self-intersecting (spindle) torus, or a spherical segment when the arc's centre lies on
// the axis. Closed by flat discs at both ends unless `open` (then they bound the solid but are
// no surface); either end radius may be 0.
//
// In object space (a similarity: the axis is z from 0 to 1, everything scaled by 1/length) the
// arc's circle has centre (−d, h) in the (ρ, z) half-plane, ρ = √(x² + y²), on the far side of
// the axis (d ≥ 0, so the side bulges outwards), and the solid is
//   0 ≤ z ≤ 1 and (ρ + d)² + (z − h)² ≤ R².
// An inner radius too small for such a circle (its centre would cross the axis, or it cannot
// span the two end circles) is replaced by the smallest, whose centre lies on the axis:
// R² = r_base² + h² with h = (1 + r_cap² − r_base²)/2 (the documentation's √(r² + (L/2)²) for
// equal radii); used_minimal_radius() then says so, for the builder's warning.
//
// Crossings as for the ovus's lemon: the spindle torus's quartic, each root kept where it is
// the lemon branch's in the slab and Newton-polished on (ρ + d)² + (z − h)² − R²; a sphere's
// quadratic when d = 0; the end planes inside their discs.
class Lemon final : public TransformedShape {
 public:
  // Radii ≥ 0, inner radius > 0, base ≠ cap (InputError otherwise).
  Lemon(const Vec3& base, double base_radius, const Vec3& cap, double cap_radius, double inner_radius, bool open,
        const Transform& world_from_object = {}, bool inverted = false);

  Bounds3 bounds() const override;
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;

  bool used_minimal_radius() const { return minimal_; }
  // The inner radius used, in world units (before the object's own transforms).
  double inner_radius() const { return R_ * length_; }

 protected:
  Vec3 object_normal(const Vec3& p, std::int32_t part) const override;
  bool object_inside(const Vec3& p) const override;
  void object_spans(const Ray& object_ray, SpanList& out) const override;

 private:
  enum Part : std::int32_t { side = 0, base_cap = 1, top_cap = 2 };

  double length_;
  double a_, c_;  // end radii over the length
  double R_ = 0, d_ = 0, h_ = 0;
  double r_max_ = 0;
  bool open_, minimal_ = false;
};

}  // namespace solidray
