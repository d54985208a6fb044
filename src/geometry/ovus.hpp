#pragma once

#include "geometry/shape.hpp"

namespace solidray {

// POV-Ray's ovus { bottom_radius, top_radius }: an egg around the y axis. A sphere of radius
// r_b at the origin and one of radius r_t centred at (0, r_b, 0), joined by a lemon (the inner
// part of a spindle torus) tangent to both: in the (ρ, y) half-plane, ρ = √(x² + z²), the arc
// of the circle of radius R = 2·max(r_b, r_t) centred at (−d, h), on the far side of the axis,
// that touches both spheres from outside (its distance to their centres is R − r_b and
// R − r_t), between the heights of the two tangent points. R's rule was fitted to POV-Ray
// 3.7's trace() points (every sampled point of nine ovuses lies on these surfaces to 1e-7).
// When r_t ≥ 2·r_b the top sphere holds the bottom one and the ovus is that sphere alone.
//
// The solid is the union of the two balls and the lemon cut to the slab between the tangent
// heights, (ρ + d)² + (y − h)² ≤ R² (the cut faces lie inside the balls, as the lemon's
// cross-sections there are the balls'). Crossings: the spheres' quadratics, and the lemon's
// from the spindle torus's quartic (the torus of major radius d and minor R about y = h), each
// root kept where it lies on the lemon's branch in the slab and Newton-polished on the branch's
// own equation, which stays well conditioned as d → 0, where the quartic's roots pair up.
// Spans keep only the crossings where the inside of the union changes.
class Ovus final : public TransformedShape {
 public:
  // Both radii positive (std::invalid_argument otherwise).
  Ovus(double bottom_radius, double top_radius, const Transform& world_from_object = {}, bool inverted = false);

  Bounds3 bounds() const override;
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;

  // The lemon's circle in the (ρ, y) plane (centre (−d, h), radius R) and the slab it fills.
  double lemon_radius() const { return R_; }
  double lemon_offset() const { return d_; }
  double lemon_height() const { return h_; }

 protected:
  Vec3 object_normal(const Vec3& p, std::int32_t part) const override;
  bool object_inside(const Vec3& p) const override;
  void object_spans(const Ray& object_ray, SpanList& out) const override;

 private:
  enum Part : std::int32_t { bottom = 0, top = 1, lemon = 2 };
  bool in_lemon(const Vec3& p) const;

  double rb_, rt_;
  bool has_lemon_;
  double R_ = 0, d_ = 0, h_ = 0, y_lo_ = 0, y_hi_ = 0;
  double r_max_;
};

}  // namespace solidray
