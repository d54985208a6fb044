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

namespace solidray::detail {

// Compresses `size` bytes at `data` in bands of `band_bytes` (the last one shorter; one
// band for empty input) at zlib `level` (0…9), the bands on TBB's threads. Throws
// std::runtime_error if zlib fails (out of memory).
std::vector<std::uint8_t> compress_zlib_in_bands(const std::uint8_t* data, std::size_t size, std::size_t band_bytes,
                                                 int level);

}  // namespace solidray::detail
