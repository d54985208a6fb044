#include "image/fast_deflate.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <random>

#include "image/deflate_huffman.hpp"
#include "image/image_codecs.hpp"
#include "image/zlib_bands.hpp"

namespace solidray {
namespace {

using Bytes = std::vector<std::uint8_t>;

// zlib's raw inflate (no header) of a complete stream; fails the test unless it ends
// exactly at the stream's end (BFINAL seen, no bytes left over).
Bytes inflate_raw(const Bytes& deflated, std::size_t expected_size) {
  z_stream z{};
  EXPECT_EQ(inflateInit2(&z, -15), Z_OK);
  Bytes out(expected_size + 1);  // one spare byte: a stream that inflates to more fails
  z.next_in = const_cast<Bytef*>(deflated.data());
  z.avail_in = uInt(deflated.size());
  z.next_out = out.data();
  z.avail_out = uInt(out.size());
  EXPECT_EQ(inflate(&z, Z_FINISH), Z_STREAM_END);
  EXPECT_EQ(z.avail_in, 0u);
  out.resize(out.size() - z.avail_out);
  inflateEnd(&z);
  return out;
}

Bytes deflate_last(const Bytes& data, detail::ScanlineLayout layout) {
  detail::ScanlineDeflater deflater;
  Bytes out;
  deflater.deflate(data.data(), data.size(), layout, true, out);
  return out;
}

// A rendered-looking RGB image: a flat background, a shaded disc with a highlight, a
// little noise (as antialiased edges and textures give), SUB-filtered into scanlines.
Bytes synthetic_scanlines(int width, int height, int bits, unsigned seed) {
  std::mt19937 rng(seed);
  const double max = bits == 16 ? 65535.0 : 255.0;
  std::vector<std::uint16_t> samples(std::size_t(width) * height * 3);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const double dx = (x - 0.5 * width) / (0.35 * width), dy = (y - 0.5 * height) / (0.35 * height);
      const double r2 = dx * dx + dy * dy;
      std::uint16_t* s = &samples[(std::size_t(y) * width + x) * 3];
      for (int c = 0; c < 3; ++c) {
        double v = 0.1 + 0.05 * c;
        if (r2 < 1) v = (0.3 + 0.2 * c) * std::sqrt(1 - r2) + 0.4 * std::pow(std::max(0.0, 1 - 4 * r2), 8.0);
        if (r2 < 1 && rng() % 8 == 0) v += double(rng() % 5) / 255.0;
        s[c] = std::uint16_t(std::lround(std::clamp(v, 0.0, 1.0) * max));
      }
    }
  const std::size_t line = std::size_t(width) * 3 * (bits == 16 ? 2 : 1) + 1;
  Bytes filtered(line * std::size_t(height));
  detail::filter_png_rows(samples.data(), width, bits, std::size_t(height), filtered.data());
  return filtered;
}

detail::ScanlineLayout layout_for(int width, int bits) { return detail::png_rgb_layout(std::size_t(width), bits); }

Bytes zlib_raw(const Bytes& data, int level) {
  z_stream z{};
  EXPECT_EQ(deflateInit2(&z, level, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY), Z_OK);
  Bytes out(deflateBound(&z, uLong(data.size())));
  z.next_in = const_cast<Bytef*>(data.data());
  z.avail_in = uInt(data.size());
  z.next_out = out.data();
  z.avail_out = uInt(out.size());
  EXPECT_EQ(deflate(&z, Z_FINISH), Z_STREAM_END);
  out.resize(out.size() - z.avail_out);
  deflateEnd(&z);
  return out;
}

TEST(FastDeflate, SmallAndDegenerateInputsRoundTrip) {
  const detail::ScanlineLayout layout{3, 301, 1};
  std::vector<Bytes> inputs = {Bytes{}, Bytes{42}, Bytes{1, 2}, Bytes(3, 7), Bytes(300, 0), Bytes(259, 9),
                               Bytes(70000, 0)};
  Bytes ramp(100000);
  for (std::size_t i = 0; i < ramp.size(); ++i) ramp[i] = std::uint8_t(i * 3 / 7);
  inputs.push_back(ramp);
  Bytes pattern(50000);  // period 3: matches at the pixel distance only
  for (std::size_t i = 0; i < pattern.size(); ++i) pattern[i] = std::uint8_t(i % 3 * 40 + (i / 3000));
  inputs.push_back(pattern);
  for (const Bytes& in : inputs) EXPECT_EQ(inflate_raw(deflate_last(in, layout), in.size()), in) << in.size();
  // Any layout is correct, even one whose distances are all repeats, zero or out of reach.
  const Bytes scan = synthetic_scanlines(200, 40, 8, 2);
  for (const detail::ScanlineLayout odd : {detail::ScanlineLayout{0, 0, 0}, detail::ScanlineLayout{1, 1, 1},
                                           detail::ScanlineLayout{40000, 70000, 0}, detail::ScanlineLayout{7, 5, 600}})
    EXPECT_EQ(inflate_raw(deflate_last(scan, odd), scan.size()), scan) << odd.pixel_bytes << " " << odd.line_bytes;
  // Runs compress: 70,000 zeros take a few hundred bytes at most.
  EXPECT_LT(deflate_last(Bytes(70000, 0), layout).size(), 400u);
}

TEST(FastDeflate, IncompressibleBytesStayNearTheirSize) {
  std::mt19937 rng(11);
  Bytes noise(200000);
  for (auto& b : noise) b = std::uint8_t(rng());
  const Bytes out = deflate_last(noise, {3, 2401});
  EXPECT_EQ(inflate_raw(out, noise.size()), noise);
  // Stored blocks: 5 bytes per 65535 and per Huffman block's worth of symbols at most.
  EXPECT_LE(out.size(), noise.size() + 6 * (noise.size() / 16384 + 4));
}

TEST(FastDeflate, ScanlinesOfManyWidthsAndDepthsRoundTrip) {
  // Rows shorter than a match (151 bytes), longer (2401, 4801), and past the window (6000
  // pixels at 16 bits: 36,001 bytes, where the row above is not tried).
  for (int bits : {8, 16})
    for (int width : {1, 50, 800, 6000}) {
      const int height = std::max(2, 300000 / (width * 3 * bits / 8 + 1));
      const Bytes in = synthetic_scanlines(width, height, bits, unsigned(width + bits));
      const Bytes out = deflate_last(in, layout_for(width, bits));
      EXPECT_EQ(inflate_raw(out, in.size()), in) << width << " pixels, " << bits << " bits";
      EXPECT_LT(out.size(), in.size() / 2) << width << " pixels, " << bits << " bits";
    }
}

TEST(FastDeflate, BandsJoinIntoOneZlibStream) {
  const Bytes in = synthetic_scanlines(400, 300, 8, 3);
  const detail::ScanlineLayout layout = layout_for(400, 8);
  const std::size_t band_bytes = 40 * layout.line_bytes;
  std::vector<detail::ZlibBand> bands((in.size() + band_bytes - 1) / band_bytes);
  ASSERT_GT(bands.size(), 3u);
  for (std::size_t b = 0; b < bands.size(); ++b) {
    const std::size_t first = b * band_bytes, n = std::min(band_bytes, in.size() - first);
    const bool last = b + 1 == bands.size();
    detail::compress_scanline_band(in.data() + first, n, layout, last, bands[b]);
    if (!last) {
      // The sync flush's empty stored block ends every band but the last.
      const Bytes& c = bands[b].compressed;
      ASSERT_GE(c.size(), 4u);
      EXPECT_EQ(Bytes(c.end() - 4, c.end()), (Bytes{0, 0, 0xff, 0xff}));
    }
  }
  const Bytes stream = detail::join_zlib_bands(bands, 1);
  Bytes back(in.size() + 1);
  uLongf size = uLongf(back.size());
  // uncompress checks the header, every block and the combined adler32.
  ASSERT_EQ(uncompress(back.data(), &size, stream.data(), uLong(stream.size())), Z_OK);
  back.resize(size);
  EXPECT_EQ(back, in);
  // An empty band before the last one is only the sync flush, as zlib writes it.
  detail::ZlibBand empty;
  detail::compress_scanline_band(nullptr, 0, layout, false, empty);
  EXPECT_EQ(empty.compressed, (Bytes{0, 0, 0, 0xff, 0xff}));
}

TEST(FastDeflate, TheSameInputGivesTheSameBytes) {
  const Bytes a = synthetic_scanlines(300, 200, 16, 5), b = synthetic_scanlines(123, 77, 8, 6);
  detail::ScanlineDeflater reused;
  Bytes first, second, other;
  reused.deflate(a.data(), a.size(), layout_for(300, 16), false, first);
  reused.deflate(b.data(), b.size(), layout_for(123, 8), false, other);  // leaves state behind, if any
  reused.deflate(a.data(), a.size(), layout_for(300, 16), false, second);
  EXPECT_EQ(first, second);
  detail::ScanlineDeflater fresh;
  fresh.deflate(a.data(), a.size(), layout_for(300, 16), false, second);
  EXPECT_EQ(first, second);
}

TEST(FastDeflate, SizesStayNearZlibLevelTwo) {
  // Fixed distances against zlib's hash chains: a little larger, never stored-block large.
  for (int bits : {8, 16}) {
    const Bytes in = synthetic_scanlines(800, 160, bits, 9);
    const std::size_t ours = deflate_last(in, layout_for(800, bits)).size(), zlib2 = zlib_raw(in, 2).size();
    EXPECT_LT(double(ours), 1.15 * double(zlib2)) << bits << " bits: " << ours << " vs zlib " << zlib2;
    EXPECT_LT(double(ours), 0.4 * double(in.size())) << bits << " bits";
  }
}

TEST(DeflateHuffman, LengthsAreLimitedAndComplete) {
  // Fibonacci frequencies give an unlimited Huffman tree as deep as there are symbols.
  std::vector<std::uint32_t> freq(30);
  freq[0] = freq[1] = 1;
  for (std::size_t i = 2; i < freq.size(); ++i) freq[i] = freq[i - 1] + freq[i - 2];
  for (int limit : {7, 15}) {
    std::vector<std::uint8_t> lengths(freq.size());
    detail::huffman_lengths(freq.data(), int(freq.size()), limit, lengths.data());
    double kraft = 0;
    for (std::size_t i = 0; i < freq.size(); ++i) {
      EXPECT_GE(lengths[i], 1);
      EXPECT_LE(lengths[i], limit);
      kraft += std::ldexp(1.0, -lengths[i]);
      if (i > 0) {
        EXPECT_LE(lengths[i], lengths[i - 1]);  // more frequent, no longer
      }
    }
    EXPECT_DOUBLE_EQ(kraft, 1.0) << limit;
  }
  // Canonical codes (RFC 1951 §3.2.2's example, sent bit-reversed): lengths 3 3 3 3 3 2 4 4
  // are codes 010 011 100 101 110 00 1110 1111.
  const std::uint8_t lengths[8] = {3, 3, 3, 3, 3, 2, 4, 4};
  std::uint16_t codes[8];
  detail::canonical_codes(lengths, 8, codes);
  const std::uint16_t expected[8] = {0b010, 0b110, 0b001, 0b101, 0b011, 0b00, 0b0111, 0b1111};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(codes[i], expected[i]) << i;
}

}  // namespace
}  // namespace solidray
