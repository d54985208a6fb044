#include "geometry/sor.hpp"
#include "geometry/surface_uv.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "core/error.hpp"
#include "core/polynomial_roots.hpp"
#include "core/roots.hpp"
#include "geometry/crossing_spans.hpp"

namespace solidray {

Sor::Sor(std::vector<Point> points, bool open, bool sturm, const Transform& world_from_object, bool inverted)
    : TransformedShape(world_from_object, inverted), open_(open), sturm_(sturm) {
  const std::size_t n = points.size();
  if (n < 4) throw InputError("a sor needs at least 4 points");
  // POV-Ray's rule: the points the curve passes through rise; the first and last, which
  // only set the end slopes, may lie anywhere.
  for (std::size_t i = 0; i < n; ++i) {
    if (!(points[i].r >= 0)) throw InputError("the radii of a sor's points must not be negative");
    if (i >= 2 && i + 1 < n && !(points[i].y > points[i - 1].y))
      throw InputError("the heights of a sor's points must increase");
  }
  // A slope by central differences; 0 where the neighbours are level (a first or last point
  // at the height of the point after or before the next).
  auto slope = [](double dr, double dy) { return dy != 0 ? dr / dy : 0.0; };
  for (std::size_t i = 1; i + 2 < n; ++i) {
    const Point &prev = points[i - 1], &a = points[i], &b = points[i + 1], &next = points[i + 2];
    // Hermite data in (y, r²): the values, and slopes 2r·dr/dy with dr/dy by central differences.
    const double h0 = a.r * a.r, h1 = b.r * b.r;
    const double m0 = 2 * a.r * slope(b.r - prev.r, b.y - prev.y);
    const double m1 = 2 * b.r * slope(next.r - a.r, next.y - a.y);
    const double d = b.y - a.y, chord = (h1 - h0) / d;
    Segment s;
    s.y_lo = a.y;
    s.y_hi = b.y;
    s.c[0] = (m0 + m1 - 2 * chord) / (d * d);
    s.c[1] = (3 * chord - 2 * m0 - m1) / d;
    s.c[2] = m0;
    s.c[3] = h0;
    // The largest h on the segment: at an end, or where h' = 3c0·u² + 2c1·u + c2 vanishes.
    double top = std::max(h0, h1), roots[2];
    const int k = solve_quadratic(3 * s.c[0], 2 * s.c[1], s.c[2], roots);
    for (int j = 0; j < k; ++j)
      if (roots[j] > 0 && roots[j] < d) top = std::max(top, h(s, s.y_lo + roots[j]));
    r_max_ = std::max(r_max_, std::sqrt(std::max(0.0, top)));
    segments_.push_back(s);
  }
  y_bottom_ = points[1].y;
  y_top_ = points[n - 2].y;
  r_bottom_ = points[1].r;
  r_top_ = points[n - 2].r;
}

double Sor::h(const Segment& s, double y) const {
  const double u = y - s.y_lo;
  return ((s.c[0] * u + s.c[1]) * u + s.c[2]) * u + s.c[3];
}

double Sor::dh(const Segment& s, double y) const {
  const double u = y - s.y_lo;
  return (3 * s.c[0] * u + 2 * s.c[1]) * u + s.c[2];
}

const Sor::Segment* Sor::segment_at(double y) const {
  if (!(y >= y_bottom_ && y <= y_top_)) return nullptr;
  const auto it = std::upper_bound(segments_.begin(), segments_.end(), y,
                                   [](double v, const Segment& s) { return v < s.y_hi; });
  return it == segments_.end() ? &segments_.back() : &*it;
}

Bounds3 Sor::bounds() const {
  if (inverted()) return Bounds3::infinite();
  return world_from_object().bounds(Bounds3{{-r_max_, y_bottom_, -r_max_}, {r_max_, y_top_, r_max_}});
}

void Sor::crossings(const Ray& ray, std::vector<std::pair<double, std::int32_t>>& out) const {
  const double speed = length(ray.direction);
  if (!(speed > 0)) return;
  const Vec3 d = ray.direction / speed;
  // The bounding cylinder's box: a miss there is a miss; the polynomials are written with
  // the origin moved to where the ray enters it, so their roots are O(1).
  double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
  const double lo[3] = {-r_max_, y_bottom_, -r_max_}, hi[3] = {r_max_, y_top_, r_max_};
  for (int a = 0; a < 3; ++a) {
    const double o = ray.origin[a], v = d[a];
    if (v == 0) {
      if (o < lo[a] || o > hi[a]) return;
      continue;
    }
    double ta = (lo[a] - o) / v, tb = (hi[a] - o) / v;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (!(t0 <= t1)) return;
  const Vec3 o = ray.origin + t0 * d;  // τ = speed·t − t0 from here on
  auto emit = [&](double tau, std::int32_t part) { out.emplace_back((t0 + tau) / speed, part); };
  const double A = d.x * d.x + d.z * d.z, B = 2 * (o.x * d.x + o.z * d.z), C = o.x * o.x + o.z * o.z;
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const Segment& s = segments_[i];
    const double u0 = o.y - s.y_lo, dy = d.y, span = s.y_hi - s.y_lo;
    if (dy == 0 && !(u0 >= 0 && u0 <= span)) continue;
    // x² + z² − h(u0 + τ·dy), a cubic in τ.
    const double c3 = s.c[0], c2 = s.c[1], c1 = s.c[2], c0 = s.c[3];
    const double poly[4] = {-c3 * dy * dy * dy, A - (3 * c3 * u0 + c2) * dy * dy,
                            B - (3 * c3 * u0 * u0 + 2 * c2 * u0 + c1) * dy,
                            C - (((c3 * u0 + c2) * u0 + c1) * u0 + c0)};
    double roots[kMaxSturmDegree];
    int n;
    if (sturm_) {
      int first = 0;
      while (first < 3 && poly[first] == 0) ++first;
      n = first < 3 ? solve_polynomial_sturm(poly + first, 3 - first, -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), roots) : 0;
    } else {
      n = solve_cubic(poly, roots);
    }
    const bool last = i + 1 == segments_.size();
    for (int k = 0; k < n; ++k) {
      const double u = u0 + roots[k] * dy;
      if (u >= 0 && (u < span || (last && u <= span))) emit(roots[k], static_cast<std::int32_t>(i));
    }
  }
  if (d.y != 0) {
    for (const auto& [y, r, part] : {std::tuple{y_bottom_, r_bottom_, bottom_part()}, std::tuple{y_top_, r_top_, top_part()}}) {
      const double tau = (y - o.y) / d.y;
      const double x = o.x + tau * d.x, z = o.z + tau * d.z;
      if (x * x + z * z < r * r) emit(tau, cap_part(part));
    }
  }
  std::sort(out.begin(), out.end());
}

void Sor::object_spans(const Ray& r, SpanList& out) const {
  thread_local std::vector<Crossing> t;
  t.clear();
  crossings(r, t);
  spans_from_crossings(this, r, t, [&](const Vec3& p) { return object_inside(p); }, out);
}

std::optional<Hit> Sor::intersect(const Ray& ray, double t_min, double t_max) const {
  // Through the spans: a crossing counts only where the inside changes, which drops the
  // false roots the closed-form cubic can give for a nearly level ray.
  thread_local SpanList spans;
  spans.clear();
  object_spans(object_ray(ray), spans);
  return first_surface_hit(this, spans, t_min, t_max);
}

Vec3 Sor::object_normal(const Vec3& p, std::int32_t part) const {
  if (part < 0) part = -part - 1;
  if (part == bottom_part()) return {0, -1, 0};
  if (part == top_part()) return {0, 1, 0};
  // The gradient of x² + z² − h(y).
  const Segment& s = segments_[static_cast<std::size_t>(part)];
  return {2 * p.x, -dh(s, std::clamp(p.y, s.y_lo, s.y_hi)), 2 * p.z};
}

bool Sor::object_inside(const Vec3& p) const {
  const Segment* s = segment_at(p.y);
  return s && p.x * p.x + p.z * p.z < h(*s, p.y);
}

}  // namespace solidray

namespace solidray {

// u around y as for a sphere. On the side, v = (segment + (y − y_lo)/(y_hi − y_lo))/segments;
// on the caps POV-Ray's disc mapping: r/r_bottom on the bottom cap, 1 − r/r_top on the top
// (measured with POV-Ray 3.7).
bool Sor::object_uv(const Vec3& p, std::int32_t part, Vec3& uv) const {
  if (part < 0) part = -part - 1;
  const double r = std::sqrt(p.x * p.x + p.z * p.z);
  double v;
  if (part == bottom_part()) {
    v = r_bottom_ > 0 ? r / r_bottom_ : 0;
  } else if (part == top_part()) {
    v = r_top_ > 0 ? 1 - r / r_top_ : 0;
  } else {
    const std::size_t i = static_cast<std::size_t>(std::clamp<std::int32_t>(part, 0, bottom_part() - 1));
    const Segment& s = segments_[i];
    const double along = s.y_hi > s.y_lo ? std::clamp((p.y - s.y_lo) / (s.y_hi - s.y_lo), 0.0, 1.0) : 0.0;
    v = (static_cast<double>(i) + along) / static_cast<double>(segments_.size());
  }
  uv = {turn_around_y(p), v, 0};
  return true;
}

}  // namespace solidray
