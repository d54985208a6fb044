#include "geometry/lathe.hpp"
#include "geometry/surface_uv.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/polynomial_roots.hpp"
#include "core/roots.hpp"
#include "geometry/crossing_spans.hpp"

namespace solidray {

namespace {

// a(s)·b(s) for cubics a, b (highest power first): degree 6.
void multiply(const double* a, const double* b, double* out) {
  for (int i = 0; i < 7; ++i) out[i] = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) out[i + j] += a[i] * b[j];
}

}  // namespace

Lathe::Lathe(std::vector<PlaneCurve> segments, const Transform& world_from_object, bool inverted)
    : TransformedShape(world_from_object, inverted), segments_(std::move(segments)) {
  if (segments_.empty()) throw InputError("a lathe needs at least one segment");
  const PlaneCurve &first = segments_.front(), &last = segments_.back();
  ends_ = {{{first.u[3], first.v[3]},
            {PlaneCurve::at(last.u, 1), PlaneCurve::at(last.v, 1)}}};
  y_lo_ = std::numeric_limits<double>::infinity();
  y_hi_ = -y_lo_;
  // The Bézier control points of each piece hold it: their box is the curve's.
  for (const PlaneCurve& c : segments_) {
    SegmentBox box{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                   std::numeric_limits<double>::infinity(), 0};
    double r_lo = std::numeric_limits<double>::infinity(), r_hi = 0;
    bool r_changes_sign = false;
    for (int k = 0; k < 2; ++k) {
      const auto& p = k == 0 ? c.u : c.v;
      const double b[4] = {p[3], p[3] + p[2] / 3, p[3] + 2 * p[2] / 3 + p[1] / 3, p[3] + p[2] + p[1] + p[0]};
      for (double v : b) {
        if (k == 0) {
          r_lo = std::min(r_lo, std::abs(v));
          r_hi = std::max(r_hi, std::abs(v));
          r_changes_sign |= (v < 0) != (b[0] < 0) || v == 0;
        } else {
          box.y_lo = std::min(box.y_lo, v);
          box.y_hi = std::max(box.y_hi, v);
        }
      }
    }
    r_max_ = std::max(r_max_, r_hi);
    y_lo_ = std::min(y_lo_, box.y_lo);
    y_hi_ = std::max(y_hi_, box.y_hi);
    box.r_lo2 = r_changes_sign ? 0 : r_lo * r_lo;
    box.r_hi2 = r_hi * r_hi;
    boxes_.push_back(box);
  }
}

Bounds3 Lathe::bounds() const {
  if (inverted()) return Bounds3::infinite();
  return world_from_object().bounds(Bounds3{{-r_max_, y_lo_, -r_max_}, {r_max_, y_hi_, r_max_}});
}

void Lathe::crossings(const Ray& ray, std::vector<std::pair<double, std::int32_t>>& out) const {
  const double speed = length(ray.direction);
  if (!(speed > 0)) return;
  const Vec3 d = ray.direction / speed;
  // Clipped to the box, with the origin moved to where the ray enters it (roots O(1)).
  double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
  const double lo[3] = {-r_max_, y_lo_, -r_max_}, hi[3] = {r_max_, y_hi_, r_max_};
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0) {
      if (ray.origin[a] < lo[a] || ray.origin[a] > hi[a]) return;
      continue;
    }
    double ta = (lo[a] - ray.origin[a]) / d[a], tb = (hi[a] - ray.origin[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (!(t0 <= t1)) return;
  const Vec3 o = ray.origin + t0 * d;
  auto emit = [&](double tau, std::size_t k) { out.emplace_back((t0 + tau) / speed, static_cast<std::int32_t>(k)); };
  // The squared distance from the axis along the ray, ρ²(τ) = a·τ² + b·τ + c (a convex
  // quadratic), against each segment's radii over the stretch at its heights. The tests
  // are widened by a relative 10⁻⁹ (and a little more), far beyond their rounding.
  const double a = d.x * d.x + d.z * d.z, b = 2 * (o.x * d.x + o.z * d.z), c0 = o.x * o.x + o.z * o.z;
  auto rho2 = [&](double tau) { return (a * tau + b) * tau + c0; };
  const double slack_y = 1e-9 * (std::abs(y_lo_) + std::abs(y_hi_)) + 1e-300;
  const double slack_r2 = 1e-9 * r_max_ * r_max_ + 1e-300;
  for (std::size_t k = 0; k < segments_.size(); ++k) {
    const PlaneCurve& c = segments_[k];
    const SegmentBox& box = boxes_[k];
    if (d.y != 0) {
      double ta = (box.y_lo - slack_y - o.y) / d.y, tb = (box.y_hi + slack_y - o.y) / d.y;
      if (ta > tb) std::swap(ta, tb);
      const double nearest = a > 0 ? std::clamp(-b / (2 * a), ta, tb) : ta;
      if (rho2(nearest) > box.r_hi2 + slack_r2) continue;                 // outside its widest circle
      if (std::max(rho2(ta), rho2(tb)) < box.r_lo2 - slack_r2) continue;  // inside its narrowest
      // τ(s) = (y(s) − o.y)/d.y; x = o.x + τ·d.x, z likewise; x² + z² − r(s)² = 0.
      const std::array<double, 4> tau = {c.v[0] / d.y, c.v[1] / d.y, c.v[2] / d.y, (c.v[3] - o.y) / d.y};
      double x[4], z[4];
      for (int i = 0; i < 4; ++i) {
        x[i] = tau[i] * d.x;
        z[i] = tau[i] * d.z;
      }
      x[3] += o.x;
      z[3] += o.z;
      double xx[7], zz[7], rr[7], f[7];
      multiply(x, x, xx);
      multiply(z, z, zz);
      multiply(c.u.data(), c.u.data(), rr);
      for (int i = 0; i < 7; ++i) f[i] = xx[i] + zz[i] - rr[i];
      // Leading terms that are rounding noise (cancelled cubic terms) are dropped.
      double largest = 0;
      for (double v : f) largest = std::max(largest, std::abs(v));
      int first = 0;
      while (first < 6 && std::abs(f[first]) <= 1e-14 * largest) ++first;
      if (first == 6) continue;
      double s[kMaxSturmDegree];
      const int n = solve_polynomial_sturm(f + first, 6 - first, 0, 1, s);
      for (int i = 0; i < n; ++i)
        if (s[i] >= 0 && s[i] < 1) emit(PlaneCurve::at(tau, s[i]), k);
    } else {
      // A level ray: where the curve is at the ray's height, a circle of radius r(s).
      if (o.y < box.y_lo - slack_y || o.y > box.y_hi + slack_y) continue;
      const double level[4] = {c.v[0], c.v[1], c.v[2], c.v[3] - o.y};
      double s[3];
      const int n = unit_cubic_roots(level, s);
      for (int i = 0; i < n; ++i) {
        const double r = PlaneCurve::at(c.u, s[i]);
        double t[2];
        const int m = solve_quadratic(d.x * d.x + d.z * d.z, 2 * (o.x * d.x + o.z * d.z), o.x * o.x + o.z * o.z - r * r, t);
        for (int j = 0; j < m; ++j) emit(t[j], k);
      }
    }
  }
  // The discs at the profile's open ends: the inside changes there, with no surface.
  if (d.y != 0)
    for (const auto& [r, y] : ends_) {
      if (!(r > 0)) continue;
      const double tau = (y - o.y) / d.y;
      const double x = o.x + tau * d.x, z = o.z + tau * d.z;
      if (x * x + z * z < r * r) out.emplace_back((t0 + tau) / speed, -1);
    }
  std::sort(out.begin(), out.end());
}

void Lathe::object_spans(const Ray& r, SpanList& out) const {
  thread_local std::vector<Crossing> t;
  t.clear();
  crossings(r, t);
  spans_from_crossings(this, r, t, [&](const Vec3& p) { return object_inside(p); }, out);
}

std::optional<Hit> Lathe::intersect(const Ray& ray, double t_min, double t_max) const {
  thread_local SpanList spans;
  spans.clear();
  object_spans(object_ray(ray), spans);
  return first_surface_hit(this, spans, t_min, t_max);
}

bool Lathe::object_inside(const Vec3& p) const {
  if (!(p.y >= y_lo_ && p.y <= y_hi_)) return false;
  const double rp = std::sqrt(p.x * p.x + p.z * p.z);
  int count = 0;
  for (const PlaneCurve& c : segments_) {
    const double level[4] = {c.v[0], c.v[1], c.v[2], c.v[3] - p.y};
    double s[3];
    const int n = unit_cubic_roots(level, s);
    for (int i = 0; i < n; ++i)
      if (PlaneCurve::at(c.u, s[i]) > rp) ++count;
  }
  return count % 2 == 1;
}

Vec3 Lathe::object_normal(const Vec3& p, std::int32_t part) const {
  const PlaneCurve& c = segments_[static_cast<std::size_t>(std::max(part, 0))];
  const double rp = std::sqrt(p.x * p.x + p.z * p.z);
  const double s = c.nearest(rp, p.y);
  const double tu = PlaneCurve::slope(c.u, s), tv = PlaneCurve::slope(c.v, s);
  // The turned curve's normal: (v', −u') in the (r, y) plane, r along the point's radius.
  const Vec3 radial = rp > 0 ? Vec3(p.x / rp, 0, p.z / rp) : Vec3(1, 0, 0);
  Vec3 n = radial * tv + Vec3(0, -tu, 0);
  if (length_squared(n) == 0) return {0, 1, 0};
  const Vec3 step = normalize(n) * (1e-7 * std::max(1.0, max_component(abs(p))));
  return object_inside(p + step) ? -n : n;
}

}  // namespace solidray

namespace solidray {

// u around y as for a sphere; v = (segment + s)/segments with s the curve parameter of the
// nearest point of the hit segment (POV-Ray 3.7: v follows the spline's parameter, segment
// by segment, measured on linear, quadratic, cubic and Bézier lathes).
bool Lathe::object_uv(const Vec3& p, std::int32_t part, Vec3& uv) const {
  const std::size_t i = static_cast<std::size_t>(std::clamp<std::int32_t>(part, 0, static_cast<std::int32_t>(segments_.size()) - 1));
  const double s = segments_[i].nearest(std::sqrt(p.x * p.x + p.z * p.z), p.y);
  uv = {turn_around_y(p), (static_cast<double>(i) + s) / static_cast<double>(segments_.size()), 0};
  return true;
}

}  // namespace solidray
