#include "render/film.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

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

TEST(Film, TableEncodingEqualsTheDirectFormula) {
  // The 8-bit path looks codes up in a table of thresholds; it must give exactly the codes
  // of round(encode(v)·255), including at the boundaries between codes.
  for (const OutputEncoding encoding : {OutputEncoding{true, 1.0}, OutputEncoding{true, 2.2}, OutputEncoding{false, 1.0}}) {
    // Evenly spaced values, values crowded near black (where codes are densest), and values
    // exactly on and one ulp below each code boundary of the direct formula.
    std::vector<double> values;
    for (int i = 0; i < 4096; ++i) values.push_back(i / 4095.0);
    for (int i = 0; i < 4096; ++i) values.push_back(std::pow(i / 4095.0, 3));
    for (int k = 1; k < 256; ++k) {
      double lo = 0, hi = 1;  // bisection for the boundary of code k, then both sides of it
      for (int step = 0; step < 80; ++step) {
        const double mid = 0.5 * (lo + hi);
        (std::lround(std::clamp(encoding.encode(mid), 0.0, 1.0) * 255) >= k ? hi : lo) = mid;
      }
      values.insert(values.end(), {hi, lo, std::nextafter(hi, 0.0)});
    }
    Film film(static_cast<int>(values.size()), 1);
    for (std::size_t i = 0; i < values.size(); ++i) film.pixels[i] = Color(values[i], values[i], -values[i]);
    const Image table = encode_film(film, encoding, 8);
    for (int i = 0; i < film.width; ++i) {
      const Color& c = film.at(i, 0);
      const double v[3] = {c.r, c.g, c.b};
      for (int ch = 0; ch < 3; ++ch) {
        const double clamped = std::clamp(v[ch], 0.0, 1.0);
        const long direct = std::lround(std::clamp(encoding.encode(clamped), 0.0, 1.0) * 255);
        ASSERT_EQ(table.at(i, 0, ch), direct) << "value " << v[ch];
      }
    }
  }
}

// 16-bit output encodes exactly like 8-bit, with 65535 levels: round(encode(clamp(v))·65535).
TEST(Film, SixteenBitsUseTheSameGammaEncoding) {
  for (const OutputEncoding encoding : {OutputEncoding{true, 1.0}, OutputEncoding{true, 2.2}, OutputEncoding{false, 1.0},
                                        OutputEncoding{true, 1.0, 2.2}, OutputEncoding{true, 2.2, 1.8}}) {
    Film film(1001, 1);
    for (int i = 0; i < film.width; ++i) film.pixels[std::size_t(i)] = Color(i / 1000.0, std::pow(i / 1000.0, 4), 1.5);
    const Image sixteen = encode_film(film, encoding, 16);
    const Image eight = encode_film(film, encoding, 8);
    for (int i = 0; i < film.width; ++i)
      for (int ch = 0; ch < 3; ++ch) {
        const Color& c = film.at(i, 0);
        const double v = std::clamp(ch == 0 ? c.r : ch == 1 ? c.g : c.b, 0.0, 1.0);
        const long direct = std::lround(std::clamp(encoding.encode(v), 0.0, 1.0) * 65535);
        ASSERT_EQ(sixteen.at(i, 0, ch), direct) << v;
        // The two depths agree to within rounding: code16/257 lies within ½ of code8.
        ASSERT_LE(std::abs(sixteen.at(i, 0, ch) / 257.0 - eight.at(i, 0, ch)), 0.5 + 1e-9) << v;
      }
  }
  Film grey(1, 1);
  grey.at(0, 0) = Color(0.5);
  EXPECT_EQ(encode_film(grey, OutputEncoding{true, 1.0}, 16).at(0, 0, 0), 48192);  // sRGB(0.5)·65535
}

// File_Gamma 2.2: light L is written as L^(1/2.2), and the PNG is told so.
TEST(Film, RowsEncodedApartEqualTheWholeFilm) {
  Film film(7, 5);
  for (std::size_t i = 0; i < film.pixels.size(); ++i)
    film.pixels[i] = Color(0.013 * double(i), 1.2 - 0.03 * double(i), i % 3 == 0 ? -0.1 : 0.5);
  for (int bits : {8, 16})
    for (const OutputEncoding& encoding : {OutputEncoding{true, 1.0}, OutputEncoding{true, 2.2, 1.8}, OutputEncoding{false, 1.0}}) {
      const Image whole = encode_film(film, encoding, bits);
      const FilmEncoder encoder(encoding, bits);
      std::vector<std::uint16_t> rows(whole.samples.size());
      encoder.encode_rows(rows_of(film, 3, 5), rows.data() + 3 * 7 * 3);  // out of order, and split
      encoder.encode_rows(rows_of(film, 0, 1), rows.data());
      encoder.encode_rows(rows_of(film, 1, 3), rows.data() + 1 * 7 * 3);
      EXPECT_EQ(rows, whole.samples) << bits << " bits";
    }
}

TEST(Film, PowerLawFileGamma) {
  Film film(1, 1);
  film.at(0, 0) = Color(0.5, 0.25, 0.0031308);
  const Image image = encode_film(film, OutputEncoding{true, 1.0, 2.2});
  EXPECT_EQ(image.file_gamma, 2.2);
  EXPECT_EQ(image.at(0, 0, 0), std::lround(std::pow(0.5, 1 / 2.2) * 255));  // 186, not sRGB's 188
  EXPECT_EQ(image.at(0, 0, 1), std::lround(std::pow(0.25, 1 / 2.2) * 255));
  EXPECT_EQ(image.at(0, 0, 2), std::lround(std::pow(0.0031308, 1 / 2.2) * 255));  // no linear toe
  EXPECT_EQ(encode_film(film, OutputEncoding{true, 1.0}).file_gamma, 0.0);
}

TEST(Film, LinearFilmForHdrKeepsValuesAboveOne) {
  Film film(3, 1);
  film.at(0, 0) = Color(0.5, 2.5, -1);
  film.at(1, 0) = Color(std::nan(""), 0, 1);
  film.at(2, 0) = Color(0.5);
  const FloatImage linear = linear_film(film, OutputEncoding{true, 1.0});
  EXPECT_EQ(linear.channels, (std::vector<std::string>{"R", "G", "B"}));
  EXPECT_EQ(linear.at(0, 0, 0), 0.5f);
  EXPECT_EQ(linear.at(0, 0, 1), 2.5f);
  EXPECT_EQ(linear.at(0, 0, 2), 0.0f);
  EXPECT_EQ(linear.at(1, 0, 0), 0.0f);
  // assumed_gamma 2.2: the scene's 0.5 stands for 0.5^2.2 of full light.
  EXPECT_FLOAT_EQ(linear_film(film, OutputEncoding{true, 2.2}).at(2, 0, 1), std::pow(0.5f, 2.2f));
  EXPECT_EQ(linear_film(film, OutputEncoding{false, 2.2}).at(2, 0, 1), 0.5f);
}

}  // namespace
}  // namespace solidray
