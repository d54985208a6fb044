#pragma once

#include <vector>

#include "geometry/plane_curve.hpp"
#include "geometry/shape.hpp"

namespace solidray {

// POV-Ray's lathe: a curve in the (r, y) half-plane turned around the y axis. The curve's
// segments are cubic pieces (straight for linear_spline, uniform Catmull–Rom for
// cubic_spline — fitted to POV-Ray's trace() points —, Bézier for bezier_spline); the
// solid is what the turned curve encloses, by the even-odd rule along r (a profile from the
// axis back to the axis encloses what lies between it and the axis; one that ends off the
// axis is open there: the disc at its end bounds the solid but is no surface).
//
// Exact: on a segment, y(s) = o.y + t·d.y gives t as a cubic in s, and x(t)² + z(t)² = r(s)²
// becomes a polynomial of degree 6 in s, solved by Sturm sequences on [0, 1] (for a ray of
// constant y: the cubic y(s) = o.y, then a quadratic in t). The normal is the turned
// curve's, from its tangent at the nearest parameter.
class Lathe final : public TransformedShape {
 public:
  // Segments with u = r and v = y.
  explicit Lathe(std::vector<PlaneCurve> segments, const Transform& world_from_object = {}, bool inverted = false);

  Bounds3 bounds() const override;
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;

 protected:
  Vec3 object_normal(const Vec3& p, std::int32_t part) const override;
  bool object_inside(const Vec3& p) const override;
  void object_spans(const Ray& object_ray, SpanList& out) const override;
  bool object_uv(const Vec3& p, std::int32_t part, Vec3& uv) const override;

 private:
  void crossings(const Ray& r, std::vector<std::pair<double, std::int32_t>>& out) const;

  std::vector<PlaneCurve> segments_;
  // Each segment's box in (r, y), from its Bézier control points, which hold the piece: its
  // heights and the least and greatest radius (r_lo 0 where the radius may change sign). A
  // ray that is farther from the axis than r_hi, or nearer than r_lo, all the while it is
  // at the segment's heights cannot meet it, and its degree-6 solve is skipped — most of a
  // tall profile's segments for most rays (glasschess.pov's 39-point cubic_spline lathes).
  struct SegmentBox {
    double y_lo, y_hi, r_lo2, r_hi2;  // squared radii
  };
  std::vector<SegmentBox> boxes_;
  // The profile's two ends (r, y): where it does not end on the axis, the disc there bounds
  // the solid without being a surface (a vase's mouth), crossed with a negative part.
  std::array<std::array<double, 2>, 2> ends_;
  double r_max_ = 0, y_lo_, y_hi_;
};

}  // namespace solidray
