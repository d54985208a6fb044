#pragma once

#include <array>
#include <vector>

#include "geometry/shape.hpp"

namespace solidray {

// poly { N, <c…> [sturm] }, cubic { <20> }, quartic { <35> }, polynomial { N, xyz(i,j,k):c … }:
// the algebraic surface f(x, y, z) = Σ c_ijk x^i y^j z^k = 0 of degree N (2…kMaxOrder) in
// object space; the solid is f < 0 (POV-Ray's inside test uses f < 1e-4; solidray keeps the
// exact sign so that inside() and spans() agree), placed by world_from_object.
//
// Coefficients come in POV-Ray's order (research/povray.md §3, checked by rendering with
// POV-Ray 3.7): every monomial x^i y^j z^k with i + j + k ≤ N, i descending, then j
// descending, then k descending, the constant last. povray_term_index() maps exponents to
// that position.
//
// Intersection: the ray's origin moves to its closest approach to the object-space origin
// and its direction is normalised (as for Torus), then the polynomial is expanded along the
// ray into a univariate polynomial in s, its leading coefficients that vanish (the ray runs
// along an asymptotic direction) dropped. Degree ≤ 4 without `sturm` goes to the closed-form
// solvers (Newton-polished); degree > 4 or `sturm` to Sturm sequences on the whole line.
// Spans are the gaps between consecutive roots (and the two infinite ends) where f < 0 at a
// sample point, merged where adjacent, so double roots and tangent rays never break the
// inside bookkeeping; intersect() returns the first end of those spans.
//
// The surface is unbounded: bounds() is infinite. Scenes bound it with clipped_by or by an
// intersection with a box (bounded_by is a hint solidray ignores).
class Poly final : public TransformedShape {
 public:
  static constexpr int kMaxOrder = 12;
  static constexpr int kMaxTerms = (kMaxOrder + 1) * (kMaxOrder + 2) * (kMaxOrder + 3) / 6;

  // Number of coefficients of a poly of this order: (N+1)(N+2)(N+3)/6.
  static constexpr int term_count(int order) { return (order + 1) * (order + 2) * (order + 3) / 6; }
  // Position of x^i y^j z^k (i + j + k ≤ order) in POV-Ray's coefficient list.
  static int povray_term_index(int order, int i, int j, int k);

  // `coefficients` in POV-Ray's order, term_count(order) of them. Throws InputError for an
  // order outside 2…kMaxOrder, a wrong count or all-zero coefficients.
  Poly(int order, const std::vector<double>& coefficients, bool sturm = false, const Transform& world_from_object = {},
       bool inverted = false);

  Bounds3 bounds() const override { return Bounds3::infinite(); }
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;

  int order() const { return order_; }
  bool sturm() const { return sturm_; }
  // f at an object-space point.
  double evaluate(const Vec3& p) const;

 protected:
  Vec3 object_normal(const Vec3& p, std::int32_t part) const override;
  bool object_inside(const Vec3& p) const override;
  void object_spans(const Ray& object_ray, SpanList& out) const override;

 private:
  // A nonzero term c·x^i y^j z^k.
  struct Term {
    double c;
    int i, j, k;
  };
  // The solid spans along an object-space ray in world t (ends may be ±∞), ascending;
  // returns how many (at most kMaxOrder / 2 + 1).
  int solid_spans(const Ray& r, double enter[], double exit[]) const;

  int order_;
  bool sturm_;
  std::vector<Term> terms_;  // sorted by (i, j), so the expansion can share x^i y^j
};

}  // namespace solidray
