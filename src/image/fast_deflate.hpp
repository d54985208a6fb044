#pragma once
// A fast raw deflate (RFC 1951) encoder for PNG scanlines.
//
// PNG rows filtered with SUB repeat mostly at a few distances: the previous pixel (flat or
// evenly shaded areas), 1 (runs of zeros) and one scanline (the row above). The encoder
// looks for matches only there — no hash table, no window search — greedily taking the
// longest match of 3…258 bytes at any of those distances, else a literal. Each ~16 K
// symbols become one block with dynamic Huffman codes (or a stored block when that is
// smaller, as for noise). The bytes depend only on the input and the layout.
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
// scanline (the filter byte included). Any values ≥ 1 are correct; these only pick the
// distances tried (a scanline longer than deflate's 32 KiB window is not tried).
struct ScanlineLayout {
  std::size_t pixel_bytes = 3;
  std::size_t line_bytes = 0;
};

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
