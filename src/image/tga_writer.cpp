// Truevision TGA output (POV-Ray's +FT and +FC): 8-bit BGR pixels (BGRA, 32 bits, with the
// descriptor's 8 alpha bits when the image has alpha, as POV-Ray's +UA files), rows from the
// top (the descriptor's bit 5), uncompressed (image type 2) or run-length encoded (type 10), with the
// TGA 2.0 footer and no extension area. As POV-Ray's files: a run packet repeats a pixel
// (2 to 128 times), a raw packet lists up to 128 pixels, and no packet crosses the end of a row.

#include "image/image_codecs.hpp"

#include <array>
#include <stdexcept>

namespace solidray::detail {
namespace {

void put16(std::vector<std::uint8_t>& out, int v) {
  out.push_back(std::uint8_t(v & 0xff));
  out.push_back(std::uint8_t(v >> 8 & 0xff));
}

}  // namespace

std::vector<std::uint8_t> encode_tga(const Image& image, bool run_length) {
  validate_image(image);
  if (image.bits != 8) throw std::invalid_argument("TGA files hold 8 bits per channel");
  if (image.width > 0xffff || image.height > 0xffff) throw std::invalid_argument("TGA images are at most 65535 pixels a side");
  std::vector<std::uint8_t> out;
  const bool alpha = image.has_alpha();
  const std::size_t pixel_bytes = alpha ? 4 : 3;
  out.reserve(18 + std::size_t(image.width) * image.height * pixel_bytes + 26);
  out.insert(out.end(), {0, 0, std::uint8_t(run_length ? 10 : 2), 0, 0, 0, 0, 0});  // no id, no colour map
  put16(out, 0);  // x origin
  put16(out, 0);  // y origin
  put16(out, image.width);
  put16(out, image.height);
  out.push_back(alpha ? 32 : 24);      // bits per pixel
  out.push_back(alpha ? 0x28 : 0x20);  // rows from the top; 8 alpha bits or none
  // BGR(A); the fourth byte is 0 and unwritten without alpha (`size` bytes are copied).
  const auto size = static_cast<std::ptrdiff_t>(pixel_bytes);
  auto pixel = [&](int x, int y) {
    const std::size_t p = std::size_t(y) * image.width + x, i = p * 3;
    return std::array<std::uint8_t, 4>{std::uint8_t(image.samples[i + 2]), std::uint8_t(image.samples[i + 1]),
                                       std::uint8_t(image.samples[i]), std::uint8_t(alpha ? image.alpha[p] : 0)};
  };
  for (int y = 0; y < image.height; ++y) {
    if (!run_length) {
      for (int x = 0; x < image.width; ++x) {
        const auto p = pixel(x, y);
        out.insert(out.end(), p.begin(), p.begin() + size);
      }
      continue;
    }
    int x = 0;
    while (x < image.width) {
      // A run of equal pixels from x; else the raw stretch up to the next run of two.
      int run = 1;
      while (x + run < image.width && run < 128 && pixel(x + run, y) == pixel(x, y)) ++run;
      if (run >= 2) {
        out.push_back(std::uint8_t(0x80 | (run - 1)));
        const auto p = pixel(x, y);
        out.insert(out.end(), p.begin(), p.begin() + size);
        x += run;
        continue;
      }
      int raw = 1;
      while (x + raw < image.width && raw < 128 && !(x + raw + 1 < image.width && pixel(x + raw, y) == pixel(x + raw + 1, y)))
        ++raw;
      out.push_back(std::uint8_t(raw - 1));
      for (int i = 0; i < raw; ++i) {
        const auto p = pixel(x + i, y);
        out.insert(out.end(), p.begin(), p.begin() + size);
      }
      x += raw;
    }
  }
  // TGA 2.0 footer: no extension area, no developer area, the signature.
  out.insert(out.end(), 8, 0);
  const char signature[] = "TRUEVISION-XFILE.";
  out.insert(out.end(), signature, signature + sizeof signature);  // with its terminating zero
  return out;
}

}  // namespace solidray::detail
