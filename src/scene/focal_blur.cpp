#include "scene/focal_blur.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace solidray {

void FocalBlur::lens_point(double u, double v, double& a, double& b) const {
  const double x = 2 * u - 1, y = 2 * v - 1;
  if (square_lens) {
    a = x;
    b = y;
    return;
  }
  // Shirley–Chiu: the square's concentric squares go to the disc's concentric circles, each
  // square's perimeter evenly round its circle, so equal areas stay equal (uniform density).
  if (x == 0 && y == 0) {
    a = b = 0;
    return;
  }
  double r, phi;
  if (std::abs(x) > std::abs(y)) {
    r = x;
    phi = std::numbers::pi / 4 * (y / x);
  } else {
    r = y;
    phi = std::numbers::pi / 2 - std::numbers::pi / 4 * (x / y);
  }
  a = r * std::cos(phi);
  b = r * std::sin(phi);
}

bool FocalBlur::converged(const Color& sum, const Color& sum_of_squares, int n) const {
  // Each channel's unbiased sample variance s² = (Σc² − (Σc)²/n)/(n − 1); the mean of n
  // samples has the variance s²/n, and lies within z·s/√n of the true mean with the
  // probability C: enough once (z·s/√n)² ≤ V.
  const double limit = variance * n * (n - 1) / std::max(quantile_squared, 1e-300);
  auto ok = [&](double s, double s2) { return s2 * n - s * s <= limit * n; };
  return ok(sum.r, sum_of_squares.r) && ok(sum.g, sum_of_squares.g) && ok(sum.b, sum_of_squares.b);
}

double normal_quantile_two_sided(double c) {
  // P(|X| ≤ z) = erf(z/√2), increasing in z: bisection to double precision.
  double lo = 0, hi = 40;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (std::erf(mid / std::numbers::sqrt2) < c ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace solidray
