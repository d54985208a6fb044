#pragma once

#include <vector>

#include "geometry/shape.hpp"

namespace solidray {

// POV-Ray's sphere_sweep { linear_spline | b_spline | cubic_spline N, <c1>, r1, … }: the space a
// sphere occupies while its centre c(s) and radius r(s) follow a spline through (or near) the
// given spheres. Each segment of the spline is a polynomial (degree 1 or 3) in s ∈ [0, 1] for
// the centre and, with the same weights, the radius (measured with POV-Ray 3.7's trace()):
//   linear_spline  segment i joins sphere i to sphere i + 1 (at least 2 spheres);
//   b_spline       the uniform cubic B-spline of spheres i … i + 3, which passes through none
//                  of them (at least 4; N − 3 segments);
//   cubic_spline   the uniform Catmull–Rom spline through spheres 2 … N − 1, the first and
//                  last only setting the end tangents (at least 4; N − 3 segments).
// The solid is the union of the balls B(c(s), |r(s)|) over every segment and s, i.e. where
//   g(x) = min over s of |x − c(s)|² − r(s)² ≤ 0;
// its surface is the envelope of the moving sphere plus the parts of the end spheres that
// stick out (for linear_spline: two spheres and the tangent truncated cone).
//
// Exact intersection, no marching: along a unit ray x = b + τ·u, ball s covers
// τ ∈ [a(s) − √D(s), a(s) + √D(s)] with a(s) = u·(c(s) − b) and D(s) = r(s)² − |w(s)|², w the
// part of c(s) − b across the ray. Where D ≥ 0 on a connected stretch of s the balls' chords
// overlap into one interval, whose ends are the extrema of a ∓ √D: at s = 0, 1, or where
// a′√D = ±D′/2, i.e. at a root of the polynomial 4a′²D − D′² (degree 10 for a cubic segment,
// 2 for a straight one). The roots of D (degree 6) and of that polynomial in [0, 1] come from
// Sturm sequences; because a ∓ √D is stationary at the extremum, an error δ in s moves τ only
// by O(δ²). The segments' intervals are merged into the spans of the union.
//
// The normal is x − c(s*) with s* the s minimising |x − c(s)|² − r(s)² on the hit's segment
// (the gradient of g by the envelope theorem). `tolerance` (POV-Ray's self-shadowing depth) is
// read and kept for the record; the roots here need no depth tolerance.
class SphereSweep final : public TransformedShape {
 public:
  enum class Kind { linear_spline, b_spline, cubic_spline };
  struct Sphere {
    Vec3 centre;
    double radius;
  };
  // At least 2 spheres for linear_spline, 4 for the others (std::invalid_argument otherwise).
  SphereSweep(Kind kind, const std::vector<Sphere>& spheres, const Transform& world_from_object = {},
              bool inverted = false);

  Bounds3 bounds() const override;
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;

  static int minimum_spheres(Kind kind) { return kind == Kind::linear_spline ? 2 : 4; }
  std::size_t segment_count() const { return segments_.size(); }

 protected:
  Vec3 object_normal(const Vec3& p, std::int32_t part) const override;
  bool object_inside(const Vec3& p) const override;
  void object_spans(const Ray& object_ray, SpanList& out) const override;

 private:
  // One segment in the power basis: c(s) = Σ c[j]·s^j, r(s) = Σ r[j]·s^j, j ≤ degree; a
  // bounding sphere (from the Bernstein control points, which hold the curve in their hull).
  struct Segment {
    Vec3 c[4];
    double r[4];
    int degree;
    Vec3 centre;
    double reach;  // bounding sphere radius
    Bounds3 box;
  };
  // The part of one segment's solid along the unit ray base + τ·u: up to kMaxIntervals
  // intervals in τ, written to lo/hi; returns how many.
  static constexpr int kMaxIntervals = 8;
  static int segment_intervals(const Segment& seg, const Vec3& base, const Vec3& u, double lo[], double hi[]);
  // s in [0, 1] minimising |p − c(s)|² − r(s)², and that minimum.
  static double nearest_parameter(const Segment& seg, const Vec3& p, double& q_min);
  static Vec3 centre_at(const Segment& seg, double s);
  static double radius_at(const Segment& seg, double s);

  // A bounding-volume hierarchy over the segments' boxes for long sweeps (a leaf holds
  // `count` > 0 segments from `first`; an inner node's children are the next node and `right`),
  // so a ray tests O(log n) boxes instead of every segment. Empty for short sweeps.
  struct Node {
    Bounds3 box;
    std::int32_t first = 0, count = 0, right = 0;
  };
  void build_hierarchy();
  std::int32_t build_node(std::vector<std::int32_t>& order, std::int32_t first, std::int32_t count);

  std::vector<Segment> segments_;
  std::vector<Node> nodes_;
  Bounds3 box_;
};

}  // namespace solidray
