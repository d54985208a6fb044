#include "scene/spline.hpp"

#include <gtest/gtest.h>

#include <random>

namespace solidray {
namespace {

Spline::Point p(double x, double y = 0, double z = 0) { return {x, y, z, 0, 0}; }

// Weights of unit impulses at non-uniform t — what the values were fitted to: POV-Ray 3.7's
// cubic_spline through t = 0, 1, 3, 4, 6 weighs its points at t = 1.5 by −0.140625, 0.9375,
// 0.25, −0.046875 (and its uniform pieces are Catmull–Rom's).
TEST(Spline, CubicWeightsArePovRays) {
  const double ts[] = {0, 1, 3, 4, 6};
  const double expected[] = {-0.140625, 0.9375, 0.25, -0.046875, 0};
  for (int k = 0; k < 5; ++k) {
    Spline s;
    s.kind = Spline::Kind::cubic;
    for (int i = 0; i < 5; ++i) s.add(ts[i], p(i == k ? 1 : 0), 3);
    EXPECT_NEAR(s.at(1.5)[0], expected[k], 1e-12) << "point " << k;
  }
  Spline u;
  u.kind = Spline::Kind::cubic;
  for (int i = 0; i < 5; ++i) u.add(i, p(i == 1 ? 1 : 0), 3);
  EXPECT_NEAR(u.at(1.25)[0], 0.8671875, 1e-12);  // Catmull–Rom: 1 − 2.5 s² + 1.5 s³ at s = 1/4
}

// Every kind passes through its points (cubic: all but the first and last), is continuous,
// and stays at the ends' values beyond them.
TEST(Spline, PassesThroughItsPointsAndIsContinuous) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-5, 5), gap(0.2, 3);
  for (const auto kind : {Spline::Kind::linear, Spline::Kind::quadratic, Spline::Kind::cubic, Spline::Kind::natural}) {
    Spline s;
    s.kind = kind;
    std::vector<double> ts;
    double t = u(rng);
    for (int i = 0; i < 7; ++i, t += gap(rng)) {
      ts.push_back(t);
      s.add(t, p(u(rng), u(rng), u(rng)), 3);
    }
    const std::size_t first = kind == Spline::Kind::cubic ? 1 : 0, last = ts.size() - 1 - first;
    for (std::size_t i = first; i <= last; ++i) {
      const Spline::Point at = s.at(ts[i]);
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(s.at(ts[i] - 1e-9)[c], at[c], 1e-6) << "kind " << int(kind) << " point " << i;
        EXPECT_NEAR(s.at(ts[i] + 1e-9)[c], at[c], 1e-6) << "kind " << int(kind) << " point " << i;
      }
    }
    EXPECT_EQ(s.at(ts[first] - 10), s.at(ts[first]));
    EXPECT_EQ(s.at(ts[last] + 10), s.at(ts[last]));
  }
}

// The natural spline has zero second derivative at its ends and is C² inside.
TEST(Spline, NaturalSplineIsC2WithFreeEnds) {
  Spline s;
  s.kind = Spline::Kind::natural;
  const double ts[] = {0, 1, 3, 4, 7};
  const double ys[] = {0, 2, -1, 1, 0};
  for (int i = 0; i < 5; ++i) s.add(ts[i], p(ys[i]), 2);
  auto second = [&](double t) {
    const double h = 1e-4;
    return (s.at(t + h)[0] - 2 * s.at(t)[0] + s.at(t - h)[0]) / (h * h);
  };
  EXPECT_NEAR(second(0 + 2e-4), 0, 1e-2);
  EXPECT_NEAR(second(7 - 2e-4), 0, 1e-2);
  for (double t : {1.0, 3.0, 4.0}) EXPECT_NEAR(second(t - 2e-4), second(t + 2e-4), 2e-2) << t;
}

}  // namespace
}  // namespace solidray
