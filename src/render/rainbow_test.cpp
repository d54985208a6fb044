#include "render/rainbow.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace solidray {
namespace {

// The expected values are POV-Ray 3.7's, read from 16-bit renders with File_Gamma=1.0
// (within 1/65535 of the linear value): a camera at the origin looking along z (angle 90,
// 200×200 or 400×400), background rgb <0.2, 0.4, 0.6>, a rainbow of direction z, angle 20,
// width 20, and for finite depths a wall of colour <0.1, 0.9, 0.3> at z = 10.
constexpr double pov = 3e-5;
constexpr double inf = std::numeric_limits<double>::infinity();
const Color background(0.2, 0.4, 0.6);
const Color wall(0.1, 0.9, 0.3);

ColorFT rgbft(double r, double g, double b, double f, double t) {
  ColorFT c(Color(r, g, b));
  c.filter = f;
  c.transmit = t;
  return c;
}

Rainbow rainbow(ColorFT colour, double distance = 1e7) {
  Rainbow r;
  r.direction = Vec3(0, 0, 1);
  r.start = 10;
  r.width = 20;
  r.distance = distance;
  r.colours.entries = {{0, colour}, {1, colour}};
  return r;
}

// The unit direction of pixel (x, y) of a w×w image with the probes' camera.
Vec3 pixel(int x, int y, int w) {
  const double h = w / 2.0;
  return normalize(Vec3((x + 0.5 - h) / h, (h - (y + 0.5)) / h, 1));
}

void expect_color(const Color& got, const Color& want, double tol = pov) {
  EXPECT_NEAR(got.r, want.r, tol);
  EXPECT_NEAR(got.g, want.g, tol);
  EXPECT_NEAR(got.b, want.b, tol);
}

double wall_depth(const Vec3& d) { return 10 / d.z; }

TEST(Rainbow, IndexRunsFromTheInnerToTheOuterRing) {
  Rainbow r = rainbow(ColorFT(Color(0.0)));
  r.colours.entries = {{0, ColorFT(Color(0.0))}, {1, ColorFT(Color(1.0))}};
  const std::vector<Rainbow> rs{r};
  // POV-Ray's values along row 100 of the 200×200 render; pixels 82 and 83 are inside 10°.
  const struct { int x; double value; } row[] = {{42, 0.99499504}, {50, 0.81683070}, {60, 0.57778286},
                                                 {70, 0.32191958}, {81, 0.02424659}};
  for (const auto& p : row) expect_color(apply_rainbows(rs, background, pixel(p.x, 100, 200), inf, 0), Color(p.value));
  expect_color(apply_rainbows(rs, background, pixel(82, 100, 200), inf, 0), background);
  expect_color(apply_rainbows(rs, background, pixel(20, 100, 200), inf, 0), background);
}

TEST(Rainbow, FilterAndTransmitMixAsPovRaysRenders) {
  const Vec3 sky = pixel(60, 100, 200), on_wall = pixel(140, 100, 200);
  const struct { double f, t; Color sky, wall; } cases[] = {
      {0.5, 0, {1.0, 0.5, 0.0}, {0.6940, 0.5855, 0.0683}}, {0, 0.3, {0.76, 0.47, 0.18}, {0.6940, 0.6360, 0.1020}},
      {0.5, 0.3, {0.76, 0.4490, 0.1170}, {0.6940, 0.5855, 0.0683}}, {1, 0, {1.0, 0.5, 0.0}, {0.6940, 0.5350, 0.0347}},
      {0, 1, background, wall}};
  for (const auto& c : cases) {
    const std::vector<Rainbow> rs{rainbow(rgbft(1, 0.5, 0, c.f, c.t), 10)};
    SCOPED_TRACE(testing::Message() << "filter " << c.f << " transmit " << c.t);
    expect_color(apply_rainbows(rs, background, sky, inf, 0), c.sky, 1e-4);
    expect_color(apply_rainbows(rs, wall, on_wall, wall_depth(on_wall), 0), c.wall, 1e-4);
  }
}

TEST(Rainbow, TheDefaultDistanceLeavesNearObjectsAlone) {
  const std::vector<Rainbow> rs{rainbow(ColorFT(Color(1, 0.5, 0)))};
  const Vec3 d = pixel(140, 100, 200);
  expect_color(apply_rainbows(rs, wall, d, wall_depth(d), 0), wall, 1e-5);
}

TEST(Rainbow, TheArcFadesBySmoothstepBetweenFalloffAndArc) {
  // arc_angle 180, falloff_angle 0, up y, a grey ramp: the weight w shows in the blue channel
  // (background blue 0.6 moves to the index by w). POV-Ray's weights at these azimuths.
  Rainbow r = rainbow(ColorFT(Color(0.0)));
  r.colours.entries = {{0, ColorFT(Color(0.0))}, {1, ColorFT(Color(1.0))}};
  r.half_arc = 90;
  r.half_falloff = 0;
  const std::vector<Rainbow> rs{r};
  const double radius = std::tan(20 * M_PI / 180);
  for (const double az : {4.921, 24.495, 44.068, 63.622, 83.186}) {
    const double a = az * M_PI / 180;
    const Vec3 d = normalize(Vec3(radius * std::sin(a), radius * std::cos(a), 1));
    const double x = az / 90, w = 1 - x * x * (3 - 2 * x);
    const Color got = apply_rainbows(rs, background, d, inf, 0);
    EXPECT_NEAR((got.b - 0.6) / (0.5 - 0.6), w, 1e-3) << az;
  }
  // Past the arc's end, nothing; at its middle, all of it.
  expect_color(apply_rainbows(rs, background, normalize(Vec3(-radius, -0.01, 1)), inf, 0), background);
  expect_color(apply_rainbows(rs, background, normalize(Vec3(0, radius, 1)), inf, 0), Color(0.5), 1e-9);
}

TEST(Rainbow, TheFadeRaisesTheColoursTransmitNotTheDepthsShare) {
  // arc_angle 180, falloff_angle 0, distance 10, the wall at z = 10 (400×400): where the
  // faded transmit 1 − w beats exp(−d/10), it decides (POV-Ray's values).
  Rainbow r = rainbow(ColorFT(Color(1, 0.5, 0)), 10);
  r.half_arc = 90;
  r.half_falloff = 0;
  const struct { int x, y; double f; Color want; } cases[] = {{250, 140, 0, {0.6199, 0.6689, 0.1267}},
                                                             {260, 160, 0, {0.3762, 0.7772, 0.2079}},
                                                             {250, 140, 0.6, {0.6199, 0.6031, 0.0828}},
                                                             {260, 160, 0.6, {0.3762, 0.7198, 0.1696}}};
  for (const auto& c : cases) {
    r.colours.entries = {{0, rgbft(1, 0.5, 0, c.f, 0)}, {1, rgbft(1, 0.5, 0, c.f, 0)}};
    const std::vector<Rainbow> rs{r};
    const Vec3 d = pixel(c.x, c.y, 400);
    expect_color(apply_rainbows(rs, wall, d, wall_depth(d), 0), c.want, 1e-4);
  }
}

TEST(Rainbow, ThoseARayMeetsAreAveraged) {
  // POV-Ray: red transmit 0.2 (angle 20) with green filter 0.4 transmit 0.6 (angle 25), and a
  // blue one at 50° that the ray misses.
  Rainbow red = rainbow(rgbft(1, 0, 0, 0, 0.2));
  Rainbow green = rainbow(rgbft(0, 1, 0, 0.4, 0.6));
  green.start = 15;
  Rainbow blue = rainbow(ColorFT(Color(0, 0, 1)));
  blue.start = 49;
  blue.width = 2;
  const std::vector<Rainbow> rs{red, green, blue};
  expect_color(apply_rainbows(rs, background, pixel(100, 200, 400), inf, 0), Color(0.4704, 0.36, 0.2112), 1e-4);
  expect_color(apply_rainbows(rs, background, pixel(152, 200, 400), inf, 0), Color(0.84, 0.08, 0.12), 1e-4);
}

TEST(Rainbow, JitterMovesTheIndexWithinItsAmountAndDependsOnTheRayOnly) {
  Rainbow r = rainbow(ColorFT(Color(0.0)));
  r.colours.entries = {{0, ColorFT(Color(0.0))}, {1, ColorFT(Color(1.0))}};
  r.jitter = 0.1;
  const std::vector<Rainbow> rs{r};
  const Vec3 d = pixel(60, 100, 200);
  const double index = 0.57778286;
  double lo = 1, hi = 0;
  for (std::uint64_t seed = 0; seed < 2000; ++seed) {
    const double v = apply_rainbows(rs, background, d, inf, seed).r - index;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    EXPECT_EQ(apply_rainbows(rs, background, d, inf, seed).r, v + index);  // the same seed, the same value
  }
  EXPECT_GE(lo, -0.1 - 1e-12);
  EXPECT_LE(hi, 0.1 + 1e-12);
  EXPECT_LT(lo, -0.09);  // spread over the whole ±jitter, as POV-Ray's
  EXPECT_GT(hi, 0.09);
}

}  // namespace
}  // namespace solidray
