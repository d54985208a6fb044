#include "image/image_compare.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace solidray {
namespace {

Image flat_image(int width, int height, int bits, std::uint16_t value) {
  Image image;
  image.width = width;
  image.height = height;
  image.bits = bits;
  image.samples.assign(std::size_t(width) * height * 3, value);
  return image;
}

TEST(CompareImages, IdenticalImages) {
  const Image a = flat_image(4, 3, 8, 77);
  const ImageDifference d = compare_images(a, a);
  EXPECT_TRUE(std::isinf(d.psnr_db));
  EXPECT_GT(d.psnr_db, 0);
  EXPECT_EQ(d.visible_share, 0);
  EXPECT_EQ(d.max_difference, 0);
  EXPECT_EQ(d.mean_difference, 0);
}

// 2×2 image, one channel of one pixel off by 10: MSE = 10²/12 over the 12 channel samples,
// PSNR = 10·log10(255²·12/100) = 10·log10(7803) ≈ 38.9226 dB.
TEST(CompareImages, SinglePixelDifference) {
  const Image a = flat_image(2, 2, 8, 100);
  Image b = a;
  b.samples[1 * 3 + 2] = 110;
  const ImageDifference d = compare_images(a, b);
  EXPECT_NEAR(d.psnr_db, 10 * std::log10(7803.0), 1e-9);
  EXPECT_NEAR(d.psnr_db, 38.9226, 1e-4);
  EXPECT_DOUBLE_EQ(d.visible_share, 0.25);
  EXPECT_EQ(d.max_difference, 10);
  EXPECT_DOUBLE_EQ(d.mean_difference, 10.0 / 12.0);

  // The threshold is exclusive: a difference equal to it is not visible.
  EXPECT_EQ(compare_images(a, b, 10).visible_share, 0);
  EXPECT_DOUBLE_EQ(compare_images(a, b, 9).visible_share, 0.25);
  // Symmetric.
  EXPECT_DOUBLE_EQ(compare_images(b, a).psnr_db, d.psnr_db);
}

TEST(CompareImages, SixteenBitIsScaledTo255) {
  const Image a8 = flat_image(3, 3, 8, 200);
  const Image a16 = flat_image(3, 3, 16, 200 * 257);
  EXPECT_TRUE(std::isinf(compare_images(a8, a16).psnr_db));
  const Image b16 = flat_image(3, 3, 16, 0);
  const ImageDifference d = compare_images(a16, b16);
  EXPECT_EQ(d.max_difference, 200);
  EXPECT_DOUBLE_EQ(d.mean_difference, 200);
  EXPECT_DOUBLE_EQ(d.visible_share, 1);
  EXPECT_NEAR(d.psnr_db, 10 * std::log10(255.0 * 255.0 / (200.0 * 200.0)), 1e-9);
}

TEST(CompareImages, SizeMismatchThrows) {
  EXPECT_THROW(compare_images(flat_image(2, 2, 8, 0), flat_image(2, 3, 8, 0)), std::invalid_argument);
  EXPECT_THROW(compare_images(flat_image(3, 2, 8, 0), flat_image(2, 3, 8, 0)), std::invalid_argument);
}

TEST(CompareImages, MeanColourDifference) {
  Image a = flat_image(2, 1, 8, 100);
  a.samples[0] = 200;  // pixel 0 red: mean red 150 against 100
  const ImageDifference d = compare_images(a, flat_image(2, 1, 8, 100));
  EXPECT_DOUBLE_EQ(d.mean_color_difference, 50);
}

TEST(BoxBlur, AveragesOverTheClippedBox) {
  // A checker of 0 and 255 blurs to an even grey inside; radius 0 is a copy.
  Image checker = flat_image(4, 4, 8, 0);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x)
      for (int c = 0; c < 3; ++c) checker.samples[(std::size_t(y) * 4 + x) * 3 + c] = (x + y) % 2 ? 255 : 0;
  EXPECT_EQ(box_blur(checker, 0).samples, checker.samples);
  const Image blurred = box_blur(checker, 1);
  EXPECT_EQ(blurred.at(1, 1, 0), 113);  // 4 of 9 white: 255·4/9 = 113.3
  EXPECT_EQ(blurred.at(2, 1, 0), 142);  // 5 of 9 white
  EXPECT_EQ(blurred.at(0, 0, 0), 128);  // corner: 2 of 4 white (127.5 rounds up)
}

}  // namespace
}  // namespace solidray
