#include "geometry/prism.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "core/error.hpp"
#include "core/polynomial_roots.hpp"
#include "geometry/crossing_spans.hpp"

namespace solidray {

namespace {

double eval(const std::array<double, 4>& c, double s) { return PlaneCurve::at(c, s); }
double slope(const std::array<double, 4>& c, double s) { return PlaneCurve::slope(c, s); }

}  // namespace

Prism::Prism(std::vector<Segment> segments, double height1, double height2, bool conic, bool open,
             const Transform& world_from_object, bool inverted)
    : TransformedShape(world_from_object, inverted),
      y_lo_(std::min(height1, height2)),
      y_hi_(std::max(height1, height2)),
      conic_(conic),
      open_(open) {
  if (segments.empty()) throw InputError("a prism needs at least one segment");
  if (!(y_lo_ < y_hi_)) throw InputError("a prism's two heights must differ");
  lo_x_ = lo_z_ = std::numeric_limits<double>::infinity();
  hi_x_ = hi_z_ = -std::numeric_limits<double>::infinity();
  for (const Segment& s : segments) {
    Curve c;
    if (s.size() == 2) {
      c = PlaneCurve::line(s[0].x, s[0].z, s[1].x, s[1].z);
    } else if (s.size() == 4) {
      c = PlaneCurve::bezier({{{s[0].x, s[0].z}, {s[1].x, s[1].z}, {s[2].x, s[2].z}, {s[3].x, s[3].z}}});
    } else {
      throw InputError("a prism segment has 2 or 4 control points");
    }
    CurveBox box{s[0].x, s[0].x, s[0].z, s[0].z};
    for (const Point& p : s) {
      box.x_lo = std::min(box.x_lo, p.x);
      box.x_hi = std::max(box.x_hi, p.x);
      box.z_lo = std::min(box.z_lo, p.z);
      box.z_hi = std::max(box.z_hi, p.z);
    }
    lo_x_ = std::min(lo_x_, box.x_lo);
    hi_x_ = std::max(hi_x_, box.x_hi);
    lo_z_ = std::min(lo_z_, box.z_lo);
    hi_z_ = std::max(hi_z_, box.z_hi);
    curves_.push_back(c);
    boxes_.push_back(box);
  }
}

Bounds3 Prism::bounds() const {
  if (inverted()) return Bounds3::infinite();
  Bounds3 b;
  if (!conic_) {
    b = {{lo_x_, y_lo_, lo_z_}, {hi_x_, y_hi_, hi_z_}};
  } else {
    // The curves scaled by y: the extremes lie at the two heights.
    for (double h : {y_lo_, y_hi_})
      for (double x : {lo_x_, hi_x_})
        for (double z : {lo_z_, hi_z_}) b.grow(Vec3(h * x, h, h * z));
  }
  return world_from_object().bounds(b);
}

// How far outside a curve's box a point or a line must pass for the curve to be skipped: a
// relative 10⁻⁹ of the numbers involved, far beyond the rounding of the cubic's roots, so
// that a skipped curve is one whose cubic has no root in [0, 1] to find.
constexpr double box_slack = 1e-9;

bool Prism::in_region(double x, double z) const {
  // Crossings of the ray from (x, z) towards +x: where a curve's z(s) = z, past x.
  int count = 0;
  for (std::size_t k = 0; k < curves_.size(); ++k) {
    const Curve& c = curves_[k];
    const CurveBox& box = boxes_[k];
    const double slack = box_slack * (std::abs(box.z_lo) + std::abs(box.z_hi) + std::abs(z) + std::abs(box.x_hi) +
                                      std::abs(x)) + 1e-300;
    if (z < box.z_lo - slack || z > box.z_hi + slack || box.x_hi + slack < x) continue;
    const double poly[4] = {c.v[0], c.v[1], c.v[2], c.v[3] - z};
    double s[3];
    const int n = unit_cubic_roots(poly, s);
    for (int i = 0; i < n; ++i)
      if (eval(c.u, s[i]) > x) ++count;
  }
  return count % 2 == 1;
}

void Prism::crossings(const Ray& r, std::vector<std::pair<double, std::int32_t>>& out) const {
  const Vec3 &o = r.origin, &d = r.direction;
  // The plane holding the ray: a·x + b·z + c = 0 in the curves' plane.
  double a, b, c;
  if (conic_) {
    a = o.z * d.y - o.y * d.z;
    b = o.y * d.x - o.x * d.y;
    c = o.x * d.z - o.z * d.x;
  } else {
    a = d.z;
    b = -d.x;
    c = d.x * o.z - d.z * o.x;
  }
  if (a != 0 || b != 0) {
    for (std::size_t k = 0; k < curves_.size(); ++k) {
      const Curve& cv = curves_[k];
      // a·x + b·z + c over the box's corners bounds it over the curve.
      const CurveBox& box = boxes_[k];
      const double f[4] = {a * box.x_lo + b * box.z_lo + c, a * box.x_lo + b * box.z_hi + c,
                           a * box.x_hi + b * box.z_lo + c, a * box.x_hi + b * box.z_hi + c};
      const double slack = box_slack * (std::abs(a) * std::max(std::abs(box.x_lo), std::abs(box.x_hi)) +
                                        std::abs(b) * std::max(std::abs(box.z_lo), std::abs(box.z_hi)) + std::abs(c)) +
                           1e-300;
      if (std::min({f[0], f[1], f[2], f[3]}) > slack || std::max({f[0], f[1], f[2], f[3]}) < -slack) continue;
      double poly[4];
      for (int i = 0; i < 4; ++i) poly[i] = a * cv.u[i] + b * cv.v[i];
      poly[3] += c;
      double s[3];
      const int n = unit_cubic_roots(poly, s);
      for (int i = 0; i < n; ++i) {
        const double bx = eval(cv.u, s[i]), bz = eval(cv.v, s[i]);
        double t;
        if (!conic_) {
          t = std::abs(d.x) >= std::abs(d.z) ? (bx - o.x) / d.x : (bz - o.z) / d.z;
        } else {
          // x = y·bx, z = y·bz along the ray: the better conditioned of the two.
          const double dxn = d.x - d.y * bx, dzn = d.z - d.y * bz;
          if (dxn == 0 && dzn == 0) continue;
          t = std::abs(dxn) >= std::abs(dzn) ? (o.y * bx - o.x) / dxn : (o.y * bz - o.z) / dzn;
        }
        const double y = o.y + t * d.y;
        if (y >= y_lo_ && y <= y_hi_ && std::isfinite(t)) out.emplace_back(t, static_cast<std::int32_t>(k));
      }
    }
  }
  if (d.y != 0) {
    for (const auto& [h, part] : {std::pair{y_lo_, bottom_part()}, std::pair{y_hi_, top_part()}}) {
      const double t = (h - o.y) / d.y;
      const Vec3 p = o + t * d;
      if (conic_ && h == 0) continue;  // the apex: a point
      const double scale = conic_ ? h : 1;
      if (in_region(p.x / scale, p.z / scale)) out.emplace_back(t, cap_part(part));
    }
  }
  std::sort(out.begin(), out.end());
}

void Prism::object_spans(const Ray& r, SpanList& out) const {
  thread_local std::vector<Crossing> t;
  t.clear();
  crossings(r, t);
  spans_from_crossings(this, r, t, [&](const Vec3& p) { return object_inside(p); }, out);
}

std::optional<Hit> Prism::intersect(const Ray& ray, double t_min, double t_max) const {
  // Through the spans, so that a crossing counts only where the inside changes.
  thread_local SpanList spans;
  spans.clear();
  object_spans(object_ray(ray), spans);
  return first_surface_hit(this, spans, t_min, t_max);
}

Vec3 Prism::object_normal(const Vec3& p, std::int32_t part) const {
  if (part < 0) part = -part - 1;
  if (part == bottom_part()) return {0, -1, 0};
  if (part == top_part()) return {0, 1, 0};
  const Curve& c = curves_[static_cast<std::size_t>(part)];
  const double scale = conic_ && p.y != 0 ? p.y : 1;
  const double s = c.nearest(p.x / scale, p.z / scale);
  const double tx = slope(c.u, s), tz = slope(c.v, s);
  Vec3 n;
  if (!conic_) {
    n = {tz, 0, -tx};
  } else {
    // The wall (y·x(s), y, y·z(s)): the cross product of its two tangents.
    const double bx = eval(c.u, s), bz = eval(c.v, s);
    n = Vec3(-tz, tz * bx - tx * bz, tx) * p.y;
  }
  if (length_squared(n) == 0) return {1, 0, 0};
  // Outward: the even-odd rule gives the curves no orientation, so ask which side is solid.
  const Vec3 step = normalize(n) * (1e-7 * std::max(1.0, max_component(abs(p))));
  return object_inside(p + step) ? -n : n;
}

bool Prism::object_inside(const Vec3& p) const {
  if (!(p.y >= y_lo_ && p.y <= y_hi_)) return false;
  if (!conic_) return in_region(p.x, p.z);
  if (p.y == 0) return false;
  return in_region(p.x / p.y, p.z / p.y);
}

}  // namespace solidray
