#include "core/polynomial_roots.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// Coefficients (highest degree first) of lead·∏(t − r_i).
std::vector<double> from_roots(const std::vector<double>& r, double lead = 1) {
  std::vector<double> c{lead};
  for (double root : r) {
    c.push_back(0);
    for (std::size_t i = c.size() - 1; i > 0; --i) c[i] -= root * c[i - 1];
  }
  return c;
}

void expect_roots(const double* got, int n, std::vector<double> want, double tolerance) {
  std::sort(want.begin(), want.end());
  ASSERT_EQ(n, static_cast<int>(want.size()));
  for (int i = 0; i < n; ++i)
    EXPECT_NEAR(got[i], want[i], tolerance * std::max(1.0, std::abs(want[i]))) << "root " << i;
  for (int i = 1; i < n; ++i) EXPECT_LE(got[i - 1], got[i]);
}

TEST(SolveCubic, ThreeKnownRoots) {
  const auto c = from_roots({1, 2, 3});
  double r[3];
  expect_roots(r, solve_cubic(c.data(), r), {1, 2, 3}, 1e-14);
}

TEST(SolveCubic, OneRealRoot) {
  const double c[4] = {1, 0, 1, -2};  // (t − 1)(t² + t + 2)
  double r[3];
  expect_roots(r, solve_cubic(c, r), {1}, 1e-15);
}

TEST(SolveCubic, DoubleAndTripleRoots) {
  double r[3];
  auto c = from_roots({2, 2, -1});
  expect_roots(r, solve_cubic(c.data(), r), {-1, 2, 2}, 1e-7);
  c = from_roots({0.5, 0.5, 0.5});
  expect_roots(r, solve_cubic(c.data(), r), {0.5, 0.5, 0.5}, 1e-5);
}

TEST(SolveCubic, WidelySeparatedRootsKeepTheirRelativePrecision) {
  const auto c = from_roots({1e-6, 1, 1e5}, 3);
  double r[3];
  const int n = solve_cubic(c.data(), r);
  ASSERT_EQ(n, 3);
  EXPECT_NEAR(r[0], 1e-6, 1e-18);
  EXPECT_NEAR(r[1], 1, 1e-13);
  EXPECT_NEAR(r[2], 1e5, 1e-9);
}

TEST(SolveCubic, LeadingZeroIsAQuadratic) {
  const double c[4] = {0, 1, -3, 2};
  double r[3];
  expect_roots(r, solve_cubic(c, r), {1, 2}, 1e-15);
}

TEST(SolveCubic, RandomRoots) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-10, 10);
  double r[3];
  for (int i = 0; i < 2000; ++i) {
    const std::vector<double> want{u(rng), u(rng), u(rng)};
    auto sorted = want;
    std::sort(sorted.begin(), sorted.end());
    if (sorted[1] - sorted[0] < 1e-3 || sorted[2] - sorted[1] < 1e-3) continue;
    const auto c = from_roots(want, u(rng) + 20);
    expect_roots(r, solve_cubic(c.data(), r), want, 1e-9);
  }
}

TEST(SolveQuartic, FourKnownRoots) {
  const auto c = from_roots({-2, -1, 1, 3});
  double r[4];
  expect_roots(r, solve_quartic(c.data(), r), {-2, -1, 1, 3}, 1e-14);
}

TEST(SolveQuartic, TwoRealRootsAndAComplexPair) {
  // (t − 1)(t + 4)(t² + 1)
  const auto real = from_roots({1, -4});
  const double c[5] = {1, real[1], real[2] + 1, real[1], real[2]};
  double r[4];
  expect_roots(r, solve_quartic(c, r), {-4, 1}, 1e-14);
}

TEST(SolveQuartic, NoRealRoots) {
  const double c[5] = {1, 0, 2, 0, 1.5};  // t⁴ + 2t² + 1.5 > 0
  double r[4];
  EXPECT_EQ(solve_quartic(c, r), 0);
}

TEST(SolveQuartic, BiquadraticAndDoubleRoots) {
  double r[4];
  auto c = from_roots({-2, -1, 1, 2});  // q = 0 exactly
  expect_roots(r, solve_quartic(c.data(), r), {-2, -1, 1, 2}, 1e-14);
  c = from_roots({1, 1, 3, 3});  // two tangent crossings
  expect_roots(r, solve_quartic(c.data(), r), {1, 1, 3, 3}, 1e-7);
  c = from_roots({-0.5, 0.25, 0.25, 2});
  expect_roots(r, solve_quartic(c.data(), r), {-0.5, 0.25, 0.25, 2}, 1e-7);
}

TEST(SolveQuartic, BiquadraticWhoseResolventRootIsZeroUpToRounding) {
  // x⁴ + 15.5x² − 3.9375: q = 0, so the resolvent's largest root is 0, computed as a tiny
  // positive number; w − v = q/u is then meaningless and v, w must come from v + w, v·w.
  // (A torus hit straight down through the tube's centre circle gives this quartic.)
  const double c[5] = {1, 0, 15.5, 0, 7.75 * 7.75 - 64};
  double r[4];
  expect_roots(r, solve_quartic(c, r), {-0.5, 0.5}, 1e-15);
}

TEST(SolveQuartic, WidelySeparatedRoots) {
  const auto c = from_roots({-1e3, 1e-3, 1, 10}, 0.5);
  double r[4];
  const int n = solve_quartic(c.data(), r);
  ASSERT_EQ(n, 4);
  EXPECT_NEAR(r[0], -1e3, 1e-10);
  EXPECT_NEAR(r[1], 1e-3, 1e-15);
  EXPECT_NEAR(r[2], 1, 1e-13);
  EXPECT_NEAR(r[3], 10, 1e-12);
}

TEST(SolveQuartic, LowerDegreeCases) {
  double r[4];
  const double cubic[5] = {0, 1, -6, 11, -6};
  expect_roots(r, solve_quartic(cubic, r), {1, 2, 3}, 1e-13);
  const auto zero_root = from_roots({0, 1, 2, 3});  // constant term exactly 0
  expect_roots(r, solve_quartic(zero_root.data(), r), {0, 1, 2, 3}, 1e-14);
}

TEST(SolveQuartic, RandomRoots) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-3, 3);
  double r[4];
  for (int i = 0; i < 5000; ++i) {
    const std::vector<double> want{u(rng), u(rng), u(rng), u(rng)};
    auto sorted = want;
    std::sort(sorted.begin(), sorted.end());
    bool separated = true;
    for (int k = 0; k < 3; ++k) separated = separated && sorted[k + 1] - sorted[k] > 1e-2;
    if (!separated) continue;
    const auto c = from_roots(want, 0.5 + std::abs(u(rng)));
    expect_roots(r, solve_quartic(c.data(), r), want, 1e-9);
    if (::testing::Test::HasFailure()) break;
  }
}

TEST(SolveQuartic, RandomRootsWithAComplexPair) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(-3, 3);
  double r[4];
  for (int i = 0; i < 5000; ++i) {
    const double r0 = u(rng), r1 = u(rng), re = u(rng), im = 0.05 + std::abs(u(rng));
    if (std::abs(r0 - r1) < 1e-2) continue;
    // (t − r0)(t − r1)(t² − 2re·t + re² + im²)
    const auto real = from_roots({r0, r1});
    const double s = -2 * re, p = re * re + im * im;
    const double c[5] = {1, real[1] + s, real[2] + real[1] * s + p, real[2] * s + real[1] * p, real[2] * p};
    expect_roots(r, solve_quartic(c, r), {r0, r1}, 1e-9);
    if (::testing::Test::HasFailure()) break;
  }
}

// first_quartic_root against the known roots of random quartics: with four real roots
// (pairwise at least 1e-3 apart) or two and a complex pair, a random leading coefficient
// of either sign, and a random interval, it must find exactly the smallest root past lo
// inside [lo, hi] (all roots here are simple, so each is a crossing), or report none.
// Tolerance 1e-10·max(1, |root|): the roots of the rounded coefficients move by about
// ε·Σ|c_i||t|^i / |f'(root)| ≲ 1e-12 for this separation.
TEST(FirstQuarticRoot, KnownRoots) {
  double root = 0;
  const auto c = from_roots({-1, 0.5, 2, 3});
  ASSERT_EQ(first_quartic_root(c.data(), -5, 5, root), 1);
  EXPECT_NEAR(root, -1, 1e-14);
  ASSERT_EQ(first_quartic_root(c.data(), 0, 5, root), 1);  // starts between two roots (f < 0)
  EXPECT_NEAR(root, 0.5, 1e-14);
  ASSERT_EQ(first_quartic_root(c.data(), 0.6, 2.5, root), 1);
  EXPECT_NEAR(root, 2, 1e-14);
  EXPECT_EQ(first_quartic_root(c.data(), 3.5, 50, root), 0);
  EXPECT_EQ(first_quartic_root(c.data(), 0.6, 1.9, root), 0);
  ASSERT_EQ(first_quartic_root(c.data(), 2, 5, root), 1);  // a root at lo is lo
  EXPECT_EQ(root, 2);
  // A negative leading coefficient, and no real roots at all.
  const auto neg = from_roots({-1, 0.5, 2, 3}, -2);
  ASSERT_EQ(first_quartic_root(neg.data(), 0.6, 5, root), 1);
  EXPECT_NEAR(root, 2, 1e-14);
  const double none[5] = {1, 0, 2, 0, 1};  // (t² + 1)²
  EXPECT_EQ(first_quartic_root(none, -10, 10, root), 0);
  // Degenerate input is undecided (the caller solves the whole polynomial).
  const double cubic[5] = {0, 1, 0, 0, -1};
  EXPECT_EQ(first_quartic_root(cubic, -10, 10, root), -1);
  EXPECT_EQ(first_quartic_root(c.data(), -inf, 10, root), -1);
}

TEST(FirstQuarticRoot, RandomRootsAndIntervals) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u(-3, 3);
  int found = 0;
  for (int i = 0; i < 200000; ++i) {
    std::vector<double> real;
    std::vector<double> c;
    const double lead = (u(rng) < 0 ? -1 : 1) * (0.2 + std::abs(u(rng)));
    if (i % 2 == 0) {
      real = {u(rng), u(rng), u(rng), u(rng)};
      c = from_roots(real, lead);
    } else {
      real = {u(rng), u(rng)};
      const double re = u(rng), im = 0.05 + std::abs(u(rng));
      const auto r2 = from_roots(real, lead);
      const double s = -2 * re, p = re * re + im * im;  // × (t² + s·t + p)
      c = {r2[0], r2[1] + r2[0] * s, r2[2] + r2[1] * s + r2[0] * p, r2[2] * s + r2[1] * p, r2[2] * p};
    }
    std::sort(real.begin(), real.end());
    bool separated = true;
    for (std::size_t k = 0; k + 1 < real.size(); ++k) separated = separated && real[k + 1] - real[k] > 1e-3;
    if (!separated) continue;
    double lo = u(rng) * 1.3, hi = u(rng) * 1.3;
    if (lo > hi) std::swap(lo, hi);
    double want = inf;
    for (double r : real)
      if (r >= lo && r <= hi) {
        want = r;
        break;
      }
    // A root within rounding of an end may fall either side of it: not a fair case.
    bool near_end = false;
    for (double r : real) near_end = near_end || std::abs(r - lo) < 1e-9 || std::abs(r - hi) < 1e-9;
    if (near_end) continue;
    double root = 0;
    const int n = first_quartic_root(c.data(), lo, hi, root);
    if (std::isfinite(want)) {
      ASSERT_EQ(n, 1) << "i=" << i << " lo=" << lo << " hi=" << hi << " want " << want;
      ASSERT_NEAR(root, want, 1e-10 * std::max(1.0, std::abs(want))) << "i=" << i << " lo=" << lo << " hi=" << hi;
      ++found;
    } else {
      ASSERT_EQ(n, 0) << "i=" << i << " lo=" << lo << " hi=" << hi << " found " << root;
    }
  }
  EXPECT_GT(found, 20000);
}

// Two roots δ apart (a ray grazing the torus's tube): the pair must never be missed while
// the quartic visibly dips below zero between them (δ ≥ 1e-6 here: a dip of about
// (δ/2)²·|other factors| ≥ 1e-13, well above the rounding of f, ~1e-15). Undecided (−1,
// the caller then solves the whole quartic) is allowed; a wrong "none" is not.
TEST(FirstQuarticRoot, CloseRootPairsAreNeverMissed) {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> u(-2, 2), e(-6, -3);
  int undecided = 0, cases = 0;
  for (int i = 0; i < 100000; ++i) {
    const double a = u(rng), delta = std::pow(10.0, e(rng));
    double other0 = u(rng), other1 = u(rng);
    if (std::abs(other0 - a) < 0.1 || std::abs(other1 - a) < 0.1 || std::abs(other0 - other1) < 1e-3) continue;
    const double lo = a - 0.05 - 0.5 * std::abs(u(rng)), hi = a + 0.05 + 0.5 * std::abs(u(rng));
    // the first root at or past lo
    double want = a;
    for (double r : {other0, other1})
      if (r >= lo && r < want) want = r;
    if (std::abs(want - lo) < 1e-9) continue;
    const auto c = from_roots({a, a + delta, other0, other1}, 1 + std::abs(u(rng)));
    ++cases;
    double root = 0;
    const int n = first_quartic_root(c.data(), lo, hi, root);
    ASSERT_NE(n, 0) << "missed a pair " << delta << " apart at " << a << ", lo=" << lo;
    if (n < 0) {
      ++undecided;
      continue;
    }
    // No solver can beat the conditioning: the rounded coefficients (and the rounding of f
    // itself, about ε·Σ|c_i||t|^i) move the root by that over |f'(root)|, which is small
    // for a close pair. Allowed: 100 times that, plus 1e-12.
    double magnitude = 0, slope = c[0];
    for (int k = 0; k <= 4; ++k) magnitude = magnitude * std::abs(want) + std::abs(c[k]);
    for (double r : {a, a + delta, other0, other1})
      if (r != want) slope *= want - r;
    const double tolerance = 1e-12 + 100 * std::numeric_limits<double>::epsilon() * magnitude / std::abs(slope);
    ASSERT_NEAR(root, want, tolerance) << "δ=" << delta << " lo=" << lo;
  }
  EXPECT_GT(cases, 50000);
  EXPECT_LT(undecided, cases / 100);
}

TEST(SolvePolynomialSturm, KnownRootsInAnInterval) {
  const auto c = from_roots({-3, -1, 0.5, 2, 4});
  double r[5];
  expect_roots(r, solve_polynomial_sturm(c.data(), 5, -inf, inf, r), {-3, -1, 0.5, 2, 4}, 1e-13);
  expect_roots(r, solve_polynomial_sturm(c.data(), 5, -1.5, 3, r), {-1, 0.5, 2}, 1e-13);
  EXPECT_EQ(solve_polynomial_sturm(c.data(), 5, 5, 10, r), 0);
}

TEST(SolvePolynomialSturm, DoubleRootIsFoundOnce) {
  const auto c = from_roots({1, 1, 2, -1});
  double r[4];
  const int n = solve_polynomial_sturm(c.data(), 4, -inf, inf, r);
  ASSERT_EQ(n, 3);
  EXPECT_NEAR(r[0], -1, 1e-12);
  EXPECT_NEAR(r[1], 1, 1e-6);  // even multiplicity: located by the count, no sign change
  EXPECT_NEAR(r[2], 2, 1e-12);
}

TEST(SolvePolynomialSturm, RootAtTheIntervalEnds) {
  const auto c = from_roots({1, 2, 3});
  double r[3];
  expect_roots(r, solve_polynomial_sturm(c.data(), 3, 1, 3, r), {1, 2, 3}, 1e-14);
}

TEST(SolvePolynomialSturm, LeadingZerosAndBadDegrees) {
  const double c[4] = {0, 0, 2, -4};
  double r[3];
  expect_roots(r, solve_polynomial_sturm(c, 3, -inf, inf, r), {2}, 1e-15);
  EXPECT_EQ(solve_polynomial_sturm(c, 0, -inf, inf, r), 0);
}

TEST(SolvePolynomialSturm, RandomPolynomialsUpToDegreeSeven) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u(-4, 4);
  double r[7];
  for (int degree = 1; degree <= 7; ++degree) {
    for (int i = 0; i < 400; ++i) {
      std::vector<double> want(degree);
      for (double& w : want) w = u(rng);
      auto sorted = want;
      std::sort(sorted.begin(), sorted.end());
      bool separated = true;
      for (int k = 0; k + 1 < degree; ++k) separated = separated && sorted[k + 1] - sorted[k] > 0.05;
      if (!separated) continue;
      const auto c = from_roots(want, 0.25 + std::abs(u(rng)));
      expect_roots(r, solve_polynomial_sturm(c.data(), degree, -inf, inf, r), want, 1e-9);
      if (::testing::Test::HasFailure()) return;
    }
  }
}

TEST(SolvePolynomialSturm, AgreesWithTheQuarticOnRandomCoefficients) {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> u(-1, 1);
  double a[4], b[4];
  for (int i = 0; i < 3000; ++i) {
    const double c[5] = {1, u(rng), u(rng), u(rng), u(rng) * 0.2};
    const int na = solve_quartic(c, a);
    const int nb = solve_polynomial_sturm(c, 4, -inf, inf, b);
    // Near-double roots may be reported as a pair by one and not at all by the other; only
    // compare well-separated cases.
    bool separated = true;
    for (int k = 0; k + 1 < nb; ++k) separated = separated && b[k + 1] - b[k] > 1e-3;
    for (int k = 0; k + 1 < na; ++k) separated = separated && a[k + 1] - a[k] > 1e-3;
    if (!separated) continue;
    ASSERT_EQ(na, nb) << "case " << i;
    for (int k = 0; k < na; ++k) EXPECT_NEAR(a[k], b[k], 1e-10);
  }
}

TEST(QuadraticNonpositiveIntervals, AllCases) {
  double lo[2], hi[2];
  ASSERT_EQ(quadratic_nonpositive_intervals(1, -3, 2, lo, hi), 1);  // between 1 and 2
  EXPECT_DOUBLE_EQ(lo[0], 1);
  EXPECT_DOUBLE_EQ(hi[0], 2);
  ASSERT_EQ(quadratic_nonpositive_intervals(-1, 3, -2, lo, hi), 2);  // outside 1 and 2
  EXPECT_EQ(lo[0], -inf);
  EXPECT_DOUBLE_EQ(hi[0], 1);
  EXPECT_DOUBLE_EQ(lo[1], 2);
  EXPECT_EQ(hi[1], inf);
  EXPECT_EQ(quadratic_nonpositive_intervals(1, 0, 1, lo, hi), 0);    // always positive
  EXPECT_EQ(quadratic_nonpositive_intervals(1, -2, 1, lo, hi), 0);   // tangent from outside
  ASSERT_EQ(quadratic_nonpositive_intervals(-1, 0, -1, lo, hi), 1);  // always negative
  EXPECT_EQ(lo[0], -inf);
  EXPECT_EQ(hi[0], inf);
  ASSERT_EQ(quadratic_nonpositive_intervals(0, 2, -4, lo, hi), 1);  // linear, rising
  EXPECT_EQ(lo[0], -inf);
  EXPECT_DOUBLE_EQ(hi[0], 2);
  ASSERT_EQ(quadratic_nonpositive_intervals(0, -2, 4, lo, hi), 1);  // linear, falling
  EXPECT_DOUBLE_EQ(lo[0], 2);
  EXPECT_EQ(hi[0], inf);
  EXPECT_EQ(quadratic_nonpositive_intervals(0, 0, 1, lo, hi), 0);
  EXPECT_EQ(quadratic_nonpositive_intervals(0, 0, -1, lo, hi), 1);
}

TEST(QuadraticNonpositiveIntervals, NearlyLinearKeepsTheNearRootPrecise) {
  // a tiny: one root near 2 and one far away; the near one must not lose digits.
  double lo[2], hi[2];
  ASSERT_EQ(quadratic_nonpositive_intervals(1e-14, -2, 4, lo, hi), 1);
  EXPECT_NEAR(lo[0], 2 + 2e-14, 1e-15);  // the exact root, not the linear 2
  EXPECT_GT(hi[0], 1e13);
}

}  // namespace
}  // namespace solidray
