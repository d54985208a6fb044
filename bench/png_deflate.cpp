// solidray-png-deflate: the PNG encoder's compression step on real frames.
//
//   solidray-png-deflate [--runs N] FRAME.png...
//
// Each PNG is read, SUB-filtered and cut into bands exactly as PngStreamEncoder does
// (~128 KiB of whole scanlines), then the bands are compressed on this thread by zlib at
// levels 1 and 2 (the encoder's former step) and by the scanline deflater (its step now).
// Prints per frame and method the compressed size (the bands joined) and the best time of
// N runs (default 20). The scanline deflater's stream is checked to inflate to the input.

#include <fmt/format.h>
#include <zlib.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "image/image.hpp"
#include "image/image_codecs.hpp"
#include "image/zlib_bands.hpp"

namespace {

using namespace solidray;
using Bytes = std::vector<std::uint8_t>;

double best_ms(int runs, const std::function<void()>& work) {
  double best = 1e30;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    work();
    best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 20;
  std::vector<std::string> files;
  for (int a = 1; a < argc; ++a) {
    if (std::string(argv[a]) == "--runs" && a + 1 < argc) runs = std::max(1, std::atoi(argv[++a]));
    else files.emplace_back(argv[a]);
  }
  for (const std::string& file : files) {
    const Image image = read_png(file);
    const std::size_t pixel = image.bits == 16 ? 6 : 3, line = std::size_t(image.width) * pixel + 1;
    Bytes filtered(line * std::size_t(image.height));
    detail::filter_png_rows(image.samples.data(), image.width, image.bits, std::size_t(image.height), filtered.data());
    const std::size_t band_bytes = std::clamp<std::size_t>((std::size_t(128) << 10) / line, 1, image.height) * line;
    std::vector<detail::ZlibBand> bands((filtered.size() + band_bytes - 1) / band_bytes);
    auto each_band = [&](auto&& compress) {
      for (std::size_t b = 0; b < bands.size(); ++b) {
        const std::size_t first = b * band_bytes;
        compress(filtered.data() + first, std::min(band_bytes, filtered.size() - first), b + 1 == bands.size(),
                 bands[b]);
      }
    };
    auto joined_size = [&] { return detail::join_zlib_bands(bands, 1).size(); };
    fmt::print("{}: {}x{} {}-bit, {} filtered bytes, {} bands\n", file, image.width, image.height, image.bits,
               filtered.size(), bands.size());
    for (int level : {1, 2}) {
      const double ms = best_ms(runs, [&] {
        each_band([&](const std::uint8_t* in, std::size_t n, bool last, detail::ZlibBand& band) {
          detail::compress_zlib_band(in, n, level, last, band);
        });
      });
      fmt::print("  zlib level {}   {:8.3f} ms {:8} bytes\n", level, ms, joined_size());
    }
    const detail::ScanlineLayout layout = detail::png_rgb_layout(std::size_t(image.width), image.bits);
    const double ms = best_ms(runs, [&] {
      each_band([&](const std::uint8_t* in, std::size_t n, bool last, detail::ZlibBand& band) {
        detail::compress_scanline_band(in, n, layout, last, band);
      });
    });
    const Bytes stream = detail::join_zlib_bands(bands, 1);
    Bytes back(filtered.size() + 1);
    uLongf size = uLongf(back.size());
    const bool ok = uncompress(back.data(), &size, stream.data(), uLong(stream.size())) == Z_OK &&
                    size == filtered.size() && std::equal(filtered.begin(), filtered.end(), back.begin());
    fmt::print("  scanline      {:8.3f} ms {:8} bytes{}\n", ms, stream.size(), ok ? "" : "  DOES NOT INFLATE BACK");
    if (!ok) return 1;
  }
  return 0;
}
