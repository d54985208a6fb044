// Netpbm greymaps and pixmaps: P2/P5 (grey) and P3/P6 (RGB), ASCII or binary, any maxval up
// to 65535 (binary samples of two bytes, most significant first, above 255). Samples are
// kept as they are when maxval is 255 or 65535, else rescaled to 8 or 16 bits (rounded).
// file_gamma 1: POV-Ray 3.7 takes a Netpbm file's values as linear (measured: an image_map of
// a PPM it wrote with 124 everywhere renders as 185, the sRGB encoding of 124/255).

#include <cctype>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "image/image.hpp"

namespace solidray {

namespace {

// The header's next number after whitespace and '#' comments; −1 when there is none.
long header_number(const std::string& data, std::size_t& pos) {
  while (pos < data.size()) {
    const unsigned char c = static_cast<unsigned char>(data[pos]);
    if (c == '#') {
      while (pos < data.size() && data[pos] != '\n' && data[pos] != '\r') ++pos;
    } else if (std::isspace(c)) {
      ++pos;
    } else {
      break;
    }
  }
  if (pos >= data.size() || !std::isdigit(static_cast<unsigned char>(data[pos]))) return -1;
  long v = 0;
  while (pos < data.size() && std::isdigit(static_cast<unsigned char>(data[pos]))) {
    v = v * 10 + (data[pos] - '0');
    if (v > 1000000000) return -1;
    ++pos;
  }
  return v;
}

}  // namespace

Image read_pnm(const std::filesystem::path& path) {
  const std::string name = quoted_file_name(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + name);
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (data.size() < 2 || data[0] != 'P' || (data[1] != '2' && data[1] != '3' && data[1] != '5' && data[1] != '6'))
    throw std::runtime_error("cannot read " + name + ": not a PGM or PPM file (P2, P3, P5 or P6)");
  const bool binary = data[1] == '5' || data[1] == '6';
  const int channels = data[1] == '3' || data[1] == '6' ? 3 : 1;
  std::size_t pos = 2;
  const long width = header_number(data, pos), height = header_number(data, pos), maxval = header_number(data, pos);
  if (width < 1 || height < 1 || maxval < 1 || maxval > 65535)
    throw std::runtime_error("cannot read " + name + ": a damaged header (width, height and maxval up to 65535)");
  if (static_cast<double>(width) * height > 1e9) throw std::runtime_error("cannot read " + name + ": image too large");
  const std::size_t count = static_cast<std::size_t>(width) * height * channels;
  // What the file can hold, before anything is allocated (a damaged header must not ask for
  // gigabytes): binary samples of 1 or 2 bytes, ASCII ones of at least 2 (digit, space).
  const std::size_t left = data.size() - pos;
  if (count > (binary ? left / (maxval > 255 ? 2 : 1) : left / 2 + 1))
    throw std::runtime_error("cannot read " + name + ": the file is truncated");
  Image image;
  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  image.bits = maxval > 255 ? 16 : 8;
  image.grey = channels == 1;
  image.file_gamma = 1;
  image.samples.resize(static_cast<std::size_t>(width) * height * 3);
  const long target = image.bits == 16 ? 65535 : 255;
  auto store = [&](std::size_t k, long v) {
    if (v > maxval) throw std::runtime_error("cannot read " + name + ": a sample above the maxval");
    const auto s = static_cast<std::uint16_t>(maxval == target ? v : (v * target + maxval / 2) / maxval);
    if (channels == 3) {
      image.samples[k] = s;
    } else {
      for (int c = 0; c < 3; ++c) image.samples[3 * k + c] = s;
    }
  };
  if (binary) {
    ++pos;  // the single whitespace after maxval
    const std::size_t bytes = maxval > 255 ? 2 : 1;
    if (data.size() < pos + count * bytes) throw std::runtime_error("cannot read " + name + ": the file is truncated");
    for (std::size_t k = 0; k < count; ++k) {
      const auto* p = reinterpret_cast<const unsigned char*>(data.data() + pos + k * bytes);
      store(k, bytes == 2 ? (p[0] << 8 | p[1]) : p[0]);
    }
  } else {
    for (std::size_t k = 0; k < count; ++k) {
      const long v = header_number(data, pos);
      if (v < 0) throw std::runtime_error("cannot read " + name + ": the file is truncated or damaged");
      store(k, v);
    }
  }
  return image;
}

}  // namespace solidray
