#include "image/png_stream.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "image/image_codecs.hpp"

namespace solidray {

namespace {
// Rendering an 800×600 frame takes a fraction of a second, so the encoder must not take
// longer: one cheap row filter (SUB) and the scanline deflater (fast_deflate.hpp, a few
// fixed match distances) instead of zlib's deflate; docs/performance.md has the sizes.
// kHeaderLevel only fills the zlib header's informative FLEVEL field ("fastest").
constexpr int kHeaderLevel = 1;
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
  band_buffers_.assign(std::size_t(band_count_), nullptr);
  rows_missing_ = std::make_unique<std::atomic<int>[]>(std::size_t(band_count_));
  for (int b = 0; b < band_count_; ++b) rows_missing_[b].store(std::min(band_rows_, height - b * band_rows_));
  bands_.resize(std::size_t(band_count_));
}

PngStreamEncoder::~PngStreamEncoder() = default;

std::uint8_t* PngStreamEncoder::band_buffer(int band) {
  std::lock_guard lock(pool_mutex_);
  std::uint8_t*& buffer = band_buffers_[std::size_t(band)];
  if (!buffer) {
    if (free_buffers_.empty()) {
      // Not zeroed: add_rows writes every byte of the band before it is compressed.
      owned_buffers_.push_back(std::make_unique_for_overwrite<std::uint8_t[]>(std::size_t(band_rows_) * line_bytes_));
      free_buffers_.push_back(owned_buffers_.back().get());
    }
    buffer = free_buffers_.back();
    free_buffers_.pop_back();
  }
  return buffer;
}

void PngStreamEncoder::add_rows(int y0, int y1, const std::uint16_t* samples) {
  if (y0 < 0 || y1 > height_ || y0 > y1)
    throw std::invalid_argument("rows " + std::to_string(y0) + "…" + std::to_string(y1) + " outside the image");
  const std::size_t row_samples = std::size_t(width_) * 3;
  const std::size_t count = std::size_t(y1 - y0) * row_samples;
  const std::uint16_t limit = bits_ == 16 ? 65535 : 255;
  if (std::any_of(samples, samples + count, [limit](std::uint16_t s) { return s > limit; }))
    throw std::invalid_argument("image sample exceeds " + std::to_string(limit) + " for " + std::to_string(bits_) +
                                "-bit output");
  // Each band's rows are filtered into its buffer; each band's count of missing rows: the
  // call that brings it to zero has, through the acquire-release decrement, seen every
  // other call's filtered rows of that band.
  for (int b = y0 / band_rows_; b < band_count_ && b * band_rows_ < y1; ++b) {
    const int first = std::max(y0, b * band_rows_), end = std::min(y1, (b + 1) * band_rows_);
    const int n = end - first;
    if (rows_missing_[b].load(std::memory_order_relaxed) < n) throw std::logic_error("PNG rows given twice");
    detail::filter_png_rows(samples + std::size_t(first - y0) * row_samples, width_, bits_, std::size_t(n),
                            band_buffer(b) + std::size_t(first - b * band_rows_) * line_bytes_);
    const int before = rows_missing_[b].fetch_sub(n, std::memory_order_acq_rel);
    if (before < n) throw std::logic_error("PNG rows given twice");
    if (before == n) compress_band(b);
  }
}

void PngStreamEncoder::compress_band(int band) {
  const int rows = std::min(band_rows_, height_ - band * band_rows_);
  std::uint8_t* buffer = band_buffers_[std::size_t(band)];  // set before any of its rows came
  const detail::ScanlineLayout layout = detail::png_rgb_layout(std::size_t(width_), bits_);
  detail::compress_scanline_band(buffer, std::size_t(rows) * line_bytes_, layout, band + 1 == band_count_,
                                 bands_[std::size_t(band)]);
  std::lock_guard lock(pool_mutex_);
  band_buffers_[std::size_t(band)] = nullptr;
  free_buffers_.push_back(buffer);
}

std::vector<std::uint8_t> PngStreamEncoder::finish() {
  for (int b = 0; b < band_count_; ++b)
    if (rows_missing_[b].load(std::memory_order_acquire) != 0) throw std::logic_error("PNG rows missing at finish");
  owned_buffers_.clear();  // freed before the file is assembled: peak memory
  const std::vector<std::uint8_t> idat = detail::join_zlib_bands(bands_, kHeaderLevel);
  std::vector<detail::ZlibBand>().swap(bands_);
  return detail::assemble_png(detail::PngHeader{width_, height_, bits_, file_gamma_}, idat);
}

void PngStreamEncoder::write(const std::filesystem::path& path) { detail::write_file_atomically(finish(), path); }

}  // namespace solidray
