#include "geometry/lemon.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <tuple>

#include "core/error.hpp"
#include "core/polynomial_roots.hpp"
#include "core/roots.hpp"
#include "core/small_sort.hpp"
#include "geometry/crossing_spans.hpp"
#include "geometry/cylinder.hpp"
#include "geometry/spindle_lemon.hpp"

namespace solidray {

namespace {

double checked_length(const Vec3& base, const Vec3& cap, double base_radius, double cap_radius, double inner) {
  if (!(base_radius >= 0) || !(cap_radius >= 0)) throw InputError("a lemon's end radii must not be negative");
  if (!(inner > 0)) throw InputError("a lemon's inner radius must be positive");
  const double l = length(cap - base);
  if (!(l > 0)) throw InputError("a lemon's base and cap points must differ");
  return l;
}

}  // namespace

Lemon::Lemon(const Vec3& base, double base_radius, const Vec3& cap, double cap_radius, double inner_radius,
             bool open, const Transform& world_from_object, bool inverted)
    // A similarity frame: z along the axis, x and y scaled like z, so that circles stay circles.
    : TransformedShape(
          frame_along_axis(base, cap, checked_length(base, cap, base_radius, cap_radius, inner_radius))
              .then(world_from_object),
          inverted),
      length_(length(cap - base)),
      a_(base_radius / length_),
      c_(cap_radius / length_),
      open_(open) {
  R_ = inner_radius / length_;
  // The circle of radius R through A = (a, 0) and B = (c, 1) whose centre lies on the far side
  // of the chord: M + m·n with M the chord's middle, n = (−1, c − a)/ℓ its normal pointing to
  // −ρ and m = √(R² − ℓ²/4).
  const double ell2 = 1 + (c_ - a_) * (c_ - a_), ell = std::sqrt(ell2);
  const double m2 = R_ * R_ - ell2 / 4;
  if (m2 >= 0) {
    const double m = std::sqrt(m2);
    d_ = m / ell - (a_ + c_) / 2;
    h_ = 0.5 + m * (c_ - a_) / ell;
  }
  if (!(m2 >= 0) || d_ < 0) {
    minimal_ = true;
    d_ = 0;
    h_ = (1 + c_ * c_ - a_ * a_) / 2;
    R_ = std::sqrt(a_ * a_ + h_ * h_);
  }
  r_max_ = std::max(a_, c_);
  if (h_ > 0 && h_ < 1) r_max_ = std::max(r_max_, R_ - d_);
}

Bounds3 Lemon::bounds() const {
  if (inverted()) return Bounds3::infinite();
  return world_from_object().bounds(Bounds3{{-r_max_, -r_max_, 0}, {r_max_, r_max_, 1}});
}

bool Lemon::object_inside(const Vec3& p) const {
  if (!(p.z >= 0 && p.z <= 1)) return false;
  const double rho = std::sqrt(p.x * p.x + p.y * p.y), dz = p.z - h_;
  return (rho + d_) * (rho + d_) + dz * dz <= R_ * R_;
}

void Lemon::object_spans(const Ray& r, SpanList& out) const {
  const double speed = length(r.direction);
  if (!(speed > 0)) return;
  const Vec3 u = r.direction / speed;
  // The bounding sphere about the axis's middle (radius² = r_max² + ¼) culls most misses.
  const Vec3 middle{0, 0, 0.5};
  const Vec3 to_middle = middle - r.origin;
  const double along = dot(to_middle, u);
  if (length_squared(to_middle - along * u) > r_max_ * r_max_ + 0.25) return;
  // τ = speed·t − s0 from the ray's closest approach to the circle's centre height on the axis.
  const Vec3 centre{0, 0, h_};
  const double s0 = dot(centre - r.origin, u);
  const Vec3 o = r.origin + s0 * u;
  std::array<Crossing, 8> found;
  std::size_t n = 0;
  auto emit = [&](double tau, std::int32_t part) { found[n++] = {(s0 + tau) / speed, part}; };
  const Vec3 q = o - centre;
  if (d_ <= 1e-9 * R_) {
    // A spherical segment: |q + τu|² = R².
    double roots[2];
    const int k = solve_quadratic(1, 2 * dot(q, u), length_squared(q) - R_ * R_, roots);
    for (int i = 0; i < k && k == 2 && roots[1] > roots[0]; ++i) {
      const double z = q.z + roots[i] * u.z + h_;
      if (z >= 0 && z <= 1) emit(roots[i], side);
    }
  } else {
    // The spindle torus's lemon about the z axis, between the end planes z = 0 and 1.
    double roots[4];
    const int m = spindle_lemon_roots(q, u, d_, R_, [&](double, double z) { return z + h_ >= 0 && z + h_ <= 1; }, roots);
    for (int i = 0; i < m; ++i) emit(roots[i], side);
  }
  // The end discs (z = 0 radius a, z = 1 radius c); when open they bound the solid only.
  if (u.z != 0) {
    for (auto [z, radius, part] : {std::tuple{0.0, a_, base_cap}, std::tuple{1.0, c_, top_cap}}) {
      const double tau = (z - o.z) / u.z;
      const double x = o.x + tau * u.x, y = o.y + tau * u.y;
      if (x * x + y * y < radius * radius) emit(tau, open_ ? -part - 1 : part);
    }
  }
  sort_small(found.begin(), found.begin() + static_cast<std::ptrdiff_t>(n));
  spans_from_crossings(this, r, std::span<const Crossing>(found.data(), n), [&](const Vec3& p) { return object_inside(p); },
                       out);
}

std::optional<Hit> Lemon::intersect(const Ray& ray, double t_min, double t_max) const {
  thread_local SpanList spans;
  spans.clear();
  object_spans(object_ray(ray), spans);
  return first_surface_hit(this, spans, t_min, t_max);
}

Vec3 Lemon::object_normal(const Vec3& p, std::int32_t part) const {
  if (part < 0) part = -part - 1;
  if (part == base_cap) return {0, 0, -1};
  if (part == top_cap) return {0, 0, 1};
  // The gradient of (ρ + d)² + (z − h)²: (ρ + d)/ρ·(x, y, 0) + (z − h)·ẑ (halved).
  const double rho = std::sqrt(p.x * p.x + p.y * p.y);
  if (!(rho > 0)) return {0, 0, p.z > h_ ? 1.0 : -1.0};
  const double k = (rho + d_) / rho;
  return {k * p.x, k * p.y, p.z - h_};
}

}  // namespace solidray
