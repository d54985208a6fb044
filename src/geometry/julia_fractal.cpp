#include "geometry/julia_fractal.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "geometry/sampled_surface.hpp"

namespace solidray {

namespace {

using Vec4 = JuliaFractal::Vec4;
using Complex = std::complex<double>;

double norm2(const Vec4& h) { return h[0] * h[0] + h[1] * h[1] + h[2] * h[2] + h[3] * h[3]; }

// Quaternion product: (a₀, a⃗)(b₀, b⃗) = (a₀b₀ − a⃗·b⃗, a₀b⃗ + b₀a⃗ + a⃗ × b⃗).
Vec4 qmul(const Vec4& a, const Vec4& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

// h² = (h₀² − |h⃗|², 2h₀h⃗).
Vec4 qsqr(const Vec4& h) {
  return {h[0] * h[0] - h[1] * h[1] - h[2] * h[2] - h[3] * h[3], 2 * h[0] * h[1], 2 * h[0] * h[2], 2 * h[0] * h[3]};
}

Complex apply(JuliaFractal::Function f, Complex z, Complex exponent) {
  using F = JuliaFractal::Function;
  switch (f) {
    case F::sqr:
    case F::cube:  // POV-Ray 3.7 draws hypercomplex `cube` as `sqr`
      return z * z;
    case F::exp: return std::exp(z);
    case F::reciprocal: return 1.0 / z;
    case F::sin: return std::sin(z);
    case F::asin: return std::asin(z);
    case F::sinh: return std::sinh(z);
    case F::asinh: return std::asinh(z);
    case F::cos: return std::cos(z);
    case F::acos: return std::acos(z);
    case F::cosh: return std::cosh(z);
    case F::acosh: return std::acosh(z);
    case F::tan: return std::tan(z);
    case F::atan: return std::atan(z);
    case F::tanh: return std::tanh(z);
    case F::atanh: return std::atanh(z);
    case F::ln: return std::log(z);
    case F::pwr: return std::pow(z, exponent);
  }
  return z;
}

}  // namespace

JuliaFractal::JuliaFractal(const Settings& settings, const Transform& world_from_object, bool inverted)
    : TransformedShape(world_from_object, inverted), s_(settings) {
  if (s_.max_iteration < 1) throw std::invalid_argument("a julia_fractal needs max_iteration of at least 1");
  if (s_.algebra == Algebra::quaternion && s_.function != Function::sqr && s_.function != Function::cube)
    throw std::invalid_argument("a quaternion julia_fractal takes only sqr or cube");
  const Vec4& n = s_.slice_normal;
  const double length = std::sqrt(norm2(n));
  if (!(length > 0) || n[3] == 0)
    throw std::invalid_argument("a julia_fractal's slice normal must be nonzero with a nonzero fourth component");
  // n̂·(x, y, z, w) = d solved for w.
  const double nw = n[3] / length;
  slice_w_ = {-n[0] / length / nw, -n[1] / length / nw, -n[2] / length / nw, s_.slice_distance / nw};
  s_.precision = std::max(1.0, s_.precision);
  if (s_.algebra == Algebra::quaternion) {
    radius_ = 1 + std::sqrt(norm2(s_.parameter));
    bailout_ = radius_ * radius_;
  } else {
    radius_ = 4;
    bailout_ = 16;
  }
}

Bounds3 JuliaFractal::bounds() const {
  if (inverted()) return Bounds3::infinite();
  return world_from_object().round_bounds(Vec3(0.0), radius_, true, true, true);
}

JuliaFractal::Vec4 JuliaFractal::lift(const Vec3& p) const {
  return {p.x, p.y, p.z, slice_w_[0] * p.x + slice_w_[1] * p.y + slice_w_[2] * p.z + slice_w_[3]};
}

JuliaFractal::Vec4 JuliaFractal::step(const Vec4& h) const {
  Vec4 f;
  if (s_.algebra == Algebra::quaternion) {
    f = s_.function == Function::cube ? qmul(qsqr(h), h) : qsqr(h);
  } else {
    // The two complex halves of the hypercomplex number, each mapped by the function.
    const Complex a = apply(s_.function, Complex(h[0] - h[3], h[1] + h[2]), s_.exponent);
    const Complex b = apply(s_.function, Complex(h[0] + h[3], h[1] - h[2]), s_.exponent);
    f = {0.5 * (a.real() + b.real()), 0.5 * (a.imag() + b.imag()), 0.5 * (a.imag() - b.imag()),
         0.5 * (b.real() - a.real())};
  }
  for (int i = 0; i < 4; ++i) f[i] += s_.parameter[i];
  return f;
}

bool JuliaFractal::contains(const Vec3& p) const {
  Vec4 h = lift(p);
  if (s_.algebra == Algebra::quaternion) {
    for (int n = 0; n < s_.max_iteration; ++n) {
      if (!(norm2(h) <= bailout_)) return false;  // NaN escapes too
      h = step(h);
    }
    return true;
  }
  for (int n = 1; n < s_.max_iteration; ++n) {
    h = step(h);
    if (!(norm2(h) <= bailout_)) return false;
  }
  return true;
}

// Inside the bounding sphere as well: hypercomplex orbits are not tested at h₀ itself.
bool JuliaFractal::object_inside(const Vec3& p) const { return length_squared(p) <= radius_ * radius_ && contains(p); }

double JuliaFractal::end_norm(const Vec3& p) const {
  Vec4 h = lift(p);
  for (int n = 0; n < s_.max_iteration; ++n) h = step(h);
  return norm2(h);
}

bool JuliaFractal::chord(const Ray& r, double& t0, double& t1) const {
  // |o + t·d|² = R², the roots in the cancellation-free form.
  const double a = dot(r.direction, r.direction), h = dot(r.origin, r.direction);
  const Vec3 closest = r.origin - (h / a) * r.direction;
  const double disc = a * (radius_ * radius_ - dot(closest, closest));
  if (!(disc > 0)) return false;
  const double q = -(h + std::copysign(std::sqrt(disc), h));
  t0 = q / a;
  t1 = (dot(r.origin, r.origin) - radius_ * radius_) / q;
  if (t0 > t1) std::swap(t0, t1);
  return true;
}

double JuliaFractal::narrow(const Ray& r, double lo, double hi, bool lo_inside) const {
  return bisect_change(r, lo, hi, lo_inside, [this](const Vec3& p) { return contains(p); });
}

template <class F>
bool JuliaFractal::walk(const Ray& r, double a, double b, F&& crossed) const {
  const double speed = length(r.direction);
  // Steps of 1/precision in object space — and at most 10⁵ of them on one chord, so that
  // an absurd precision cannot stall a render.
  const double dt = std::max(1.0 / (s_.precision * speed), (b - a) * 1e-5);
  // (A grid fixed at the sphere's entry for rays that start inside it, shadow and mirror
  // rays, matched POV-Ray's renders less well: 28.7 dB against 30.2 dB on objects/fractal1.)
  double t = a;
  bool in = contains(r.at(t));
  while (t < b) {
    const double t2 = std::min(t + dt, b);
    const bool in2 = contains(r.at(t2));
    if (in2 != in) {
      if (!crossed(narrow(r, t, t2, in), in2)) return in2;
      in = in2;
    }
    if (!(t2 > t)) break;  // no progress in double precision
    t = t2;
  }
  return in;
}

std::optional<Hit> JuliaFractal::intersect(const Ray& ray, double t_min, double t_max) const {
  const Ray r = object_ray(ray);
  double c0, c1;
  if (!chord(r, c0, c1)) return std::nullopt;
  const double a = std::max(c0, t_min), b = std::min(c1, t_max);
  if (!(a < b)) return std::nullopt;
  // Entering the bounding sphere inside the set: the sphere is the surface there.
  if (c0 > t_min && contains(r.at(c0))) return Hit{c0, this, sphere_part};
  std::optional<Hit> found;
  const bool inside_at_end = walk(r, a, b, [&](double t, bool) {
    if (t > t_min && t < t_max) {
      found = Hit{t, this, surface_part};
      return false;
    }
    return true;
  });
  if (found) return found;
  if (inside_at_end && c1 < t_max) return Hit{c1, this, sphere_part};
  return std::nullopt;
}

void JuliaFractal::object_spans(const Ray& r, SpanList& out) const {
  double c0, c1;
  if (!chord(r, c0, c1)) return;
  bool inside = contains(r.at(c0));
  SpanEnd enter{c0, this, sphere_part};
  walk(r, c0, c1, [&](double t, bool entering) {
    if (entering) {
      enter = {t, this, surface_part};
    } else {
      out.push_back({enter, {t, this, surface_part}});
    }
    inside = entering;
    return true;
  });
  if (inside) out.push_back({enter, {c1, this, sphere_part}});
}

Vec3 JuliaFractal::object_normal(const Vec3& p, std::int32_t part) const {
  if (part == sphere_part) return p;
  // The gradient of |h(N)|² by central differences, the step 10⁻⁷ of the point's magnitude.
  const Vec3 g = central_gradient(p, 1e-7, [this](const Vec3& q) { return end_norm(q); });
  if (length_squared(g) > 0 && std::isfinite(length_squared(g))) return g;
  return p;  // a flat spot or an overflow: radial is as good as any
}

}  // namespace solidray
