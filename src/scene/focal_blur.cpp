#include "scene/focal_blur.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace solidray {

namespace {

// The place in [0, 1] where the piecewise-linear distribution `cdf` (n + 1 rising values,
// from 0 to 1 over n equal cells) reaches t: the cell holding t, then linearly within it.
double invert(const double* cdf, int n, double t, int& cell) {
  const double* end = cdf + n + 1;
  // The first value above t ends the cell; a cell of zero weight is never chosen.
  const double* above = std::upper_bound(cdf + 1, end, t);
  if (above == end) above = end - 1;
  cell = int(above - cdf) - 1;
  const double lo = cdf[cell], width = cdf[cell + 1] - lo;
  const double within = width > 0 ? std::clamp((t - lo) / width, 0.0, 1.0) : 0.5;
  return (cell + within) / n;
}

}  // namespace

std::shared_ptr<const BokehLens> BokehLens::from_weights(const std::vector<double>& weights) {
  constexpr int n = cells;
  auto lens = std::make_shared<BokehLens>();
  lens->row_cdf.assign(n + 1, 0.0);
  lens->column_cdf.assign(std::size_t(n) * (n + 1), 0.0);
  for (int j = 0; j < n; ++j) {
    double* row = &lens->column_cdf[std::size_t(j) * (n + 1)];
    for (int i = 0; i < n; ++i) row[i + 1] = row[i] + std::max(0.0, weights[std::size_t(j) * n + i]);
    const double total = row[n];
    lens->row_cdf[j + 1] = lens->row_cdf[j] + total;
    for (int i = 1; i <= n; ++i) row[i] = total > 0 ? row[i] / total : double(i) / n;
    row[n] = 1;  // exactly, so that every u < 1 finds a cell of weight
  }
  const double total = lens->row_cdf[n];
  if (!(total > 0)) return nullptr;
  for (double& c : lens->row_cdf) c /= total;
  lens->row_cdf[n] = 1;
  return lens;
}

void BokehLens::sample(double u, double v, double& x, double& y) const {
  int row, column;
  y = invert(row_cdf.data(), cells, v, row);
  x = invert(&column_cdf[std::size_t(row) * (cells + 1)], cells, u, column);
}

void FocalBlur::lens_point(double u, double v, double& a, double& b) const {
  if (bokeh) {
    double px, py;
    bokeh->sample(u, v, px, py);
    a = 2 * px - 1;
    b = 1 - 2 * py;
    return;
  }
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
