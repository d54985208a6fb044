#include "render/film.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>

#if defined(__linux__)
#endif

namespace solidray {

namespace {

// The code POV-Ray writes for a linear value: round(clamp(encode(clamp(v)))·max).
std::uint16_t direct_code(double v, const OutputEncoding& encoding, double max) {
  if (!(v > 0)) return 0;  // also NaN
  const double encoded = encoding.encode(std::min(v, 1.0));
  return static_cast<std::uint16_t>(std::lround(std::clamp(encoded, 0.0, 1.0) * max));
}

// The inverse of OutputEncoding::encode, up to rounding: the linear value written as y.
double decode(double y, const OutputEncoding& encoding) {
  if (!encoding.gamma_correct) return y;
  const double linear = encoding.file_gamma > 0 ? std::pow(y, encoding.file_gamma)
                        : y <= 0.04045 ? y / 12.92 : std::pow((y + 0.055) / 1.055, 2.4);
  return encoding.working_gamma == 1.0 ? linear : std::pow(linear, 1.0 / encoding.working_gamma);
}

// For 8-bit output the code of v is the number of thresholds b_1 … b_255 that v reaches,
// b_k being the smallest double whose direct_code is ≥ k. Each b_k starts from the inverse
// of the encoding at the code boundary (k − ½)/255 and is moved ulp by ulp until it is exact,
// so the table gives exactly direct_code's answers without two pow() calls per channel.
struct EightBitTable {
  std::array<double, 257> threshold{};  // threshold[k] = b_k; threshold[0] = 0, threshold[256] = ∞
  // bucket[i]: the code of i/buckets, where each lookup starts before stepping up.
  static constexpr int buckets = 4096;
  std::array<std::uint8_t, buckets + 1> bucket{};

  explicit EightBitTable(const OutputEncoding& encoding) {
    for (int k = 1; k <= 255; ++k) {
      double b = std::clamp(decode((k - 0.5) / 255.0, encoding), 0.0, 1.0);
      while (b > 0 && direct_code(b, encoding, 255) >= k) b = std::nextafter(b, 0.0);
      while (direct_code(b, encoding, 255) < k) b = std::nextafter(b, 2.0);
      threshold[k] = b;
    }
    threshold[256] = std::numeric_limits<double>::infinity();  // no code above 255
    int code = 0;
    for (int i = 0; i <= buckets; ++i) {
      const double v = static_cast<double>(i) / buckets;
      while (code < 255 && v >= threshold[code + 1]) ++code;
      bucket[i] = static_cast<std::uint8_t>(code);
    }
  }

  std::uint16_t code(double v) const {
    if (!(v > 0)) return 0;  // also NaN
    if (v >= 1) return 255;
    int c = bucket[static_cast<int>(v * buckets)];
    while (v >= threshold[c + 1]) ++c;  // rarely more than one step
    return static_cast<std::uint16_t>(c);
  }
};

}  // namespace

struct FilmEncoder::Table : EightBitTable {
  using EightBitTable::EightBitTable;
};

FilmEncoder::FilmEncoder(const OutputEncoding& encoding, int bits)
    : encoding_(encoding), bits_(bits), table_(bits == 8 ? std::make_unique<const Table>(encoding) : nullptr) {}

FilmEncoder::~FilmEncoder() = default;

void FilmEncoder::encode_rows(const FilmRows& rows, std::uint16_t* out) const {
  const Color* first = rows.pixels;
  const Color* last = rows.pixels + std::size_t(rows.y1 - rows.y0) * std::size_t(rows.width);
  if (table_) {
    for (const Color* c = first; c != last; ++c)
      for (double v : {c->r, c->g, c->b}) *out++ = table_->code(v);
    return;
  }
  const double max = bits_ == 16 ? 65535.0 : 255.0;  // Image::max_value()
  for (const Color* c = first; c != last; ++c)
    for (double v : {c->r, c->g, c->b}) *out++ = direct_code(v, encoding_, max);
}

Film::Film(int w, int h) : width(w), height(h) {
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  pixels.resize(n);  // zeroes, faulting the pages in
}

namespace {
// A pixel's alpha from its background share and its (premultiplied) colour, as POV-Ray 3.7
// writes it: 1 − share, but at least the greyscale of the colour — light a surface adds
// beyond its own opacity (a highlight on glass) makes the pixel that much more opaque —
// clamped to [0, 1] (a negative transmit can push the share outside). Measured: a phong
// highlight of colour <0.6855, 0.2056, 0.0685> on a ball of transmit 0.9, alpha otherwise
// 0.19, is written with alpha 0.3325 (its greyscale) and straight colour <1, 0.618, 0.206>;
// and it is the pixel's rule, after antialiasing's mean, not each sample's (an antialiased
// highlight whose samples' mean greyscale passes 1 is written opaque).
double alpha_of(double background_share, const Color& c) {
  const double a = std::max(1.0 - background_share, greyscale(c));
  return a > 0 ? std::min(a, 1.0) : 0.0;  // also NaN
}
}  // namespace

Image encode_film(const Film& film, const OutputEncoding& encoding, int bits, bool alpha) {
  Image image;
  image.width = film.width;
  image.height = film.height;
  image.bits = bits;
  if (encoding.gamma_correct) image.file_gamma = encoding.file_gamma;
  image.samples.resize(film.pixels.size() * 3);
  const FilmEncoder encoder(encoding, bits);
  if (film.background_share.empty() || !alpha) {
    encoder.encode_rows(rows_of(film, 0, film.height), image.samples.data());
    return image;
  }
  // Straight colour: the premultiplied colour over its alpha, then encoded as any colour.
  std::vector<Color> straight(film.pixels.size());
  image.alpha.resize(film.pixels.size());
  const double max = image.max_value();
  for (std::size_t i = 0; i < film.pixels.size(); ++i) {
    const double a = alpha_of(film.background_share[i], film.pixels[i]);
    straight[i] = a > 0 ? film.pixels[i] * (1.0 / a) : Color(0.0);
    image.alpha[i] = static_cast<std::uint16_t>(std::lround(a * max));
  }
  encoder.encode_rows(FilmRows{film.width, 0, film.height, straight.data()}, image.samples.data());
  return image;
}

FloatImage linear_film(const Film& film, const OutputEncoding& encoding, bool with_alpha) {
  const bool alpha = with_alpha && !film.background_share.empty();
  FloatImage image(film.width, film.height,
                   alpha ? std::vector<std::string>{"R", "G", "B", "A"} : std::vector<std::string>{"R", "G", "B"});
  const bool power = encoding.gamma_correct && encoding.working_gamma != 1.0;
  auto linear = [&](double v) {
    if (!(v > 0)) return 0.0f;  // also NaN
    return static_cast<float>(power ? std::pow(v, encoding.working_gamma) : v);
  };
  std::size_t k = 0;
  for (std::size_t i = 0; i < film.pixels.size(); ++i) {
    const Color& c = film.pixels[i];
    for (double v : {c.r, c.g, c.b}) image.samples[k++] = linear(v);
    if (alpha) image.samples[k++] = static_cast<float>(alpha_of(film.background_share[i], c));
  }
  return image;
}

}  // namespace solidray
