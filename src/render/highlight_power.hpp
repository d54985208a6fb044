#pragma once
// x^e for the highlight exponents of a finish (phong_size, 1/roughness, brilliance): glibc's
// pow costs ~100 instructions per call and a lit pixel calls it once or twice per light, a
// few % of a whole render. The default exponents are small integers (phong_size 40,
// 1/roughness 20), for which repeated squaring takes at most 2·log2(e) multiplications.
// Each squaring doubles the relative error it inherits, so the result is good to about
// e·ε/2 (40 ulps for e = 40, 1e-13 relative for e = 1024) — far below what an 8- or 16-bit
// sample resolves. Other exponents, and x outside (0, 1] (a cosine rounded past 1), take
// std::pow.

#include <cmath>

namespace solidray {

[[gnu::always_inline]] inline double highlight_power(double x, double e) {
  // Within [1, 1024] the conversion truncates exactly, so `e` is an integer iff it survives
  // the round trip (the same test as e == floor(e), without floor's rounding sequence).
  if (e >= 1 && e <= 1024 && e == static_cast<double>(static_cast<unsigned>(e)) && x > 0 && x <= 1) {
    auto n = static_cast<unsigned>(e);
    double result = 1, base = x;
    while (true) {
      if (n & 1u) result *= base;
      n >>= 1;
      if (n == 0) break;
      base *= base;
    }
    return result;  // may underflow to 0 for tiny x, as pow does
  }
  return std::pow(x, e);
}

}  // namespace solidray
