#pragma once
// A fast raw deflate (RFC 1951) encoder for PNG scanlines.
//
// PNG rows filtered with SUB repeat mostly at a few distances: the previous pixel (flat or
// evenly shaded areas), 1 (runs of zeros) and one scanline (the row above). The encoder
// tries those at every position, plus one candidate at any distance: the last position
// tried whose first 4 bytes hashed alike (one 16 K-entry table, no chains, updated only
// where a match or literal starts). It greedily takes the longest match of 3…258 bytes
// (5 at least, and 2 longer than the fixed distances' best, from the hash), else a
// literal. Each ~16 K symbols become one block with dynamic Huffman codes (or stored
// blocks when those are smaller, as for noise). The bytes depend only on the input and
// the layout.
//
// A stream can be cut into bands, each deflated on its own as zlib does with Z_SYNC_FLUSH:
// a band that does not end the stream ends with an empty stored block (BFINAL 0, aligned,
// LEN 0, NLEN 0xFFFF), so the next band starts on a byte and the bands simply concatenate;
// the band that ends the stream has BFINAL set on its last block.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace solidray::detail {

// How the input is laid out: bytes per pixel (3 for 8-bit RGB, 6 for 16-bit) and per
// scanline (the filter byte included), and a third distance to try: 1 (runs of equal bytes)
// for 8-bit samples; two pixels back for 16-bit ones, whose noisy low bytes rarely run
// (measured on the bench frames: docs/performance.md). Any values are correct; they only
// pick the distances tried (0, or one past deflate's 32 KiB window, is not tried).
struct ScanlineLayout {
  std::size_t pixel_bytes = 3;
  std::size_t line_bytes = 0;
  std::size_t short_distance = 1;
};

// The layout of PNG RGB scanlines `width` pixels wide of 8- or 16-bit samples.
inline ScanlineLayout png_rgb_layout(std::size_t width, int bits) {
  const std::size_t pixel = bits == 16 ? 6 : 3;
  return {pixel, width * pixel + 1, bits == 16 ? 2 * pixel : 1};
}

// Deflates `size` bytes at `in` (no dictionary), replacing `out`'s contents with the raw
// deflate bytes. `last`: the band ends the stream; otherwise it ends with the sync flush.
// Keeps its working memory from call to call, one object per thread.
class ScanlineDeflater {
 public:
  void deflate(const std::uint8_t* in, std::size_t size, const ScanlineLayout& layout, bool last,
               std::vector<std::uint8_t>& out);

 private:
  std::vector<std::uint32_t> symbols_;  // one block's literals and matches, packed
  std::vector<std::uint8_t> buffer_;    // the compressed bytes, then copied to `out`
  std::vector<std::uint32_t> head_;     // the hash table (fast_deflate.cpp)
};

}  // namespace solidray::detail
