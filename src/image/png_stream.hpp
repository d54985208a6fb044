#pragma once
// A PNG encoded while its rows arrive, so that a render's file is mostly compressed by the
// time its last tile is done.
//
// The rows are cut into bands of ~128 KiB of scanlines (a whole number of rows; the count
// depends only on the width and bit depth). Each add_rows SUB-filters its rows at once; the
// call that brings in a band's last row deflates that band on its own dictionary
// (zlib_bands.hpp); finish() joins the bands into one zlib stream and adds the chunks. The bytes depend only
// on the samples, never on the order the rows came in, how they were split between calls,
// or the threads: encode_png (image_codecs.hpp) uses this same encoder for a whole Image.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <vector>

#include "image/zlib_bands.hpp"

namespace solidray {

class PngStreamEncoder {
 public:
  // An 8- or 16-bit RGB image of width × height (both > 0); file_gamma as Image::file_gamma.
  // Throws std::invalid_argument for a bad size or depth.
  PngStreamEncoder(int width, int height, int bits, double file_gamma);
  ~PngStreamEncoder();
  PngStreamEncoder(const PngStreamEncoder&) = delete;
  PngStreamEncoder& operator=(const PngStreamEncoder&) = delete;

  // Rows [y0, y1): (y1 − y0)·width·3 samples, interleaved RGB, each ≤ 2^bits − 1 (checked).
  // Every row must be given exactly once (a band that gets more rows than it has throws
  // std::logic_error; the encoder is then unusable). Calls for disjoint rows may run at the
  // same time on different threads. The call that completes a band compresses it.
  void add_rows(int y0, int y1, const std::uint16_t* samples);

  // Rows per band (the last band may be shorter).
  int band_rows() const { return band_rows_; }

  // Once every row has been given (std::logic_error otherwise; runs on the calling thread
  // after all add_rows calls have returned): the complete file's bytes.
  std::vector<std::uint8_t> finish();

  // finish(), then the bytes written atomically to `path` (as write_image does).
  void write(const std::filesystem::path& path);

 private:
  // The band's buffer for its filtered scanlines: taken from the pool by the first call
  // that brings rows of it, given back once the band is compressed.
  std::uint8_t* band_buffer(int band);
  void compress_band(int band);

  int width_, height_, bits_;
  double file_gamma_;
  std::size_t line_bytes_;
  int band_rows_, band_count_;
  // Filtered scanlines live only per band, in band_rows × line_bytes buffers that are reused
  // once their band is deflated: bands finish about in the order rows arrive, so a few
  // buffers serve the whole image. (One zeroed buffer for all rows, 1.4 MB at 800×600, cost
  // ~3 ms of page faults before the render could start.)
  std::mutex pool_mutex_;
  std::vector<std::uint8_t*> band_buffers_;  // per band: its buffer while it fills, else null
  std::vector<std::uint8_t*> free_buffers_;
  std::vector<std::unique_ptr<std::uint8_t[]>> owned_buffers_;
  std::unique_ptr<std::atomic<int>[]> rows_missing_;  // per band
  std::vector<detail::ZlibBand> bands_;
};

}  // namespace solidray
