// Radiance RGBE pictures (.hdr, .pic), as Greg Ward's format defines them.
//
// A text header ("#?RADIANCE" or "#?RGBE", then lines such as FORMAT=32-bit_rle_rgbe, up to
// an empty line), the resolution line, then the scanlines. A pixel is four bytes: a mantissa
// each for red, green and blue and a shared exponent e; the colour is m · 2^(e − 136), the
// mantissas being 8-bit fractions of 2^(e − 128), and e = 0 is black. POV-Ray and Radiance
// itself read the mantissa as m + ½ (the middle of its step): so does this reader.
// Scanlines come in three forms: flat (width pixels); "new" run-length encoded, flagged by
// the bytes 2, 2 and the width (8 to 32767), each of the four byte planes in turn as runs
// (a count above 128: count − 128 copies of one byte) and literals (a count up to 128 of
// bytes); and the old RLE, where a pixel 1, 1, 1, n repeats the previous pixel n times
// (n shifted left by 8 for each such pixel in a row).

#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "image/float_image.hpp"
#include "image/image.hpp"

namespace solidray {

FloatImage read_hdr(const std::filesystem::path& path) {
  const std::string name = quoted_file_name(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + name);
  const std::vector<std::uint8_t> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto fail = [&](const std::string& why) { throw std::runtime_error("cannot read " + name + ": " + why); };
  std::size_t pos = 0;
  auto line = [&] {
    std::string text;
    while (pos < data.size() && data[pos] != '\n') {
      if (text.size() > 4096) fail("a damaged header (a line too long)");
      text += static_cast<char>(data[pos++]);
    }
    if (pos >= data.size()) fail("the header is truncated");
    ++pos;
    return text;
  };
  if (data.size() < 2 || data[0] != '#' || data[1] != '?') fail("not a Radiance HDR file");
  line();  // "#?RADIANCE", "#?RGBE" or another program's name
  while (true) {
    const std::string text = line();
    if (text.empty()) break;
    if (text.rfind("FORMAT=", 0) == 0 && text != "FORMAT=32-bit_rle_rgbe")
      fail("unsupported pixel format '" + text.substr(7) + "' (only 32-bit_rle_rgbe is read)");
  }
  // The resolution: "-Y H +X W" (top row first) or "+Y H +X W" (bottom row first).
  std::istringstream resolution(line());
  std::string y_axis, x_axis;
  long height = 0, width = 0;
  resolution >> y_axis >> height >> x_axis >> width;
  if (!resolution || (y_axis != "-Y" && y_axis != "+Y") || x_axis != "+X")
    fail("unsupported resolution line (only '-Y H +X W' and '+Y H +X W' are read)");
  if (width < 1 || height < 1 || width > 65535 || height > 65535) fail("a damaged header (the image size)");
  // At least one byte a pixel in any encoding that is not a run; a run of one byte plane
  // covers at most 127 pixels for two bytes, so a file holds at most ~64 pixels per byte.
  const std::size_t count = std::size_t(width) * std::size_t(height);
  if (count / 64 > data.size() - pos) fail("the file is truncated");

  FloatImage image(static_cast<int>(width), static_cast<int>(height), {"R", "G", "B"});
  std::vector<std::uint8_t> scanline(std::size_t(width) * 4);
  auto need = [&](std::size_t n) {
    if (data.size() - pos < n) fail("the file is truncated");
  };
  for (long row = 0; row < height; ++row) {
    need(4);
    const bool new_rle = width >= 8 && width < 32768 && data[pos] == 2 && data[pos + 1] == 2 && !(data[pos + 2] & 0x80);
    if (new_rle) {
      if ((long(data[pos + 2]) << 8 | data[pos + 3]) != width) fail("a damaged scanline (its width)");
      pos += 4;
      for (int plane = 0; plane < 4; ++plane) {
        long x = 0;
        while (x < width) {
          need(1);
          const unsigned count_byte = data[pos++];
          if (count_byte > 128) {
            const long n = count_byte - 128;
            if (x + n > width) fail("a damaged scanline (a run past its end)");
            need(1);
            const std::uint8_t v = data[pos++];
            for (long k = 0; k < n; ++k) scanline[std::size_t(x++) * 4 + plane] = v;
          } else {
            const long n = count_byte;
            if (n == 0 || x + n > width) fail("a damaged scanline (a literal past its end)");
            need(std::size_t(n));
            for (long k = 0; k < n; ++k) scanline[std::size_t(x++) * 4 + plane] = data[pos++];
          }
        }
      }
    } else {
      // Flat pixels, with the old run-length pixels (1, 1, 1, n) among them.
      long x = 0;
      int shift = 0;
      while (x < width) {
        need(4);
        const std::uint8_t* p = &data[pos];
        pos += 4;
        if (p[0] == 1 && p[1] == 1 && p[2] == 1) {
          if (x == 0) fail("a damaged scanline (a repeat with nothing before it)");
          const long n = shift < 24 ? long(p[3]) << shift : width;
          if (x + n > width) fail("a damaged scanline (a run past its end)");
          for (long k = 0; k < n; ++k, ++x)
            for (int c = 0; c < 4; ++c) scanline[std::size_t(x) * 4 + c] = scanline[std::size_t(x - 1) * 4 + c];
          shift += 8;
        } else {
          for (int c = 0; c < 4; ++c) scanline[std::size_t(x) * 4 + c] = p[c];
          ++x;
          shift = 0;
        }
      }
    }
    const long y = y_axis == "-Y" ? row : height - 1 - row;
    for (long x = 0; x < width; ++x) {
      const std::uint8_t* p = &scanline[std::size_t(x) * 4];
      const float scale = p[3] == 0 ? 0.0f : std::ldexp(1.0f, int(p[3]) - 136);
      for (int c = 0; c < 3; ++c)
        image.at(static_cast<int>(x), static_cast<int>(y), c) = p[3] == 0 ? 0.0f : (p[c] + 0.5f) * scale;
    }
  }
  return image;
}

}  // namespace solidray
