// The lattice noise's invariants, which its fast floor and gradient table must keep: zero at
// lattice points, a period of 256 along each axis, and the same cells either side of zero
// (a floor that truncated towards zero would shift every negative cell by one).
#include "scene/noise.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace solidray {
namespace {

TEST(Noise, IsZeroAtLatticePoints) {
  for (int x = -300; x <= 300; x += 37)
    for (int y = -5; y <= 5; ++y)
      for (int z : {-1000, -1, 0, 1, 999}) EXPECT_EQ(gradient_noise(Vec3(x, y, z)), 0.0) << x << " " << y << " " << z;
  // Far out, where the lattice index comes from the library floor: still a lattice point.
  EXPECT_EQ(gradient_noise(Vec3(0x1p62, 3, 0x1p70)), 0.0);
}

TEST(Noise, RepeatsEvery256UnitsAlsoAcrossZero) {
  // Dyadic points, so that adding 256 is exact and the fractions are the same bits.
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> k(-64 * 300, 64 * 300);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 p(k(rng) / 64.0, k(rng) / 64.0, k(rng) / 64.0);
    const double n = gradient_noise(p);
    EXPECT_EQ(gradient_noise(p + Vec3(256, 0, 0)), n);
    EXPECT_EQ(gradient_noise(p + Vec3(0, -256, 0)), n);
    EXPECT_EQ(gradient_noise(p + Vec3(0, 0, 512)), n);
  }
  // −0.25 lies in the cell of 255 (floor −1), as 255.75 does.
  EXPECT_EQ(gradient_noise(Vec3(-0.25, 0.5, -3.75)), gradient_noise(Vec3(255.75, 0.5, 252.25)));
}

TEST(Noise, IsContinuousAcrossCellFaces) {
  // Perlin's quintic fade makes the value continuous where the lattice cell changes.
  for (double x : {-2.0, -1.0, 0.0, 1.0, 17.0})
    EXPECT_NEAR(gradient_noise(Vec3(x - 1e-9, 0.3, 0.7)), gradient_noise(Vec3(x + 1e-9, 0.3, 0.7)), 1e-7);
}

}  // namespace
}  // namespace solidray
