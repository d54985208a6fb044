// Truevision TGA: colour-mapped (1, 9), true-colour (2, 10) and greyscale (3, 11) images,
// uncompressed or run-length encoded, 8, 15/16, 24 or 32 bits a pixel, with either origin.
// Read into 8-bit RGB, row 0 at the top. The fourth byte of 32-bit pixels (or 32-bit colour
// map entries) is alpha when the descriptor's alpha-bits field says there is one (POV-Ray
// 3.7 writes 8 there with +UA); their 8-bit samples are taken as sRGB, as POV-Ray 3.7 does
// (measured: an image_map of a TGA it wrote gives back the same bytes).

#include <algorithm>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "image/image.hpp"

namespace solidray {

Image read_tga(const std::filesystem::path& path, bool palette_indices) {
  const std::string name = quoted_file_name(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + name);
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto byte = [&](std::size_t i) { return static_cast<unsigned>(static_cast<unsigned char>(data[i])); };
  auto word = [&](std::size_t i) { return byte(i) | byte(i + 1) << 8; };
  if (data.size() < 18) throw std::runtime_error("cannot read " + name + ": not a TGA file (too short)");
  const unsigned id_length = byte(0), map_type = byte(1), type = byte(2);
  const unsigned map_first = word(3), map_length = word(5), map_bits = byte(7);
  const unsigned width = word(12), height = word(14), bits = byte(16), descriptor = byte(17);
  const bool rle = type >= 9;
  const unsigned kind = rle ? type - 8 : type;  // 1 colour-mapped, 2 true colour, 3 grey
  if (kind < 1 || kind > 3 || map_type > 1 || width == 0 || height == 0)
    throw std::runtime_error("cannot read " + name + ": not a TGA image this reader knows (type " + std::to_string(type) +
                             ")");
  if ((kind == 1 && (bits != 8 || map_type != 1)) || (kind == 3 && bits != 8) ||
      (kind == 2 && bits != 15 && bits != 16 && bits != 24 && bits != 32))
    throw std::runtime_error("cannot read " + name + ": unsupported TGA pixel size (" + std::to_string(bits) + " bits)");
  std::size_t pos = 18 + id_length;
  // The colour map, as RGB.
  std::vector<unsigned> map;  // 0xAARRGGBB
  auto colour = [&](std::size_t at, unsigned size) -> unsigned {
    if (size == 15 || size == 16) {
      const unsigned v = word(at);
      auto five = [](unsigned c) { return (c << 3) | (c >> 2); };
      return 0xffu << 24 | five((v >> 10) & 31) << 16 | five((v >> 5) & 31) << 8 | five(v & 31);
    }
    const unsigned a = size == 32 ? byte(at + 3) : 0xffu;
    return a << 24 | byte(at + 2) << 16 | byte(at + 1) << 8 | byte(at);  // stored B, G, R (, A)
  };
  if (map_type == 1) {
    const unsigned entry = (map_bits + 7) / 8;
    if (map_bits != 15 && map_bits != 16 && map_bits != 24 && map_bits != 32)
      throw std::runtime_error("cannot read " + name + ": unsupported TGA colour map entries (" + std::to_string(map_bits) +
                               " bits)");
    if (data.size() < pos + std::size_t(map_length) * entry) throw std::runtime_error("cannot read " + name + ": truncated");
    for (unsigned i = 0; i < map_length; ++i) map.push_back(colour(pos + std::size_t(i) * entry, map_bits));
    pos += std::size_t(map_length) * entry;
  }
  const unsigned pixel_bytes = (bits + 7) / 8;
  const std::size_t count = std::size_t(width) * height;
  // The pixels in file order, each as its raw value (index or grey) or 0xAARRGGBB.
  // What the remaining bytes can hold, before anything is allocated (a damaged header must
  // not ask for gigabytes): a pixel each, or up to 128 for one run-length packet.
  const std::size_t left = data.size() - std::min(pos, data.size());
  const std::size_t most = rle ? left / (1 + pixel_bytes) * 128 + 128 : left / pixel_bytes;
  if (count > most) throw std::runtime_error("cannot read " + name + ": the file is truncated");
  if (count > (std::size_t(1) << 28)) throw std::runtime_error("cannot read " + name + ": image too large");
  std::vector<unsigned> raw;
  raw.reserve(count);
  auto pixel = [&](std::size_t at) { return kind == 2 ? colour(at, bits) : byte(at); };
  while (raw.size() < count) {
    if (!rle) {
      if (data.size() < pos + pixel_bytes) throw std::runtime_error("cannot read " + name + ": the file is truncated");
      raw.push_back(pixel(pos));
      pos += pixel_bytes;
      continue;
    }
    if (pos >= data.size()) throw std::runtime_error("cannot read " + name + ": the file is truncated");
    const unsigned header = byte(pos++), run = (header & 0x7f) + 1;
    const bool repeat = header & 0x80;
    for (unsigned k = 0; k < run && raw.size() < count; ++k) {
      if (data.size() < pos + pixel_bytes) throw std::runtime_error("cannot read " + name + ": the file is truncated");
      raw.push_back(pixel(pos));
      if (!repeat || k + 1 == run) pos += pixel_bytes;
    }
  }
  Image image;
  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  image.bits = 8;
  image.file_gamma = 0;
  image.grey = kind == 3;
  image.palette = kind == 1;
  image.samples.resize(count * 3);
  const bool has_alpha = (descriptor & 0x0f) != 0 && ((kind == 2 && bits == 32) || (kind == 1 && map_bits == 32)) &&
                         !(kind == 1 && palette_indices);
  if (has_alpha) image.alpha.resize(count);
  const bool top_first = descriptor & 0x20, right_first = descriptor & 0x10;
  for (unsigned y = 0; y < height; ++y)
    for (unsigned x = 0; x < width; ++x) {
      const unsigned v = raw[std::size_t(top_first ? y : height - 1 - y) * width + (right_first ? width - 1 - x : x)];
      unsigned rgb;
      if (kind == 1 && !palette_indices) {
        if (v < map_first || v - map_first >= map.size())
          throw std::runtime_error("cannot read " + name + ": a colour index outside the colour map");
        rgb = map[v - map_first];
      } else if (kind == 2) {
        rgb = v;
      } else {
        rgb = v << 16 | v << 8 | v;
      }
      if (has_alpha) image.alpha[std::size_t(y) * width + x] = std::uint16_t(rgb >> 24);
      std::uint16_t* out = &image.samples[(std::size_t(y) * width + x) * 3];
      out[0] = std::uint16_t(rgb >> 16 & 0xff);
      out[1] = std::uint16_t(rgb >> 8 & 0xff);
      out[2] = std::uint16_t(rgb & 0xff);
    }
  return image;
}

}  // namespace solidray
