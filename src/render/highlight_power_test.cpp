#include "render/highlight_power.hpp"

#include <gtest/gtest.h>

#include <random>

namespace solidray {
namespace {

TEST(HighlightPower, IntegerExponentsMatchPowToERoundings) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  for (double e : {1.0, 2.0, 3.0, 7.0, 20.0, 40.0, 64.0, 100.0, 255.0, 1024.0}) {
    for (int i = 0; i < 20000; ++i) {
      const double x = i == 0 ? 1.0 : 1 - unit(rng) * unit(rng);  // many near 1, where highlights are
      const double expected = std::pow(x, e);
      const double got = highlight_power(x, e);
      if (expected < 1e-290) {  // subnormal range: only absolute agreement means anything
        EXPECT_LT(got, 1e-289) << x << "^" << e;
        continue;
      }
      // A squaring doubles the relative error it inherits, so x^e is good to about e·ε/2
      // (plus one ε per multiplication): (e + 2·log2(e) + 2)·ε bounds it.
      const double bound = (e + 2 * std::log2(e) + 2) * std::numeric_limits<double>::epsilon();
      EXPECT_NEAR(got / expected, 1.0, bound) << x << "^" << e;
    }
  }
  EXPECT_EQ(highlight_power(1.0, 40), 1.0);
  EXPECT_EQ(highlight_power(0.5, 3), 0.125);  // exact in binary
}

TEST(HighlightPower, OtherExponentsAndArgumentsAreStdPow) {
  for (double x : {0.3, 0.999, 1.0000000000000002, 2.0, 0.0})
    for (double e : {0.5, 1.5, 19.999999999999996, 2000.0, 0.0, -2.0})
      EXPECT_EQ(highlight_power(x, e), std::pow(x, e)) << x << "^" << e;
  // x beyond (0, 1] with an integer exponent: also std::pow (rounding can nudge a cosine
  // just past 1).
  EXPECT_EQ(highlight_power(1.0000000000000002, 40), std::pow(1.0000000000000002, 40));
  EXPECT_EQ(highlight_power(0.0, 40), std::pow(0.0, 40));
}

}  // namespace
}  // namespace solidray
