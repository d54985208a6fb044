#pragma once

#include "geometry/shape.hpp"

namespace solidray {

// quadric { <A,B,C>, <D,E,F>, <G,H,I>, J }: the solid where
//   f(x,y,z) = A x² + B y² + C z² + D xy + E xz + F yz + G x + H y + I z + J ≤ 0
// (POV-Ray's order of the mixed terms: xy, xz, yz), in object space, placed by
// world_from_object (the object's transforms). Equivalently f = xᵀQx with x = (x,y,z,1) and
// Q the symmetric 4×4 matrix of the ray-casting notes; the second constructor takes Q.
//
// Along a ray p + t·v, f = (vᵀQv)t² + 2(vᵀQp)t + pᵀQp; the solid's spans are where this
// quadratic is ≤ 0: between the roots, outside them, everything or nothing, decided by
// the sign of vᵀQv (quadratic_nonpositive_intervals). A quadric may be unbounded: bounds()
// are finite for an ellipsoid, finite across the axis for a cylinder whose axis is an
// object axis (x² + z² ≤ r², unbounded along y only; likewise a slab x² ≤ r²), and infinite
// otherwise (see object_bounds_). The normal is the gradient 2Qx.
class Quadric final : public TransformedShape {
 public:
  Quadric(const Vec3& abc, const Vec3& def, const Vec3& ghi, double j, const Transform& world_from_object = {},
          bool inverted = false);
  // f = xᵀQx; only the symmetric part (Q + Qᵀ)/2 matters, so any Q with that part works.
  explicit Quadric(const Matrix4& q, const Transform& world_from_object = {}, bool inverted = false);

  Bounds3 bounds() const override;
  // For a quadric without mixed terms in object space (every shapes.inc quadric: cylinders,
  // cones, hyperboloids, paraboloids along an axis), the box of its solid within the box,
  // by completing the square per axis (quadric.cpp); otherwise Shape's.
  Bounds3 solid_bounds_within(const Bounds3& box) const override;
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;

  // f at an object-space point.
  double object_value(const Vec3& p) const;

 protected:
  Vec3 object_normal(const Vec3& p, std::int32_t part) const override;
  bool object_inside(const Vec3& p) const override;
  void object_spans(const Ray& object_ray, SpanList& out) const override;

 private:
  // The intervals where f ≤ 0 along an object-space ray (see quadratic_nonpositive_intervals).
  int intervals(const Ray& r, double lo[2], double hi[2]) const;

  double q_[4][4];  // symmetric
  // f has no mixed terms (D = E = F = 0): a sum of one quadratic per axis.
  bool separable_ = false;
  // The object-space box of the solid: finite for an ellipsoid, empty for nothing, finite
  // along the axes f depends on for a cylinder or slab along object axes, else
  // Bounds3::infinite(). Computed once at construction.
  Bounds3 object_bounds_ = Bounds3::infinite();
};

}  // namespace solidray
