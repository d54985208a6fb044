#include "geometry/ovus.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "core/error.hpp"
#include "core/polynomial_roots.hpp"
#include "core/roots.hpp"
#include "core/small_sort.hpp"
#include "geometry/crossing_spans.hpp"
#include "geometry/spindle_lemon.hpp"

namespace solidray {

Ovus::Ovus(double bottom_radius, double top_radius, const Transform& world_from_object, bool inverted)
    : TransformedShape(world_from_object, inverted), rb_(bottom_radius), rt_(top_radius) {
  if (!(rb_ > 0) || !(rt_ > 0)) throw InputError("the radii of an ovus must be positive");
  R_ = 2 * std::max(rb_, rt_);
  // The arc's centre (−d, h): h² + d² = (R − r_b)² and d² + (h − r_b)² = (R − r_t)².
  h_ = (rb_ * rb_ + (R_ - rb_) * (R_ - rb_) - (R_ - rt_) * (R_ - rt_)) / (2 * rb_);
  const double d2 = (R_ - rb_) * (R_ - rb_) - h_ * h_;
  has_lemon_ = d2 > 0 && rt_ < 2 * rb_;
  r_max_ = std::max(rb_, rt_);
  if (has_lemon_) {
    d_ = std::sqrt(d2);
    // The tangent points lie on the lines from the arc's centre through the spheres' centres,
    // one radius beyond them.
    y_lo_ = rb_ * (0 - h_) / (R_ - rb_);
    y_hi_ = rb_ + rt_ * (rb_ - h_) / (R_ - rt_);
    // The lemon's widest circle: at y = h when the slab holds it, else at a slab face, where it
    // is a ball's.
    if (h_ > y_lo_ && h_ < y_hi_) r_max_ = std::max(r_max_, R_ - d_);
  }
}

Bounds3 Ovus::bounds() const {
  if (inverted()) return Bounds3::infinite();
  const double y_lo = has_lemon_ ? -rb_ : rb_ - rt_;
  return world_from_object().bounds(Bounds3{{-r_max_, y_lo, -r_max_}, {r_max_, rb_ + rt_, r_max_}});
}

bool Ovus::in_lemon(const Vec3& p) const {
  if (!has_lemon_ || !(p.y >= y_lo_ && p.y <= y_hi_)) return false;
  const double rho = std::sqrt(p.x * p.x + p.z * p.z), dy = p.y - h_;
  return (rho + d_) * (rho + d_) + dy * dy <= R_ * R_;
}

bool Ovus::object_inside(const Vec3& p) const {
  const double top_dy = p.y - rb_;
  if (p.x * p.x + p.z * p.z + top_dy * top_dy <= rt_ * rt_) return true;
  if (!has_lemon_) return false;
  return length_squared(p) <= rb_ * rb_ || in_lemon(p);
}

void Ovus::object_spans(const Ray& r, SpanList& out) const {
  const double speed = length(r.direction);
  if (!(speed > 0)) return;
  const Vec3 u = r.direction / speed;
  // τ = speed·t − s0 measures unit length from the ray's closest approach to the origin.
  const double s0 = -dot(r.origin, u);
  const Vec3 o = r.origin + s0 * u;
  const double reach = 2 * r_max_ + rb_ + rt_;
  if (length_squared(o) > reach * reach) return;
  std::array<Crossing, 8> found;
  std::size_t n = 0;
  auto emit = [&](double tau, std::int32_t part) { found[n++] = {(s0 + tau) / speed, part}; };
  // The spheres: |o + τu − c|² = r².
  auto sphere = [&](const Vec3& c, double radius, Part part) {
    const Vec3 q = o - c;
    double roots[2];
    const int k = solve_quadratic(1, 2 * dot(q, u), length_squared(q) - radius * radius, roots);
    if (k == 2 && roots[1] > roots[0]) {
      emit(roots[0], part);
      emit(roots[1], part);
    }
  };
  sphere({0, rb_, 0}, rt_, top);
  if (has_lemon_) {
    sphere({0, 0, 0}, rb_, bottom);
    // The spindle torus's lemon about the y axis, q = p − (0, h, 0), between the spheres'
    // caps: the shared solver's z axis is y here (x, z, y: the same lengths and dots).
    const Vec3 q{o.x, o.z, o.y - h_}, along{u.x, u.z, u.y};
    double roots[4];
    const int m = spindle_lemon_roots(
        q, along, d_, R_, [&](double, double y) { return y + h_ >= y_lo_ && y + h_ <= y_hi_; }, roots);
    for (int i = 0; i < m; ++i) emit(roots[i], lemon);
  }
  sort_small(found.begin(), found.begin() + static_cast<std::ptrdiff_t>(n));
  spans_from_crossings(this, r, std::span<const Crossing>(found.data(), n), [&](const Vec3& p) { return object_inside(p); },
                       out);
}

std::optional<Hit> Ovus::intersect(const Ray& ray, double t_min, double t_max) const {
  thread_local SpanList spans;
  spans.clear();
  object_spans(object_ray(ray), spans);
  return first_surface_hit(this, spans, t_min, t_max);
}

Vec3 Ovus::object_normal(const Vec3& p, std::int32_t part) const {
  if (part == bottom) return p;
  if (part == top) return {p.x, p.y - rb_, p.z};
  // The gradient of (ρ + d)² + (y − h)²: 2(ρ + d)·(x, 0, z)/ρ + 2(y − h)·ŷ.
  const double rho = std::sqrt(p.x * p.x + p.z * p.z);
  if (!(rho > 0)) return {0, p.y > h_ ? 1.0 : -1.0, 0};
  const double k = (rho + d_) / rho;
  return {k * p.x, p.y - h_, k * p.z};
}

}  // namespace solidray
