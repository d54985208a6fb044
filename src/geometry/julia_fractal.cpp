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

Vec4 add(const Vec4& a, const Vec4& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]}; }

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

// One step h ↦ f(h) + p for each kind of fractal, as a small function object, so that
// the orbit loops below are instantiated per kind with no branch on the settings inside
// (the orbit test is nearly all of a julia_fractal's time: dozens of samples a ray, each
// up to max_iteration steps). Every kind computes exactly what the general form did.
struct QuaternionSqr {
  Vec4 p;
  Vec4 operator()(const Vec4& h) const { return add(qsqr(h), p); }
};
struct QuaternionCube {
  Vec4 p;
  Vec4 operator()(const Vec4& h) const { return add(qmul(qsqr(h), h), p); }
};
// Hypercomplex numbers as the two complex numbers a = (h₀ − h₃) + i(h₁ + h₂) and
// b = (h₀ + h₃) + i(h₁ − h₂), each mapped by the function, and back.
Vec4 from_halves(Complex a, Complex b) {
  return {0.5 * (a.real() + b.real()), 0.5 * (a.imag() + b.imag()), 0.5 * (a.imag() - b.imag()),
          0.5 * (b.real() - a.real())};
}
// z² written out: std::complex's product, which for finite factors (the only ones an orbit
// steps from: it escapes before a step from anything larger) is the same value.
Complex square(Complex z) {
  const double x = z.real(), y = z.imag();
  return {x * x - y * y, x * y + y * x};
}
struct HypercomplexSqr {  // also POV-Ray 3.7's hypercomplex `cube`
  Vec4 p;
  Vec4 operator()(const Vec4& h) const {
    return add(from_halves(square(Complex(h[0] - h[3], h[1] + h[2])), square(Complex(h[0] + h[3], h[1] - h[2]))), p);
  }
};
struct HypercomplexAny {
  Vec4 p;
  JuliaFractal::Function function;
  Complex exponent;
  Vec4 operator()(const Vec4& h) const {
    return add(from_halves(apply(function, Complex(h[0] - h[3], h[1] + h[2]), exponent),
                           apply(function, Complex(h[0] + h[3], h[1] - h[2]), exponent)),
               p);
  }
};

// Quaternions: escaped when one of h₀ … h(N−1) has |h|² > bailout.
template <class Step>
bool quaternion_orbit_bounded(Vec4 h, int max_iteration, double bailout, const Step& step) {
  for (int n = 0; n < max_iteration; ++n) {
    if (!(norm2(h) <= bailout)) return false;  // NaN escapes too
    h = step(h);
  }
  return true;
}

// The same test, and for an orbit that escapes POV-Ray 3.7's estimate of the distance to
// the set, which sets how far the ray may step from this point: with h(k) the first point
// past the bailout and g = 2 for f = h², 3 for h³,
//   distance = ln|h(k)|² / (g^(k+1) · |h₀|·|h₁|·…·|h(k−1)|),
// a cruder form of the classical |h| ln|h| / |h′| (checked against POV-Ray's trace(), which
// it reproduces where steps of 1/precision do not). 0 when the orbit stays bounded.
template <class Step>
bool quaternion_orbit_bounded(Vec4 h, int max_iteration, double bailout, const Step& step, double degree,
                              double& distance) {
  double scale = 1 / degree, norms2 = 1;  // g^−(k+1) and Π |h(j)|², j < k
  for (int n = 0; n < max_iteration; ++n) {
    const double r2 = norm2(h);
    if (!(r2 <= bailout)) {
      distance = scale * std::log(r2) / std::sqrt(norms2);
      return false;
    }
    norms2 *= r2;
    scale /= degree;
    h = step(h);
  }
  distance = 0;
  return true;
}

// Hypercomplex numbers: N − 1 steps, escaped when |h(k)|² > bailout after one.
template <class Step>
bool hypercomplex_orbit_bounded(Vec4 h, int max_iteration, double bailout, const Step& step) {
  for (int n = 1; n < max_iteration; ++n) {
    h = step(h);
    if (!(norm2(h) <= bailout)) return false;
  }
  return true;
}

// The orbit test of hypercomplex_orbit_bounded for h² + p (POV-Ray 3.7's `cube` as well), and
// POV-Ray 3.7's step from a point outside: with F = |h(n)|² the first value past the
// bailout and F′ its slope along the ray's unit direction d (w held fixed, as POV-Ray holds
// it), the step F/(−F′) towards F = 0 when the ray heads down F (F′ < −2·10⁻⁸) and that
// step lies between min_step and 30·min_step; otherwise 0 (min_step). The halves make the
// derivative simple: a(k+1) = a(k)² + …, so da(n)/da₀ = 2ⁿ Π a(k), and as a₀ moves by 1, i, i
// and b₀ by 1, i, −i along x, y, z, F = (|a|² + |b|²)/2 has the gradient
// (Re u + Re v, −Im u − Im v, Im v − Im u) with u = ā(n)·da(n)/da₀, v = b̄(n)·db(n)/db₀.
Complex times(Complex x, Complex y) {
  return {x.real() * y.real() - x.imag() * y.imag(), x.real() * y.imag() + x.imag() * y.real()};
}
bool hypercomplex_sqr_orbit_bounded(Vec4 h, int max_iteration, double bailout, const HypercomplexSqr& step,
                                    const Vec3& d, double min_step, double& distance) {
  distance = 0;
  Complex da(1, 0), db(1, 0);
  for (int n = 1; n < max_iteration; ++n) {
    da = times(da, Complex(2 * (h[0] - h[3]), 2 * (h[1] + h[2])));
    db = times(db, Complex(2 * (h[0] + h[3]), 2 * (h[1] - h[2])));
    h = step(h);
    const double f = norm2(h);
    if (!(f <= bailout)) {
      const Complex u = times(Complex(h[0] - h[3], -(h[1] + h[2])), da);
      const Complex v = times(Complex(h[0] + h[3], -(h[1] - h[2])), db);
      const double slope = (u.real() + v.real()) * d.x - (u.imag() + v.imag()) * d.y + (v.imag() - u.imag()) * d.z;
      if (slope < -2e-8 && f > min_step * -slope && f < 30 * min_step * -slope) distance = f / -slope;
      return false;
    }
  }
  return true;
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
    // POV-Ray pads both by its fractal tolerance of 10⁻⁷, so that a ray's entry point on
    // the sphere is inside the bailout (its escape test, and so its distance estimate,
    // comes one step later there).
    radius_ = 1 + std::sqrt(norm2(s_.parameter)) + 1e-7;
    bailout_ = radius_ * radius_ + 1e-7;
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

// Calls visit with the step function object of this fractal's kind.
template <class Visit>
decltype(auto) JuliaFractal::with_step(Visit&& visit) const {
  if (s_.algebra == Algebra::quaternion) {
    if (s_.function == Function::cube) return visit(QuaternionCube{s_.parameter});
    return visit(QuaternionSqr{s_.parameter});
  }
  if (s_.function == Function::sqr || s_.function == Function::cube) return visit(HypercomplexSqr{s_.parameter});
  return visit(HypercomplexAny{s_.parameter, s_.function, s_.exponent});
}

bool JuliaFractal::contains(const Vec3& p) const {
  const Vec4 h = lift(p);
  if (s_.algebra == Algebra::quaternion)
    return with_step([&](const auto& step) { return quaternion_orbit_bounded(h, s_.max_iteration, bailout_, step); });
  return with_step([&](const auto& step) { return hypercomplex_orbit_bounded(h, s_.max_iteration, bailout_, step); });
}

bool JuliaFractal::sample(const Vec3& p, const Vec3& direction, double& distance) const {
  if (s_.algebra == Algebra::quaternion) {
    const double degree = s_.function == Function::cube ? 3 : 2;
    return with_step([&](const auto& step) {
      return quaternion_orbit_bounded(lift(p), s_.max_iteration, bailout_, step, degree, distance);
    });
  }
  if (s_.function == Function::sqr || s_.function == Function::cube)
    return hypercomplex_sqr_orbit_bounded(lift(p), s_.max_iteration, bailout_, HypercomplexSqr{s_.parameter}, direction,
                                          1 / s_.precision, distance);
  distance = 0;  // the other functions: not estimated (steps of 1/precision)
  return contains(p);
}

// Inside the bounding sphere as well: hypercomplex orbits are not tested at h₀ itself.
bool JuliaFractal::object_inside(const Vec3& p) const { return length_squared(p) <= radius_ * radius_ && contains(p); }

double JuliaFractal::end_norm(const Vec3& p) const {
  return with_step([&](const auto& step) {
    Vec4 h = lift(p);
    for (int n = 0; n < s_.max_iteration; ++n) h = step(h);
    return norm2(h);
  });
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
  // Steps of at least 1/precision in object space — and at most 10⁵ of them on one chord,
  // so that an absurd precision cannot stall a render. From a point outside a quaternion
  // or hypercomplex fractal the step is POV-Ray's estimate when that is longer (sample()).
  const double dt = std::max(1.0 / (s_.precision * speed), (b - a) * 1e-5);
  // (A grid fixed at the sphere's entry for rays that start inside it, shadow and mirror
  // rays, matched POV-Ray's renders less well: 28.7 dB against 30.2 dB on objects/fractal1.)
  const Vec3 unit = r.direction / speed;
  double t = a, distance;
  bool in = sample(r.at(t), unit, distance);
  while (t < b) {
    const double estimate = distance / speed;
    const double t2 = std::min(t + (estimate > dt ? estimate : dt), b);  // NaN: dt
    const bool in2 = sample(r.at(t2), unit, distance);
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
