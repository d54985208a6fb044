#include "render/iridescence.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace solidray {
namespace {

const Color kDefaultWavelengths(0.70, 0.52, 0.48);

Finish irid(double amount, double thickness, double turbulence = 0) {
  Finish f;
  f.irid = amount;
  f.irid_thickness = thickness;
  f.irid_turbulence = turbulence;
  return f;
}

// Values read from POV-Ray 3.7's 16-bit linear renders of a diffuse sphere under a parallel
// light from the eye (so cos θ_l = cos θ_e): the ratio of the lit colour with and without irid.
TEST(Iridescence, MatchesPovRaysRenders) {
  const Finish f = irid(0.5, 0.5);
  const Color head_on = irid_factor(f, 0.5, 1, 1, kDefaultWavelengths);
  EXPECT_NEAR(head_on.r, 0.5495, 1e-4);
  EXPECT_NEAR(head_on.g, 1.4427, 1e-4);
  EXPECT_NEAR(head_on.b, 1.4330, 1e-4);
  const Color tilted = irid_factor(f, 0.5, 0.9001, 0.9001, kDefaultWavelengths);  // 0.4356 off the centre
  EXPECT_NEAR(tilted.r, 0.8882, 2e-3);
  EXPECT_NEAR(tilted.g, 0.9404, 2e-3);
  EXPECT_NEAR(tilted.b, 1.3541, 2e-3);
}

// The phase depends on the sum of the two cosines (light and eye play the same part), on
// their sizes, and on nothing else; amount 0 leaves the light as it is.
TEST(Iridescence, LightAndEyeAreInterchangeable) {
  const Finish f = irid(0.7, 0.8);
  for (double a : {0.1, 0.5, 0.93})
    for (double b : {0.2, 0.6, 1.0}) {
      const Color x = irid_factor(f, 0.8, a, b, kDefaultWavelengths);
      EXPECT_EQ(x, irid_factor(f, 0.8, b, a, kDefaultWavelengths));
      EXPECT_EQ(x, irid_factor(f, 0.8, -a, b, kDefaultWavelengths));
      for (double c : {x.r, x.g, x.b}) {
        EXPECT_GE(c, 1 - 0.7 - 1e-12);
        EXPECT_LE(c, 1 + 0.7 + 1e-12);
      }
    }
  EXPECT_EQ(irid_factor(irid(0, 0.8), 0.8, 0.3, 0.4, kDefaultWavelengths), Color(1.0));
  // A film of thickness 0 adds the whole amount (cos 0 = 1) in every channel.
  EXPECT_EQ(irid_factor(f, 0.0, 0.3, 0.4, kDefaultWavelengths), Color(1.7));
}

// Without turbulence the thickness is the same everywhere; with it, it is T·(1 + U·t) with t
// spread as in POV-Ray's renders (mean 1.0, standard deviation 0.56 over a large surface),
// reproducibly.
TEST(Iridescence, TurbulenceVariesTheThicknessAsPovRay) {
  EXPECT_EQ(irid_thickness_at(irid(0.3, 0.4), {1.3, -2.1, 0.7}), 0.4);
  const Finish f = irid(0.3, 0.5, 0.5);
  double sum = 0, sum2 = 0;
  const int n = 40;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Vec3 p{0.77 * i + 0.1, 0.31 * j, 0.53 * i - 0.29 * j};
      const double thickness = irid_thickness_at(f, p);
      EXPECT_EQ(thickness, irid_thickness_at(f, p));
      const double t = (thickness / 0.5 - 1) / 0.5;
      sum += t;
      sum2 += t * t;
    }
  const double mean = sum / (n * n), sd = std::sqrt(sum2 / (n * n) - mean * mean);
  EXPECT_NEAR(mean, 1.0, 0.08);
  EXPECT_NEAR(sd, 0.57, 0.08);
}

}  // namespace
}  // namespace solidray
