// crackle's form, metric, offset and solid: the definitions (checked against POV-Ray 3.7's
// statistics, since its cells are its own), and their parsing.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "scene/noise_patterns.hpp"
#include "scene/parser_test_support.hpp"

namespace solidray {
namespace {

struct Stats {
  double mean = 0, deviation = 0, least = INFINITY, most = -INFINITY;
};

// Over 3000 random points of [−10, 10]³, as the POV-Ray probe sampled its function patterns.
Stats stats(const CrackleParams& c) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-10, 10);
  double sum = 0, sum2 = 0;
  Stats s;
  const int n = 3000;
  for (int i = 0; i < n; ++i) {
    const Vec3 p{coordinate(random), coordinate(random), coordinate(random)};
    const double v = crackle_value(c, p);
    sum += v;
    sum2 += v * v;
    s.least = std::min(s.least, v);
    s.most = std::max(s.most, v);
  }
  s.mean = sum / n;
  s.deviation = std::sqrt(sum2 / n - s.mean * s.mean);
  return s;
}

CrackleParams with_form(double a, double b, double c) {
  CrackleParams p;
  p.form = {a, b, c};
  return p;
}

TEST(Crackle, TheDefaultFormIsTheSecondDistanceLessTheFirst) {
  for (const Vec3& p : {Vec3{0.3, 0.7, 1.1}, Vec3{-4.2, 2.5, 7.9}, Vec3{10.01, -3.3, 0.5}}) {
    double d1 = 0, d2 = 0;
    crackle_distances(p, d1, d2);
    EXPECT_NEAR(crackle_value(CrackleParams{}, p), std::clamp(d2 - d1, 0.0, 1.0), 1e-12);
    EXPECT_NEAR(crackle_value(with_form(1, 0, 0), p), std::min(d1, 1.0), 1e-12);
  }
}

TEST(Crackle, DistancesMetricsAndOffsetAgreeWithPovRaysStatistics) {
  // POV-Ray 3.7 over 3000 random points (mean, deviation): d1 0.5124 0.1765, d2 0.7143
  // 0.1433, d3 0.8414 0.1207; d1 under metric 1: 0.7287, metric 3: 0.4630.
  EXPECT_NEAR(stats(with_form(1, 0, 0)).mean, 0.5124, 0.02);
  EXPECT_NEAR(stats(with_form(1, 0, 0)).deviation, 0.1765, 0.02);
  EXPECT_NEAR(stats(with_form(0, 1, 0)).mean, 0.7143, 0.02);
  EXPECT_NEAR(stats(with_form(0, 0, 1)).mean, 0.8414, 0.02);
  CrackleParams manhattan = with_form(1, 0, 0), cubic = with_form(1, 0, 0);
  manhattan.metric = 1;
  cubic.metric = 3;
  EXPECT_NEAR(stats(manhattan).mean, 0.7287, 0.03);
  EXPECT_NEAR(stats(cubic).mean, 0.4630, 0.02);
  // offset 0.5, a fourth coordinate: POV-Ray's least d1 0.5002 (√(0.0143² + 0.25)), mean
  // 0.7266; with metric 1 it adds: least 0.5240.
  CrackleParams offset = with_form(1, 0, 0);
  offset.offset = 0.5;
  const Stats o = stats(offset);
  EXPECT_GE(o.least, 0.5);
  EXPECT_LT(o.least, 0.51);
  EXPECT_NEAR(o.mean, 0.7266, 0.02);
  manhattan.offset = 0.5;
  EXPECT_GE(stats(manhattan).least, 0.5);
  // Values are clamped to [0, 1]: POV-Ray's form <−1, 0, 0> is 0 everywhere, <2, 0, 0>
  // reaches 1.
  EXPECT_EQ(stats(with_form(-1, 0, 0)).most, 0);
  EXPECT_EQ(stats(with_form(2, 0, 0)).most, 1);
}

TEST(Crackle, SolidIsOneNoiseValuePerCell) {
  CrackleParams solid;
  solid.solid = true;
  // POV-Ray: mean 0.5041, deviation 0.1207 (noise-like, not uniform).
  const Stats s = stats(solid);
  EXPECT_NEAR(s.mean, 0.504, 0.03);
  EXPECT_NEAR(s.deviation, 0.121, 0.03);
  // Constant inside a cell: near a point, away from the cell's borders (d2 − d1 large).
  const Vec3 p{0.3, 0.7, 1.1};
  double d1 = 0, d2 = 0;
  crackle_distances(p, d1, d2);
  const double step = 0.25 * (d2 - d1);
  EXPECT_EQ(crackle_value(solid, p), crackle_value(solid, p + Vec3(step, -step, 0) * 0.5));
}

TEST(Crackle, ParsesItsModifiersWithoutWarnings) {
  const auto d = parse(
      "sphere { 0, 1 pigment { crackle form <1, 0.5, 0> metric 3 offset 0.25 solid } }\n"
      "sphere { 0, 1 normal { crackle 0.5 form <1, 0, 0> scale 0.2 } }");
  EXPECT_TRUE(d.warnings.empty()) << d.warnings[0];
  const CrackleParams& c = d.objects[0].texture->pigment.crackle;
  EXPECT_EQ(c.form, Vec3(1, 0.5, 0));
  EXPECT_EQ(c.metric, 3);
  EXPECT_EQ(c.offset, 0.25);
  EXPECT_TRUE(c.solid);
  EXPECT_EQ(d.objects[1].texture->normal.crackle.form, Vec3(1, 0, 0));
  const InputError e = parse_error("sphere { 0, 1 pigment { crackle metric 0 } }");
  EXPECT_TRUE(contains(e.what(), "crackle's metric (the power of its distances) must be above 0")) << e.what();
  EXPECT_EQ(e.loc().column, 40);
}

}  // namespace
}  // namespace solidray
