#include "image/zlib_bands.hpp"

#include <tbb/parallel_for.h>
#include <zlib.h>

#include <algorithm>
#include <stdexcept>

namespace solidray::detail {
// Raw deflate of one band; the last band finishes the stream (BFINAL), the others end with
// Z_SYNC_FLUSH so that the next band's blocks start on a byte boundary.
namespace {

// One deflate state and one output buffer per thread, kept from band to band: a fresh
// deflateInit2 allocates ~260 KB of state and a fresh output vector zero-fills a bound of
// the input's size, and on the VMs measured every newly touched 4 KB page costs ~8 us.
// deflateReset gives exactly the stream a fresh state would (zlib documents it as
// deflateEnd followed by deflateInit without the reallocation).
struct ThreadDeflater {
  z_stream z{};
  int level = -1;  // the level `z` was made for; -1: none yet
  std::vector<std::uint8_t> out;

  ThreadDeflater() = default;
  ThreadDeflater(const ThreadDeflater&) = delete;
  ThreadDeflater& operator=(const ThreadDeflater&) = delete;
  ~ThreadDeflater() {
    if (level >= 0) deflateEnd(&z);
  }

  // A state for `level`, reset to the start of a stream; null if zlib is out of memory.
  z_stream* start(int wanted) {
    if (level == wanted) {
      if (deflateReset(&z) == Z_OK) return &z;
    }
    if (level >= 0) deflateEnd(&z);
    level = -1;
    z = z_stream{};
    // windowBits −15: raw deflate (no zlib header or trailer), a 32 KiB window.
    if (deflateInit2(&z, wanted, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK) return nullptr;
    level = wanted;
    return &z;
  }
};

}  // namespace

// Raw deflate of one band; the last band finishes the stream (BFINAL), the others end with
// Z_SYNC_FLUSH so that the next band's blocks start on a byte boundary.
void compress_zlib_band(const std::uint8_t* in, std::size_t size, int level, bool last, ZlibBand& band) {
  thread_local ThreadDeflater deflater;
  z_stream* z = deflater.start(level);
  if (!z) {
    band.failed = true;
    return;
  }
  // deflateBound covers Z_FINISH; a sync flush adds at most an empty stored block (5 bytes)
  // and a few bits of padding. The buffer only grows, so its pages are touched once.
  std::vector<std::uint8_t>& out = deflater.out;
  const std::size_t bound = deflateBound(z, uLong(size)) + 16;
  if (out.size() < bound) out.resize(bound);
  z->next_in = const_cast<Bytef*>(in);
  z->avail_in = uInt(size);
  z->next_out = out.data();
  z->avail_out = uInt(out.size());
  const int flush = last ? Z_FINISH : Z_SYNC_FLUSH;
  int status = deflate(z, flush);
  // With the buffer above one call does it all; the loop only guards against a zlib that
  // needs another call to drain its pending output.
  while (status == Z_OK && (last || z->avail_in > 0 || z->avail_out == 0)) {
    if (z->avail_out == 0) {
      const std::size_t used = out.size();
      out.resize(used * 2);
      z->next_out = out.data() + used;
      z->avail_out = uInt(out.size() - used);
    }
    status = deflate(z, flush);
  }
  band.failed = last ? status != Z_STREAM_END : status != Z_OK && status != Z_BUF_ERROR;
  // The band keeps exactly its compressed bytes.
  band.compressed.assign(out.data(), out.data() + (out.size() - z->avail_out));
  band.adler = std::uint32_t(adler32(1, in, uInt(size)));
  band.size = size;
}

void compress_scanline_band(const std::uint8_t* in, std::size_t size, const ScanlineLayout& layout, bool last,
                            ZlibBand& band) {
  thread_local ScanlineDeflater deflater;
  deflater.deflate(in, size, layout, last, band.compressed);
  band.adler = std::uint32_t(adler32(1, in, uInt(size)));
  band.size = size;
  band.failed = false;
}

std::vector<std::uint8_t> compress_zlib_in_bands(const std::uint8_t* data, std::size_t size, std::size_t band_bytes,
                                                 int level) {
  band_bytes = std::max<std::size_t>(band_bytes, 1);
  // Bands are kept well below 4 GiB so zlib's 32-bit counters hold them.
  band_bytes = std::min<std::size_t>(band_bytes, std::size_t(1) << 30);
  const std::size_t count = std::max<std::size_t>(1, (size + band_bytes - 1) / band_bytes);
  std::vector<ZlibBand> bands(count);
  tbb::parallel_for(std::size_t(0), count, [&](std::size_t i) {
    const std::size_t first = i * band_bytes, n = std::min(band_bytes, size - std::min(size, first));
    compress_zlib_band(data + first, n, level, i + 1 == count, bands[i]);
  });
  return join_zlib_bands(bands, level);
}

std::vector<std::uint8_t> join_zlib_bands(const std::vector<ZlibBand>& bands, int level) {

  // The zlib header: CM = 8 (deflate), CINFO = 7 (32 KiB window), FLEVEL as zlib writes it
  // for this level (informative only), and FCHECK making the 16-bit header a multiple of 31.
  const unsigned flevel = level < 2 ? 0 : level < 6 ? 1 : level == 6 ? 2 : 3;
  unsigned header = 0x78u << 8 | flevel << 6;
  header += 31 - header % 31;
  std::size_t total = 2 + 4;
  for (const ZlibBand& b : bands) {
    if (b.failed) throw std::runtime_error("zlib compression failed (out of memory)");
    total += b.compressed.size();
  }
  std::vector<std::uint8_t> out;
  out.reserve(total);
  out.push_back(std::uint8_t(header >> 8));
  out.push_back(std::uint8_t(header & 0xff));
  uLong adler = 1;
  for (const ZlibBand& b : bands) {
    out.insert(out.end(), b.compressed.begin(), b.compressed.end());
    adler = adler32_combine(adler, b.adler, z_off_t(b.size));
  }
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(std::uint8_t((adler >> shift) & 0xff));
  return out;
}

}  // namespace solidray::detail
