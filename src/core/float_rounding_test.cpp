#include "core/float_rounding.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <random>
#include <vector>

namespace solidray {
namespace {

// The definition, spelled with libm: the nearest float, moved one step outward when it
// lies on the wrong side of t.
float reference_above(double t) {
  if (!std::isfinite(t)) return static_cast<float>(t);
  const float f = static_cast<float>(t);
  return static_cast<double>(f) >= t ? f : std::nextafter(f, std::numeric_limits<float>::infinity());
}
float reference_below(double t) {
  if (!std::isfinite(t)) return static_cast<float>(t);
  const float f = static_cast<float>(t);
  return static_cast<double>(f) <= t ? f : std::nextafter(f, -std::numeric_limits<float>::infinity());
}

void expect_same_bits(float a, float b, double t) {
  if (std::isnan(a) && std::isnan(b)) return;
  EXPECT_EQ(std::bit_cast<std::uint32_t>(a), std::bit_cast<std::uint32_t>(b)) << "t = " << t;
}

TEST(FloatRounding, AgreesWithNextafterEverywhere) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  constexpr float fmax = std::numeric_limits<float>::max(), fmin = std::numeric_limits<float>::denorm_min();
  std::vector<double> ts = {0.0, -0.0, 1.0, -1.0, 0.1, -0.1, 1e-50, -1e-50, 1e-40, -1e-40, fmin, -fmin, 0.5 * fmin,
                            -0.5 * fmin, 1.5 * fmin, fmax, -fmax, static_cast<double>(fmax) * (1 + 1e-12),
                            -static_cast<double>(fmax) * (1 + 1e-12), 1e39, -1e39, 1e300, -1e300, inf, -inf,
                            std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<float>::min(),
                            std::nextafter(static_cast<double>(std::numeric_limits<float>::min()), 0.0)};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> mantissa(-1, 1);
  std::uniform_int_distribution<int> exponent(-160, 140);
  for (int i = 0; i < 200000; ++i) ts.push_back(std::ldexp(mantissa(rng), exponent(rng)));
  for (int i = 0; i < 20000; ++i) {  // exact floats and their double neighbours
    const float f = static_cast<float>(std::ldexp(mantissa(rng), exponent(rng) / 2));
    ts.push_back(f);
    ts.push_back(std::nextafter(static_cast<double>(f), inf));
    ts.push_back(std::nextafter(static_cast<double>(f), -inf));
  }
  for (double t : ts) {
    expect_same_bits(float_above(t), reference_above(t), t);
    expect_same_bits(float_below(t), reference_below(t), t);
    if (std::isfinite(t) && std::abs(t) <= fmax) {
      EXPECT_GE(static_cast<double>(float_above(t)), t);
      EXPECT_LE(static_cast<double>(float_below(t)), t);
    }
    if (HasFailure()) break;
  }
}

}  // namespace
}  // namespace solidray
