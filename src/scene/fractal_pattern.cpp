#include "scene/fractal_pattern.hpp"

#include <algorithm>
#include <cmath>

namespace solidray {

namespace {

struct Complex {
  double re, im;
};
Complex operator+(Complex a, Complex b) { return {a.re + b.re, a.im + b.im}; }
Complex operator-(Complex a, Complex b) { return {a.re - b.re, a.im - b.im}; }
Complex operator*(Complex a, Complex b) { return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re}; }
Complex operator/(Complex a, Complex b) {
  const double d = b.re * b.re + b.im * b.im;
  if (d == 0) return {HUGE_VAL, 0};  // a pole: the orbit escapes
  return {(a.re * b.re + a.im * b.im) / d, (a.im * b.re - a.re * b.im) / d};
}
Complex scale(Complex a, double s) { return {a.re * s, a.im * s}; }
double norm(Complex a) { return a.re * a.re + a.im * a.im; }

Complex power(Complex z, int p) {
  Complex r = z;
  for (int i = 1; i < p; ++i) r = r * z;
  return r;
}

// Fractint's magnetic renormalisation maps.
Complex magnet_step(int type, Complex z, Complex c) {
  const Complex one{1, 0}, two{2, 0};
  if (type == 1) {
    const Complex q = (z * z + c - one) / (scale(z, 2) + c - two);
    return q * q;
  }
  const Complex c1 = c - one, c2 = c - two;
  const Complex q = (z * z * z + scale(c1 * z, 3) + c1 * c2) / (scale(z * z, 3) + scale(c2 * z, 3) + c1 * c2 + one);
  return q * q;
}

double colouring(int type, double factor, Complex z, double nearest, bool exterior, std::uint32_t n, std::uint32_t iterations) {
  switch (type) {
    case 0:
      return factor;
    case 1:
      return exterior ? static_cast<double>(n) / iterations : nearest * factor;
    case 2:
      return z.re * factor;
    case 3:
      return z.im * factor;
    case 4:
      return z.re * z.re * factor;
    case 5:
      return z.im * z.im * factor;
    default:
      return std::sqrt(norm(z)) * factor;
  }
}

}  // namespace

double fractal_value(const FractalParams& f, const Vec3& p) {
  const Complex point{p.x, p.y};
  Complex z = point, c = point;
  if (f.set == FractalParams::Set::julia) c = {f.cx, f.cy};
  else if (f.magnet != 0) z = {0, 0};
  double nearest = std::sqrt(norm(z));
  for (std::uint32_t n = 0; n < f.iterations; ++n) {
    z = f.magnet != 0 ? magnet_step(f.magnet, z, c) : power(z, f.exponent) + c;
    const double r2 = norm(z);
    const bool escaped = f.magnet != 0 ? (r2 > 1e4 || norm(z - Complex{1, 0}) < 1e-4) : r2 > 4;
    if (escaped || !std::isfinite(r2)) return colouring(f.exterior, f.exterior_factor, z, nearest, true, n, f.iterations);
    nearest = std::min(nearest, std::sqrt(r2));
  }
  return colouring(f.interior, f.interior_factor, z, nearest, false, f.iterations, f.iterations);
}

}  // namespace solidray
