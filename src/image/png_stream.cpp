#include "image/png_stream.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "image/image_codecs.hpp"

namespace solidray {

namespace {
// Rendering an 800×600 frame takes a fraction of a second, so the encoder must not take
// longer: one cheap row filter (SUB) and a fast zlib level cost ~10% in size against
// libpng's defaults (all five filters tried per row, level 6) at a fraction of the time.
constexpr int kLevel = 2;
constexpr std::size_t kBandBytes = std::size_t(128) << 10;
}  // namespace

PngStreamEncoder::PngStreamEncoder(int width, int height, int bits, double file_gamma)
    : width_(width), height_(height), bits_(bits), file_gamma_(file_gamma) {
  if (bits != 8 && bits != 16)
    throw std::invalid_argument("image has " + std::to_string(bits) + " bits per sample (need 8 or 16)");
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("image size " + std::to_string(width) + "x" + std::to_string(height) + " is empty");
  line_bytes_ = std::size_t(width) * 3 * (bits == 16 ? 2 : 1) + 1;
  band_rows_ = int(std::clamp<std::size_t>(kBandBytes / line_bytes_, 1, std::size_t(height)));
  band_count_ = (height + band_rows_ - 1) / band_rows_;
  filtered_size_ = line_bytes_ * std::size_t(height);
  filtered_.resize(filtered_size_);  // zeroed, but in huge pages that is one fault per 2 MB
  rows_missing_ = std::make_unique<std::atomic<int>[]>(std::size_t(band_count_));
  for (int b = 0; b < band_count_; ++b) rows_missing_[b].store(std::min(band_rows_, height - b * band_rows_));
  bands_.resize(std::size_t(band_count_));
}

PngStreamEncoder::~PngStreamEncoder() = default;

void PngStreamEncoder::add_rows(int y0, int y1, const std::uint16_t* samples) {
  if (y0 < 0 || y1 > height_ || y0 > y1)
    throw std::invalid_argument("rows " + std::to_string(y0) + "…" + std::to_string(y1) + " outside the image");
  const std::size_t count = std::size_t(y1 - y0) * std::size_t(width_) * 3;
  const std::uint16_t limit = bits_ == 16 ? 65535 : 255;
  if (std::any_of(samples, samples + count, [limit](std::uint16_t s) { return s > limit; }))
    throw std::invalid_argument("image sample exceeds " + std::to_string(limit) + " for " + std::to_string(bits_) +
                                "-bit output");
  detail::filter_png_rows(samples, width_, bits_, std::size_t(y1 - y0), filtered_.data() + std::size_t(y0) * line_bytes_);
  // Each band's count of missing rows: the call that brings it to zero has, through the
  // acquire-release decrement, seen every other call's filtered rows of that band.
  for (int b = y0 / band_rows_; b < band_count_ && b * band_rows_ < y1; ++b) {
    const int n = std::min(y1, (b + 1) * band_rows_) - std::max(y0, b * band_rows_);
    const int before = rows_missing_[b].fetch_sub(n, std::memory_order_acq_rel);
    if (before < n) throw std::logic_error("PNG rows given twice");
    if (before == n) compress_band(b);
  }
}

void PngStreamEncoder::compress_band(int band) {
  const std::size_t first = std::size_t(band) * std::size_t(band_rows_) * line_bytes_;
  const std::size_t size = std::min(std::size_t(band_rows_) * line_bytes_, filtered_size_ - first);
  detail::compress_zlib_band(filtered_.data() + first, size, kLevel, band + 1 == band_count_, bands_[std::size_t(band)]);
}

std::vector<std::uint8_t> PngStreamEncoder::finish() {
  for (int b = 0; b < band_count_; ++b)
    if (rows_missing_[b].load(std::memory_order_acquire) != 0) throw std::logic_error("PNG rows missing at finish");
  decltype(filtered_)().swap(filtered_);  // freed before the file is assembled: peak memory
  const std::vector<std::uint8_t> idat = detail::join_zlib_bands(bands_, kLevel);
  std::vector<detail::ZlibBand>().swap(bands_);
  return detail::assemble_png(detail::PngHeader{width_, height_, bits_, file_gamma_}, idat);
}

void PngStreamEncoder::write(const std::filesystem::path& path) { detail::write_file_atomically(finish(), path); }

}  // namespace solidray
