// The numerical slope of value-pattern normals: POV-Ray's tetrahedron of samples, the step
// `accuracy`, slope_map's heights; and their parsing and errors.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "scene/material.hpp"
#include "scene/parser.hpp"
#include "scene/parser_test_support.hpp"
#include "scene/slope_map.hpp"

namespace solidray {
namespace {

constexpr double pi = std::numbers::pi;

// normal { gradient x Amount sine_wave accuracy Delta }: v = ½(1 + sin 2πx).
Normal sine_gradient(double amount, double delta) {
  Normal n;
  n.kind = PatternKind::gradient;
  n.gradient_axis = {1, 0, 0};
  n.wave = WaveType::sine;
  n.amount = amount;
  n.accuracy = delta;
  return n;
}

// The tilt −n_x/n_y of the normal +y perturbed at x.
double tilt_at(const Normal& normal, double x) {
  const Vec3 p = normal.perturb({0, 1, 0}, {x, 0.25, 0.4});
  return -p.x / p.y;
}

TEST(NormalSlope, ALinearPatternTiltsByTwoFifteenthsWhateverTheAccuracy) {
  for (double delta : {0.001, 0.02, 0.1, 0.3}) {
    Normal n;
    n.kind = PatternKind::gradient;
    n.gradient_axis = {1, 0, 0};
    n.amount = 1;
    n.accuracy = delta;
    n.transform(Transform::scale({10, 10, 10}));  // v = x/10 over [0, 10): no wrap nearby
    // ∇v = (0.1, 0, 0) in world units, but the tilt is taken in pattern space: 2/15.
    EXPECT_NEAR(tilt_at(n, 3.3), 2.0 / 15, 1e-9) << delta;
  }
}

TEST(NormalSlope, TheTetrahedronShiftsAndDampsASineAsPovRaysDoes) {
  // Σ tₓ·v(x + δtₓ) over POV-Ray's corners (tₓ = 2√2/3, −√2/3, −√2/3, 0): the derivative of
  // the sine moved by δ/(3√2) and damped by |Σ tₓ e^{2πiδtₓ}|/((4/3)·2πδ) — measured from
  // POV-Ray 3.7 as 0.8735 and 0.04714 for δ = 0.2 (the phase is the sine's, in turns).
  const double delta = 0.2, amount = 0.1;
  const Normal n = sine_gradient(amount, delta);
  const double peak = 2.0 / 15 * amount * pi;  // the exact derivative's amplitude
  // Fit tilt(x) = a cos 2πx + b sin 2πx over one period.
  double a = 0, b = 0;
  const int samples = 400;
  for (int i = 0; i < samples; ++i) {
    const double x = (i + 0.5) / samples;
    const double t = tilt_at(n, x);
    a += 2 * t * std::cos(2 * pi * x) / samples;
    b += 2 * t * std::sin(2 * pi * x) / samples;
  }
  // The tilt is −n_x/n_y exactly: no normalisation error.
  EXPECT_NEAR(std::hypot(a, b) / peak, 0.87350, 2e-4);
  EXPECT_NEAR(std::atan2(b, a) / (2 * pi), -0.04714, 2e-4);  // cos 2π(x + 0.04714)
  // Along y (a plane facing x): corners' y = −⅓ three times, 1 once: moved by δ/3.
  Normal ny = sine_gradient(amount, delta);
  ny.gradient_axis = {0, 1, 0};
  double ay = 0, by = 0;
  for (int i = 0; i < samples; ++i) {
    const double y = (i + 0.5) / samples;
    const Vec3 p = ny.perturb({1, 0, 0}, {0.3, y, 0.7});
    ay += 2 * (-p.y / p.x) * std::cos(2 * pi * y) / samples;
    by += 2 * (-p.y / p.x) * std::sin(2 * pi * y) / samples;
  }
  EXPECT_NEAR(std::atan2(by, ay) / (2 * pi), -delta / 3, 2e-4);
}

TEST(NormalSlope, TheDefaultAccuracyIsPovRays) {
  Normal n;
  EXPECT_EQ(n.accuracy, 0.02);
  const auto d = parse("sphere { 0, 1 normal { granite 0.7 accuracy 0.1 } }\nsphere { 0, 1 normal { granite } }");
  EXPECT_TRUE(d.warnings.empty()) << d.warnings[0];
  EXPECT_EQ(d.objects[0].texture->normal.accuracy, 0.1);
  EXPECT_EQ(d.objects[1].texture->normal.accuracy, 0.02);
}

TEST(NormalSlope, ANonPositiveAccuracyIsAnError) {
  const InputError e = parse_error("sphere { 0, 1 normal { granite 0.7\n accuracy 0 } }");
  EXPECT_NE(std::string(e.what()).find("accuracy (the step of its numerical slope) must be above 0"), std::string::npos)
      << e.what();
  EXPECT_EQ(e.loc().line, 2);
  EXPECT_EQ(e.loc().column, 11);
}

TEST(SlopeMap, HermiteBetweenEntriesWithSlopesPerUnitOfTheInterval) {
  // The maps of the POV-Ray measurements (slope_map.hpp).
  const SlopeMap identity{{0, 0, 1}, {1, 1, 1}};
  const SlopeMap smooth{{0, 0, 0}, {1, 1, 0}};
  const SlopeMap two{{0, 0, 1}, {0.5, 1, 1}, {1, 0, -1}};
  const SlopeMap inner{{0.25, 0, 1}, {0.75, 1, 1}};
  for (double v : {0.1, 0.37, 0.8}) {
    EXPECT_NEAR(slope_map_height(identity, v), v, 1e-12);
    EXPECT_NEAR(slope_map_height(smooth, v), v * v * (3 - 2 * v), 1e-12);
  }
  // Slopes of 1 per half interval: a straight line of slope 2 in v.
  EXPECT_NEAR(slope_map_height(two, 0.2), 0.4, 1e-12);
  // Second interval: 1 → 0 with slopes 1 and −1 (per t): h(t) = H00 + H10 − H11.
  const double t = 0.3;
  EXPECT_NEAR(slope_map_height(two, 0.5 + 0.5 * t),
              (2 * t * t * t - 3 * t * t + 1) + (t * t * t - 2 * t * t + t) - (t * t * t - t * t), 1e-12);
  // Flat outside the entries.
  EXPECT_EQ(slope_map_height(inner, 0.1), 0);
  EXPECT_EQ(slope_map_height(inner, 0.9), 1);
  EXPECT_NEAR(slope_map_height(inner, 0.5), 0.5, 1e-12);
  // Equal values: a sharp switch, the later entry from its value on.
  const SlopeMap sharp{{0, 0, 1}, {0.5, 1, 1}, {0.5, 1, -1}, {1, 0, -1}};
  EXPECT_NEAR(slope_map_height(sharp, 0.5), 1, 1e-12);
  EXPECT_TRUE(std::isfinite(slope_map_height(sharp, 0.75)));
  EXPECT_EQ(slope_map_height(sharp, std::nan("")), 0);
}

TEST(SlopeMap, TheNormalTiltsByTheHeightsSlope) {
  // gradient x 1 slope_map { [0 <0, 0>] [1 <1, 0>] }: h = 3v² − 2v³, h' = 6v(1 − v); the
  // tilt is (2/15)·h' as the tetrahedron estimates it (δ = 0.001): POV-Ray's tilts/(2/15).
  Normal n;
  n.kind = PatternKind::gradient;
  n.gradient_axis = {1, 0, 0};
  n.amount = 1;
  n.accuracy = 0.001;
  n.slope_map = {{0, 0, 0}, {1, 1, 0}};
  const double povray[4][2] = {{0.025, 0.1476}, {0.475, 1.4962}, {0.775, 1.0456}, {0.975, 0.1451}};
  for (const auto& [x, expected] : povray) EXPECT_NEAR(tilt_at(n, x) / (2.0 / 15), expected, 3e-4) << x;
  // Below the first and above the last entry the height is flat: no tilt.
  n.slope_map = {{0.25, 0, 1}, {0.75, 1, 1}};
  EXPECT_NEAR(tilt_at(n, 0.1), 0, 1e-12);
  EXPECT_NEAR(tilt_at(n, 0.5) / (2.0 / 15), 2, 1e-6);
}

TEST(SlopeMap, ParsesEntriesWithOrWithoutCommasAndSortsThem) {
  const auto d = parse(
      "sphere { 0, 1 normal { gradient x 1 slope_map { [0 <0, 1>] [1, <1, 1>] } } }\n"
      "sphere { 0, 1 normal { gradient x slope_map { [1 <1, 0>] [0 <0, 0.5>] } } }");
  ASSERT_EQ(d.objects.size(), 2u);
  const SlopeMap& a = d.objects[0].texture->normal.slope_map;
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[1], (SlopeMapEntry{1, 1, 1}));
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_NE(d.warnings[0].find("slope_map entries are not in increasing order"), std::string::npos);
  EXPECT_EQ(d.objects[1].texture->normal.slope_map[0], (SlopeMapEntry{0, 0, 0.5}));
}

TEST(SlopeMap, BadEntriesAreErrorsAtTheirPlace) {
  const InputError empty = parse_error("sphere { 0, 1 normal { gradient x slope_map { } } }");
  EXPECT_NE(std::string(empty.what()).find("a slope_map needs at least one entry"), std::string::npos);
  const InputError open = parse_error("sphere { 0, 1 normal { gradient x slope_map { [0 <0, 1> } } }");
  EXPECT_NE(std::string(open.what()).find("']'"), std::string::npos) << open.what();
}

}  // namespace
}  // namespace solidray
