#pragma once
// bounded_by, as POV-Ray 3.7 renders it. A bound does two things there, measured from its
// renders (docs/scene-language.md, bounded_by):
//
// - Where POV-Ray keeps the bound (CSG, text, polys: the builder decides), a ray sees the
//   object only when it meets every bounding shape. "Meets" is POV-Ray's test, made once per
//   ray, never per hit: the bound's surface lies somewhere ahead on the ray (t > 0, however
//   far), or the ray starts inside the bound.
// - On every bounded object, kept bound or not, the bound's box becomes the object's box, and
//   in a scene of two objects or more (where POV-Ray's automatic bounding is used) a ray
//   that does not meet that box ahead of its start misses the object.
//
// When the ray passes both, the shape is intersected as if it had no bound, so a hit may lie
// outside the bound: a plane bounded by a sphere shows as the sphere's outline, not as the
// disc the sphere cuts from it, and a ball bounded by a small box as the box's outline.
// Scenes use this to cut unbounded polys (objects/quartic/*.pov).
//
// An invariant this class does not keep, by design: its spans depend on where the ray
// starts, so inside() (the body's, without the bound, as POV-Ray's inside test is) need not
// agree with the parity of the spans of a ray that misses the bound.

#include <memory>
#include <optional>
#include <vector>

#include "geometry/composite_shape.hpp"

namespace solidray {

class Bounded final : public CompositeShape {
 public:
  // Takes ownership of the shape and of the bounding shapes; `box`, if any, is the box rays
  // must meet. At least one of the two tests must be given.
  Bounded(std::unique_ptr<Shape> shape, std::vector<std::unique_ptr<Shape>> bounds,
          std::optional<Bounds3> box = std::nullopt);

  // The body's boxes: every hit is a hit of the body, wherever the bound is.
  Bounds3 bounds() const override { return shape_->bounds(); }
  Bounds3 solid_bounds() const override { return shape_->solid_bounds(); }
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;
  bool inside(const Vec3& p) const override { return shape_->inside(p); }
  void window_spans(const Ray& ray, double t0, double t1, SpanList& out) const override;

  // Whether the ray passes the bound: it meets the box ahead of its start (or starts in
  // it), and every bounding shape (starts inside it or has its surface ahead).
  bool ray_meets_bounds(const Ray& ray) const;

  const Shape& shape() const { return *shape_; }

 private:
  std::unique_ptr<Shape> shape_;
  csg_detail::Operand body_;
  std::vector<std::unique_ptr<Shape>> bounds_;
  std::optional<Bounds3> box_;
};

}  // namespace solidray
