#include "render/fog.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace solidray {
namespace {

// The expected values are POV-Ray 3.7's own, read from 16-bit renders written with
// File_Gamma=1.0 (so within 1/65535 of the linear value): a black, unlit plane at depth d in
// front of an orthographic or perspective camera, or the background (d = ∞).
constexpr double pov = 2.5e-5;
constexpr double inf = std::numeric_limits<double>::infinity();

Fog constant_fog(double distance, ColorFT colour = ColorFT(Color(1.0))) {
  Fog fog;
  fog.distance = distance;
  fog.colour = colour;
  return fog;
}

Fog ground_fog(double distance, double offset, double alt) {
  Fog fog = constant_fog(distance);
  fog.ground = true;
  fog.offset = offset;
  fog.alt = alt;
  return fog;
}

ColorFT rgbft(double r, double g, double b, double f, double t) {
  ColorFT c(Color(r, g, b));
  c.filter = f;
  c.transmit = t;
  return c;
}

// A white fog over black: the fogged value is 1 − transmittance.
double white_over_black(const Fog& fog, const Vec3& origin, const Vec3& dir, double depth) {
  const std::vector<Fog> fogs{fog};
  return apply_fogs(fogs, Color(0.0), origin, dir, depth).r;
}

TEST(Fog, ConstantFogIsExponentialInDepth) {
  const Fog fog = constant_fog(10);
  const Vec3 o(0, 0, 0), z(0, 0, 1);
  EXPECT_NEAR(white_over_black(fog, o, z, 1), 0.0951553, pov);
  EXPECT_NEAR(white_over_black(fog, o, z, 5), 0.3934691, pov);
  EXPECT_NEAR(white_over_black(fog, o, z, 10), 0.6321202, pov);  // the documentation's 64 % / 36 %
  EXPECT_NEAR(white_over_black(fog, o, z, 30), 0.9502098, pov);
  EXPECT_EQ(white_over_black(fog, o, z, inf), 1.0);  // POV-Ray: the background shows the fog colour
}

TEST(Fog, GroundFogDensityOnLevelRays) {
  // Level rays at height y, 5 units long, fog_offset 1, fog_alt 2, distance 10. The density
  // above the offset is 1/(1 + x²) (x = (y − offset)/alt), not the documentation's 1/(1 + x)²:
  // at y = 3.25 that would give 0.1047, POV-Ray renders 0.1980.
  const Fog fog = ground_fog(10, 1, 2);
  const Vec3 z(0, 0, 1);
  EXPECT_NEAR(white_over_black(fog, {0, 5.75, 0}, z, 5), 0.072526, pov);
  EXPECT_NEAR(white_over_black(fog, {0, 3.25, 0}, z, 5), 0.198032, pov);
  EXPECT_NEAR(white_over_black(fog, {0, 1.75, 0}, z, 5), 0.354910, pov);
  EXPECT_NEAR(white_over_black(fog, {0, 0.75, 0}, z, 5), 0.393469, pov);  // below the offset: density 1
  EXPECT_NEAR(white_over_black(fog, {0, -1.75, 0}, z, 5), 0.393469, pov);
}

TEST(Fog, GroundFogIntegratesAlongSlopedRays) {
  // A perspective camera at height 0.5 looking along z (right x, up 2y), 4 × 16 pixels,
  // the plane z = 5: the top and bottom rows' rays of column 1, and the same rays missing
  // everything (climbing out of the fog keeps some light; going down, none).
  const Fog fog = ground_fog(10, 1, 2);
  const Vec3 eye(0, 0.5, 0);
  for (const auto& [dy, at_plane, escaping] :
       {std::tuple{0.9375, 0.332235, 0.414130}, std::tuple{-0.9375, 0.497520, 1.0},
        std::tuple{0.0625, 0.396414, 0.997208}}) {
    const Vec3 v(-0.125, dy, 1);
    const Vec3 dir = normalize(v);
    EXPECT_NEAR(white_over_black(fog, eye, dir, 5 * length(v)), at_plane, pov) << dy;
    EXPECT_NEAR(white_over_black(fog, eye, dir, inf), escaping, pov) << dy;
  }
}

TEST(Fog, GroundFogWithoutAltitudeEndsAtTheOffset) {
  const Fog fog = ground_fog(10, -1, 0);
  EXPECT_EQ(white_over_black(fog, {0, 0, 0}, {0, 0, 1}, 5), 0.0);  // POV-Ray renders no fog here
  EXPECT_NEAR(white_over_black(fog, {0, -2, 0}, {0, 0, 1}, 5), 0.393469, pov);
  EXPECT_EQ(white_over_black(fog, {0, 0, 0}, {0, 0, 1}, inf), 0.0);
}

TEST(Fog, GroundFogHeightsAreAlongUp) {
  // up <0, 1, 1> (normalised when the scene is built): a level ray at y = 5.75 along z climbs
  // through the fog's heights; POV-Ray's optical depth there is 0.5 · 0.16058.
  Fog fog = ground_fog(10, 1, 2);
  fog.up = normalize(Vec3(0, 1, 1));
  EXPECT_NEAR(white_over_black(fog, {0, 5.75, 0}, {0, 0, 1}, 5), 1 - std::exp(-0.5 * 0.16058), 1e-4);
}

TEST(Fog, TransmitIsTheLeastThatPassesAndFilterTints) {
  // An object of colour (0.2, 0.6, 0.9) 5 units away in a fog of distance 10 (k = 0.6065).
  const Color object(0.2, 0.6, 0.9);
  auto seen = [&](ColorFT colour) {
    const std::vector<Fog> fogs{constant_fog(10, colour)};
    return apply_fogs(fogs, object, {0, 0, 0}, {0, 0, 1}, 5);
  };
  auto expect_near = [](const Color& c, double r, double g, double b) {
    EXPECT_NEAR(c.r, r, pov);
    EXPECT_NEAR(c.g, g, pov);
    EXPECT_NEAR(c.b, b, pov);
  };
  expect_near(seen(rgbft(1, 0.5, 0.25, 0, 0)), 0.514778, 0.560647, 0.644251);
  expect_near(seen(rgbft(1, 0.5, 0.25, 0, 0.3)), 0.514778, 0.560647, 0.644251);  // transmit below k: no effect
  expect_near(seen(rgbft(1, 0.5, 0.25, 0, 0.8)), 0.360006, 0.579995, 0.770001);  // k raised to 0.8
  expect_near(seen(rgbft(1, 0.5, 0.25, 0.7, 0)), 0.514778, 0.433280, 0.357656);
  expect_near(seen(rgbft(1, 0.5, 0.25, 0.5, 0.8)), 0.360006, 0.459998, 0.500008);
  expect_near(seen(rgbft(1, 0.5, 0.25, 0.9, 0.7)), 0.439994, 0.381003, 0.279744);
}

TEST(Fog, SeveralFogsAddTheirColoursAndMultiplyWhatPasses) {
  // POV-Ray's two fogs are not one after the other: a red fog of distance 10 and a blue one
  // of 20 over black at depth 5 give (1 − 0.6065, 0, 1 − 0.7788), not (0.3065, 0, 0.2212).
  const std::vector<Fog> plain{constant_fog(10, ColorFT(Color(1, 0, 0))), constant_fog(20, ColorFT(Color(0, 0, 1)))};
  const Color c = apply_fogs(plain, Color(0.0), {0, 0, 0}, {0, 0, 1}, 5);
  EXPECT_NEAR(c.r, 0.393469, pov);
  EXPECT_NEAR(c.g, 0.0, pov);
  EXPECT_NEAR(c.b, 0.221195, pov);
  const std::vector<Fog> tinted{constant_fog(10, rgbft(1, 0.5, 0.25, 0.5, 0.2)),
                                constant_fog(20, rgbft(0.1, 0.3, 1, 0.6, 0.85))};
  const Color t = apply_fogs(tinted, Color(0.2, 0.6, 0.9), {0, 0, 0}, {0, 0, 1}, 5);
  EXPECT_NEAR(t.r, 0.455894, pov);
  EXPECT_NEAR(t.g, 0.376287, pov);
  EXPECT_NEAR(t.b, 0.538369, pov);
}

TEST(Fog, TurbulenceThinsTheFogUpToPovRaysFloor) {
  // POV-Ray's stirred optical depth is τ·(1 − exp(−d/D)·min(1, turb_depth·N)): unchanged for
  // turb_depth 0 and for rays that leave the scene, and never below τ·(1 − exp(−d/D)) — the
  // floor its renders reach for turb_depth ≥ 1.5 (d = 5, D = 10: 0.3935·τ, for both types).
  const Vec3 eye(0.3, 0.7, 0), dir = normalize(Vec3(0.1, -0.2, 1));
  for (Fog fog : {constant_fog(10), ground_fog(10, 1, 2)}) {
    const Fog calm = fog;
    const double plain = fog_transmittance(fog, eye, dir, 5);
    fog.turbulence.amount = Vec3(1, 1, 1);
    fog.turb_depth = 0;
    EXPECT_EQ(fog_transmittance(fog, eye, dir, 5), plain);
    fog.turb_depth = 100;
    EXPECT_NEAR(std::log(fog_transmittance(fog, eye, dir, 5)), std::log(plain) * (1 - std::exp(-0.5)), 1e-12);
    fog.turb_depth = 0.5;
    const double stirred = fog_transmittance(fog, eye, dir, 5);
    EXPECT_GT(stirred, plain);  // thinner, but not below the floor
    EXPECT_LE(std::log(stirred), std::log(plain) * (1 - std::exp(-0.5)) + 1e-12);
    EXPECT_EQ(fog_transmittance(fog, eye, {0, 1, 0}, inf), fog_transmittance(calm, eye, {0, 1, 0}, inf));
  }
}

TEST(Fog, TurbulenceScalesTheNoisesFrequencyByItsAmount) {
  // POV-Ray's N at amount a and midpoint m is its N at amount a/2 and midpoint 2m (same to
  // 4 digits in its renders): the amount multiplies the point, not the strength.
  Fog fog = constant_fog(100);
  fog.turbulence.amount = Vec3(1, 1, 1);
  Fog half = fog;
  half.turbulence.amount = Vec3(0.5, 0.5, 0.5);
  for (double d : {1.0, 2.5, 4.0}) {
    const Vec3 o(0.37, 0.61, 0), z(0, 0, 1);
    const double a = std::log(fog_transmittance(fog, o, z, d)) / (d / 100);
    const double b = std::log(fog_transmittance(half, 2 * o, z, 2 * d)) / (2 * d / 100);
    // Both are −(1 − exp(−d/D)·min(1, ½N)); the floors differ by exp(−d/D), N is the same.
    EXPECT_NEAR((1 + a) / std::exp(-d / 100), (1 + b) / std::exp(-2 * d / 100), 1e-9) << d;
  }
}

}  // namespace
}  // namespace solidray
