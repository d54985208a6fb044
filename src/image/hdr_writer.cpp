// Radiance RGBE output (POV-Ray's +FH): the header "#?RADIANCE", a SOFTWARE and a FORMAT line
// and an empty line, the resolution "-Y height +X width" (rows from the top), then the
// scanlines. A pixel's largest channel v = m·2^e with m in [½, 1) (frexp) sets the shared
// exponent byte e + 128 and every channel c becomes the mantissa byte ⌊c·256/2^e⌋ (Greg Ward's
// rule, as POV-Ray writes it; readers add ½). Values below 10⁻³² are black (0, 0, 0, 0);
// negative channels are written as 0 (RGBE has no sign). Rows 8 to 32767 pixels wide are
// run-length encoded the "new" way (the bytes 2, 2 and the width, then each of the four byte
// planes as runs of a repeated byte and literal stretches); other rows are flat.

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "image/float_image.hpp"
#include "image/image_codecs.hpp"

namespace solidray::detail {
namespace {

std::array<std::uint8_t, 4> rgbe(float r, float g, float b) {
  r = std::max(r, 0.0f);  // (NaN becomes 0 too)
  g = std::max(g, 0.0f);
  b = std::max(b, 0.0f);
  const float v = std::max({r, g, b});
  if (!(v >= 1e-32f)) return {0, 0, 0, 0};
  if (!std::isfinite(v)) return {255, 255, 255, 255};
  int e;
  const float m = std::frexp(v, &e);
  const float scale = m * 256.0f / v;
  return {std::uint8_t(r * scale), std::uint8_t(g * scale), std::uint8_t(b * scale), std::uint8_t(e + 128)};
}

// One byte plane of a row, as runs (count 129–255: count − 128 copies) and literals (1–128).
void encode_plane(const std::vector<std::uint8_t>& plane, std::vector<std::uint8_t>& out) {
  std::size_t i = 0;
  const std::size_t n = plane.size();
  while (i < n) {
    std::size_t run = 1;
    while (i + run < n && run < 127 && plane[i + run] == plane[i]) ++run;
    if (run >= 3) {
      out.push_back(std::uint8_t(128 + run));
      out.push_back(plane[i]);
      i += run;
      continue;
    }
    // Literals up to the next run of three.
    std::size_t literal = 0;
    while (i + literal < n && literal < 128 &&
           !(i + literal + 2 < n && plane[i + literal] == plane[i + literal + 1] &&
             plane[i + literal] == plane[i + literal + 2]))
      ++literal;
    out.push_back(std::uint8_t(literal));
    out.insert(out.end(), plane.begin() + std::ptrdiff_t(i), plane.begin() + std::ptrdiff_t(i + literal));
    i += literal;
  }
}

}  // namespace

std::vector<std::uint8_t> encode_hdr(const FloatImage& image) {
  if (image.width <= 0 || image.height <= 0) throw std::invalid_argument("an HDR image needs pixels");
  if (image.channels.size() != 3) throw std::invalid_argument("an HDR image holds three channels (R, G, B)");
  if (image.samples.size() != std::size_t(image.width) * image.height * 3)
    throw std::invalid_argument("image sample count does not match its size");
  const std::string header = "#?RADIANCE\nSOFTWARE=solidray\nFORMAT=32-bit_rle_rgbe\n\n-Y " +
                             std::to_string(image.height) + " +X " + std::to_string(image.width) + "\n";
  std::vector<std::uint8_t> out(header.begin(), header.end());
  const bool rle = image.width >= 8 && image.width <= 32767;
  std::array<std::vector<std::uint8_t>, 4> planes;
  for (auto& p : planes) p.resize(std::size_t(image.width));
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const auto p = rgbe(image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2));
      if (!rle) {
        out.insert(out.end(), p.begin(), p.end());
        continue;
      }
      for (int c = 0; c < 4; ++c) planes[c][std::size_t(x)] = p[c];
    }
    if (!rle) continue;
    out.insert(out.end(), {2, 2, std::uint8_t(image.width >> 8), std::uint8_t(image.width & 0xff)});
    for (const auto& plane : planes) encode_plane(plane, out);
  }
  return out;
}

}  // namespace solidray::detail
