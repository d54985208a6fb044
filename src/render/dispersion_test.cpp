#include "render/dispersion.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace solidray {
namespace {

// The ior of band k of n as a ray carries it.
double band_ior(double ior, double dispersion, int k, int n) {
  return dispersed_ior(ior, dispersion, spectral_position(spectral_band(k, n)));
}

void expect_color_near(const Color& a, const Color& b, double tolerance) {
  EXPECT_NEAR(a.r, b.r, tolerance);
  EXPECT_NEAR(a.g, b.g, tolerance);
  EXPECT_NEAR(a.b, b.b, tolerance);
}

// The bands' tints add up to the spectrum's colour for every sample count, and that colour
// is white to within POV-Ray's 0.6 %.
TEST(Dispersion, HuesSumToTheSpectrumForEveryCount) {
  const Color total = spectrum_total();
  EXPECT_NEAR(total.r, 0.9938, 1e-12);
  EXPECT_NEAR(total.g, 1.0, 1e-12);
  EXPECT_NEAR(total.b, 0.9962, 1e-12);
  for (int n = 1; n <= 300; ++n) {
    Color sum(0.0);
    for (int k = 0; k < n; ++k) {
      const Color hue = dispersion_hue(k, n);
      EXPECT_GE(hue.r, 0);
      EXPECT_GE(hue.g, 0);
      EXPECT_GE(hue.b, 0);
      sum += hue;
    }
    expect_color_near(sum, total, 1e-12);
  }
}

// POV-Ray 3.7's tints read from its renders of a white stripe through a prism (16-bit linear).
TEST(Dispersion, HuesMatchPovRaysRenders) {
  expect_color_near(dispersion_hue(0, 2), Color(0.03949, 0.2724, 0.98402), 1e-4);
  expect_color_near(dispersion_hue(1, 2), Color(0.9543, 0.72755, 0.01221), 1e-4);
  expect_color_near(dispersion_hue(0, 3), Color(0.03951, 0.0015, 0.69441), 1e-4);
  expect_color_near(dispersion_hue(1, 3), Color(0.1593, 0.73486, 0.30179), 1e-4);
  expect_color_near(dispersion_hue(2, 3), Color(0.795, 0.26363, 0.0), 1e-4);
  const Color seven[] = {{0.0365, 0.0, 0.20472},      {0.00299, 0.0, 0.36652}, {0.0, 0.1095, 0.32703},
                         {0.00977, 0.36115, 0.09802}, {0.27082, 0.37867, 0.0}, {0.41669, 0.15058, 0.0},
                         {0.25696, 0.0, 0.0}};
  for (int k = 0; k < 7; ++k) expect_color_near(dispersion_hue(k, 7), seven[k], 1e-4);
}

// One band is the whole spectrum at the nominal ior: plain refraction, tinted by the
// (nearly white) spectrum; no dispersion (D = 1) gives every band the nominal ior.
TEST(Dispersion, OneBandIsPlainRefraction) {
  EXPECT_DOUBLE_EQ(dispersed_ior(1.5, 1.2, spectral_position(spectral_band(0, 1))), 1.5);
  expect_color_near(dispersion_hue(0, 1), spectrum_total(), 1e-15);
  for (int k = 0; k < 7; ++k) EXPECT_DOUBLE_EQ(band_ior(1.33, 1.0, k, 7), 1.33);
}

// The iors POV-Ray refracts its 7 bands at (I = 1.5, D = 1.2), read off the prism's
// deflections: geometric, violet highest, the middle band at the nominal ior.
TEST(Dispersion, IorsAreGeometricAboutTheNominalIor) {
  const double measured[] = {1.62194, 1.58021, 1.53960, 1.50004, 1.46141, 1.42382, 1.38725};
  for (int k = 0; k < 7; ++k) EXPECT_NEAR(band_ior(1.5, 1.2, k, 7), measured[k], 2e-4);
  EXPECT_DOUBLE_EQ(band_ior(1.5, 1.2, 3, 7), 1.5);
  for (int n : {2, 5, 64}) {
    for (int k = 0; k + 1 < n; ++k)
      EXPECT_NEAR(band_ior(1.5, 1.2, k, n) / band_ior(1.5, 1.2, k + 1, n), std::pow(1.2, 1.0 / n), 1e-5);
    // (The band a ray carries is rounded to 2⁻¹⁶: its ior is within 2·10⁻⁶ of the exact one.)
    // The outer bands' centres: D^(±(½ − 1/2N)), their ratio D^(1 − 1/N).
    EXPECT_NEAR(band_ior(1.5, 1.2, 0, n) / band_ior(1.5, 1.2, n - 1, n), std::pow(1.2, 1 - 1.0 / n), 1e-5);
  }
}

}  // namespace
}  // namespace solidray
