// The readers behind image_map, image_pattern and height_field: JPEG (files written here with
// libjpeg), GIF (an LZW encoder of this test's own), Radiance HDR (flat, RLE and old-RLE
// scanlines written here), the alpha of PNG and TGA, the file type from keyword, extension
// and contents, and damaged files: every one an exception that names the file, never a crash.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <jpeglib.h>

#include "image/float_image.hpp"
#include "image/image.hpp"
#include "image/image_file.hpp"

namespace solidray {
namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<std::uint8_t>;

class ImageReaders : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "solidray-readers-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    folder_ = pattern;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(folder_, ec);
  }
  fs::path write(const std::string& name, const Bytes& bytes) const {
    const fs::path path = folder_ / name;
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    return path;
  }
  fs::path folder_;
};

template <typename F>
std::string error_message(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

// ---- JPEG files written with libjpeg (quality 100, no chroma subsampling).

Bytes encode_jpeg(int width, int height, int components, const std::vector<std::uint8_t>& pixels) {
  jpeg_compress_struct info{};
  jpeg_error_mgr errors{};
  info.err = jpeg_std_error(&errors);
  jpeg_create_compress(&info);
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&info, &buffer, &size);
  info.image_width = JDIMENSION(width);
  info.image_height = JDIMENSION(height);
  info.input_components = components;
  info.in_color_space = components == 1 ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_set_defaults(&info);
  jpeg_set_quality(&info, 100, TRUE);
  for (int c = 0; c < info.num_components; ++c) info.comp_info[c].h_samp_factor = info.comp_info[c].v_samp_factor = 1;
  jpeg_start_compress(&info, TRUE);
  while (info.next_scanline < info.image_height) {
    JSAMPROW row = const_cast<unsigned char*>(pixels.data()) + std::size_t(info.next_scanline) * width * components;
    jpeg_write_scanlines(&info, &row, 1);
  }
  jpeg_finish_compress(&info);
  Bytes out(buffer, buffer + size);
  std::free(buffer);
  jpeg_destroy_compress(&info);
  return out;
}

TEST_F(ImageReaders, JpegColourAndGrey) {
  // A smooth colour ramp survives quality 100 within a few steps.
  const int w = 16, h = 8;
  std::vector<std::uint8_t> rgb(std::size_t(w) * h * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &rgb[(std::size_t(y) * w + x) * 3];
      p[0] = std::uint8_t(16 * x), p[1] = std::uint8_t(30 * y), p[2] = 100;
    }
  const Image colour = read_jpeg(write("c.jpg", encode_jpeg(w, h, 3, rgb)));
  ASSERT_EQ(colour.width, w);
  ASSERT_EQ(colour.height, h);
  EXPECT_EQ(colour.bits, 8);
  EXPECT_FALSE(colour.grey);
  EXPECT_FALSE(colour.has_alpha());
  EXPECT_EQ(colour.file_gamma, 0);  // sRGB, as POV-Ray takes it
  int worst = 0;
  for (std::size_t i = 0; i < rgb.size(); ++i) worst = std::max(worst, std::abs(int(colour.samples[i]) - rgb[i]));
  EXPECT_LE(worst, 4);
  // Row 0 is the top: the green ramp grows downwards.
  EXPECT_LT(colour.at(3, 0, 1), colour.at(3, h - 1, 1));

  std::vector<std::uint8_t> grey(std::size_t(w) * h);
  for (std::size_t i = 0; i < grey.size(); ++i) grey[i] = std::uint8_t(i * 2);
  const Image g = read_jpeg(write("g.jpeg", encode_jpeg(w, h, 1, grey)));
  EXPECT_TRUE(g.grey);
  for (std::size_t i = 0; i < grey.size(); ++i) {
    EXPECT_NEAR(g.samples[3 * i], grey[i], 2);
    EXPECT_EQ(g.samples[3 * i], g.samples[3 * i + 2]);
  }
}

TEST_F(ImageReaders, DamagedJpegsAreErrors) {
  std::vector<std::uint8_t> rgb(8 * 8 * 3, 77);
  const Bytes good = encode_jpeg(8, 8, 3, rgb);
  EXPECT_NE(error_message([&] { read_jpeg(write("n.jpg", {'G', 'I', 'F', '8'})); }).find("not a JPEG"), std::string::npos);
  // The header cut short: libjpeg's message, with the file's name.
  const std::string cut = error_message([&] { read_jpeg(write("cut.jpg", Bytes(good.begin(), good.begin() + 40))); });
  EXPECT_NE(cut.find("cut.jpg"), std::string::npos) << cut;
  EXPECT_NE(error_message([&] { read_jpeg(folder_ / "missing.jpg"); }).find("missing.jpg"), std::string::npos);
}

// ---- GIF files: a real LZW encoder (growing codes, a full table, the KwKwK case).

Bytes lzw_encode(const std::vector<std::uint8_t>& indices, int min_code_size) {
  const int clear = 1 << min_code_size, end = clear + 1;
  Bytes out;
  std::uint32_t acc = 0;
  int bits = 0, size = min_code_size + 1, next = clear + 2;
  auto emit = [&](int code) {
    acc |= std::uint32_t(code) << bits;
    bits += size;
    while (bits >= 8) {
      out.push_back(std::uint8_t(acc & 0xff));
      acc >>= 8;
      bits -= 8;
    }
  };
  std::map<std::pair<int, int>, int> table;
  emit(clear);
  int current = -1;
  for (std::uint8_t index : indices) {
    if (current < 0) {
      current = index;
      continue;
    }
    const auto found = table.find({current, index});
    if (found != table.end()) {
      current = found->second;
      continue;
    }
    emit(current);
    if (next < 4096) {
      table[{current, index}] = next++;
      if (next - 1 == (1 << size) && size < 12) ++size;
    } else {
      emit(clear);  // the table is full: start again
      table.clear();
      size = min_code_size + 1;
      next = clear + 2;
    }
    current = index;
  }
  emit(current);
  emit(end);
  if (bits > 0) out.push_back(std::uint8_t(acc & 0xff));
  return out;
}

struct GifSpec {
  int width = 0, height = 0;
  std::vector<std::array<std::uint8_t, 3>> palette;
  std::vector<std::uint8_t> indices;  // in file order
  int transparent = -1;
  bool interlaced = false;
  bool local_table = false;
};

Bytes encode_gif(const GifSpec& spec) {
  int table_bits = 1;
  while ((1 << table_bits) < int(spec.palette.size())) ++table_bits;
  Bytes g = {'G', 'I', 'F', '8', '9', 'a'};
  auto word = [&](int v) {
    g.push_back(std::uint8_t(v & 0xff));
    g.push_back(std::uint8_t(v >> 8));
  };
  auto table = [&] {
    for (int i = 0; i < (1 << table_bits); ++i)
      for (int c = 0; c < 3; ++c) g.push_back(i < int(spec.palette.size()) ? spec.palette[i][c] : 0);
  };
  word(spec.width);
  word(spec.height);
  g.push_back(std::uint8_t(spec.local_table ? 0 : 0x80 | (table_bits - 1)));
  g.push_back(0);
  g.push_back(0);
  if (!spec.local_table) table();
  g.insert(g.end(), {0x21, 0xfe, 3, 'h', 'i', '!', 0});  // a comment extension, skipped
  if (spec.transparent >= 0) g.insert(g.end(), {0x21, 0xf9, 4, 1, 0, 0, std::uint8_t(spec.transparent), 0});
  g.push_back(0x2c);
  word(0);
  word(0);
  word(spec.width);
  word(spec.height);
  g.push_back(std::uint8_t((spec.local_table ? 0x80 | (table_bits - 1) : 0) | (spec.interlaced ? 0x40 : 0)));
  if (spec.local_table) table();
  const int min_code_size = std::max(2, table_bits);
  g.push_back(std::uint8_t(min_code_size));
  const Bytes data = lzw_encode(spec.indices, min_code_size);
  for (std::size_t i = 0; i < data.size(); i += 255) {
    const std::size_t n = std::min<std::size_t>(255, data.size() - i);
    g.push_back(std::uint8_t(n));
    g.insert(g.end(), data.begin() + long(i), data.begin() + long(i + n));
  }
  g.push_back(0);
  g.push_back(0x3b);
  return g;
}

TEST_F(ImageReaders, GifColoursIndicesAndTransparency) {
  GifSpec spec;
  spec.width = 5;
  spec.height = 3;
  spec.palette = {{10, 20, 30}, {200, 100, 50}, {0, 255, 0}};
  spec.indices = {0, 1, 2, 1, 0, 1, 1, 1, 1, 1, 2, 2, 0, 0, 2};
  spec.transparent = 2;
  const fs::path path = write("p.gif", encode_gif(spec));
  const Image colours = read_gif(path);
  ASSERT_EQ(colours.width, 5);
  ASSERT_EQ(colours.height, 3);
  EXPECT_TRUE(colours.palette);
  EXPECT_EQ(colours.at(1, 0, 0), 200);
  EXPECT_EQ(colours.at(2, 2, 2), 30);
  ASSERT_TRUE(colours.has_alpha());
  EXPECT_EQ(colours.alpha[2], 0);  // index 2 is the transparent one
  EXPECT_EQ(colours.alpha[1], 255);
  const Image indices = read_gif(path, true);
  EXPECT_FALSE(indices.has_alpha());
  for (std::size_t i = 0; i < spec.indices.size(); ++i) EXPECT_EQ(indices.samples[3 * i], spec.indices[i]);
}

TEST_F(ImageReaders, GifLongRunsFillTheLzwTableAndInterlace) {
  // 300 × 40 of long runs and noise: codes grow to 12 bits, the table fills, the encoder
  // clears it; interlaced rows come back in their places; a local table replaces the global.
  GifSpec spec;
  spec.width = 300;
  spec.height = 40;
  spec.local_table = true;
  for (int i = 0; i < 256; ++i) spec.palette.push_back({std::uint8_t(i), std::uint8_t(255 - i), std::uint8_t(i / 2)});
  std::mt19937 random(7);
  std::vector<std::uint8_t> image(std::size_t(spec.width) * spec.height);
  for (std::size_t i = 0; i < image.size(); ++i) image[i] = (i / 700) % 2 ? std::uint8_t(random() % 256) : std::uint8_t(i / 3000);
  for (const bool interlaced : {false, true}) {
    spec.interlaced = interlaced;
    spec.indices.clear();
    std::vector<int> order;
    if (interlaced) {
      for (const auto& [start, step] : {std::pair{0, 8}, {4, 8}, {2, 4}, {1, 2}})
        for (int y = start; y < spec.height; y += step) order.push_back(y);
    } else {
      for (int y = 0; y < spec.height; ++y) order.push_back(y);
    }
    for (int y : order)
      spec.indices.insert(spec.indices.end(), image.begin() + y * spec.width, image.begin() + (y + 1) * spec.width);
    const Image read = read_gif(write("long.gif", encode_gif(spec)), true);
    ASSERT_EQ(read.width, spec.width);
    for (std::size_t i = 0; i < image.size(); ++i) ASSERT_EQ(read.samples[3 * i], image[i]) << "pixel " << i;
    const Image colours = read_gif(write("long.gif", encode_gif(spec)));
    EXPECT_EQ(colours.at(5, 0, 1), 255 - image[5]);
  }
}

TEST_F(ImageReaders, DamagedGifsAreErrors) {
  GifSpec spec;
  spec.width = 4;
  spec.height = 4;
  spec.palette = {{0, 0, 0}, {255, 255, 255}};
  spec.indices = std::vector<std::uint8_t>(16, 1);
  const Bytes good = encode_gif(spec);
  EXPECT_NE(error_message([&] { read_gif(write("a.gif", Bytes(good.begin(), good.begin() + 30))); }).find("truncated"),
            std::string::npos);
  EXPECT_NE(error_message([&] { read_gif(write("b.gif", {'G', 'I', 'F'})); }).find("not a GIF"), std::string::npos);
  // Fewer pixels than the image holds.
  GifSpec short_spec = spec;
  short_spec.indices.resize(5);
  EXPECT_NE(error_message([&] { read_gif(write("c.gif", encode_gif(short_spec))); }).find("ends before"), std::string::npos);
  // 2 × 1, codes of 3 bits: clear (4), then 7, which is not in the table yet.
  const Bytes beyond = {'G', 'I', 'F', '8', '7', 'a', 2, 0, 1, 0, 0x80, 0, 0, 0, 0, 0, 9, 9, 9,  //
                        0x2c, 0, 0, 0, 0, 2, 0, 1, 0, 0, 2, 2, 0x7c, 0x01, 0, 0x3b};
  EXPECT_NE(error_message([&] { read_gif(write("e.gif", beyond)); }).find("damaged"), std::string::npos);
  const Bytes no_image = {'G', 'I', 'F', '8', '9', 'a', 1, 0, 1, 0, 0x80, 0, 0, 0, 0, 0, 1, 1, 1, 0x3b};
  EXPECT_NE(error_message([&] { read_gif(write("d.gif", no_image)); }).find("no image"), std::string::npos);
}

// ---- Radiance HDR files.

// RGBE of a colour: the largest component's exponent shared, mantissas truncated.
std::array<std::uint8_t, 4> rgbe(float r, float g, float b) {
  const float m = std::max({r, g, b});
  if (m < 1e-32f) return {0, 0, 0, 0};
  int e = 0;
  const float f = std::frexp(m, &e) * 256.0f / m;
  return {std::uint8_t(r * f), std::uint8_t(g * f), std::uint8_t(b * f), std::uint8_t(e + 128)};
}

float from_rgbe(std::uint8_t m, std::uint8_t e) { return e == 0 ? 0.0f : std::ldexp(m + 0.5f, int(e) - 136); }

Bytes hdr_header(int width, int height, const char* y_axis = "-Y") {
  const std::string text = "#?RADIANCE\n# written by the test\nFORMAT=32-bit_rle_rgbe\nEXPOSURE=1\n\n" +
                           std::string(y_axis) + " " + std::to_string(height) + " +X " + std::to_string(width) + "\n";
  return Bytes(text.begin(), text.end());
}

TEST_F(ImageReaders, HdrFlatRleAndOldRleScanlines) {
  // 9 × 3: row 0 flat, row 1 "new" RLE (a run and literals per plane), row 2 old RLE.
  const int w = 9, h = 3;
  std::vector<std::array<std::uint8_t, 4>> px(w * h);
  for (int x = 0; x < w; ++x) {
    px[x] = rgbe(0.1f * x, 2.5f, 0.01f);                  // flat
    px[w + x] = x < 5 ? rgbe(4, 1, 0.5f) : rgbe(0, 0, x);  // a run of 5, then literals
    px[2 * w + x] = x == 0 ? rgbe(0.25f, 0.5f, 0.75f) : px[2 * w];
  }
  Bytes file = hdr_header(w, h);
  for (int x = 0; x < w; ++x) file.insert(file.end(), px[x].begin(), px[x].end());
  file.insert(file.end(), {2, 2, 0, std::uint8_t(w)});
  for (int c = 0; c < 4; ++c) {
    file.insert(file.end(), {128 + 5, px[w][c]});
    file.push_back(4);
    for (int x = 5; x < 9; ++x) file.push_back(px[w + x][c]);
  }
  file.insert(file.end(), px[2 * w].begin(), px[2 * w].end());
  file.insert(file.end(), {1, 1, 1, 8});  // the previous pixel 8 more times
  const FloatImage image = read_hdr(write("a.hdr", file));
  ASSERT_EQ(image.width, w);
  ASSERT_EQ(image.height, h);
  ASSERT_EQ(image.channels.size(), 3u);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(image.at(x, y, c), from_rgbe(px[y * w + x][c], px[y * w + x][3])) << x << "," << y;
  EXPECT_GT(image.at(0, 0, 1), 2.4f);  // above 1: linear light, not clamped
  // +Y: the file's first row is the bottom.
  Bytes flipped = hdr_header(w, h, "+Y");
  flipped.insert(flipped.end(), file.begin() + long(hdr_header(w, h).size()), file.end());
  const FloatImage up = read_hdr(write("b.hdr", flipped));
  EXPECT_EQ(up.at(3, 2, 0), image.at(3, 0, 0));
}

TEST_F(ImageReaders, DamagedHdrsAreErrors) {
  Bytes file = hdr_header(10, 2);
  const Bytes header = file;
  EXPECT_NE(error_message([&] { read_hdr(write("t.hdr", file)); }).find("truncated"), std::string::npos);
  file.insert(file.end(), {2, 2, 0, 10, 128 + 11, 5});  // a run past the scanline's end
  EXPECT_NE(error_message([&] { read_hdr(write("r.hdr", file)); }).find("past its end"), std::string::npos);
  EXPECT_NE(error_message([&] { read_hdr(write("m.hdr", {'P', '6'})); }).find("not a Radiance"), std::string::npos);
  const std::string xyze = "#?RADIANCE\nFORMAT=32-bit_rle_xyze\n\n-Y 1 +X 1\n";
  EXPECT_NE(error_message([&] { read_hdr(write("x.hdr", Bytes(xyze.begin(), xyze.end()))); }).find("xyze"), std::string::npos);
  const std::string huge = "#?RADIANCE\n\n-Y 60000 +X 60000\n\x01\x02";
  EXPECT_NE(error_message([&] { read_hdr(write("h.hdr", Bytes(huge.begin(), huge.end()))); }).find("truncated"),
            std::string::npos);
}

// ---- Alpha of TGA and PNG files.

TEST_F(ImageReaders, TgaAlphaFromThirtyTwoBitPixels) {
  // 2 × 1, 32 bits with 8 alpha bits (descriptor 8), bottom row first: B, G, R, A.
  const Bytes tga = {0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 0, 1, 0, 32, 8, 50, 100, 200, 255, 1, 2, 3, 64};
  const Image image = read_tga(write("a.tga", tga));
  ASSERT_TRUE(image.has_alpha());
  EXPECT_EQ(image.alpha[0], 255);
  EXPECT_EQ(image.alpha[1], 64);
  EXPECT_EQ(image.at(0, 0, 0), 200);
  EXPECT_EQ(image.file_gamma, 0);  // sRGB, as POV-Ray 3.7 reads TGA files
  Bytes no_alpha = tga;
  no_alpha[17] = 0;  // no alpha bits: the fourth byte is not alpha
  EXPECT_FALSE(read_tga(write("b.tga", no_alpha)).has_alpha());
}

// ---- The file type.

// ---- TIFF files written here: one IFD, the pixels in strips after it.
struct TiffSpec {
  bool big_endian = false;
  std::uint32_t width = 0, height = 0;
  unsigned samples = 3, bits = 8, photometric = 2, compression = 1, predictor = 1;
  std::uint32_t rows_per_strip = 0;   // 0: one strip
  std::vector<std::uint16_t> values;  // width·height·samples, as stored before the predictor
  std::vector<std::uint16_t> colour_map;  // photometric 3: 3 × 256
};

// TIFF's LZW, most significant bit first, widening a code "early" (at 511, 1023, 2047).
Bytes lzw_encode(const Bytes& in) {
  Bytes out;
  std::uint32_t bits = 0;
  int held = 0, width = 9;
  auto put = [&](int code) {
    bits = bits << width | std::uint32_t(code);
    held += width;
    while (held >= 8) {
      out.push_back(std::uint8_t(bits >> (held - 8)));
      held -= 8;
    }
  };
  std::map<std::pair<int, int>, int> table;
  int next = 258;
  put(256);
  int w = -1;
  for (const std::uint8_t b : in) {
    if (w < 0) {
      w = b;
      continue;
    }
    const auto found = table.find({w, b});
    if (found != table.end()) {
      w = found->second;
      continue;
    }
    put(w);
    table[{w, b}] = next++;
    // The decoder defines each entry one code later than the encoder, so the encoder widens
    // at 512 (libtiff's rule) for the decoder's 511.
    if (next >= (1 << width) && width < 12) ++width;
    if (next >= 4093) {  // full: start again
      put(256);
      table.clear();
      next = 258;
      width = 9;
    }
    w = b;
  }
  if (w >= 0) put(w);
  put(257);
  if (held > 0) out.push_back(std::uint8_t(bits << (8 - held)));
  return out;
}

// PackBits with a run for every repeat of three or more, literals otherwise.
Bytes packbits_encode(const Bytes& in) {
  Bytes out;
  for (std::size_t i = 0; i < in.size();) {
    std::size_t run = 1;
    while (i + run < in.size() && in[i + run] == in[i] && run < 128) ++run;
    if (run >= 3) {
      out.push_back(std::uint8_t(1 - int(run)));
      out.push_back(in[i]);
      i += run;
      continue;
    }
    std::size_t n = 0;
    while (i + n < in.size() && n < 128 && !(i + n + 2 < in.size() && in[i + n] == in[i + n + 1] && in[i + n] == in[i + n + 2])) ++n;
    out.push_back(std::uint8_t(n - 1));
    out.insert(out.end(), in.begin() + long(i), in.begin() + long(i + n));
    i += n;
  }
  return out;
}

Bytes encode_tiff(const TiffSpec& t) {
  const bool be = t.big_endian;
  auto put16 = [&](Bytes& b, unsigned v) {
    if (be) b.insert(b.end(), {std::uint8_t(v >> 8), std::uint8_t(v)});
    else b.insert(b.end(), {std::uint8_t(v), std::uint8_t(v >> 8)});
  };
  auto put32 = [&](Bytes& b, std::uint32_t v) {
    if (be) { put16(b, v >> 16); put16(b, v & 0xffff); }
    else { put16(b, v & 0xffff); put16(b, v >> 16); }
  };
  const std::uint32_t rows = t.rows_per_strip ? t.rows_per_strip : t.height;
  const std::uint32_t strips = (t.height + rows - 1) / rows;
  const std::size_t row_samples = std::size_t(t.width) * t.samples;
  std::vector<Bytes> strip_bytes;
  for (std::uint32_t s = 0; s < strips; ++s) {
    Bytes raw;
    for (std::size_t y = s * rows; y < std::min<std::size_t>(t.height, (s + 1) * rows); ++y)
      for (std::size_t i = 0; i < row_samples; ++i) {
        const unsigned v = t.values[y * row_samples + i];
        if (t.bits == 8) raw.push_back(std::uint8_t(v));
        else put16(raw, v);
      }
    strip_bytes.push_back(t.compression == 5 ? lzw_encode(raw) : t.compression == 32773 ? packbits_encode(raw) : raw);
  }
  struct Entry { unsigned tag, type; std::vector<std::uint32_t> values; };
  std::vector<Entry> entries = {{256, 4, {t.width}}, {257, 4, {t.height}},
                                {258, 3, std::vector<std::uint32_t>(t.samples, t.bits)}, {259, 3, {t.compression}},
                                {262, 3, {t.photometric}}, {273, 4, {}}, {277, 3, {t.samples}}, {278, 4, {rows}},
                                {279, 4, {}}, {317, 3, {t.predictor}}};
  if (!t.colour_map.empty()) entries.push_back({320, 3, std::vector<std::uint32_t>(t.colour_map.begin(), t.colour_map.end())});
  if (t.samples == 2 || t.samples == 4) entries.push_back({338, 3, {2}});
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.tag < b.tag; });
  // Layout: header, IFD, out-of-line values, strips.
  const std::size_t ifd_size = 2 + 12 * entries.size() + 4;
  std::size_t extra = 8 + ifd_size;
  for (Entry& e : entries)
    if (e.tag == 273 || e.tag == 279) e.values.assign(strips, 0);
  std::size_t extra_size = 0;
  for (const Entry& e : entries) {
    const std::size_t size = e.values.size() * (e.type == 3 ? 2 : 4);
    if (size > 4) extra_size += size;
  }
  std::size_t strip_at = extra + extra_size;
  for (Entry& e : entries) {
    if (e.tag == 273)
      for (std::uint32_t s = 0; s < strips; ++s) { e.values[s] = std::uint32_t(strip_at); strip_at += strip_bytes[s].size(); }
    if (e.tag == 279)
      for (std::uint32_t s = 0; s < strips; ++s) e.values[s] = std::uint32_t(strip_bytes[s].size());
  }
  Bytes file = be ? Bytes{'M', 'M'} : Bytes{'I', 'I'};
  put16(file, 42);
  put32(file, 8);
  put16(file, unsigned(entries.size()));
  Bytes out_of_line;
  for (const Entry& e : entries) {
    put16(file, e.tag);
    put16(file, e.type);
    put32(file, std::uint32_t(e.values.size()));
    Bytes value;
    for (const std::uint32_t v : e.values) e.type == 3 ? put16(value, v) : put32(value, v);
    if (value.size() > 4) {
      put32(file, std::uint32_t(extra + out_of_line.size()));
      out_of_line.insert(out_of_line.end(), value.begin(), value.end());
    } else {
      value.resize(4, 0);
      file.insert(file.end(), value.begin(), value.end());
    }
  }
  put32(file, 0);
  file.insert(file.end(), out_of_line.begin(), out_of_line.end());
  for (const Bytes& s : strip_bytes) file.insert(file.end(), s.begin(), s.end());
  return file;
}

// An RGB gradient that LZW and PackBits both have work on (runs and changes).
TiffSpec rgb_tiff(std::uint32_t width, std::uint32_t height, unsigned bits) {
  TiffSpec t;
  t.width = width;
  t.height = height;
  t.bits = bits;
  const unsigned top = bits == 16 ? 65535 : 255;
  for (std::uint32_t y = 0; y < height; ++y)
    for (std::uint32_t x = 0; x < width; ++x)
      t.values.insert(t.values.end(), {std::uint16_t(x * top / (width - 1)), std::uint16_t(y < height / 2 ? 7 : top),
                                       std::uint16_t((x / 4 + y) % 2 ? top / 3 : 0)});
  return t;
}

// The image holds t's samples as POV-Ray reads them: 8 bits, 16-bit ones as round(v/257).
void expect_pixels(const Image& image, const TiffSpec& t) {
  ASSERT_EQ(image.width, int(t.width));
  ASSERT_EQ(image.height, int(t.height));
  EXPECT_EQ(image.file_gamma, 1);
  EXPECT_EQ(image.bits, 8);
  for (std::uint32_t y = 0; y < t.height; ++y)
    for (std::uint32_t x = 0; x < t.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const unsigned v = t.values[(std::size_t(y) * t.width + x) * 3 + c];
        ASSERT_EQ(image.at(int(x), int(y), c), t.bits == 16 ? (v + 128) / 257 : v) << x << ' ' << y << ' ' << c;
      }
}

TEST_F(ImageReaders, TiffCompressionsByteOrdersAndStrips) {
  for (const unsigned compression : {1u, 5u, 32773u})
    for (const bool big : {false, true})
      for (const unsigned bits : {8u, 16u}) {
        TiffSpec t = rgb_tiff(37, 23, bits);  // LZW reaches 10-bit codes
        t.compression = compression;
        t.big_endian = big;
        t.rows_per_strip = compression == 5 ? 0 : 5;
        SCOPED_TRACE(std::to_string(compression) + (big ? " MM " : " II ") + std::to_string(bits));
        const Image image = read_tiff(write("t.tif", encode_tiff(t)));
        EXPECT_FALSE(image.grey);
        expect_pixels(image, t);
      }
  // A long LZW strip: the table fills, codes reach 12 bits and the encoder clears it.
  TiffSpec big = rgb_tiff(300, 40, 8);
  for (std::size_t i = 0; i < big.values.size(); ++i) big.values[i] = std::uint16_t((i * i / 7 + i / 13) % 251);
  big.compression = 5;
  expect_pixels(read_tiff(write("big.tif", encode_tiff(big))), big);
}

TEST_F(ImageReaders, TiffPredictorGreyPaletteAndAlpha) {
  // Predictor 2: each sample stored as the difference from its left neighbour (mod 2^bits).
  TiffSpec d = rgb_tiff(9, 4, 16);
  const TiffSpec plain = d;
  for (std::uint32_t y = 0; y < d.height; ++y)
    for (std::uint32_t x = d.width - 1; x > 0; --x)
      for (int c = 0; c < 3; ++c) {
        const std::size_t i = (std::size_t(y) * d.width + x) * 3 + c;
        d.values[i] = std::uint16_t(plain.values[i] - plain.values[i - 3]);
      }
  d.predictor = 2;
  d.compression = 5;
  expect_pixels(read_tiff(write("p.tif", encode_tiff(d))), plain);
  // Grey: BlackIsZero as it is, WhiteIsZero inverted; grey set.
  TiffSpec g;
  g.width = 3;
  g.height = 1;
  g.samples = 1;
  g.photometric = 1;
  g.values = {0, 100, 255};
  Image grey = read_tiff(write("g.tif", encode_tiff(g)));
  EXPECT_TRUE(grey.grey);
  EXPECT_EQ(grey.at(1, 0, 0), 100);
  EXPECT_EQ(grey.at(1, 0, 2), 100);
  g.photometric = 0;
  EXPECT_EQ(read_tiff(write("w.tif", encode_tiff(g))).at(1, 0, 1), 155);
  // An 8-bit palette with an alpha sample: the colour map's entries >> 8; with alpha the
  // image is 16-bit, each colour c read back as round(c·a/255)/a (libtiff's premultiplied
  // 8-bit RGBA, which POV-Ray divides out again), alpha 8-bit scaled to 16.
  TiffSpec p;
  p.width = 2;
  p.height = 1;
  p.samples = 2;
  p.photometric = 3;
  p.values = {1, 255, 0, 0};
  p.colour_map.assign(3 * 256, 0);
  p.colour_map[1] = 65535;       // red of entry 1
  p.colour_map[256 + 1] = 1000;  // green: 3
  p.colour_map[512 + 1] = 20;    // blue: 0
  const Image palette = read_tiff(write("pal.tif", encode_tiff(p)));
  EXPECT_EQ(palette.bits, 16);
  EXPECT_EQ(palette.at(0, 0, 0), 65535);
  EXPECT_EQ(palette.at(0, 0, 1), 3 * 257);
  EXPECT_EQ(palette.at(0, 0, 2), 0);
  ASSERT_TRUE(palette.has_alpha());
  EXPECT_EQ(palette.alpha[0], 65535);
  EXPECT_EQ(palette.alpha[1], 0);
  EXPECT_EQ(palette.at(1, 0, 0), 0);
  // For a height field: the indices, 8-bit, in all three channels, the alpha dropped.
  const Image indices = read_tiff(write("pal.tif", encode_tiff(p)), true);
  EXPECT_TRUE(indices.palette);
  EXPECT_EQ(indices.bits, 8);
  EXPECT_FALSE(indices.has_alpha());
  EXPECT_EQ(indices.at(0, 0, 0), 1);
  EXPECT_EQ(indices.at(0, 0, 2), 1);
  EXPECT_EQ(indices.at(1, 0, 1), 0);
  // RGBA at alpha 128: 10 → round(1280/255) = 5 → 5/128; 30 → 15/128.
  TiffSpec a;
  a.width = 1;
  a.height = 1;
  a.samples = 4;
  a.values = {10, 20, 30, 128};
  const Image rgba = read_tiff(write("a.tif", encode_tiff(a)));
  EXPECT_EQ(rgba.at(0, 0, 0), 2560);
  EXPECT_EQ(rgba.at(0, 0, 2), 7680);
  ASSERT_TRUE(rgba.has_alpha());
  EXPECT_EQ(rgba.alpha[0], 128 * 257);
}

TEST_F(ImageReaders, TiffsItCannotReadAreErrors) {
  TiffSpec t = rgb_tiff(4, 2, 8);
  Bytes file = encode_tiff(t);
  // Deflate (8) and floats are refused by name; a truncated strip is an error.
  TiffSpec deflate = t;
  deflate.compression = 8;
  EXPECT_NE(error_message([&] { read_tiff(write("d.tif", encode_tiff(deflate))); }).find("compression 8 is not supported"),
            std::string::npos);
  TiffSpec one_bit = t;
  one_bit.bits = 1;
  EXPECT_NE(error_message([&] { read_tiff(write("b.tif", encode_tiff(one_bit))); }).find("1-bit TIFF samples"),
            std::string::npos);
  const Bytes cut(file.begin(), file.end() - 5);
  EXPECT_NE(error_message([&] { read_tiff(write("cut.tif", cut)); }).find("truncated"), std::string::npos);
  EXPECT_NE(error_message([&] { read_tiff(write("no.tif", Bytes{'I', 'I', 43, 0, 8, 0, 0, 0})); }).find("BigTIFF"),
            std::string::npos);
}

TEST(ImageFileType, KeywordsAndExtensions) {
  EXPECT_EQ(image_file_type_from_keyword("jpeg"), ImageFileType::jpeg);
  EXPECT_EQ(image_file_type_from_keyword("pot"), ImageFileType::pot);
  EXPECT_EQ(image_file_type_from_keyword("jpg"), std::nullopt);
  EXPECT_EQ(image_file_type_from_extension("a/b.JPG"), ImageFileType::jpeg);
  EXPECT_EQ(image_file_type_from_extension("b.jpeg"), ImageFileType::jpeg);
  EXPECT_EQ(image_file_type_from_extension("sky.hdr"), ImageFileType::hdr);
  EXPECT_EQ(image_file_type_from_extension("x.Gif"), ImageFileType::gif);
  EXPECT_EQ(image_file_type_from_extension("x.tif"), ImageFileType::tiff);
  EXPECT_EQ(image_file_type_from_extension("x.pnm"), ImageFileType::ppm);
  EXPECT_EQ(image_file_type_from_extension("mtmand.pot"), ImageFileType::pot);
  EXPECT_EQ(image_file_type_from_extension("x.bmp"), std::nullopt);
  EXPECT_EQ(image_file_type_from_extension("x"), std::nullopt);
  EXPECT_EQ(image_file_type_keyword(ImageFileType::tga), "tga");
}

TEST_F(ImageReaders, ReadImageFileDispatchesAndNamesWhatTheBytesAre) {
  GifSpec spec;
  spec.width = 2;
  spec.height = 1;
  spec.palette = {{1, 2, 3}, {4, 5, 6}};
  spec.indices = {1, 0};
  const fs::path gif = write("really_a_gif.png", encode_gif(spec));
  EXPECT_EQ(read_image_file(gif, ImageFileType::gif).image.at(0, 0, 2), 6);
  const std::string wrong = error_message([&] { read_image_file(gif, ImageFileType::png); });
  EXPECT_NE(wrong.find("look like a gif file"), std::string::npos) << wrong;
  EXPECT_NE(error_message([&] { read_image_file(gif, ImageFileType::tiff); }).find("look like a gif file"),
            std::string::npos);
  const SourceImage hdr = read_image_file(write("s.hdr", [] {
                                            Bytes f = hdr_header(1, 1);
                                            f.insert(f.end(), {128, 64, 32, 129});
                                            return f;
                                          }()),
                                          ImageFileType::hdr);
  ASSERT_TRUE(hdr.is_float());
  EXPECT_EQ(hdr.width(), 1);
  EXPECT_FLOAT_EQ(hdr.linear.at(0, 0, 0), 128.5f / 128);
}

// Damaged files of every type: each byte of a good file changed, the file cut at every
// length. Each read succeeds or throws; none may crash, hang or allocate without bound.
TEST_F(ImageReaders, MutatedFilesNeverCrash) {
  GifSpec spec;
  spec.width = 7;
  spec.height = 5;
  spec.palette = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}};
  spec.transparent = 1;
  for (int i = 0; i < 35; ++i) spec.indices.push_back(std::uint8_t(i * 7 % 3));
  std::vector<std::uint8_t> rgb(7 * 5 * 3);
  for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = std::uint8_t(i * 37);
  Bytes hdr = hdr_header(9, 2);
  for (int k = 0; k < 2; ++k) {
    hdr.insert(hdr.end(), {2, 2, 0, 9});
    for (int c = 0; c < 4; ++c) hdr.insert(hdr.end(), {128 + 9, std::uint8_t(100 + c)});
  }
  const Bytes tga = {0, 0, 10, 0, 0, 0, 0, 0, 0, 0, 0, 0, 3, 0, 2, 0, 32, 8, 0x82, 1, 2, 3, 4, 2, 10, 20, 30, 40, 11, 21, 31, 41, 12, 22, 32, 42};
  const std::vector<std::pair<ImageFileType, Bytes>> files = {
      {ImageFileType::gif, encode_gif(spec)},
      {ImageFileType::jpeg, encode_jpeg(7, 5, 3, rgb)},
      {ImageFileType::hdr, hdr},
      {ImageFileType::tga, tga},
      {ImageFileType::tiff, [] {
         TiffSpec t = rgb_tiff(6, 3, 8);
         t.compression = 5;
         t.predictor = 2;
         return encode_tiff(t);
       }()},
      {ImageFileType::tiff, [] {
         TiffSpec t = rgb_tiff(6, 3, 16);
         t.compression = 32773;
         t.rows_per_strip = 1;
         return encode_tiff(t);
       }()},
  };
  std::mt19937 random(11);
  for (const auto& [type, good] : files) {
    const std::string name = std::string("m.") + std::string(image_file_type_keyword(type));
    for (std::size_t n = 0; n < good.size(); n += 1 + good.size() / 60) {
      const fs::path path = write(name, Bytes(good.begin(), good.begin() + long(n)));
      error_message([&] { read_image_file(path, type); });
    }
    for (int trial = 0; trial < 100; ++trial) {
      Bytes bad = good;
      for (int k = 0; k < 3; ++k) bad[random() % bad.size()] = std::uint8_t(random());
      const fs::path path = write(name, bad);
      error_message([&] { read_image_file(path, type); });
      error_message([&] { read_image_file(path, type, true); });
    }
  }
}

}  // namespace
}  // namespace solidray
