#include "geometry/polygon.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"

namespace solidray {

namespace {

double component(const Vec3& p, int axis) { return axis == 0 ? p.x : axis == 1 ? p.y : p.z; }

}  // namespace

Polygon::Polygon(const std::vector<std::vector<Vec3>>& loops, const Transform& world_from_object, bool inverted)
    : TransformedShape(world_from_object, inverted) {
  std::vector<Vec3> all;
  for (const auto& loop : loops)
    for (const Vec3& p : loop) {
      all.push_back(p);
      object_bounds_.grow(p);
    }
  degenerate_ = true;
  if (all.size() < 3) return;
  // A well-conditioned plane: p0, the point farthest from it (p1), and the point farthest
  // from the line p0 p1. Their cross product is the largest any triple through p0 and p1
  // gives, so a polygon whose first corners are nearly collinear still gets an exact normal.
  const Vec3 p0 = all[0];
  Vec3 p1 = p0;
  for (const Vec3& p : all)
    if (length_squared(p - p0) > length_squared(p1 - p0)) p1 = p;
  Vec3 n(0, 0, 0);
  for (const Vec3& p : all) {
    const Vec3 c = cross(p1 - p0, p - p0);
    if (length_squared(c) > length_squared(n)) n = c;
  }
  const double size2 = length_squared(p1 - p0);
  // Collinear (relative to the polygon's size): no area, never hit (POV-Ray draws nothing).
  if (!(length_squared(n) > 1e-24 * size2 * size2)) return;
  n = normalize(n);
  // Orient n by the first loop's winding (Newell's area vector), when that loop has area.
  Vec3 newell(0, 0, 0);
  const auto& first = loops.front();
  for (std::size_t i = 0; i < first.size(); ++i) newell += cross(first[i], first[(i + 1) % first.size()]);
  if (dot(newell, n) < 0) n = -n;
  normal_ = n;
  offset_ = dot(n, p0);
  const double tolerance = 1e-9 * std::sqrt(size2);
  for (std::size_t i = 0; i < all.size(); ++i) {
    const double off = dot(n, all[i]) - offset_;
    if (std::abs(off) > tolerance)
      throw InputError(fmt::format("the polygon's points are not coplanar: point {} lies {:.3g} off the plane of the others "
                                   "(POV-Ray draws nothing for such a polygon)",
                                   i + 1, std::abs(off)));
  }
  // Keep the two axes in which the plane is widest: drop n's largest component.
  const double ax = std::abs(n.x), ay = std::abs(n.y), az = std::abs(n.z);
  const int drop = ax >= ay && ax >= az ? 0 : ay >= az ? 1 : 2;
  axis_u_ = drop == 0 ? 1 : 0;
  axis_v_ = drop == 2 ? 1 : 2;
  for (const auto& loop : loops)
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Vec3& a = loop[i];
      const Vec3& b = loop[(i + 1) % loop.size()];
      Edge e{component(a, axis_u_), component(a, axis_v_), component(b, axis_u_), component(b, axis_v_)};
      if (e.v0 == e.v1) continue;  // an edge along u never changes the parity
      // Lower end first: the same edge in two polygons then gives the same rounded crossing,
      // so a point on it is inside exactly one of them.
      if (e.v0 > e.v1) e = {e.u1, e.v1, e.u0, e.v0};
      edges_.push_back(e);
    }
  degenerate_ = edges_.empty();
}

Bounds3 Polygon::bounds() const { return world_from_object().bounds(object_bounds_); }

bool Polygon::covers(const Vec3& p) const {
  const double u = component(p, axis_u_), v = component(p, axis_v_);
  bool in = false;
  for (const Edge& e : edges_) {
    // Half-open in v (v0 < v1): the edge counts when v0 ≤ v < v1.
    if (!(v >= e.v0 && v < e.v1)) continue;
    // Where the edge crosses the line through the point along u; the crossing is on the +u side.
    const double cu = e.u0 + (v - e.v0) * (e.u1 - e.u0) / (e.v1 - e.v0);
    if (u < cu) in = !in;
  }
  return in;
}

std::optional<Hit> Polygon::intersect(const Ray& ray, double t_min, double t_max) const {
  if (degenerate_) return std::nullopt;
  const Ray r = object_ray(ray);
  const double rate = dot(normal_, r.direction);
  // Parallel to the plane (or in it): a plane seen edge-on is not a surface crossing.
  if (!(std::abs(rate) > 1e-14 * length(r.direction))) return std::nullopt;
  const double t = (offset_ - dot(normal_, r.origin)) / rate;
  if (!(t > t_min && t < t_max)) return std::nullopt;
  if (!covers(r.at(t))) return std::nullopt;
  return Hit{t, this, 0};
}

}  // namespace solidray
