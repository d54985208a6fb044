#include "image/image.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>

#include "core/error.hpp"
#include "image/float_image.hpp"

namespace solidray {
namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<std::uint8_t>;

// ---- A minimal PNG builder, independent of libpng, so that the reader is checked against
// files whose every byte is known. Image data goes into stored (uncompressed) deflate blocks.

std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0) {
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i) {
    crc ^= data[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

void put_u32(Bytes& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(std::uint8_t(v >> shift));
}

void put_chunk(Bytes& out, const char* type, const Bytes& data) {
  put_u32(out, std::uint32_t(data.size()));
  Bytes typed(type, type + 4);
  typed.insert(typed.end(), data.begin(), data.end());
  out.insert(out.end(), typed.begin(), typed.end());
  put_u32(out, crc32(typed.data(), typed.size()));
}

Bytes zlib_stored(const Bytes& raw) {
  Bytes z = {0x78, 0x01};
  std::size_t pos = 0;
  do {
    const std::size_t n = std::min<std::size_t>(raw.size() - pos, 65535);
    const bool last = pos + n == raw.size();
    z.push_back(last ? 1 : 0);
    z.push_back(std::uint8_t(n & 0xff));
    z.push_back(std::uint8_t(n >> 8));
    z.push_back(std::uint8_t(~n & 0xff));
    z.push_back(std::uint8_t((~n >> 8) & 0xff));
    z.insert(z.end(), raw.begin() + long(pos), raw.begin() + long(pos + n));
    pos += n;
  } while (pos < raw.size());
  std::uint32_t a = 1, b = 0;
  for (std::uint8_t byte : raw) {
    a = (a + byte) % 65521;
    b = (b + a) % 65521;
  }
  put_u32(z, b << 16 | a);
  return z;
}

// `scanlines`: the filtered image data (each row starts with its filter byte, here 0).
Bytes make_png(int width, int height, int bit_depth, int color_type, const Bytes& scanlines, const Bytes& palette = {},
               const Bytes& transparency = {}, bool interlaced = false) {
  Bytes png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  Bytes header;
  put_u32(header, std::uint32_t(width));
  put_u32(header, std::uint32_t(height));
  header.insert(header.end(), {std::uint8_t(bit_depth), std::uint8_t(color_type), 0, 0, std::uint8_t(interlaced)});
  put_chunk(png, "IHDR", header);
  if (!palette.empty()) put_chunk(png, "PLTE", palette);
  if (!transparency.empty()) put_chunk(png, "tRNS", transparency);
  put_chunk(png, "IDAT", zlib_stored(scanlines));
  put_chunk(png, "IEND", {});
  return png;
}

// ---- Helpers

class ImageFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "solidray-image-test-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    folder_ = pattern;
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(folder_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(folder_, ec);
  }

  fs::path file(const std::string& name) const { return folder_ / name; }

  std::vector<std::string> folder_entries() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(folder_)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  static void write_bytes(const fs::path& path, const Bytes& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  }

  static Bytes read_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }

  fs::path folder_;
};

Image noise_image(int width, int height, int bits, unsigned seed) {
  Image image;
  image.width = width;
  image.height = height;
  image.bits = bits;
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> sample(0, bits == 16 ? 65535 : 255);
  image.samples.resize(std::size_t(width) * height * 3);
  for (auto& s : image.samples) s = std::uint16_t(sample(random));
  return image;
}

Image rgb_image(int width, int height, int bits, std::vector<std::uint16_t> samples) {
  Image image;
  image.width = width;
  image.height = height;
  image.bits = bits;
  image.samples = std::move(samples);
  return image;
}

template <typename F>
std::string error_message(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

// ---- Formats

TEST(ImageFormat, FromExtensionIgnoresCase) {
  EXPECT_EQ(format_from_extension("out.png"), ImageFormat::png);
  EXPECT_EQ(format_from_extension("dir.d/OUT.PNG"), ImageFormat::png);
  EXPECT_EQ(format_from_extension("a.Ppm"), ImageFormat::ppm);
  EXPECT_EQ(format_from_extension("hdr.EXR"), ImageFormat::exr);
}

TEST(ImageFormat, RejectsOtherExtensions) {
  EXPECT_EQ(format_from_extension("x.jpg"), ImageFormat::jpeg);
  EXPECT_EQ(format_from_extension("x.JPEG"), ImageFormat::jpeg);
  EXPECT_EQ(format_from_extension("x.tga"), ImageFormat::tga);  // uncompressed unless asked
  EXPECT_EQ(format_from_extension("x.bmp"), ImageFormat::bmp);
  EXPECT_EQ(format_from_extension("x.hdr"), ImageFormat::hdr);
  EXPECT_THROW(format_from_extension("x.tif"), InputError);
  EXPECT_EQ(error_message([] { format_from_extension("x.xyz"); }),
            "unsupported output format '.xyz' (use .png, .ppm, .tga, .bmp, .jpg, .hdr or .exr)");
  EXPECT_THROW(format_from_extension("noextension"), InputError);
}

// ---- TGA, BMP, JPEG and Radiance HDR output (the layouts of POV-Ray 3.7's +FT, +FC, +FB,
// +FJ and +FH files, measured on its renders).

TEST_F(ImageFiles, TgaRoundTripPlainAndRunLength) {
  // Rows with runs, lone pixels and a run longer than a packet holds.
  Image image = noise_image(150, 4, 8, 7);
  for (int x = 0; x < 150; ++x)
    for (int c = 0; c < 3; ++c) image.samples[(std::size_t(1) * 150 + x) * 3 + c] = std::uint16_t(40 + c);
  for (int x = 10; x < 14; ++x)
    for (int c = 0; c < 3; ++c) image.samples[(std::size_t(2) * 150 + x) * 3 + c] = 200;
  for (const auto& [format, type] : {std::pair{ImageFormat::tga, 2}, std::pair{ImageFormat::tga_rle, 10}}) {
    write_image(image, file("a.tga"), format);
    const Bytes bytes = read_bytes(file("a.tga"));
    ASSERT_GT(bytes.size(), 18u + 26u);
    EXPECT_EQ(bytes[2], type);
    EXPECT_EQ(bytes[16], 24);    // bits per pixel
    EXPECT_EQ(bytes[17], 0x20);  // rows from the top
    EXPECT_EQ(std::string(bytes.end() - 18, bytes.end() - 1), "TRUEVISION-XFILE.");
    const Image back = read_tga(file("a.tga"));
    EXPECT_EQ(back.width, 150);
    EXPECT_EQ(back.height, 4);
    EXPECT_EQ(back.samples, image.samples) << int(type);
  }
  // Plain: BGR in order. Run-length: no packet crosses a row (a uniform 3×2 image is two runs).
  write_image(rgb_image(3, 2, 8, std::vector<std::uint16_t>(18, 9)), file("u.tga"), ImageFormat::tga_rle);
  const Bytes rle = read_bytes(file("u.tga"));
  EXPECT_EQ(Bytes(rle.begin() + 18, rle.begin() + 26), (Bytes{0x82, 9, 9, 9, 0x82, 9, 9, 9}));
  write_image(rgb_image(1, 1, 8, {1, 2, 3}), file("p.tga"), ImageFormat::tga);
  const Bytes plain = read_bytes(file("p.tga"));
  EXPECT_EQ(Bytes(plain.begin() + 18, plain.begin() + 21), (Bytes{3, 2, 1}));
}

TEST_F(ImageFiles, BmpLayoutAsPovRayWritesIt) {
  // 2×2: rows padded to 8 bytes, bottom row first, BGR.
  write_image(rgb_image(2, 2, 8, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}), file("a.bmp"), ImageFormat::bmp);
  const Bytes bytes = read_bytes(file("a.bmp"));
  ASSERT_EQ(bytes.size(), 54u + 16u);
  EXPECT_EQ(bytes[0], 'B');
  EXPECT_EQ(bytes[1], 'M');
  EXPECT_EQ(bytes[2], 70);   // file size
  EXPECT_EQ(bytes[10], 54);  // pixel offset
  EXPECT_EQ(bytes[14], 40);  // BITMAPINFOHEADER
  EXPECT_EQ(bytes[18], 2);   // width
  EXPECT_EQ(bytes[22], 2);   // height (positive: bottom-up)
  EXPECT_EQ(bytes[28], 24);  // bits per pixel
  EXPECT_EQ(Bytes(bytes.begin() + 54, bytes.end()), (Bytes{9, 8, 7, 12, 11, 10, 0, 0, 3, 2, 1, 6, 5, 4, 0, 0}));
}

TEST_F(ImageFiles, HdrRoundTripFlatAndRunLength) {
  for (const int width : {5, 40}) {  // below 8 pixels rows are flat, else run-length encoded
    FloatImage image(width, 3, {"R", "G", "B"});
    for (std::size_t i = 0; i < image.samples.size(); ++i) image.samples[i] = float(0.01 * double(i % 17) + (i % 5 == 0 ? 3.5 : 0.2));
    for (int x = 0; x < width / 2; ++x) image.at(x, 1, 0) = image.at(x, 1, 1) = image.at(x, 1, 2) = 0.25f;  // runs
    image.at(0, 2, 0) = -1.0f;  // no sign in RGBE: 0
    write_hdr(image, file("a.hdr"));
    const FloatImage back = read_hdr(file("a.hdr"));
    ASSERT_EQ(back.width, width);
    ASSERT_EQ(back.height, 3);
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < width; ++x) {
        const float largest = std::max({image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2)});
        for (int c = 0; c < 3; ++c)  // within one step of the shared exponent's mantissa
          EXPECT_NEAR(back.at(x, y, c), std::max(image.at(x, y, c), 0.0f), largest / 128) << x << "," << y << "," << c;
      }
  }
  // POV-Ray's value of rgb <0.2, 0.3, 0.6>: mantissas 51, 76, 153, exponent 128.
  FloatImage one(1, 1, {"R", "G", "B"});
  one.samples = {0.2f, 0.3f, 0.6f};
  write_hdr(one, file("b.hdr"));
  const Bytes bytes = read_bytes(file("b.hdr"));
  EXPECT_EQ(Bytes(bytes.end() - 4, bytes.end()), (Bytes{51, 76, 153, 128}));
  EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 11), "#?RADIANCE\n");
}

TEST_F(ImageFiles, JpegOutputReadsBack) {
  Image image = rgb_image(32, 16, 8, std::vector<std::uint16_t>(32 * 16 * 3));
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 32; ++x) {
      image.samples[(std::size_t(y) * 32 + x) * 3] = std::uint16_t(x * 8);
      image.samples[(std::size_t(y) * 32 + x) * 3 + 1] = std::uint16_t(y * 16);
      image.samples[(std::size_t(y) * 32 + x) * 3 + 2] = 128;
    }
  write_image(image, file("a.jpg"), ImageFormat::jpeg);
  const Bytes bytes = read_bytes(file("a.jpg"));
  ASSERT_GT(bytes.size(), 4u);
  EXPECT_EQ(bytes[0], 0xff);
  EXPECT_EQ(bytes[1], 0xd8);
  const Image back = read_jpeg(file("a.jpg"));
  ASSERT_EQ(back.samples.size(), image.samples.size());
  double error = 0;
  for (std::size_t i = 0; i < back.samples.size(); ++i) error += std::abs(double(back.samples[i]) - image.samples[i]);
  EXPECT_LT(error / double(back.samples.size()), 2.0);  // quality 85 on smooth ramps
  write_image(image, file("low.jpg"), ImageFormat::jpeg, 10);
  EXPECT_LT(read_bytes(file("low.jpg")).size(), bytes.size());
}

TEST_F(ImageFiles, EightBitFormatsRefuseSixteenBits) {
  const Image deep = noise_image(4, 4, 16, 3);
  for (const ImageFormat f : {ImageFormat::tga, ImageFormat::tga_rle, ImageFormat::bmp, ImageFormat::jpeg})
    EXPECT_THROW(write_image(deep, file("x.out"), f), std::invalid_argument);
  EXPECT_THROW(write_image(noise_image(4, 4, 8, 3), file("x.hdr"), ImageFormat::hdr), std::invalid_argument);
  EXPECT_TRUE(folder_entries().empty());  // nothing half-written
}

// ---- PNG

TEST_F(ImageFiles, PngRoundTrip8Bit) {
  const Image image = noise_image(17, 5, 8, 1);
  write_image(image, file("a.png"), ImageFormat::png);
  const Image back = read_png(file("a.png"));
  EXPECT_EQ(back.width, 17);
  EXPECT_EQ(back.height, 5);
  EXPECT_EQ(back.bits, 8);
  EXPECT_EQ(back.samples, image.samples);
}

TEST_F(ImageFiles, PngRoundTrip16Bit) {
  Image image = noise_image(9, 7, 16, 2);
  image.samples[0] = 0x1234;
  image.samples[1] = 0xff00;
  image.samples[2] = 0x00ff;
  image.samples[3] = 65535;
  write_image(image, file("a.png"), ImageFormat::png);
  const Image back = read_png(file("a.png"));
  EXPECT_EQ(back.bits, 16);
  EXPECT_EQ(back.samples, image.samples);
}

// The file says RGB of the right depth and labels its data as sRGB (sRGB + gAMA chunks).
TEST_F(ImageFiles, PngHeaderAndColourChunks) {
  write_image(noise_image(3, 2, 16, 3), file("a.png"), ImageFormat::png);
  const Bytes png = read_bytes(file("a.png"));
  ASSERT_GT(png.size(), 33u);
  EXPECT_EQ(Bytes(png.begin(), png.begin() + 8), (Bytes{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'}));
  EXPECT_EQ(std::string(png.begin() + 12, png.begin() + 16), "IHDR");
  EXPECT_EQ(png[16 + 3], 3);  // width 3
  EXPECT_EQ(png[20 + 3], 2);  // height 2
  EXPECT_EQ(png[24], 16);     // bit depth
  EXPECT_EQ(png[25], 2);      // colour type RGB
  const std::string text(png.begin(), png.end());
  EXPECT_NE(text.find("sRGB"), std::string::npos);
  const std::size_t gama = text.find("gAMA");
  ASSERT_NE(gama, std::string::npos);
  EXPECT_EQ(Bytes(png.begin() + long(gama) + 4, png.begin() + long(gama) + 8), (Bytes{0, 0, 0xb1, 0x8f}));  // 45455
}

// A grey image (Image::grey, --grayscale) is written as a grey PNG of its R samples, with
// alpha as grey-alpha; read back, R = G = B.
TEST_F(ImageFiles, GreyPngsHoldOneChannel) {
  for (const bool with_alpha : {false, true}) {
    for (const int bits : {8, 16}) {
      SCOPED_TRACE(::testing::Message() << bits << " bits, alpha " << with_alpha);
      Image image = noise_image(7, 3, bits, 4);
      image.grey = true;
      if (with_alpha) image.alpha.assign(21, std::uint16_t(bits == 16 ? 40000 : 200));
      write_image(image, file("g.png"), ImageFormat::png);
      const Bytes png = read_bytes(file("g.png"));
      ASSERT_GT(png.size(), 33u);
      EXPECT_EQ(png[24], bits);
      EXPECT_EQ(png[25], with_alpha ? 4 : 0);  // grey with alpha, grey
      const Image back = read_png(file("g.png"));
      EXPECT_TRUE(back.grey);
      ASSERT_EQ(back.samples.size(), image.samples.size());
      for (std::size_t i = 0; i < 21; ++i)
        for (int k = 0; k < 3; ++k) EXPECT_EQ(back.samples[3 * i + k], image.samples[3 * i]) << i;
      EXPECT_EQ(back.alpha, image.alpha);
    }
  }
}

TEST_F(ImageFiles, ReadsEveryColourType) {
  struct Case {
    const char* name;
    Bytes png;
    int bits;
    std::vector<std::uint16_t> samples;
  };
  const Bytes palette = {10, 20, 30, 200, 100, 50};
  const std::vector<Case> cases = {
      {"grey 8", make_png(2, 1, 8, 0, {0, 7, 250}), 8, {7, 7, 7, 250, 250, 250}},
      {"grey 1", make_png(3, 1, 1, 0, {0, 0b10100000}), 8, {255, 255, 255, 0, 0, 0, 255, 255, 255}},
      {"grey 16", make_png(1, 1, 16, 0, {0, 0x12, 0x34}), 16, {0x1234, 0x1234, 0x1234}},
      {"grey+alpha 8", make_png(2, 1, 8, 4, {0, 9, 0, 99, 255}), 8, {9, 9, 9, 99, 99, 99}},
      {"grey+alpha 16", make_png(1, 1, 16, 4, {0, 0xab, 0xcd, 0, 0}), 16, {0xabcd, 0xabcd, 0xabcd}},
      {"rgb 8", make_png(1, 2, 8, 2, {0, 1, 2, 3, 0, 4, 5, 6}), 8, {1, 2, 3, 4, 5, 6}},
      {"rgb 16", make_png(1, 1, 16, 2, {0, 0x12, 0x34, 0xff, 0x00, 0x00, 0xff}), 16, {0x1234, 0xff00, 0x00ff}},
      {"rgba 8", make_png(2, 1, 8, 6, {0, 1, 2, 3, 4, 5, 6, 7, 8}), 8, {1, 2, 3, 5, 6, 7}},
      {"rgba 16", make_png(1, 1, 16, 6, {0, 1, 2, 3, 4, 5, 6, 7, 8}), 16, {0x0102, 0x0304, 0x0506}},
      {"palette 8", make_png(3, 1, 8, 3, {0, 1, 0, 1}, palette), 8, {200, 100, 50, 10, 20, 30, 200, 100, 50}},
      {"palette 8 + tRNS", make_png(2, 1, 8, 3, {0, 0, 1}, palette, {0}), 8, {10, 20, 30, 200, 100, 50}},
      {"palette 2",
       make_png(4, 1, 2, 3, {0, 0b01000100}, palette),
       8,
       {200, 100, 50, 10, 20, 30, 200, 100, 50, 10, 20, 30}},
      {"grey 8 + tRNS", make_png(1, 1, 8, 0, {0, 5}, {}, {0, 5}), 8, {5, 5, 5}},
      // Adam7 for 2×2: pass 1 holds (0,0), pass 6 holds (1,0), pass 7 holds row 1.
      {"rgb 8 interlaced",
       make_png(2, 2, 8, 2, {0, 1, 1, 1, 0, 2, 2, 2, 0, 3, 3, 3, 4, 4, 4}, {}, {}, true),
       8,
       {1, 1, 1, 2, 2, 2, 3, 3, 3, 4, 4, 4}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    write_bytes(file("in.png"), c.png);
    Image image;
    ASSERT_NO_THROW(image = read_png(file("in.png")));
    EXPECT_EQ(image.bits, c.bits);
    EXPECT_EQ(image.width * image.height * 3, int(c.samples.size()));
    EXPECT_EQ(image.samples, c.samples);
  }
}

TEST_F(ImageFiles, ReadPngReportsProblems) {
  EXPECT_NE(error_message([&] { read_png(file("missing.png")); }).find("No such file or directory"), std::string::npos);
  write_bytes(file("text.png"), Bytes{'h', 'e', 'l', 'l', 'o', ' ', 'w', 'o', 'r', 'l', 'd'});
  EXPECT_NE(error_message([&] { read_png(file("text.png")); }).find("not a PNG file"), std::string::npos);
  write_bytes(file("short.png"), Bytes{0x89, 'P'});
  EXPECT_NE(error_message([&] { read_png(file("short.png")); }).find("not a PNG file"), std::string::npos);

  write_image(noise_image(40, 40, 8, 4), file("good.png"), ImageFormat::png);
  Bytes truncated = read_bytes(file("good.png"));
  truncated.resize(truncated.size() / 2);
  write_bytes(file("truncated.png"), truncated);
  EXPECT_THROW(read_png(file("truncated.png")), std::runtime_error);

  Bytes corrupt = make_png(1, 1, 8, 2, {0, 1, 2, 3});
  corrupt[30] ^= 0xff;  // a byte of the IHDR CRC: the header no longer checks out
  write_bytes(file("corrupt.png"), corrupt);
  EXPECT_THROW(read_png(file("corrupt.png")), std::runtime_error);

  EXPECT_THROW(read_png(folder_), std::runtime_error);
}

// ---- PPM

TEST_F(ImageFiles, Ppm8BitHeaderAndBytes) {
  write_image(rgb_image(2, 1, 8, {1, 2, 3, 250, 251, 255}), file("a.ppm"), ImageFormat::ppm);
  const Bytes expected = {'P', '6', '\n', '2', ' ', '1', '\n', '2', '5', '5', '\n', 1, 2, 3, 250, 251, 255};
  EXPECT_EQ(read_bytes(file("a.ppm")), expected);
}

TEST_F(ImageFiles, Ppm16BitIsBigEndian) {
  write_image(rgb_image(1, 1, 16, {0x1234, 0xff00, 0x00ff}), file("a.ppm"), ImageFormat::ppm);
  const std::string header = "P6\n1 1\n65535\n";
  Bytes expected(header.begin(), header.end());
  expected.insert(expected.end(), {0x12, 0x34, 0xff, 0x00, 0x00, 0xff});
  EXPECT_EQ(read_bytes(file("a.ppm")), expected);
}

// A grey image is a PGM file (P5) of its R samples.
TEST_F(ImageFiles, GreyPpmIsAPgm) {
  Image image = rgb_image(2, 1, 16, {0x1234, 7, 7, 0xff00, 9, 9});
  image.grey = true;
  write_image(image, file("g.ppm"), ImageFormat::ppm);
  const std::string header = "P5\n2 1\n65535\n";
  Bytes expected(header.begin(), header.end());
  expected.insert(expected.end(), {0x12, 0x34, 0xff, 0x00});
  EXPECT_EQ(read_bytes(file("g.ppm")), expected);
  image = rgb_image(2, 1, 8, {3, 1, 1, 250, 2, 2});
  image.grey = true;
  write_image(image, file("g8.ppm"), ImageFormat::ppm);
  EXPECT_EQ(read_bytes(file("g8.ppm")), (Bytes{'P', '5', '\n', '2', ' ', '1', '\n', '2', '5', '5', '\n', 3, 250}));
}

TEST_F(ImageFiles, RejectsMalformedImages) {
  EXPECT_THROW(write_image(rgb_image(2, 2, 8, {1, 2, 3}), file("a.png"), ImageFormat::png), std::invalid_argument);
  EXPECT_THROW(write_image(rgb_image(1, 1, 12, {1, 2, 3}), file("a.png"), ImageFormat::png), std::invalid_argument);
  EXPECT_THROW(write_image(rgb_image(1, 1, 8, {1, 2, 256}), file("a.ppm"), ImageFormat::ppm), std::invalid_argument);
  EXPECT_THROW(write_image(rgb_image(0, 0, 8, {}), file("a.png"), ImageFormat::png), std::invalid_argument);
  EXPECT_TRUE(folder_entries().empty());
}

// ---- Atomic writing

TEST_F(ImageFiles, SuccessfulWriteLeavesOnlyTheTarget) {
  write_image(noise_image(8, 8, 8, 5), file("a.png"), ImageFormat::png);
  write_image(noise_image(8, 8, 16, 6), file("b.ppm"), ImageFormat::ppm);
  EXPECT_EQ(folder_entries(), (std::vector<std::string>{"a.png", "b.ppm"}));
}

TEST_F(ImageFiles, OverwriteReplacesContentAndKeepsPermissions) {
  write_bytes(file("a.png"), Bytes{'o', 'l', 'd'});
  fs::permissions(file("a.png"), fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  const Image image = noise_image(4, 4, 8, 7);
  write_image(image, file("a.png"), ImageFormat::png);
  EXPECT_EQ(read_png(file("a.png")).samples, image.samples);
  EXPECT_EQ(fs::status(file("a.png")).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  EXPECT_EQ(folder_entries(), std::vector<std::string>{"a.png"});
}

// A write that fails half-way (here: the file-size limit makes write() fail with EFBIG, which
// works even as root) leaves the previous image untouched and no temporary behind.
TEST_F(ImageFiles, FailedWriteKeepsTheOldFile) {
  const Bytes old_content = {'o', 'l', 'd', ' ', 'i', 'm', 'a', 'g', 'e'};
  write_bytes(file("a.png"), old_content);

  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto saved_handler = ::signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = 100;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string message =
      error_message([&] { write_image(noise_image(64, 64, 8, 8), file("a.png"), ImageFormat::png); });
  ::setrlimit(RLIMIT_FSIZE, &saved);
  ::signal(SIGXFSZ, saved_handler);

  EXPECT_NE(message.find("cannot write '" + file("a.png").string() + "'"), std::string::npos) << message;
  EXPECT_NE(message.find("File too large"), std::string::npos) << message;
  EXPECT_EQ(read_bytes(file("a.png")), old_content);
  EXPECT_EQ(folder_entries(), std::vector<std::string>{"a.png"});
}

TEST_F(ImageFiles, WriteIntoMissingFolderFailsCleanly) {
  const std::string message =
      error_message([&] { write_image(noise_image(2, 2, 8, 9), file("no/such/a.png"), ImageFormat::png); });
  EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
  EXPECT_TRUE(folder_entries().empty());
}

TEST_F(ImageFiles, WriteOverFolderOrSpecialFileFails) {
  fs::create_directory(file("dir.png"));
  EXPECT_THROW(write_image(noise_image(2, 2, 8, 10), file("dir.png"), ImageFormat::png), std::runtime_error);
  EXPECT_TRUE(fs::is_directory(file("dir.png")));
  ASSERT_EQ(::mkfifo(file("fifo.png").c_str(), 0600), 0);
  EXPECT_NE(error_message([&] {
              write_image(noise_image(2, 2, 8, 10), file("fifo.png"), ImageFormat::png);
            }).find("not a regular file"),
            std::string::npos);
  EXPECT_EQ(fs::status(file("fifo.png")).type(), fs::file_type::fifo);
  EXPECT_EQ(folder_entries(), (std::vector<std::string>{"dir.png", "fifo.png"}));
}

TEST_F(ImageFiles, WriteThroughSymlinkReplacesItsTarget) {
  fs::create_directory(file("renders"));
  write_bytes(file("renders/real.png"), Bytes{'o', 'l', 'd'});
  fs::create_symlink("renders/real.png", file("latest.png"));
  const Image image = noise_image(3, 3, 8, 11);
  write_image(image, file("latest.png"), ImageFormat::png);
  EXPECT_TRUE(fs::is_symlink(file("latest.png")));
  EXPECT_EQ(read_png(file("renders/real.png")).samples, image.samples);
}

// ---- check_writable

TEST_F(ImageFiles, CheckWritableAcceptsGoodPaths) {
  EXPECT_NO_THROW(check_writable(file("new.png")));
  write_bytes(file("old.png"), Bytes{'x'});
  EXPECT_NO_THROW(check_writable(file("old.png")));
  EXPECT_EQ(read_bytes(file("old.png")), Bytes{'x'});
  EXPECT_EQ(folder_entries(), std::vector<std::string>{"old.png"});
}

TEST_F(ImageFiles, CheckWritableReportsMissingFolder) {
  const std::string message = error_message([&] { check_writable(file("missing/x.png")); });
  EXPECT_EQ(message, "cannot write '" + file("missing/x.png").string() + "': folder '" + file("missing").string() +
                         "' does not exist");
  EXPECT_THROW(check_writable(file("missing/x.png")), InputError);
}

TEST_F(ImageFiles, CheckWritableReportsFolders) {
  fs::create_directory(file("out"));
  EXPECT_NE(error_message([&] { check_writable(file("out")); }).find("is a folder"), std::string::npos);
  EXPECT_NE(error_message([&] { check_writable(folder_.string() + "/out/"); }).find("names a folder"),
            std::string::npos);
  write_bytes(file("plain"), Bytes{'x'});
  EXPECT_NE(error_message([&] { check_writable(file("plain/x.png")); }).find("is not a folder"), std::string::npos);
  EXPECT_THROW(check_writable(file("out")), InputError);
}

TEST_F(ImageFiles, CheckWritableReportsReadOnlyFolderAndFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root may write into read-only folders and files";
  fs::create_directory(file("locked"));
  fs::permissions(file("locked"), fs::perms::owner_read | fs::perms::owner_exec);
  const std::string message = error_message([&] { check_writable(file("locked/x.png")); });
  EXPECT_NE(message.find("is not writable (Permission denied)"), std::string::npos) << message;
  EXPECT_THROW(check_writable(file("locked/x.png")), InputError);

  write_bytes(file("kept.png"), Bytes{'x'});
  fs::permissions(file("kept.png"), fs::perms::owner_read);
  EXPECT_NE(error_message([&] { check_writable(file("kept.png")); }).find("read-only"), std::string::npos);
  EXPECT_THROW(write_image(noise_image(2, 2, 8, 12), file("kept.png"), ImageFormat::png), std::runtime_error);
  EXPECT_EQ(read_bytes(file("kept.png")), Bytes{'x'});
}

// Samples encoded for a power-law file gamma γ are labelled by gAMA = 1/γ alone (no sRGB).
TEST_F(ImageFiles, PngWithAPowerLawFileGamma) {
  Image image = noise_image(3, 2, 8, 4);
  image.file_gamma = 1.8;
  write_image(image, file("a.png"), ImageFormat::png);
  const Bytes png = read_bytes(file("a.png"));
  const std::string text(png.begin(), png.end());
  EXPECT_EQ(text.find("sRGB"), std::string::npos);
  EXPECT_EQ(text.find("cHRM"), std::string::npos);
  const std::size_t gama = text.find("gAMA");
  ASSERT_NE(gama, std::string::npos);
  EXPECT_EQ(Bytes(png.begin() + long(gama) + 4, png.begin() + long(gama) + 8), (Bytes{0, 0, 0xd9, 0x04}));  // 55556 = round(100000 / 1.8)
  EXPECT_EQ(read_png(file("a.png")).samples, image.samples);
}

// ---- OpenEXR

FloatImage float_noise(int width, int height, std::vector<std::string> channels, unsigned seed) {
  FloatImage image(width, height, std::move(channels));
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> value(-0.5f, 40.0f);  // HDR: far above 1, and below 0
  for (float& v : image.samples) v = value(random);
  return image;
}

// Every float comes back bit for bit (32-bit channels, lossless ZIP), in any size, with the
// channels by name; +∞ (the depth of a miss) survives.
TEST_F(ImageFiles, ExrRoundTripIsExact) {
  FloatImage rgb = float_noise(37, 19, {"R", "G", "B"}, 11);
  rgb.at(0, 0, 0) = std::numeric_limits<float>::infinity();
  rgb.at(36, 18, 2) = 1e-30f;
  write_exr(rgb, file("a.exr"));
  const FloatImage back = read_exr(file("a.exr"));
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 19);
  // OpenEXR stores channels alphabetically: B, G, R.
  ASSERT_EQ(back.channels, (std::vector<std::string>{"B", "G", "R"}));
  for (int y = 0; y < 19; ++y)
    for (int x = 0; x < 37; ++x)
      for (int c = 0; c < 3; ++c) ASSERT_EQ(back.at(x, y, 2 - c), rgb.at(x, y, c)) << x << "," << y << "," << c;

  const FloatImage depth = float_noise(5, 3, {"Z"}, 12);
  write_exr(depth, file("z.exr"));
  const FloatImage z = read_exr(file("z.exr"));
  EXPECT_EQ(z.channels, std::vector<std::string>{"Z"});
  EXPECT_EQ(z.samples, depth.samples);
  EXPECT_EQ(folder_entries(), (std::vector<std::string>{"a.exr", "z.exr"}));
}

// The file is a real OpenEXR file: its magic number and version, then the header's
// attributes (channels, compression), as the specification lays them out.
TEST_F(ImageFiles, ExrHeader) {
  write_exr(float_noise(4, 2, {"R", "G", "B"}, 13), file("a.exr"));
  const Bytes exr = read_bytes(file("a.exr"));
  ASSERT_GT(exr.size(), 8u);
  EXPECT_EQ(Bytes(exr.begin(), exr.begin() + 4), (Bytes{0x76, 0x2f, 0x31, 0x01}));
  EXPECT_EQ(exr[4], 2);  // version 2, single-part scan lines
  const std::string text(exr.begin(), exr.end());
  EXPECT_NE(text.find(std::string("channels\0chlist", 15)), std::string::npos);
  EXPECT_NE(text.find(std::string("compression\0compression", 23)), std::string::npos);
}

TEST_F(ImageFiles, ExrFailedWriteKeepsTheOldFile) {
  const Bytes old_content = {'o', 'l', 'd'};
  write_bytes(file("a.exr"), old_content);
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto saved_handler = ::signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = 100;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string message = error_message([&] { write_exr(float_noise(64, 64, {"R", "G", "B"}, 14), file("a.exr")); });
  ::setrlimit(RLIMIT_FSIZE, &saved);
  ::signal(SIGXFSZ, saved_handler);
  EXPECT_NE(message.find("File too large"), std::string::npos) << message;
  EXPECT_EQ(read_bytes(file("a.exr")), old_content);
  EXPECT_EQ(folder_entries(), std::vector<std::string>{"a.exr"});
}

TEST_F(ImageFiles, ExrProblemsAreReported) {
  EXPECT_THROW(write_exr(FloatImage(0, 3, {"R"}), file("a.exr")), std::invalid_argument);
  FloatImage wrong(2, 2, {"R"});
  wrong.samples.pop_back();
  EXPECT_THROW(write_exr(wrong, file("a.exr")), std::invalid_argument);
  EXPECT_NE(error_message([&] { write_exr(FloatImage(2, 2, {"R"}), file("no/such/a.exr")); }).find("does not exist"),
            std::string::npos);
  write_bytes(file("bad.exr"), Bytes{'n', 'o', 't'});
  EXPECT_NE(error_message([&] { read_exr(file("bad.exr")); }).find("cannot read"), std::string::npos);
  EXPECT_THROW(write_image(noise_image(2, 2, 8, 1), file("a.exr"), ImageFormat::exr), std::invalid_argument);
  EXPECT_EQ(folder_entries(), std::vector<std::string>{"bad.exr"});
}

}  // namespace
}  // namespace solidray

namespace solidray {
namespace {

// PGM and PPM, as height fields read them: binary and ASCII, 8 and 16 bits, other maxvals
// rescaled; damaged files are errors that name the file.
TEST_F(ImageFiles, PnmReader) {
  auto write = [&](const std::string& name, const std::string& bytes) {
    std::ofstream(file(name), std::ios::binary) << bytes;
    return file(name);
  };
  auto bytes = [](std::initializer_list<int> b) {
    std::string s;
    for (int v : b) s += static_cast<char>(v);
    return s;
  };
  const Image grey = read_pnm(write("g.pgm", "P5\n# a comment\n3 2\n255\n" + bytes({0x00, 0x10, 0x20, 0x30, 0x40, 0xff})));
  EXPECT_EQ(grey.width, 3);
  EXPECT_EQ(grey.height, 2);
  EXPECT_EQ(grey.bits, 8);
  EXPECT_TRUE(grey.grey);
  EXPECT_EQ(grey.at(1, 0, 0), 0x10);
  EXPECT_EQ(grey.at(2, 1, 2), 0xff);
  const Image deep = read_pnm(write("d.ppm", "P6 1 1 65535\n" + bytes({0x12, 0x34, 0x00, 0x01, 0xff, 0xfe})));
  EXPECT_EQ(deep.bits, 16);
  EXPECT_FALSE(deep.grey);
  EXPECT_EQ(deep.at(0, 0, 0), 0x1234);
  EXPECT_EQ(deep.at(0, 0, 2), 0xfffe);
  const Image ascii = read_pnm(write("a.pgm", "P2\n2 1\n100\n50 100\n"));
  EXPECT_EQ(ascii.bits, 8);
  EXPECT_EQ(ascii.at(0, 0, 0), 128);  // 50/100 of 255, rounded
  EXPECT_EQ(ascii.at(1, 0, 0), 255);
  EXPECT_NE(error_message([&] { read_pnm(write("t.pgm", "P5\n4 4\n255\n\x01\x02")); }).find("truncated"), std::string::npos);
  EXPECT_NE(error_message([&] { read_pnm(write("x.pgm", "P7\n")); }).find("not a PGM or PPM"), std::string::npos);
  EXPECT_NE(error_message([&] { read_pnm(write("h.pgm", "P5\n0 4\n255\n")); }).find("header"), std::string::npos);
  EXPECT_NE(error_message([&] { read_pnm(file("missing.pgm")); }).find("missing.pgm"), std::string::npos);
}

}  // namespace
}  // namespace solidray

namespace solidray {
namespace {

// TGA: run-length packets, the origin flag, a colour map as colours or as indices.
TEST_F(ImageFiles, TgaReader) {
  auto write = [&](const std::string& name, std::initializer_list<int> b) {
    std::string s;
    for (int v : b) s += static_cast<char>(v);
    std::ofstream(file(name), std::ios::binary) << s;
    return file(name);
  };
  // 3 × 2 true colour, RLE, bottom row first: a run of 3 (B, G, R = 1, 2, 3), then a raw
  // packet of 3 pixels.
  const Image rle = read_tga(write("rle.tga", {0, 0, 10, 0, 0, 0, 0, 0, 0, 0, 0, 0, 3, 0, 2, 0, 24, 0,  //
                                               0x82, 1, 2, 3,                                            //
                                               2, 10, 20, 30, 11, 21, 31, 12, 22, 32}));
  EXPECT_EQ(rle.width, 3);
  EXPECT_EQ(rle.height, 2);
  EXPECT_EQ(rle.at(0, 1, 0), 3);   // the bottom row is the run: red 3
  EXPECT_EQ(rle.at(2, 0, 0), 32);  // the top row's last pixel: red 32, green 22, blue 12
  EXPECT_EQ(rle.at(2, 0, 1), 22);
  EXPECT_EQ(rle.at(2, 0, 2), 12);
  // 2 × 1 colour-mapped, top row first (descriptor 0x20), a map of 2 entries of 24 bits.
  const auto mapped = write("map.tga", {0, 1, 1, 0, 0, 2, 0, 24, 0, 0, 0, 0, 2, 0, 1, 0, 8, 0x20,  //
                                        0, 0, 200, 0, 100, 0,                                      //
                                        1, 0});
  const Image colours = read_tga(mapped);
  EXPECT_EQ(colours.at(0, 0, 1), 100);  // entry 1: green 100
  EXPECT_EQ(colours.at(1, 0, 0), 200);  // entry 0: red 200
  const Image indices = read_tga(mapped, true);
  EXPECT_TRUE(indices.palette);
  EXPECT_EQ(indices.at(0, 0, 0), 1);
  EXPECT_EQ(indices.at(1, 0, 0), 0);
  EXPECT_NE(error_message([&] { read_tga(write("short.tga", {0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 4, 0, 4, 0, 24, 0, 1, 2})); })
                .find("truncated"),
            std::string::npos);
  EXPECT_NE(error_message([&] { read_tga(write("bad.tga", {1, 2, 3})); }).find("not a TGA"), std::string::npos);
}

}  // namespace
}  // namespace solidray
