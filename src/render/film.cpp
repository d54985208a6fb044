#include "render/film.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace solidray {

namespace {

// The code POV-Ray writes for a linear value: round(clamp(encode(clamp(v)))·max).
std::uint16_t direct_code(double v, const OutputEncoding& encoding, double max) {
  if (!(v > 0)) return 0;  // also NaN
  const double encoded = encoding.encode(std::min(v, 1.0));
  return static_cast<std::uint16_t>(std::lround(std::clamp(encoded, 0.0, 1.0) * max));
}

// For 8-bit output, the code of v is the number of thresholds b_1 … b_255 that v reaches,
// where b_k is the smallest double whose direct_code is ≥ k. The encoding is monotonic, so a
// binary search over the bit patterns of non-negative doubles (ordered like the values)
// finds each b_k exactly, and the table gives the same codes as direct_code — without the
// two pow() calls per channel.
std::array<double, 255> thresholds_8bit(const OutputEncoding& encoding) {
  std::array<double, 255> b{};
  for (int k = 1; k <= 255; ++k) {
    std::uint64_t lo = 0, hi = std::bit_cast<std::uint64_t>(1.0);  // code(lo) < k ≤ code(hi)
    while (hi - lo > 1) {
      const std::uint64_t mid = lo + (hi - lo) / 2;
      if (direct_code(std::bit_cast<double>(mid), encoding, 255) >= k)
        hi = mid;
      else
        lo = mid;
    }
    b[k - 1] = std::bit_cast<double>(hi);
  }
  return b;
}

}  // namespace

Image encode_film(const Film& film, const OutputEncoding& encoding, int bits) {
  Image image;
  image.width = film.width;
  image.height = film.height;
  image.bits = bits;
  image.samples.resize(film.pixels.size() * 3);
  std::size_t k = 0;
  if (bits == 8) {
    const auto b = thresholds_8bit(encoding);
    for (const Color& c : film.pixels)
      for (double v : {c.r, c.g, c.b})
        image.samples[k++] = v > 0 ? static_cast<std::uint16_t>(std::upper_bound(b.begin(), b.end(), v) - b.begin()) : 0;
    return image;
  }
  const double max = image.max_value();
  for (const Color& c : film.pixels)
    for (double v : {c.r, c.g, c.b}) image.samples[k++] = direct_code(v, encoding, max);
  return image;
}

}  // namespace solidray
