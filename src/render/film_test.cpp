#include "render/film.hpp"

#include <gtest/gtest.h>

namespace solidray {
namespace {

TEST(Film, EncodeClampsRoundsAndGammaEncodes) {
  Film film(4, 1);
  film.at(0, 0) = Color(0.5, 0, 1);
  film.at(1, 0) = Color(2.0, -1.0, 0.0031308);  // clamped; the sRGB knee
  film.at(2, 0) = Color(0.2);
  const Image linear = encode_film(film, OutputEncoding{false, 1.0});
  EXPECT_EQ(linear.at(0, 0, 0), 128);  // round(0.5·255) = 128
  EXPECT_EQ(linear.at(0, 0, 2), 255);
  EXPECT_EQ(linear.at(1, 0, 0), 255);
  EXPECT_EQ(linear.at(1, 0, 1), 0);
  const Image srgb = encode_film(film, OutputEncoding{true, 1.0});
  EXPECT_EQ(srgb.at(0, 0, 0), 188);  // POV-Ray 3.7 writes rgb 0.5 as 188
  EXPECT_EQ(srgb.at(1, 0, 2), 10);   // 12.92·0.0031308·255 = 10.3
  const Image sixteen = encode_film(film, OutputEncoding{false, 1.0}, 16);
  EXPECT_EQ(sixteen.bits, 16);
  EXPECT_EQ(sixteen.at(2, 0, 0), 13107);  // 0.2·65535
}

}  // namespace
}  // namespace solidray
