#pragma once

#include "geometry/shape.hpp"

namespace solidray {

// superellipsoid { <e, n> }: POV-Ray's superquadric ellipsoid in the cube [−1, 1]³,
//   surface (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) = 1, solid where the left side ≤ 1,
// placed by world_from_object. e shapes the cross-sections in the x-y plane, n the profile
// along z: e = n = 1 is the unit sphere, small values give a box with rounded edges, 2 a
// double pyramid, larger values pinched stars.
//
// Written as h(p) = ‖(‖(x, y)‖_a, z)‖_c with a = 2/e, c = 2/n, the left side is h^c, and h
// is homogeneous of degree 1. For e ≤ 2 and n ≤ 2 both exponents are ≥ 1, h is a norm and
// so convex: along a ray the solid is one interval, found exactly — the ray is clipped to
// the cube and Newton's method on h − 1 walks in from each end of the chord, which for a
// convex function never passes the root and proves a miss once h stops falling. Where a
// gradient is out of range (the z axis of a pointed profile), a point inside is searched
// by golden sections of the (quasi-convex) left side and the two crossings are bracketed
// and solved to the last bits (regula falsi, Illinois variant, finished by bisection).
// Larger e or n make a star that a ray may cross many times: the chord is split where it crosses the planes x = 0, y = 0, z = 0 and
// x = ±y, each piece sampled at 16 points for sign changes, each change solved as above,
// and a dip of the level between samples searched for a sliver of solid by golden
// sections — two slivers within one dip can still be missed (POV-Ray samples too).
// The normal is the gradient of the left side; where it vanishes (the cusps of a star) the
// normal of the nearest coordinate axis is used.
class Superellipsoid final : public TransformedShape {
 public:
  // e and n must be positive; values below 10⁻³ are taken as 10⁻³ (a box to within 10⁻¹⁰).
  Superellipsoid(double e, double n, const Transform& world_from_object = {}, bool inverted = false);

  Bounds3 bounds() const override;
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;

 protected:
  Vec3 object_normal(const Vec3& p, std::int32_t part) const override;
  bool object_inside(const Vec3& p) const override;
  void object_spans(const Ray& object_ray, SpanList& out) const override;

 private:
  // The left side of the surface equation minus 1 at p: < 0 inside.
  double level(const Vec3& p) const;
  // Where level(o + t·d) crosses zero in (lo, hi), given opposite signs at the ends.
  double crossing(const Ray& r, double lo, double f_lo, double hi, double f_hi) const;
  // h and its derivative along the ray at t; false where the gradient is out of range.
  bool norm_along(const Ray& r, double t, double& h, double& dh) const;
  // The two crossings of a convex one by Newton's method on the chord [t0, t1]: 0 or 2, or
  // −1 when it cannot decide.
  int newton_crossings(const Ray& r, double t0, double t1, double* t, bool entry_only) const;
  // The object-space ray's chord through the cube (grown by a hair); false if none.
  static bool chord(const Ray& r, double& t0, double& t1);
  // A point of the segment [lo, hi] of the ray inside the solid, by golden sections.
  bool inside_point(const Ray& r, double lo, double hi, double& m, double& fm) const;
  // The crossings along the object-space ray, ascending; returns how many (≤ 128).
  int crossings(const Ray& r, double* t) const;
  // The solid's spans along the object-space ray (≤ 64), ascending; returns how many.
  int solid_spans(const Ray& r, double* enter, double* exit) const;

  double a_, c_;        // 2/e and 2/n
  double c_over_a_;     // e/n
  bool convex_;         // e ≤ 2 and n ≤ 2
};

}  // namespace solidray
