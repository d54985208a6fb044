#pragma once
// clipped_by: a shape (primitive or CSG tree) with its surface kept only where it lies
// inside every clipping shape, and no caps: the cut stays open, so a ray that passes the
// cut sees the inside of the shape's surface (POV-Ray: "throws away surface points that are
// not inside all clip objects"). A point is inside the clipped shape when it is inside the
// shape and inside every clip, so as an operand of a CSG node it is the solid S ∩ C₁ ∩ …
// whose ends on the clips' surfaces lie on no surface (SpanEnd.shape == nullptr): they
// bound the solid but are never hit.
//
// POV-Ray's `inverse` on a clipped object (and the implicit inverse of a difference's later
// operands) inverts the object but, as we read research §4, leaves its clip list alone:
// the result is ¬S ∩ C, not the complement ¬(S ∩ C) that a CSG node computes for a
// complemented operand. To reproduce that, build Clipped(S constructed inverted, clips) and
// put it in an intersection (difference {A, B clipped_by {C}} → intersection {A,
// Clipped(inverse B, C)}); the scene builder can push `inverse` down the tree that way.

#include <memory>
#include <vector>

#include "geometry/csg.hpp"

namespace solidray {

class Clipped final : public CompositeShape {
 public:
  // Takes ownership of the shape and of the clipping shapes (at least one).
  Clipped(std::unique_ptr<Shape> shape, std::vector<std::unique_ptr<Shape>> clips);

  Bounds3 bounds() const override { return bounds_; }
  Bounds3 solid_bounds() const override { return solid_bounds_; }
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;
  bool inside(const Vec3& p) const override;
  void window_spans(const Ray& ray, double t0, double t1, SpanList& out) const override;

  const Shape& shape() const { return *shape_; }
  const Csg& clip_region() const { return *clip_region_; }

 private:
  // The clip region's spans on (t0, t1): the one clip's own when there is one (its box
  // test is the Clipped's own, which Embree or the parent node has already made: the
  // Clipped's box lies inside the clip's), else the intersection's.
  void region_spans(const Ray& ray, double t0, double t1, SpanList& out) const {
    if (single_clip_.shape)
      single_clip_.spans(ray, t0, t1, out);
    else
      clip_region_->window_spans(ray, t0, t1, out);
  }

  std::unique_ptr<Shape> shape_;
  csg_detail::Operand body_;
  std::unique_ptr<Csg> clip_region_;  // the intersection of the clips
  csg_detail::Operand single_clip_;    // its only child, if it has one
  Bounds3 bounds_, solid_bounds_;
};

}  // namespace solidray
