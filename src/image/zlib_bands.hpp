#pragma once
// One zlib stream (RFC 1950) compressed in parallel: the input is cut into bands whose
// boundaries depend only on the input size and the band size asked for, each band is
// deflated on its own (raw deflate, a fresh dictionary, ended by a sync flush: an empty
// stored block that realigns to a byte, so the bands' bit streams simply concatenate), the
// last band ends the stream, and the adler32 checksums of the bands are combined into the
// stream's. Any decoder sees one ordinary stream.
//
// The bytes depend only on the input, the band size and the level: never on the number of
// threads or on which thread took which band.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "image/fast_deflate.hpp"

namespace solidray::detail {

// Compresses `size` bytes at `data` in bands of `band_bytes` (the last one shorter; one
// band for empty input) at zlib `level` (0…9), the bands on TBB's threads. Throws
// std::runtime_error if zlib fails (out of memory).
std::vector<std::uint8_t> compress_zlib_in_bands(const std::uint8_t* data, std::size_t size, std::size_t band_bytes,
                                                 int level);

// The two halves of compress_zlib_in_bands, for a caller that compresses each band as soon
// as its input is ready (the PNG encoder that runs beside the render).
struct ZlibBand {
  std::vector<std::uint8_t> compressed;
  std::uint32_t adler = 1;  // adler32 of the band's input (1: of no bytes)
  std::size_t size = 0;     // the band's input size
  bool failed = false;
};

// Raw deflate of one band at `level`; `last` ends the stream (BFINAL), otherwise the band
// ends with a sync flush. Never throws for zlib's failures: it sets `failed`.
void compress_zlib_band(const std::uint8_t* in, std::size_t size, int level, bool last, ZlibBand& band);

// The same band from the scanline deflater (fast_deflate.hpp) instead of zlib's deflate:
// what the PNG encoder uses. The adler32 is still zlib's.
void compress_scanline_band(const std::uint8_t* in, std::size_t size, const ScanlineLayout& layout, bool last,
                            ZlibBand& band);

// The zlib header, the bands in order and the combined adler32: one stream. Throws
// std::runtime_error if any band failed.
// `level` only sets the header's informative FLEVEL field (1: "fastest", as zlib writes it
// for levels 0 and 1).
std::vector<std::uint8_t> join_zlib_bands(const std::vector<ZlibBand>& bands, int level);

}  // namespace solidray::detail
