#pragma once

#include <vector>

#include "geometry/shape.hpp"

namespace solidray {

// POV-Ray's surface of revolution, sor { n, <r0, y0>, … }: around the y axis, the radius
// squared is a cubic in y on each segment between the points P1 … P(n−2) (P0 and P(n−1) only
// shape the first and last segments): on [y_i, y_(i+1)] the cubic Hermite that takes r_i²
// and r_(i+1)² with slopes 2·r_i·(r_(i+1) − r_(i−1))/(y_(i+1) − y_(i−1)) at the ends (fitted
// to POV-Ray's trace() points and normals). The solid is x² + z² < h(y) for y between y1 and
// y(n−2), closed by discs there unless `open` (then they bound it but are no surface).
//
// Exact: along a ray x² + z² − h(y) is a cubic in t on each segment's stretch of y (a
// quadratic for a ray of constant y), solved in closed form (or by Sturm sequences with
// `sturm`) with the origin moved to where the ray enters the bounding box.
class Sor final : public TransformedShape {
 public:
  struct Point {
    double r, y;
  };
  // At least 4 points, r ≥ 0, y strictly increasing from the second point to the one before
  // the last (the first and last only set the end slopes).
  Sor(std::vector<Point> points, bool open, bool sturm, const Transform& world_from_object = {}, bool inverted = false);

  Bounds3 bounds() const override;
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;

 protected:
  Vec3 object_normal(const Vec3& p, std::int32_t part) const override;
  bool object_inside(const Vec3& p) const override;
  void object_spans(const Ray& object_ray, SpanList& out) const override;
  bool object_uv(const Vec3& p, std::int32_t part, Vec3& uv) const override;

 private:
  // Segment i's h(y) = c[0]·u³ + c[1]·u² + c[2]·u + c[3] with u = y − y_lo.
  struct Segment {
    double y_lo, y_hi;
    double c[4];
  };
  // Parts: 0 … segments − 1 the sides, and the caps below and above (negated, less one, when open).
  std::int32_t bottom_part() const { return static_cast<std::int32_t>(segments_.size()); }
  std::int32_t top_part() const { return bottom_part() + 1; }
  std::int32_t cap_part(std::int32_t part) const { return open_ ? -part - 1 : part; }
  const Segment* segment_at(double y) const;
  double h(const Segment& s, double y) const;
  double dh(const Segment& s, double y) const;
  // The crossings of the object-space ray with the surface, ascending: t and part.
  void crossings(const Ray& r, std::vector<std::pair<double, std::int32_t>>& out) const;  // a Crossing each

  std::vector<Segment> segments_;
  double y_bottom_, y_top_, r_bottom_, r_top_;
  double r_max_ = 0;
  bool open_, sturm_;
};

}  // namespace solidray
