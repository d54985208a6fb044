// GIF (87a and 89a): the first image of the file, decoded with the variable-length LZW of the
// GIF specification.
//
// LZW as GIF uses it: codes start at min_code_size + 1 bits; 2^min_code_size is the clear
// code (reset the table and the code size), the next one ends the data. Every code after the
// first adds one entry to the table, the previous code's string plus the first byte of the
// current one (for the code not yet in the table, the "KwKwK" case, the previous string plus
// its own first byte); when the next free entry reaches 2^size the size grows, up to 12 bits,
// where the table stays full until the next clear code. Each string is kept as (prefix code,
// last byte, length), so decoding a code writes its bytes backwards from its length, without
// any allocation per code.

#include <array>
#include <memory>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "image/image.hpp"

namespace solidray {
namespace {

constexpr int kMaxCodes = 4096;

struct LzwTable {
  std::array<std::uint16_t, kMaxCodes> prefix{};
  std::array<std::uint8_t, kMaxCodes> last{};
  std::array<std::uint8_t, kMaxCodes> first{};
  std::array<std::uint16_t, kMaxCodes> length{};
};

// Decodes `data` (the image's sub-blocks joined) into `out` (width·height indices, in the
// file's row order). Returns an empty string or what is wrong with the data.
std::string decode_lzw(const std::vector<std::uint8_t>& data, int min_code_size, std::vector<std::uint8_t>& out) {
  auto table = std::make_unique<LzwTable>();
  const int clear = 1 << min_code_size, end = clear + 1;
  for (int i = 0; i < clear; ++i) {
    table->prefix[i] = 0;
    table->last[i] = table->first[i] = static_cast<std::uint8_t>(i);
    table->length[i] = 1;
  }
  int size = min_code_size + 1, next = clear + 2, previous = -1;
  std::size_t written = 0, bit = 0;
  const std::size_t total_bits = data.size() * 8;
  while (written < out.size()) {
    if (bit + size > total_bits) return "the image data is truncated";
    int code = 0;
    for (int k = 0; k < size; ++k, ++bit) code |= ((data[bit >> 3] >> (bit & 7)) & 1) << k;
    if (code == clear) {
      size = min_code_size + 1;
      next = clear + 2;
      previous = -1;
      continue;
    }
    if (code == end) break;
    if (previous < 0) {
      if (code >= clear) return "the image data is damaged (a first code outside the colour table)";
      out[written++] = static_cast<std::uint8_t>(code);
      previous = code;
      continue;
    }
    if (code > next || (code == next && next >= kMaxCodes)) return "the image data is damaged (a code beyond the table)";
    // The entry the previous code and this one make (when the table has room).
    if (next < kMaxCodes) {
      table->prefix[next] = static_cast<std::uint16_t>(previous);
      table->first[next] = table->first[previous];
      table->last[next] = code == next ? table->first[previous] : table->first[code];
      table->length[next] = static_cast<std::uint16_t>(table->length[previous] + 1);
      ++next;
      if (next == (1 << size) && size < 12) ++size;
    }
    // The string of `code`, written backwards from its end; what does not fit is dropped.
    const std::size_t n = table->length[code];
    int c = code;
    for (std::size_t k = n; k-- > 0;) {
      if (written + k < out.size()) out[written + k] = table->last[c];
      c = table->prefix[c];
    }
    written += n;
    previous = code;
  }
  if (written < out.size()) return "the image data ends before the last pixel";
  return {};
}

}  // namespace

Image read_gif(const std::filesystem::path& path, bool palette_indices) {
  const std::string name = quoted_file_name(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + name);
  const std::vector<std::uint8_t> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto fail = [&](const std::string& why) { throw std::runtime_error("cannot read " + name + ": " + why); };
  std::size_t pos = 0;
  auto need = [&](std::size_t n) {
    if (data.size() - pos < n || pos > data.size()) fail("the file is truncated");
  };
  auto word = [&](std::size_t at) { return unsigned(data[at]) | unsigned(data[at + 1]) << 8; };
  if (data.size() < 13) fail("not a GIF file (too short)");
  const std::string signature(data.begin(), data.begin() + 6);
  if (signature != "GIF87a" && signature != "GIF89a") fail("not a GIF file");
  const unsigned screen_flags = data[10];
  pos = 13;
  // Colour tables: 2^(n+1) RGB entries. The map is padded to 256 entries with black, the
  // colour an index beyond a short table gets.
  std::vector<std::array<std::uint8_t, 3>> global, local;
  auto read_table = [&](unsigned flags, std::vector<std::array<std::uint8_t, 3>>& table) {
    const std::size_t entries = std::size_t(2) << (flags & 7);
    need(entries * 3);
    table.assign(256, {0, 0, 0});
    for (std::size_t i = 0; i < entries; ++i)
      for (int c = 0; c < 3; ++c) table[i][c] = data[pos + 3 * i + c];
    pos += entries * 3;
  };
  if (screen_flags & 0x80) read_table(screen_flags, global);
  auto skip_sub_blocks = [&] {
    while (true) {
      need(1);
      const std::size_t n = data[pos++];
      if (n == 0) return;
      need(n);
      pos += n;
    }
  };
  int transparent = -1;
  while (true) {
    need(1);
    const std::uint8_t introducer = data[pos++];
    if (introducer == 0x3b) fail("the file holds no image");
    if (introducer == 0x21) {
      need(1);
      const std::uint8_t label = data[pos++];
      // A graphic control extension before the image: its transparent colour index.
      if (label == 0xf9) {
        need(6);
        if (data[pos] >= 4 && (data[pos + 1] & 1)) transparent = data[pos + 4];
      }
      skip_sub_blocks();
      continue;
    }
    if (introducer != 0x2c) fail("the file is damaged (an unknown block)");
    break;
  }
  // The image descriptor, its colour table and the LZW data.
  need(9);
  const unsigned width = word(pos + 4), height = word(pos + 6), flags = data[pos + 8];
  pos += 9;
  if (width == 0 || height == 0) fail("the image is empty");
  if (flags & 0x80) read_table(flags, local);
  const auto& table = (flags & 0x80) ? local : global;
  if (table.empty()) fail("the image has no colour table");
  need(1);
  const int min_code_size = data[pos++];
  if (min_code_size < 1 || min_code_size > 11) fail("the image data is damaged (an LZW code size of " +
                                                      std::to_string(min_code_size) + ")");
  std::vector<std::uint8_t> lzw;
  while (true) {
    need(1);
    const std::size_t n = data[pos++];
    if (n == 0) break;
    need(n);
    lzw.insert(lzw.end(), data.begin() + static_cast<long>(pos), data.begin() + static_cast<long>(pos + n));
    pos += n;
  }
  // Every pixel needs at least one bit of code data; a short file cannot ask for more.
  const std::size_t count = std::size_t(width) * height;
  if (count / 4096 > lzw.size() * 8) fail("the image data is truncated");
  if (count > (std::size_t(1) << 28)) fail("image too large");
  std::vector<std::uint8_t> indices(count);
  if (const std::string why = decode_lzw(lzw, min_code_size, indices); !why.empty()) fail(why);

  Image image;
  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  image.bits = 8;
  image.file_gamma = 0;  // sRGB, as POV-Ray 3.7 takes a GIF's colours (measured)
  image.palette = true;
  image.samples.resize(count * 3);
  const bool has_alpha = transparent >= 0 && !palette_indices;
  if (has_alpha) image.alpha.assign(count, 255);
  // Interlaced images store rows 0, 8, 16, …, then 4, 12, …, then 2, 6, …, then 1, 3, ….
  const bool interlaced = flags & 0x40;
  std::vector<unsigned> row_of(height);
  if (interlaced) {
    unsigned k = 0;
    for (const auto& [start, step] : {std::pair{0u, 8u}, {4u, 8u}, {2u, 4u}, {1u, 2u}})
      for (unsigned y = start; y < height; y += step) row_of[k++] = y;
  } else {
    for (unsigned y = 0; y < height; ++y) row_of[y] = y;
  }
  for (unsigned k = 0; k < height; ++k)
    for (unsigned x = 0; x < width; ++x) {
      const std::uint8_t index = indices[std::size_t(k) * width + x];
      const std::size_t p = std::size_t(row_of[k]) * width + x;
      for (int c = 0; c < 3; ++c) image.samples[3 * p + c] = palette_indices ? index : table[index][c];
      if (has_alpha && index == transparent) image.alpha[p] = 0;
    }
  return image;
}

}  // namespace solidray
