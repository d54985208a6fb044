// The writers of images with alpha (Image::alpha): PNG RGBA at 8 and 16 bits, TGA 32-bit
// plain and run-length encoded, BMP 32-bit (the layouts of POV-Ray 3.7's +UA files), read
// back by solidray's own readers; PPM ignores the alpha.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "image/image.hpp"
#include "image/image_compare.hpp"

namespace solidray {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("solidray-alpha-writers-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

std::vector<std::uint8_t> bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A w × h image whose samples and alpha all differ, with runs of equal pixels on row 0 (for
// the run-length encoder) and a clear pixel.
Image test_image(int w, int h, int bits) {
  Image image;
  image.width = w;
  image.height = h;
  image.bits = bits;
  const int max = bits == 16 ? 65535 : 255;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int k = y == 0 && x < 5 ? 0 : y * w + x;
      for (int c = 0; c < 3; ++c) image.samples.push_back(std::uint16_t((k * 37 + c * 91) % (max + 1)));
      image.alpha.push_back(std::uint16_t((k * 53 + 7) % (max + 1)));
    }
  image.alpha.back() = 0;
  return image;
}

void expect_same_pixels(const Image& written, const Image& read) {
  ASSERT_EQ(read.width, written.width);
  ASSERT_EQ(read.height, written.height);
  EXPECT_EQ(read.bits, written.bits);
  EXPECT_EQ(read.samples, written.samples);
  EXPECT_EQ(read.alpha, written.alpha);
}

TEST(AlphaWriters, PngRgbaRoundTripsAtBothDepths) {
  for (int bits : {8, 16}) {
    const Image image = test_image(37, 11, bits);
    const fs::path path = scratch("rgba" + std::to_string(bits) + ".png");
    write_image(image, path, ImageFormat::png);
    const std::vector<std::uint8_t> file = bytes_of(path);
    ASSERT_GT(file.size(), 26u);
    EXPECT_EQ(file[24], bits);  // IHDR bit depth
    EXPECT_EQ(file[25], 6);     // colour type RGBA
    expect_same_pixels(image, read_png(path));
  }
}

TEST(AlphaWriters, PngWithoutAlphaStaysRgb) {
  Image image = test_image(9, 4, 8);
  image.alpha.clear();
  const fs::path path = scratch("rgb.png");
  write_image(image, path, ImageFormat::png);
  EXPECT_EQ(bytes_of(path)[25], 2);
  EXPECT_FALSE(read_png(path).has_alpha());
}

TEST(AlphaWriters, TgaIs32BitsWithEightAlphaBitsPlainAndRunLength) {
  const Image image = test_image(140, 5, 8);  // rows longer than one 128-pixel packet
  for (ImageFormat format : {ImageFormat::tga, ImageFormat::tga_rle}) {
    const fs::path path = scratch(format == ImageFormat::tga ? "a.tga" : "a-rle.tga");
    write_image(image, path, format);
    const std::vector<std::uint8_t> file = bytes_of(path);
    EXPECT_EQ(file[2], format == ImageFormat::tga ? 2 : 10);
    EXPECT_EQ(file[16], 32);    // bits per pixel
    EXPECT_EQ(file[17], 0x28);  // top-down rows, 8 alpha bits (as POV-Ray's +UA files)
    if (format == ImageFormat::tga) {
      EXPECT_EQ(file.size(), 18 + 140u * 5 * 4 + 26);
      // BGRA
      EXPECT_EQ(file[18 + 4 * 7 + 0], image.samples[7 * 3 + 2]);
      EXPECT_EQ(file[18 + 4 * 7 + 3], image.alpha[7]);
    }
    expect_same_pixels(image, read_tga(path));
  }
}

TEST(AlphaWriters, BmpIs32BitBgraUnderTheSameHeader) {
  const Image image = test_image(3, 2, 8);
  const fs::path path = scratch("a.bmp");
  write_image(image, path, ImageFormat::bmp);
  const std::vector<std::uint8_t> file = bytes_of(path);
  ASSERT_EQ(file.size(), 54u + 3 * 2 * 4);  // rows of 12 bytes need no padding
  EXPECT_EQ(file[14], 40);                  // BITMAPINFOHEADER
  EXPECT_EQ(file[28], 32);                  // bits per pixel
  EXPECT_EQ(file[30], 0);                   // BI_RGB
  // The first row in the file is the bottom one (y = 1); its first pixel is BGRA.
  const std::size_t p = 1 * 3 + 0;
  EXPECT_EQ(file[54 + 0], image.samples[p * 3 + 2]);
  EXPECT_EQ(file[54 + 1], image.samples[p * 3 + 1]);
  EXPECT_EQ(file[54 + 2], image.samples[p * 3 + 0]);
  EXPECT_EQ(file[54 + 3], image.alpha[p]);
}

TEST(AlphaWriters, PpmIgnoresTheAlpha) {
  Image image = test_image(4, 3, 8);
  const fs::path with = scratch("with.ppm"), without = scratch("without.ppm");
  write_image(image, with, ImageFormat::ppm);
  image.alpha.clear();
  write_image(image, without, ImageFormat::ppm);
  EXPECT_EQ(bytes_of(with), bytes_of(without));
}

TEST(AlphaWriters, AlphaOfTheWrongSizeOrRangeIsRefused) {
  Image image = test_image(4, 3, 8);
  image.alpha.pop_back();
  EXPECT_THROW(write_image(image, scratch("bad.png"), ImageFormat::png), std::invalid_argument);
  image = test_image(4, 3, 8);
  image.alpha[0] = 256;
  EXPECT_THROW(write_image(image, scratch("bad.tga"), ImageFormat::tga), std::invalid_argument);
}

TEST(AlphaWriters, CompareImagesMeasuresTheAlphaApart) {
  const Image a = test_image(8, 8, 8);
  Image b = a;
  EXPECT_TRUE(std::isinf(compare_images(a, b).alpha_psnr_db));
  b.alpha[5] = std::uint16_t(b.alpha[5] ^ 0x10);
  const ImageDifference d = compare_images(a, b);
  EXPECT_TRUE(std::isinf(d.psnr_db));  // the colours are the same
  EXPECT_EQ(d.max_alpha_difference, 16);
  EXPECT_NEAR(d.alpha_psnr_db, 10 * std::log10(255.0 * 255 / (256.0 / 64)), 1e-9);
  Image opaque = a;
  opaque.alpha.clear();  // no alpha: opaque
  EXPECT_LT(compare_images(a, opaque).alpha_psnr_db, 20);
}

}  // namespace
}  // namespace solidray
