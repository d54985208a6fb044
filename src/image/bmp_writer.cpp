// Windows bitmap output (POV-Ray's +FB): a BITMAPFILEHEADER, a 40-byte BITMAPINFOHEADER,
// then 24-bit BGR rows from the bottom up, each padded to a multiple of four bytes — the
// layout of POV-Ray 3.7's files (resolution and colour counts left at 0). An image with
// alpha is written as POV-Ray's +UA files are: 32-bit BGRA pixels under the same 40-byte
// header (BI_RGB), the fourth byte the alpha.

#include "image/image_codecs.hpp"

#include <stdexcept>

namespace solidray::detail {
namespace {

void put16(std::vector<std::uint8_t>& out, std::uint32_t v) {
  out.push_back(std::uint8_t(v & 0xff));
  out.push_back(std::uint8_t(v >> 8 & 0xff));
}
void put32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  put16(out, v & 0xffff);
  put16(out, v >> 16);
}

}  // namespace

std::vector<std::uint8_t> encode_bmp(const Image& image) {
  validate_image(image);
  if (image.bits != 8) throw std::invalid_argument("BMP files hold 8 bits per channel");
  const bool alpha = image.has_alpha();
  const std::size_t pixel_bytes = alpha ? 4 : 3;
  const std::size_t row = (std::size_t(image.width) * pixel_bytes + 3) / 4 * 4;
  const std::size_t pixels = row * image.height;
  if (pixels > 0xffffff00u) throw std::invalid_argument("the image is too large for a BMP file");
  std::vector<std::uint8_t> out;
  out.reserve(54 + pixels);
  out.push_back('B');
  out.push_back('M');
  put32(out, std::uint32_t(54 + pixels));  // file size
  put32(out, 0);                           // reserved
  put32(out, 54);                          // where the pixels start
  put32(out, 40);                          // BITMAPINFOHEADER
  put32(out, std::uint32_t(image.width));
  put32(out, std::uint32_t(image.height));  // positive: bottom-up rows
  put16(out, 1);                            // planes
  put16(out, alpha ? 32 : 24);              // bits per pixel
  put32(out, 0);                            // no compression
  put32(out, std::uint32_t(pixels));
  put32(out, 0);  // horizontal and vertical resolution: unknown
  put32(out, 0);
  put32(out, 0);  // colours used, important: none (no palette)
  put32(out, 0);
  for (int y = image.height - 1; y >= 0; --y) {
    for (int x = 0; x < image.width; ++x) {
      const std::size_t p = std::size_t(y) * image.width + x, i = p * 3;
      out.insert(out.end(), {std::uint8_t(image.samples[i + 2]), std::uint8_t(image.samples[i + 1]),
                             std::uint8_t(image.samples[i])});
      if (alpha) out.push_back(std::uint8_t(image.alpha[p]));
    }
    out.insert(out.end(), row - std::size_t(image.width) * pixel_bytes, 0);
  }
  return out;
}

}  // namespace solidray::detail
