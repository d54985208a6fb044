#pragma once
// Constructive solid geometry: union, merge, intersection and difference of solids, nested
// to any depth, with POV-Ray's `inverse`. A node combines its children's span lists with
// the span algebra (core/span_algebra.hpp); the hit is the first span end past the ray's
// start, and each end remembers the primitive surface it lies on. The semantics are POV-Ray
// 3.7's (research/povray.md §4):
//
//   union         keeps every surface of every child, also those inside another child (they
//                 show through transparent materials), so its nearest hit is the nearest hit
//                 of any child. Its spans (as an operand of another node) are the merged
//                 solid. Inside = OR.
//   merge         the same solid without the inner surfaces. Inside = OR.
//   intersection  surfaces inside all other children. Inside = AND.
//   difference    {A, B, C, …} = A ∩ ¬B ∩ ¬C …: computed as A − (B ∪ C ∪ …). The walls of
//                 a hole lie on B, C, …; their hits carry `flip`, so the normal points out of
//                 the remaining solid.
//   inverted      the complement (De Morgan: an inverted union is the intersection of the
//                 inverted children, so it has no inner surfaces either).
//
// Known deviation: a union nested as an operand of another node contributes its merged
// solid, so its inner surfaces that POV-Ray keeps inside the other operands (visible only
// through transparency) are not kept. For a Clipped operand in a complemented position see
// clipped.hpp.
//
// Speed: the children of a union, a merge and the subtracted children of a difference sit in
// a small BVH over their bounding boxes (operand_bvh.hpp), so a ray only evaluates the
// children whose boxes its query window crosses (a golf ball with 10,000 dimples tests a
// handful per ray), and
// nested composite nodes are queried on that window only. The nearest-hit query of a
// difference stops at the first span of A that survives. Per-ray scratch span lists are
// per-thread and reused: no heap allocation per ray once warm.

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "geometry/composite_shape.hpp"
#include "geometry/operand_bvh.hpp"

namespace solidray {

namespace csg_detail {

// The slab test with a precomputed reciprocal direction: narrows [t0, t1] to the box.
inline bool clip_to_box(const Bounds3& b, const Vec3& origin, const Vec3& inv_direction, double& t0, double& t1) {
  for (int i = 0; i < 3; ++i) {
    double near = (b.lo[i] - origin[i]) * inv_direction[i];
    double far = (b.hi[i] - origin[i]) * inv_direction[i];
    if (near > far) std::swap(near, far);
    // NaN (0·∞ for a ray lying in a slab's plane) must not shrink the interval.
    if (near > t0) t0 = near;
    if (far < t1) t1 = far;
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace csg_detail

enum class CsgOperation { union_, merge, intersection, difference };

class Csg final : public CompositeShape {
 public:
  // Takes ownership of the children (at least one). For a difference, children[0] is the
  // solid the others are cut from. `inverted` is POV-Ray's `inverse` on the node.
  Csg(CsgOperation operation, std::vector<std::unique_ptr<Shape>> children, bool inverted = false);

  Bounds3 bounds() const override { return bounds_; }
  Bounds3 solid_bounds() const override { return solid_bounds_; }
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;
  bool inside(const Vec3& p) const override;
  void window_spans(const Ray& ray, double t0, double t1, SpanList& out) const override;

  CsgOperation operation() const { return operation_; }
  bool inverted() const { return inverted_; }
  const std::vector<std::unique_ptr<Shape>>& children() const { return children_; }

 private:
  // The operator's spans before inversion, correct on (t0, t1).
  void operator_spans(const Ray& ray, const Vec3& inv_direction, double t0, double t1, SpanList& out) const;
  std::optional<Hit> nearest_child_hit(const Ray& ray, double t_min, double t_max) const;
  std::optional<Hit> nearest_difference_hit(const Ray& ray, double t_min, double t_max) const;

  CsgOperation operation_;
  bool inverted_;
  std::vector<std::unique_ptr<Shape>> children_;
  Bounds3 bounds_;
  Bounds3 solid_bounds_;  // bounds_, grown where a child's spans reach beyond its bounds
  // union, merge: all children; difference: children 1…n-1 (the cutters).
  csg_detail::OperandBvh bvh_;
  // difference: children[0]; intersection: every child with its box, bounded ones first.
  csg_detail::Operand base_;
  std::vector<std::pair<Bounds3, csg_detail::Operand>> factors_;
};

// The Hit for a span end that lies on a surface.
inline Hit hit_at(const SpanEnd& e) { return Hit{e.t, e.shape, e.part, e.flip}; }

inline Vec3 reciprocal(const Vec3& d) { return {1.0 / d.x, 1.0 / d.y, 1.0 / d.z}; }

}  // namespace solidray
