// Pattern values at hand-computed points, the wave shapes, colour-map interpolation and the
// noise's range and character.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "scene/material.hpp"
#include "scene/noise.hpp"
#include "scene/noise_patterns.hpp"
#include "scene/pattern.hpp"

namespace solidray {
namespace {

double raw(PatternKind kind, const Vec3& p) {
  Pattern pattern;
  pattern.kind = kind;
  return raw_pattern_value(pattern, p);
}

TEST(Pattern, CheckerCellsAlternateInAllThreeAxes) {
  EXPECT_EQ(checker_index({0.5, 0.5, 0.5}), 0);
  EXPECT_EQ(checker_index({1.5, 0.5, 0.5}), 1);
  EXPECT_EQ(checker_index({1.5, 1.5, 0.5}), 0);
  EXPECT_EQ(checker_index({-0.5, 0.5, 0.5}), 1);
  EXPECT_EQ(checker_index({0.5, 0, 0.5}), 0);  // on a face: the cell above (the 1e-10 bias)
}

// checker_index takes the parity of the floors as integers where that is exact (below 2⁵⁰);
// it must agree with the defining formula wrap(⌊x⌋ + ⌊y⌋ + ⌊z⌋, 2) ≥ 1 everywhere: cell
// faces, negative and huge coordinates, either side of 2⁵⁰.
TEST(Pattern, CheckerParityAgreesWithTheFloorFormula) {
  auto reference = [](const Vec3& p) {
    const double sum = std::floor(p.x + 1e-10) + std::floor(p.y + 1e-10) + std::floor(p.z + 1e-10);
    return sum - 2 * std::floor(sum / 2) >= 1 ? 1 : 0;
  };
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(-1, 1);
  const double scales[] = {0.5, 3, 1e3, 1e9, 0x1p49, 0x1p50, 0x1p51, 1e15, 1e17};
  int odd = 0;
  for (int i = 0; i < 20000; ++i) {
    const double s = scales[i % std::size(scales)];
    Vec3 p{unit(rng) * s, unit(rng) * s, unit(rng) * s};
    if (i % 3 == 0) p.x = std::round(p.x);        // on a face
    if (i % 5 == 0) p.y = std::round(p.y) - 1e-10;  // at the bias
    if (i % 7 == 0) p.z = -0.0;
    const int got = checker_index(p);
    ASSERT_EQ(got, reference(p)) << p.x << " " << p.y << " " << p.z;
    odd += got;
  }
  EXPECT_GT(odd, 5000);
  EXPECT_LT(odd, 15000);
}

TEST(Pattern, HexagonCellsAndTheirEntries) {
  constexpr double r = std::numbers::sqrt3 / 2;
  EXPECT_EQ(hexagon_index({0, 0, 0}), 0);
  EXPECT_EQ(hexagon_index({0.95, 5, 0}), 0);        // near the corner on +x, any y
  EXPECT_EQ(hexagon_index({0, 0, 2 * r}), 1);      // the cell above along +z
  EXPECT_EQ(hexagon_index({0, 0, -2 * r}), 2);
  EXPECT_EQ(hexagon_index({1.5, 0, r}), 2);
  EXPECT_EQ(hexagon_index({1.5, 0, -r}), 1);
  EXPECT_EQ(hexagon_index({0, 0, 0.8}), 0);        // inside the flat top edge at z = √3/2
  EXPECT_EQ(hexagon_index({0, 0, 0.9}), 1);
}

TEST(Pattern, BrickMortarAndCourseOffsets) {
  const Vec3 size{8, 3, 4.5};
  EXPECT_EQ(brick_index({1, 1, 1}, size, 0.5), 1);
  EXPECT_EQ(brick_index({7.8, 1, 1}, size, 0.5), 0);   // vertical joint at the end of the brick
  EXPECT_EQ(brick_index({1, 2.7, 1}, size, 0.5), 0);   // the bed joint on top of the course
  EXPECT_EQ(brick_index({3.8, 4, 1}, size, 0.5), 0);   // the next course is shifted by 4 in x
  EXPECT_EQ(brick_index({7.8, 4, 1}, size, 0.5), 1);
  EXPECT_EQ(brick_index({1, 1, 2.0}, size, 0.5), 0);   // even courses: z joints shifted by 2.25
  EXPECT_EQ(brick_index({1, 4, 4.3}, size, 0.5), 0);   // odd courses: at the end of the period
  EXPECT_EQ(brick_index({1, 1, 0}, size, 0.5), 1);     // a face on z = 0 is brick
}

TEST(Pattern, ValuePatternsWithoutNoise) {
  EXPECT_NEAR(raw(PatternKind::onion, {3, 4, 0}), 5, 1e-12);
  EXPECT_NEAR(raw(PatternKind::radial, {1, 0, 0}), 0, 1e-12);
  EXPECT_NEAR(raw(PatternKind::radial, {0, 7, -1}), 0.25, 1e-12);  // growing towards −z
  EXPECT_NEAR(raw(PatternKind::radial, {-1, 0, 0}), 0.5, 1e-12);
  EXPECT_NEAR(raw(PatternKind::radial, {0, 0, 1}), 0.75, 1e-12);
  const double s = (std::sin(1.0) + std::sin(2.0) + std::sin(3.0)) / 3;
  EXPECT_NEAR(raw(PatternKind::leopard, {1, 2, 3}), s * s, 1e-12);
  EXPECT_NEAR(raw(PatternKind::spherical, {0.3, 0.4, 0}), 0.5, 1e-12);
  EXPECT_EQ(raw(PatternKind::spherical, {2, 0, 0}), 0);
  EXPECT_NEAR(raw(PatternKind::cylindrical, {0.6, 9, 0}), 0.4, 1e-12);
  EXPECT_NEAR(raw(PatternKind::planar, {5, -0.25, 5}), 0.75, 1e-12);
  EXPECT_NEAR(raw(PatternKind::boxed, {0.1, -0.6, 0.2}), 0.4, 1e-12);
  Pattern gradient;
  gradient.kind = PatternKind::gradient;
  gradient.gradient_axis = normalize(Vec3(0, 0, 2));
  EXPECT_NEAR(gradient.value({5, 5, 0.25}), 0.25, 1e-9);
  EXPECT_NEAR(gradient.value({5, 5, 3.25}), 0.25, 1e-9);
  EXPECT_NEAR(gradient.value({5, 5, -0.25}), 0.75, 1e-9);  // negative values wrap
}

TEST(Pattern, FrequencyPhaseAndWaves) {
  EXPECT_NEAR(shape_value(0.3, 2, 0, WaveType::ramp, 1), 0.6, 1e-9);
  EXPECT_NEAR(shape_value(0.3, 2, 0.5, WaveType::ramp, 1), 0.1, 1e-4);
  EXPECT_NEAR(shape_value(1.0, 1, 0, WaveType::ramp, 1), 1.0, 1e-9);  // 1 stays 1 (mod 1.00001)
  EXPECT_NEAR(shape_value(0.25, 1, 0, WaveType::sine, 1), 1.0, 1e-12);
  EXPECT_NEAR(shape_value(0.25, 1, 0, WaveType::triangle, 1), 0.5, 1e-12);
  EXPECT_NEAR(shape_value(0.75, 1, 0, WaveType::triangle, 1), 0.5, 1e-12);
  EXPECT_NEAR(shape_value(0.5, 1, 0, WaveType::scallop, 1), 1.0, 1e-12);
  EXPECT_NEAR(shape_value(0.25, 1, 0, WaveType::cubic, 1), 0.15625, 1e-12);
  EXPECT_NEAR(shape_value(0.5, 1, 0, WaveType::poly, 3), 0.125, 1e-12);
  EXPECT_NEAR(shape_value(2.5, 0, 0, WaveType::ramp, 1), 2.5, 1e-12);  // frequency 0: no modulo
}

TEST(Pattern, WarpsApplyInTheirPlaceAmongTransforms) {
  Pattern p;
  p.kind = PatternKind::gradient;
  p.transform(Transform::scale({2, 2, 2}));
  // Without warps the point is just taken into pattern space.
  EXPECT_NEAR(p.pattern_point({1, 0, 0}).x, 0.5, 1e-12);
  PatternWarp warp;
  warp.warp_from_pattern = p.world_from_pattern;
  warp.turbulence.amount = {0.5, 0.5, 0.5};
  p.warps.push_back(warp);
  const Vec3 q = p.pattern_point({1, 0, 0});
  const Vec3 expected = Transform::scale({2, 2, 2}).inverse_point(warp.turbulence.displace({1, 0, 0}));
  EXPECT_NEAR(q.x, expected.x, 1e-12);
  EXPECT_NEAR(q.y, expected.y, 1e-12);
}

TEST(ColorMap, InterpolatesAllChannelsAndClampsOutside) {
  ColorMap map{{{0.2, ColorFT{Color(0, 0, 0), 0, 0}}, {0.6, ColorFT{Color(1, 0.5, 0), 0.4, 0.8}}, {0.6, ColorFT{Color(0, 0, 1)}}}};
  EXPECT_EQ(map.at(-1.0).rgb, Color(0, 0, 0));
  EXPECT_EQ(map.at(0.2).rgb, Color(0, 0, 0));
  const ColorFT mid = map.at(0.4);
  EXPECT_NEAR(mid.rgb.r, 0.5, 1e-12);
  EXPECT_NEAR(mid.rgb.g, 0.25, 1e-12);
  EXPECT_NEAR(mid.filter, 0.2, 1e-12);
  EXPECT_NEAR(mid.transmit, 0.4, 1e-12);
  EXPECT_EQ(map.at(0.6).rgb, Color(0, 0, 1));  // the hard step takes the upper entry at 0.6
  EXPECT_EQ(map.at(5.0).rgb, Color(0, 0, 1));
  EXPECT_TRUE(map.can_transmit());
}

TEST(Pigment, ListPatternsSelectColoursOrPigments) {
  Pigment checker;
  checker.kind = PatternKind::checker;
  checker.colors = {ColorFT{Color(1, 0, 0)}, ColorFT{Color(0, 1, 0)}};
  EXPECT_EQ(checker.at({0.5, 0.5, 0.5}).rgb, Color(1, 0, 0));
  EXPECT_EQ(checker.at({1.5, 0.5, 0.5}).rgb, Color(0, 1, 0));
  Pigment inner;
  inner.kind = PatternKind::gradient;
  inner.color_map = ColorMap{{{0, ColorFT{Color(0)}}, {1, ColorFT{Color(1)}}}};
  Pigment solid;
  solid.colors = {ColorFT{Color(0, 0, 1), 0, 0.5}};
  checker.list_pigments = {inner, solid};
  EXPECT_NEAR(checker.at({0.25, 0.5, 0.5}).rgb.r, 0.25, 1e-9);
  EXPECT_EQ(checker.at({1.5, 0.5, 0.5}).rgb, Color(0, 0, 1));
  EXPECT_TRUE(checker.can_transmit());
  // Transforming the outer pigment moves the inner ones with it.
  checker.transform(Transform::scale({2, 2, 2}));
  EXPECT_NEAR(checker.at({0.5, 1, 1}).rgb.r, 0.25, 1e-9);
}

TEST(Pigment, PigmentMapBlendsSubPigments) {
  Pigment p;
  p.kind = PatternKind::gradient;
  Pigment red, blue;
  red.colors = {ColorFT{Color(1, 0, 0)}};
  blue.colors = {ColorFT{Color(0, 0, 1)}};
  p.pigment_map.values = {0.0, 1.0};
  p.pigment_map.pigments = {red, blue};
  const ColorFT c = p.at({0.25, 0, 0});
  EXPECT_NEAR(c.rgb.r, 0.75, 1e-9);
  EXPECT_NEAR(c.rgb.b, 0.25, 1e-9);
}

// `average`: Σ wᵢ·Pᵢ / Σ wᵢ, every channel (POV-Ray: (1·0 + 3·1 + 0.5·0.3)/4.5 = 0.7 green).
TEST(Pigment, AverageWeighsTheMapsPigments) {
  Pigment p;
  p.kind = PatternKind::average;
  Pigment a, b, c;
  a.colors = {ColorFT{Color(1, 0, 0), 0.5, 0}};
  b.colors = {ColorFT{Color(0, 1, 1)}};
  c.colors = {ColorFT{Color(0.2, 0.3, 0.9), 0, 0.9}};
  p.pigment_map.values = {1.0, 3.0, 0.5};
  p.pigment_map.pigments = {a, b, c};
  const ColorFT m = p.at({0.3, 0.1, 0});
  EXPECT_NEAR(m.rgb.r, (1 + 0.1) / 4.5, 1e-12);
  EXPECT_NEAR(m.rgb.g, (3 + 0.15) / 4.5, 1e-12);
  EXPECT_NEAR(m.filter, 0.5 / 4.5, 1e-12);
  EXPECT_NEAR(m.transmit, 0.45 / 4.5, 1e-12);
  EXPECT_TRUE(p.can_transmit());
}

// pigment_pattern: the grey of its pigment (POV-Ray: 0.297, 0.589, 0.114 for pure red,
// green, blue; filter and transmit not counted), at the point in the pattern's space.
TEST(Pigment, PigmentPatternIsTheGreyOfItsPigment) {
  Pigment inner;
  inner.kind = PatternKind::checker;
  inner.colors = {ColorFT{Color(1, 0, 0)}, ColorFT{Color(0, 0, 1), 0.5, 0.2}};
  Pattern p;
  p.kind = PatternKind::pigment_pattern;
  p.sub_pigment = std::make_shared<const Pigment>(inner);
  EXPECT_DOUBLE_EQ(raw_pattern_value(p, {0.5, 0.5, 0.5}), 0.297);
  EXPECT_DOUBLE_EQ(raw_pattern_value(p, {1.5, 0.5, 0.5}), 0.114);
  p.transform(Transform::scale({2, 2, 2}));  // moves the pattern's space, and the checker in it
  EXPECT_DOUBLE_EQ(p.value({1.5, 0.5, 0.5}), 0.297);
}

TEST(Pigment, PatternsWithoutAMapUseTheirDefaults) {
  Pigment p;
  p.kind = PatternKind::gradient;
  EXPECT_NEAR(p.at({0.5, 0, 0}).rgb.g, 0.5, 1e-9);  // grey ramp
  EXPECT_EQ(default_color_map(PatternKind::bozo).at(0.1).rgb, Color(1, 1, 1));
  EXPECT_EQ(default_color_map(PatternKind::bozo).at(0.9).rgb, Color(1, 0, 0));
  // marble's: pink to red at 0.9, then black at once (POV-Ray 3.7: 0.89 red, 0.91 black).
  EXPECT_NEAR(default_color_map(PatternKind::marble).at(0.89).rgb.g, 0.088, 1e-12);
  EXPECT_EQ(default_color_map(PatternKind::marble).at(0.91).rgb, Color(0, 0, 0));
  // radial's own map (POV-Ray 3.7's function { pigment { radial } }): cyan at 0, yellow at
  // 1/3, magenta at 2/3, and <1, 0.5, 0.5> halfway between them at 1/2; not a grey ramp.
  EXPECT_EQ(default_color_map(PatternKind::radial).at(0.0).rgb, Color(0, 1, 1));
  const Color half = default_color_map(PatternKind::radial).at(0.5).rgb;
  EXPECT_NEAR(half.r, 1, 1e-12);
  EXPECT_NEAR(half.g, 0.5, 1e-12);
  EXPECT_NEAR(half.b, 0.5, 1e-12);
  const Color quarter = default_color_map(PatternKind::radial).at(0.25).rgb;  // POV-Ray: 0.751 1 0.249
  EXPECT_NEAR(quarter.r, 0.75, 1e-12);
  EXPECT_NEAR(quarter.b, 0.25, 1e-12);
  // mandel's own map (POV-Ray 3.7, pigment.pov's mandel sphere): one iteration of 256 is
  // <0.264, 1, 0.736>, four are <0.993, 0.007, 1>, the inside (1) is cyan; julia and magnet
  // keep the grey ramp.
  Pigment mandel;
  mandel.kind = PatternKind::fractal;
  const Color one = default_color_map(mandel).at(1.0 / 256).rgb;
  EXPECT_NEAR(one.r, 0.264, 5e-4);
  EXPECT_NEAR(one.b, 0.736, 5e-4);
  const Color four = default_color_map(mandel).at(4.0 / 256).rgb;
  EXPECT_NEAR(four.r, 0.993, 5e-4);
  EXPECT_NEAR(four.g, 0.007, 5e-4);
  EXPECT_EQ(default_color_map(mandel).at(1.0).rgb, Color(0, 1, 1));
  EXPECT_EQ(default_color_map(mandel).at(0.0).rgb, Color(0, 0, 0));
  Pigment julia = mandel;
  julia.fractal.set = FractalParams::Set::julia;
  EXPECT_EQ(default_color_map(julia).at(0.5).rgb, Color(0.5, 0.5, 0.5));
  Pigment magnet = mandel;
  magnet.fractal.magnet = 1;
  EXPECT_EQ(default_color_map(magnet).at(0.5).rgb, Color(0.5, 0.5, 0.5));
}

TEST(Noise, RangeMeanAndSpread) {
  double sum = 0, sum2 = 0, lo = 1, hi = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const Vec3 p{i * 0.6180339 - 3000, i * 0.3819660 + 17.3, i * 0.1234567 - 55.5};
    const double v = noise(p);
    ASSERT_GE(v, 0);
    ASSERT_LE(v, 1);
    sum += v;
    sum2 += v * v;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.5, 0.02);
  EXPECT_NEAR(sd, 0.125, 0.02);  // the calibrated spread (noise.cpp)
  EXPECT_LT(lo, 0.2);
  EXPECT_GT(hi, 0.8);
  EXPECT_NEAR(gradient_noise({3, -4, 5}), 0, 1e-12);  // zero on the lattice
  EXPECT_EQ(noise({1e300, 0, 0}), noise({1e300, 0, 0}));  // finite far away
}

TEST(Pattern, HugeAndInfiniteCoordinatesGiveZeroNotNaN) {
  for (PatternKind kind : {PatternKind::hexagon, PatternKind::crackle, PatternKind::bozo, PatternKind::radial}) {
    EXPECT_EQ(raw(kind, {1e300, 0, 0}), 0);
    EXPECT_EQ(raw(kind, {INFINITY, 0, 0}), 0);
  }
  EXPECT_EQ(gradient_noise({NAN, 0, 0}), 0);
  Pattern bozo;
  bozo.kind = PatternKind::bozo;
  bozo.turbulence.amount = {1, 1, 1};
  bozo.turbulence.params.lambda = 1e300;  // octaves overflow to infinity
  EXPECT_TRUE(std::isfinite(bozo.value({0.3, 0.2, 0.1})));
}

TEST(Noise, TurbulenceAndCrackle) {
  TurbulenceParams params;
  const double t = turbulence({0.3, 0.7, 1.1}, params);
  EXPECT_GE(t, 0);
  EXPECT_LT(t, 2);
  params.octaves = 1;
  EXPECT_NEAR(turbulence({0.3, 0.7, 1.1}, params), std::abs(gradient_noise({0.3, 0.7, 1.1})), 1e-12);
  double d1 = 0, d2 = 0;
  crackle_distances({0.5, 0.5, 0.5}, d1, d2);
  EXPECT_LE(d1, d2);
  EXPECT_LT(d1, 1.8);
}

// POV-Ray 3.7's normals of value patterns, read back through `slope` pigments (16-bit, on
// a plane y = 0.5 seen from above, 2026-12-24): `normal { gradient x 1 }` gives (−0.13213, 0.99123, 0), i.e. n − (2/15)·∇v normalised; amounts 0.1 to
// 4 and `gradient <1, 1, 0>` (v = x + y, its normalised direction: (−0.10353, 0.99463, 0))
// fit the same factor. (The textures/patterns examples tilt `normal { onion 3.6 }` and the
// like with it; a factor three times larger turned their normals inside out.)
TEST(Normal, ValuePatternsTiltAsPovRay) {
  // At amount 4 the readback gives (−0.47060, 0.88236): a tilt of 0.53334 = 4·(2/15).
  Normal n;
  n.kind = PatternKind::gradient;
  n.amount = 1;
  const Vec3 a = n.perturb({0, 1, 0}, {0.25, 0.5, 0.25});
  EXPECT_NEAR(a.x, -0.13213, 1e-4);  // 16-bit readback
  EXPECT_NEAR(a.y, 0.99123, 1e-4);  // 16-bit readback
  n.gradient_axis = normalize(Vec3{1, 1, 0});
  const Vec3 b = n.perturb({0, 1, 0}, {0.25, 0.3, 0.25});
  EXPECT_NEAR(b.x, -0.10353, 1e-4);  // 16-bit readback
  EXPECT_NEAR(b.y, 0.99463, 1e-4);  // 16-bit readback
  // Large amounts no longer turn the normal away from the surface where the slope runs
  // along it (POV-Ray's `gradient y 3.6` on a plane y = 0.5 looks unbumped).
  n.gradient_axis = {0, 1, 0};
  n.amount = 3.6;
  EXPECT_GT(n.perturb({0, 1, 0}, {0.25, 0.5, 0.25}).y, 0);
}

TEST(Normal, TiltsAgainstTheSlopeIndependentlyOfScale) {
  Normal flat;
  EXPECT_EQ(flat.perturb({0, 1, 0}, {0.3, 0, 0.2}).y, 1);  // no pattern: unchanged
  Normal n;
  n.kind = PatternKind::gradient;  // v = x: slope 1 along x
  n.amount = 0.5;
  const Vec3 a = n.perturb({0, 1, 0}, {0.3, 0, 0.2});
  // (2/15) · 0.5 · ∇v = 1/15 against +x.
  const double tilt = 1.0 / 15;
  EXPECT_NEAR(a.x, -tilt / std::sqrt(1 + tilt * tilt), 1e-6);
  EXPECT_NEAR(a.y, 1 / std::sqrt(1 + tilt * tilt), 1e-6);
  EXPECT_NEAR(length(a), 1, 1e-12);
  // A uniformly scaled pattern tilts as much (POV-Ray normalises in pattern space).
  n.transform(Transform::scale({4, 4, 4}));
  const Vec3 b = n.perturb({0, 1, 0}, {1.2, 0, 0.8});
  EXPECT_NEAR(b.x, a.x, 1e-6);
  Normal bumps;
  bumps.kind = PatternKind::bumps;
  bumps.amount = 1;
  for (int i = 0; i < 50; ++i) {
    const Vec3 c = bumps.perturb({0, 0, -1}, {i * 0.37, i * 0.11, 0});
    EXPECT_NEAR(length(c), 1, 1e-9);
    EXPECT_TRUE(std::isfinite(c.x));
  }
}

}  // namespace
}  // namespace solidray

namespace solidray {
namespace {

// tiling 1: 2·max(|dx|, |dz|) from each unit square's centre on the x–z plane (POV-Ray's
// 16-bit renders: 0.025 at (0.5125, 0.4875), 0.475 at (1.2625, −0.2625)); y does not matter.
// Tilings 25–27 (Penrose) are not drawn: 0.5 everywhere (the others: tiling_test.cpp).
TEST(Pattern, TilingOneIsTheChebyshevDistanceFromEachSquaresCentre) {
  Pattern t;
  t.kind = PatternKind::tiling;
  EXPECT_NEAR(raw_pattern_value(t, {0.5125, 3, 0.4875}), 0.025, 1e-12);
  EXPECT_NEAR(raw_pattern_value(t, {1.2625, -7, -0.2625}), 0.475, 1e-12);
  EXPECT_NEAR(raw_pattern_value(t, {0.0125, 0, 0.6}), 0.975, 1e-12);
  EXPECT_NEAR(raw_pattern_value(t, {0.5, 0, 0.5}), 0, 1e-12);
  t.tiling_type = 25;
  EXPECT_EQ(raw_pattern_value(t, {0.1, 0, 0.2}), 0.5);
}

}  // namespace
}  // namespace solidray
