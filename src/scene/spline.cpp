#include "scene/spline.hpp"

#include <algorithm>
#include <cmath>

namespace solidray {

namespace {

using Point = Spline::Point;

Point combine(double a, const Point& p, double b, const Point& q) {
  Point r{};
  for (int k = 0; k < Spline::max_components; ++k) r[k] = a * p[k] + b * q[k];
  return r;
}

void add_scaled(Point& r, double a, const Point& p) {
  for (int k = 0; k < Spline::max_components; ++k) r[k] += a * p[k];
}

}  // namespace

void Spline::add(double t, const Point& value, int components) {
  const auto at = std::lower_bound(ts_.begin(), ts_.end(), t);
  if (at != ts_.end() && *at == t) return;
  const auto i = at - ts_.begin();
  ts_.insert(at, t);
  values_.insert(values_.begin() + i, value);
  components_ = std::max(components_, components);
}

Spline::Point Spline::at(double t, Kind as) const {
  const std::size_t n = ts_.size();
  if (n == 1) return values_[0];
  if (as == Kind::cubic) {
    // The first and last points only shape the end pieces: the curve runs from point 1 to
    // point n − 2. (With two points POV-Ray gives their mean, with three the middle one.)
    if (n == 2) return combine(0.5, values_[0], 0.5, values_[1]);
    if (n == 3 || t <= ts_[1]) return values_[1];
    if (t >= ts_[n - 2]) return values_[n - 2];
  } else {
    if (t <= ts_.front()) return values_.front();
    if (t >= ts_.back()) return values_.back();
  }
  // The piece [t_i, t_{i+1}) holding t.
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(ts_.begin(), ts_.end(), t) - ts_.begin()) - 1;
  const double t0 = ts_[i], t1 = ts_[i + 1], h = t1 - t0;
  const double s = (t - t0) / h;
  switch (as) {
    case Kind::linear:
      return combine(1 - s, values_[i], s, values_[i + 1]);
    case Kind::quadratic: {
      if (n == 2) return combine(1 - s, values_[i], s, values_[i + 1]);
      // Lagrange's parabola through points j, j + 1, j + 2.
      const std::size_t j = std::min(i == 0 ? 0 : i - 1, n - 3);
      const double a = ts_[j], b = ts_[j + 1], c = ts_[j + 2];
      Point r{};
      add_scaled(r, (t - b) * (t - c) / ((a - b) * (a - c)), values_[j]);
      add_scaled(r, (t - a) * (t - c) / ((b - a) * (b - c)), values_[j + 1]);
      add_scaled(r, (t - a) * (t - b) / ((c - a) * (c - b)), values_[j + 2]);
      return r;
    }
    case Kind::cubic: {
      // Hermite on [t_i, t_{i+1}], 1 ≤ i ≤ n − 3: tangents (per unit of t) the mean of the
      // neighbouring chords' slopes, times h for the unit parameter s.
      auto tangent = [&](std::size_t k) {
        const double before = ts_[k] - ts_[k - 1], after = ts_[k + 1] - ts_[k];
        Point m{};
        for (int c = 0; c < max_components; ++c)
          m[c] = 0.5 * ((values_[k][c] - values_[k - 1][c]) / before + (values_[k + 1][c] - values_[k][c]) / after);
        return m;
      };
      const Point m0 = tangent(i), m1 = tangent(i + 1);
      const double s2 = s * s, s3 = s2 * s;
      const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
      Point r = combine(h00, values_[i], h01, values_[i + 1]);
      add_scaled(r, h10 * h, m0);
      add_scaled(r, h11 * h, m1);
      return r;
    }
    case Kind::natural:
      return natural_at(t);
  }
  return values_[i];
}

Spline::Point Spline::natural_at(double t) const {
  // The second derivatives M at the points solve, for 0 < k < n − 1,
  //   h_{k−1} M_{k−1} + 2 (h_{k−1} + h_k) M_k + h_k M_{k+1} = 6 (Δ_k / h_k − Δ_{k−1} / h_{k−1}),
  // with M_0 = M_{n−1} = 0 (Thomas's algorithm, one pass per component: the matrix is the
  // same for all). Solved per call: scenes evaluate splines a few thousand times at most.
  const std::size_t n = ts_.size();
  std::vector<double> h(n - 1), diag(n, 1.0), upper(n, 0.0);
  std::vector<Point> rhs(n, Point{}), m(n, Point{});
  for (std::size_t k = 0; k + 1 < n; ++k) h[k] = ts_[k + 1] - ts_[k];
  for (std::size_t k = 1; k + 1 < n; ++k) {
    diag[k] = 2 * (h[k - 1] + h[k]);
    upper[k] = h[k];
    for (int c = 0; c < max_components; ++c)
      rhs[k][c] = 6 * ((values_[k + 1][c] - values_[k][c]) / h[k] - (values_[k][c] - values_[k - 1][c]) / h[k - 1]);
  }
  // Forward elimination of the sub-diagonal h_{k−1} (row 0 is M_0 = 0).
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double lower = h[k - 1];
    const double f = k == 1 ? 0.0 : lower / diag[k - 1];  // row 0 has no upper entry to carry
    diag[k] -= f * upper[k - 1];
    for (int c = 0; c < max_components; ++c) rhs[k][c] -= f * rhs[k - 1][c];
  }
  for (std::size_t k = n - 2; k >= 1; --k) {
    for (int c = 0; c < max_components; ++c) m[k][c] = (rhs[k][c] - upper[k] * m[k + 1][c]) / diag[k];
    if (k == 1) break;
  }
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(ts_.begin(), ts_.end(), t) - ts_.begin()) - 1;
  const double a = (ts_[i + 1] - t) / h[i], b = (t - ts_[i]) / h[i];
  Point r = combine(a, values_[i], b, values_[i + 1]);
  const double ka = (a * a * a - a) * h[i] * h[i] / 6, kb = (b * b * b - b) * h[i] * h[i] / 6;
  add_scaled(r, ka, m[i]);
  add_scaled(r, kb, m[i + 1]);
  return r;
}

}  // namespace solidray
