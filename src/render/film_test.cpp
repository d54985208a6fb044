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

}  // namespace
}  // namespace solidray
