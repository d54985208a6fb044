// Baseline TIFF strips: the first image of a classic TIFF file (II or MM), uncompressed,
// PackBits or LZW (with or without horizontal differencing, Predictor 2), 8 or 16 bits a
// sample, greyscale (BlackIsZero or WhiteIsZero), RGB or an 8-bit palette, with or without
// one extra sample taken as alpha; chunky samples only (PlanarConfiguration 1). Tiles,
// other compressions (Deflate, JPEG, CCITT), bilevel and float images are refused with an
// error that names what the file has. The samples are linear (file_gamma 1), as POV-Ray 3.7
// takes them (measured: an 8-bit 128 maps to 0.502 under assumed_gamma 1), and reduced to
// 8 bits as POV-Ray reduces them (read_tiff below).
//
// Why our own reader and not libtiff: these are the files POV-Ray users have (its own +FT
// output is an uncompressed or LZW strip RGB(A) TIFF), the code is ~300 lines with no new
// dependency, and a damaged file stays an error here rather than libtiff's warnings on
// stderr.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "image/image.hpp"

namespace solidray {
namespace {

constexpr std::size_t max_pixels = std::size_t(1) << 26;  // 8192 × 8192: a bound on memory

struct Field {
  unsigned type = 0;
  std::uint32_t count = 0;
  std::size_t offset = 0;  // of the value (in the entry itself when it fits in 4 bytes)
};

class TiffFile {
 public:
  TiffFile(std::string data, std::string name) : data_(std::move(data)), name_(std::move(name)) {
    if (data_.size() < 8) fail("not a TIFF file (too short)");
    if (data_.compare(0, 2, "II") == 0)
      big_ = false;
    else if (data_.compare(0, 2, "MM") == 0)
      big_ = true;
    else
      fail("not a TIFF file");
    if (u16(2) != 42) fail(u16(2) == 43 ? "BigTIFF files are not supported" : "not a TIFF file");
  }

  [[noreturn]] void fail(const std::string& why) const { throw std::runtime_error("cannot read " + name_ + ": " + why); }

  unsigned u8(std::size_t at) const {
    if (at >= data_.size()) fail("the file is truncated");
    return static_cast<unsigned char>(data_[at]);
  }
  unsigned u16(std::size_t at) const { return big_ ? u8(at) << 8 | u8(at + 1) : u8(at) | u8(at + 1) << 8; }
  std::uint32_t u32(std::size_t at) const {
    return big_ ? std::uint32_t(u16(at)) << 16 | u16(at + 2) : u16(at) | std::uint32_t(u16(at + 2)) << 16;
  }
  bool big_endian() const { return big_; }
  const std::string& data() const { return data_; }

  // The first IFD's entries by tag.
  std::vector<std::pair<unsigned, Field>> first_directory() const {
    const std::size_t at = u32(4);
    const unsigned n = u16(at);
    std::vector<std::pair<unsigned, Field>> fields;
    for (unsigned i = 0; i < n; ++i) {
      const std::size_t e = at + 2 + 12 * std::size_t(i);
      Field f;
      f.type = u16(e + 2);
      f.count = u32(e + 4);
      const std::size_t size = type_size(f.type) * std::size_t(f.count);
      f.offset = size <= 4 ? e + 8 : u32(e + 8);
      fields.emplace_back(u16(e), f);
    }
    return fields;
  }

  static std::size_t type_size(unsigned type) {
    switch (type) {
      case 1: case 2: case 6: case 7: return 1;  // BYTE, ASCII, SBYTE, UNDEFINED
      case 3: case 8: return 2;                  // SHORT, SSHORT
      case 4: case 9: case 11: return 4;         // LONG, SLONG, FLOAT
      case 5: case 10: case 12: return 8;        // RATIONAL, SRATIONAL, DOUBLE
      default: return 0;
    }
  }

  // Value i of an integer field (BYTE, SHORT or LONG).
  std::uint32_t value(const Field& f, std::uint32_t i) const {
    if (i >= f.count) fail("a field has too few values");
    switch (f.type) {
      case 1: return u8(f.offset + i);
      case 3: return u16(f.offset + 2 * std::size_t(i));
      case 4: return u32(f.offset + 4 * std::size_t(i));
      default: fail("a field that should hold integers holds type " + std::to_string(f.type));
    }
  }

 private:
  std::string data_;
  std::string name_;
  bool big_ = false;
};

// PackBits: a count n ≥ 0 copies the next n + 1 bytes, −127 … −1 repeats the next byte
// 1 − n times, −128 does nothing.
void unpack_bits(const TiffFile& file, std::size_t at, std::size_t size, std::vector<std::uint8_t>& out, std::size_t want) {
  const std::size_t end = at + size;
  while (at < end && out.size() < want) {
    const int n = static_cast<std::int8_t>(file.u8(at++));
    if (n >= 0) {
      for (int k = 0; k <= n; ++k) out.push_back(std::uint8_t(file.u8(at++)));
    } else if (n != -128) {
      const std::uint8_t b = std::uint8_t(file.u8(at++));
      out.insert(out.end(), std::size_t(1 - n), b);
    }
  }
}

// TIFF's LZW: codes read most significant bit first, 9 bits wide at first and one bit wider
// when the next free code reaches 511, 1023 and 2047 (one code "early", as TIFF 6.0 says);
// 256 clears the table, 257 ends the strip. Each entry is its prefix code and last byte.
void unpack_lzw(const TiffFile& file, std::size_t at, std::size_t size, std::vector<std::uint8_t>& out, std::size_t want) {
  if (size >= 2 && file.u8(at) == 0 && (file.u8(at + 1) & 1))
    file.fail("old-style (LSB-first) LZW TIFF strips are not supported");
  constexpr int clear = 256, end_of_strip = 257, first_free = 258, table_size = 4096;
  std::vector<std::uint16_t> prefix(table_size);
  std::vector<std::uint8_t> suffix(table_size), first(table_size);
  std::vector<std::uint16_t> length(table_size);
  for (int i = 0; i < 256; ++i) {
    suffix[i] = first[i] = std::uint8_t(i);
    length[i] = 1;
  }
  int next = first_free, width = 9, previous = -1;
  std::uint64_t bits = 0;
  int held = 0;
  const std::size_t end = at + size;
  auto emit = [&](int code) {
    const std::size_t start = out.size();
    out.resize(start + length[code]);
    for (int c = code, k = length[code] - 1; k >= 0; c = prefix[c], --k) out[start + k] = suffix[c];
  };
  while (out.size() < want) {
    while (held < width && at < end) {
      bits = bits << 8 | file.u8(at++);
      held += 8;
    }
    if (held < width) break;  // the strip ends without an end code
    const int code = int(bits >> (held - width)) & ((1 << width) - 1);
    held -= width;
    if (code == end_of_strip) break;
    if (code == clear) {
      next = first_free;
      width = 9;
      previous = -1;
      continue;
    }
    if (previous < 0) {
      if (code > 255) file.fail("a damaged LZW strip (a code before any entry)");
      emit(code);
      previous = code;
      continue;
    }
    if (code > next || next >= table_size) file.fail("a damaged LZW strip");
    // A new entry: the previous string and the first byte of this one (which, for the code
    // about to be defined, is the previous string's own first byte).
    const std::uint8_t head = code < next ? first[code] : first[previous];
    prefix[next] = std::uint16_t(previous);
    suffix[next] = head;
    first[next] = first[previous];
    length[next] = std::uint16_t(length[previous] + 1);
    ++next;
    emit(code);
    previous = code;
    if (next + 1 >= (1 << width) && width < 12) ++width;
  }
}

}  // namespace

Image read_tiff(const std::filesystem::path& path, bool palette_indices) {
  const std::string name = quoted_file_name(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + name);
  const TiffFile file(std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()), name);

  const auto fields = file.first_directory();
  auto find = [&](unsigned tag) -> const Field* {
    for (const auto& [t, f] : fields)
      if (t == tag) return &f;
    return nullptr;
  };
  auto integer = [&](unsigned tag, std::uint32_t fallback) {
    const Field* f = find(tag);
    return f && f->count > 0 ? file.value(*f, 0) : fallback;
  };
  const std::uint32_t width = integer(256, 0), height = integer(257, 0);
  if (width == 0 || height == 0) file.fail("a TIFF image without a width or height");
  if (width > 65535 || height > 65535 || std::size_t(width) * height > max_pixels)
    file.fail("the image is too large (" + std::to_string(width) + " x " + std::to_string(height) + ")");
  if (find(322) || find(324)) file.fail("tiled TIFF images are not supported (only strips)");
  const unsigned compression = integer(259, 1);
  if (compression != 1 && compression != 5 && compression != 32773)
    file.fail("TIFF compression " + std::to_string(compression) +
              " is not supported (uncompressed, LZW and PackBits are)");
  const unsigned photometric = integer(262, 1);
  const unsigned samples = integer(277, 1);
  const unsigned bits = find(258) ? file.value(*find(258), 0) : 1;
  if (const Field* f = find(258))
    for (std::uint32_t i = 1; i < std::min<std::uint32_t>(f->count, samples); ++i)
      if (file.value(*f, i) != bits) file.fail("TIFF samples of different sizes are not supported");
  if (integer(284, 1) != 1) file.fail("planar (separate-plane) TIFF images are not supported");
  if (integer(339, 1) != 1) file.fail("TIFF samples other than unsigned integers are not supported");
  const unsigned predictor = integer(317, 1);
  if (predictor != 1 && predictor != 2) file.fail("TIFF predictor " + std::to_string(predictor) + " is not supported");
  const bool palette = photometric == 3;
  const unsigned colours = photometric == 2 ? 3 : 1;
  if (photometric > 3) file.fail("TIFF photometric interpretation " + std::to_string(photometric) + " is not supported");
  if (bits != 8 && bits != 16) file.fail(std::to_string(bits) + "-bit TIFF samples are not supported (8 and 16 are)");
  if (palette && bits != 8) file.fail("only 8-bit TIFF palette images are supported");
  if (samples < colours || samples > colours + 1)
    file.fail(std::to_string(samples) + " samples a pixel do not fit this TIFF's photometric interpretation");
  const bool alpha = samples == colours + 1;

  const Field* offsets = find(273);
  const Field* counts = find(279);
  if (!offsets) file.fail("a TIFF image without strips");
  const std::uint32_t rows_per_strip = std::min(integer(278, height), height);
  if (rows_per_strip == 0) file.fail("a TIFF image with 0 rows a strip");
  const std::uint32_t strips = (height + rows_per_strip - 1) / rows_per_strip;
  if (offsets->count < strips || (counts && counts->count < strips)) file.fail("a TIFF image with too few strips");
  const std::size_t bytes_per_sample = bits / 8;
  const std::size_t row_bytes = std::size_t(width) * samples * bytes_per_sample;

  // The strips' bytes, decompressed, one after another.
  // (Not reserved from the header's size: a damaged header may claim far more than the
  // strips hold, and they must really decode to every byte before more is allocated.)
  std::vector<std::uint8_t> raw;
  for (std::uint32_t s = 0; s < strips; ++s) {
    const std::size_t at = file.value(*offsets, s);
    const std::size_t rows = std::min<std::size_t>(rows_per_strip, height - std::size_t(s) * rows_per_strip);
    const std::size_t want = raw.size() + rows * row_bytes;
    const std::size_t size = counts ? file.value(*counts, s) : rows * row_bytes;
    if (at > file.data().size() || size > file.data().size() - at) file.fail("the file is truncated");
    if (compression == 1) {
      for (std::size_t k = 0; k < std::min(size, rows * row_bytes); ++k) raw.push_back(std::uint8_t(file.u8(at + k)));
    } else if (compression == 32773) {
      unpack_bits(file, at, size, raw, want);
    } else {
      unpack_lzw(file, at, size, raw, want);
    }
    if (raw.size() < want) file.fail("a strip is shorter than its rows");
    raw.resize(want);
  }

  auto sample = [&](std::size_t i) -> unsigned {  // sample i in file order, as stored
    if (bytes_per_sample == 1) return raw[i];
    const std::size_t b = 2 * i;
    return file.big_endian() ? unsigned(raw[b]) << 8 | raw[b + 1] : raw[b] | unsigned(raw[b + 1]) << 8;
  };
  // Horizontal differencing: each sample is stored as its difference from the same sample
  // of the pixel to its left, modulo 2^bits.
  std::vector<std::uint16_t> values(std::size_t(width) * height * samples);
  const unsigned mask = bits == 16 ? 0xffff : 0xff;
  for (std::size_t y = 0; y < height; ++y)
    for (std::size_t x = 0; x < width; ++x)
      for (unsigned c = 0; c < samples; ++c) {
        const std::size_t i = (y * width + x) * samples + c;
        unsigned v = sample(i);
        if (predictor == 2 && x > 0) v = (v + values[i - samples]) & mask;
        values[i] = std::uint16_t(v);
      }

  // POV-Ray 3.7 reads TIFF files as 8-bit RGBA with the alpha multiplied in (libtiff's
  // RGBA interface), then divides it out again; measured from its pigment values:
  //  - 16-bit samples become 8-bit, round(v/257) (POV-Ray warns "components crunched to 8");
  //  - a 16-bit colour map entry m becomes m >> 8 (entries of 257·k, checked, give k);
  //  - with alpha a, a colour c is q/a with q = round(c·a/255): 200 at alpha 55 reads as
  //    43/55 = 0.7818, not 0.7843 (and 0 where a = 0). The image is then 16-bit to hold q/a.
  // WhiteIsZero grey is inverted (0 is white), as POV-Ray shows it.
  Image image;
  image.width = int(width);
  image.height = int(height);
  image.file_gamma = 1;  // linear, as POV-Ray takes TIFF files
  image.grey = colours == 1 && !palette;
  if (palette && palette_indices) {
    // The indices, for a height field (POV-Ray's are 256 · index: measured with trace()).
    image.palette = true;
    image.bits = 8;
    image.samples.resize(std::size_t(width) * height * 3);
    for (std::size_t p = 0; p < std::size_t(width) * height; ++p)
      for (unsigned c = 0; c < 3; ++c) image.samples[3 * p + c] = values[p * samples] & 0xff;
    return image;
  }
  // A palette image is otherwise expanded to its colours (palette stays false: no entry has
  // a filter or transmit of its own).
  std::vector<unsigned> map;  // the palette, 8-bit: all reds, then greens, then blues
  if (palette) {
    const Field* f = find(320);
    if (!f || f->count < 3 * 256) file.fail("a TIFF palette image without a colour map");
    for (std::uint32_t i = 0; i < 3 * 256; ++i) map.push_back(file.value(*f, i) >> 8);
  }
  auto to8 = [&](unsigned v) { return bits == 16 ? (v + 128) / 257 : v; };
  image.bits = alpha ? 16 : 8;
  image.samples.resize(std::size_t(width) * height * 3);
  if (alpha) image.alpha.resize(std::size_t(width) * height);
  for (std::size_t p = 0; p < std::size_t(width) * height; ++p) {
    const std::uint16_t* v = &values[p * samples];
    const unsigned a = alpha ? to8(v[colours]) : 255;
    for (unsigned c = 0; c < 3; ++c) {
      unsigned s;
      if (palette)
        s = map[c * 256 + (v[0] & 0xff)];
      else if (colours == 1)
        s = photometric == 0 ? 255 - to8(v[0]) : to8(v[0]);  // WhiteIsZero: 0 is white
      else
        s = to8(v[c]);
      if (alpha) {
        const unsigned q = (s * a + 127) / 255;  // round(s·a/255)
        s = a > 0 ? unsigned(std::lround(65535.0 * q / a)) : 0;
      }
      image.samples[3 * p + c] = std::uint16_t(std::min(s, alpha ? 65535u : 255u));
    }
    if (alpha) image.alpha[p] = std::uint16_t(a * 257);
  }
  return image;
}

}  // namespace solidray
