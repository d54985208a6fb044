#pragma once

#include <array>
#include <vector>

#include "geometry/plane_curve.hpp"
#include "geometry/shape.hpp"

namespace solidray {

// POV-Ray's prism: closed curves in the x-z plane swept along y between two heights. The
// curves are made of segments — straight (linear_spline) or cubic Bézier (bezier_spline) —
// and the region they enclose is taken by the even-odd rule (where an even number of
// sub-prisms overlap, a hole). A linear sweep keeps the curves' size (walls parallel to y);
// a conic sweep scales them by y (walls through the origin, full size at y = 1). Closed by
// the region at both heights unless `open` (then those caps bound the solid but are no
// surface).
//
// Exact: a ray meets a wall where a curve point lies on the plane that holds the ray — the
// plane parallel to y for a linear sweep, the plane through the origin for a conic one —
// a·Bx(s) + b·Bz(s) + c = 0, a cubic (or linear) equation in the segment's parameter s; t
// follows from the point. A point is inside when a ray from it across the region crosses
// the curves an odd number of times (the same cubics, solved for Bz(s) = z).
class Prism final : public TransformedShape {
 public:
  struct Point {
    double x, z;
  };
  // A segment's control points: 2 for a straight one, 4 for a Bézier.
  using Segment = std::vector<Point>;

  Prism(std::vector<Segment> segments, double height1, double height2, bool conic, bool open,
        const Transform& world_from_object = {}, bool inverted = false);

  Bounds3 bounds() const override;
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;

 protected:
  Vec3 object_normal(const Vec3& p, std::int32_t part) const override;
  bool object_inside(const Vec3& p) const override;
  void object_spans(const Ray& object_ray, SpanList& out) const override;

 private:
  // A segment as polynomials in s ∈ [0, 1]: u = x, v = z.
  using Curve = PlaneCurve;
  std::int32_t bottom_part() const { return static_cast<std::int32_t>(curves_.size()); }
  std::int32_t top_part() const { return bottom_part() + 1; }
  std::int32_t cap_part(std::int32_t part) const { return open_ ? -part - 1 : part; }
  // Whether the 2-D point lies in the region (even-odd).
  bool in_region(double x, double z) const;
  void crossings(const Ray& r, std::vector<std::pair<double, std::int32_t>>& out) const;

  // A curve's control points' box, which holds the curve (a Bézier curve lies in the hull
  // of its control points): a curve whose box a line or a level misses has no root there.
  struct CurveBox {
    double x_lo, x_hi, z_lo, z_hi;
  };

  std::vector<Curve> curves_;
  std::vector<CurveBox> boxes_;  // one per curve
  double y_lo_, y_hi_;
  bool conic_, open_;
  double lo_x_, hi_x_, lo_z_, hi_z_;  // the control points' box (at full size)
};

}  // namespace solidray
