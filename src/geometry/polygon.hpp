#pragma once

#include <cstdint>
#include <vector>

#include "geometry/shape.hpp"

namespace solidray {

// polygon { n, <p1>, …, <pn> }: one or more closed outlines ("loops") in one plane, filled by
// the even-odd rule (a loop inside another is a hole, overlapping loops cancel), placed by
// world_from_object.
//
// Intersection is exact: the ray meets the plane n·p = n·p0 at t = n·(p0 − o) / (n·d), and the
// hit point is then tested against the outlines projected onto the two coordinate axes in
// which the plane is widest (the axis of n's largest component is dropped, so the
// projection never folds the polygon and keeps its even-odd structure). The crossing test
// counts the edges that a ray along +u from the point crosses, with each edge half-open in v
// (one end in, one end out), so a point on an edge shared by two loops or two neighbouring
// polygons is counted by exactly one side: no leaks, no double hits.
//
// Like a triangle, a polygon is an open surface, not a solid: inside() is false (true when
// inverted) and spans() empty (the whole line when inverted); see geometry/triangle.hpp for
// what that means in CSG. POV-Ray 3.7's polygon is also never inside, but it does not turn
// inside out under `inverse`, and inside an intersection or as the base of a difference
// POV-Ray keeps the part of the polygon that lies inside the other operands, which the span
// algebra (a surface has no span) does not: scene-language.md lists this.
//
// The normal is constant: the plane's, oriented by the first loop's winding (counter-clockwise
// seen from the normal's tip, as for a triangle's (b − a) × (c − a)).
class Polygon final : public TransformedShape {
 public:
  // Loops of object-space points, each closed implicitly (its last point joins its first).
  // Throws InputError when the points are not coplanar (relative tolerance 1e-9 of the
  // polygon's size). Points on one line make a degenerate polygon: never hit.
  Polygon(const std::vector<std::vector<Vec3>>& loops, const Transform& world_from_object = {}, bool inverted = false);

  Bounds3 bounds() const override;
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;

  bool degenerate() const { return degenerate_; }
  // Even-odd point-in-outline test of an object-space point of the plane.
  bool covers(const Vec3& p) const;
  // POV-Ray's outside of a polygon is the side its normal points to; `inverse` leaves it.
  Vec3 outside_normal(const Ray&, const Hit&) const override { return world_from_object().normal(normal_); }

 protected:
  Vec3 object_normal(const Vec3&, std::int32_t) const override { return normal_; }
  bool object_inside(const Vec3&) const override { return false; }
  void object_spans(const Ray&, SpanList&) const override {}

 private:
  struct Edge {
    double u0, v0, u1, v1;  // the two ends in the projection's coordinates, v0 < v1
  };
  std::vector<Edge> edges_;
  Bounds3 object_bounds_;
  Vec3 normal_;          // unit, object space
  double offset_ = 0;    // the plane is dot(normal_, p) = offset_
  int axis_u_ = 0, axis_v_ = 1;  // the coordinates kept by the projection
  bool degenerate_ = false;
};

}  // namespace solidray
