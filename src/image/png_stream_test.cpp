#include "image/png_stream.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <utility>

#include "image/image.hpp"
#include "image/image_codecs.hpp"

namespace solidray {
namespace {

using Bytes = std::vector<std::uint8_t>;

Image noisy_image(int width, int height, int bits, unsigned seed) {
  std::mt19937 rng(seed);
  Image image;
  image.width = width;
  image.height = height;
  image.bits = bits;
  image.samples.resize(std::size_t(width) * height * 3);
  const unsigned max = bits == 16 ? 65535 : 255;
  // Smooth ramps with some noise, so that deflate has matches to find across rows.
  for (std::size_t i = 0; i < image.samples.size(); ++i)
    image.samples[i] = std::uint16_t(((i / 3) % std::size_t(width) * 7 + (i / 3) / std::size_t(width) * 3 +
                                      (rng() % 5 == 0 ? rng() % 64 : 0)) % (max + 1));
  return image;
}

// The whole image at once: all rows filtered, then cut into bands of whole rows, each
// deflated by the scanline deflater, then the chunks. The streamed encoder must give these
// bytes whatever order its rows come in.
Bytes whole_image_png(const Image& image) {
  const std::size_t line = std::size_t(image.width) * 3 * (image.bits == 16 ? 2 : 1) + 1;
  Bytes filtered(line * std::size_t(image.height));
  detail::filter_png_rows(image.samples.data(), image.width, image.bits, std::size_t(image.height), filtered.data());
  const std::size_t band_rows = std::max<std::size_t>(1, (std::size_t(128) << 10) / line);
  const std::size_t band_bytes = band_rows * line;
  const detail::ScanlineLayout layout = detail::png_rgb_layout(std::size_t(image.width), image.bits);
  std::vector<detail::ZlibBand> bands((filtered.size() + band_bytes - 1) / band_bytes);
  for (std::size_t b = 0; b < bands.size(); ++b) {
    const std::size_t first = b * band_bytes, n = std::min(band_bytes, filtered.size() - first);
    detail::compress_scanline_band(filtered.data() + first, n, layout, b + 1 == bands.size(), bands[b]);
  }
  const Bytes idat = detail::join_zlib_bands(bands, 1);
  return detail::assemble_png(detail::PngHeader{image.width, image.height, image.bits, image.file_gamma}, idat);
}

// Gives the image's rows to an encoder in chunks of 1…40 rows, in a shuffled order, on all
// threads at once.
Bytes streamed_png(const Image& image, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<std::pair<int, int>> chunks;
  for (int y = 0; y < image.height;) {
    const int n = std::min(image.height - y, 1 + int(rng() % 40));
    chunks.emplace_back(y, y + n);
    y += n;
  }
  std::shuffle(chunks.begin(), chunks.end(), rng);
  PngStreamEncoder encoder(image.width, image.height, image.bits, image.file_gamma);
  tbb::parallel_for(std::size_t(0), chunks.size(), [&](std::size_t i) {
    const auto [y0, y1] = chunks[i];
    encoder.add_rows(y0, y1, image.samples.data() + std::size_t(y0) * std::size_t(image.width) * 3);
  });
  return encoder.finish();
}

TEST(PngStream, RowsInAnyOrderGiveTheWholeImageBytes) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
  for (int bits : {8, 16}) {
    // 301 pixels: 904 (8-bit) or 1807 (16-bit) bytes a scanline, so 145 or 72 rows a band
    // and bands that end inside chunks.
    Image image = noisy_image(301, 700, bits, 7u + unsigned(bits));
    image.file_gamma = bits == 16 ? 2.2 : 0.0;
    const Bytes expected = whole_image_png(image);
    EXPECT_EQ(detail::encode_png(image), expected) << bits << " bits";
    for (unsigned seed = 1; seed <= 4; ++seed) EXPECT_EQ(streamed_png(image, seed), expected) << bits << " bits";
  }
}

TEST(PngStream, TheFileReadsBackSampleForSample) {
  const Image image = noisy_image(97, 61, 16, 3);
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("solidray-png-stream-" + std::to_string(::getpid()) + ".png");
  PngStreamEncoder encoder(image.width, image.height, image.bits, 0.0);
  for (int y = image.height; y-- > 0;) encoder.add_rows(y, y + 1, image.samples.data() + std::size_t(y) * 97 * 3);
  encoder.write(path);
  const Image back = read_png(path);
  std::filesystem::remove(path);
  EXPECT_EQ(back.bits, 16);
  EXPECT_EQ(back.samples, image.samples);
}

TEST(PngStream, MissingOrRepeatedRowsAndBadSamplesAreRefused) {
  const Image image = noisy_image(20, 10, 8, 5);
  {
    PngStreamEncoder encoder(20, 10, 8, 0.0);
    encoder.add_rows(0, 9, image.samples.data());
    EXPECT_THROW(encoder.finish(), std::logic_error);
  }
  {
    PngStreamEncoder encoder(20, 10, 8, 0.0);
    encoder.add_rows(0, 10, image.samples.data());
    EXPECT_THROW(encoder.add_rows(3, 4, image.samples.data()), std::logic_error);
  }
  {
    PngStreamEncoder encoder(20, 10, 8, 0.0);
    std::vector<std::uint16_t> row(60, 0);
    row[17] = 256;
    EXPECT_THROW(encoder.add_rows(0, 1, row.data()), std::invalid_argument);
    EXPECT_THROW(encoder.add_rows(9, 11, image.samples.data()), std::invalid_argument);
  }
  EXPECT_THROW(PngStreamEncoder(0, 10, 8, 0.0), std::invalid_argument);
  EXPECT_THROW(PngStreamEncoder(10, 10, 12, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace solidray
