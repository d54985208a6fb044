#include "image/fast_deflate.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>

#include "image/deflate_huffman.hpp"

namespace solidray::detail {

namespace {

constexpr std::size_t kBlockSymbols = std::size_t(1) << 14;  // symbols per Huffman block
constexpr std::size_t kMinMatch = 3, kMaxMatch = 258, kWindow = 32768;
constexpr std::size_t kStoredMax = 65535;  // the most bytes one stored block holds
constexpr std::size_t kMinHashMatch = 5;   // shorter matches found through the hash pay too little

// RFC 1951 §3.2.5: length codes 257…285 and distance codes 0…29, their first values and
// extra bits.
constexpr std::array<std::uint16_t, 29> kLengthBase = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                                       31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
constexpr std::array<std::uint8_t, 29> kLengthExtra = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                                       2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
constexpr std::array<std::uint16_t, 30> kDistanceBase = {1,   2,   3,   4,   5,   7,    9,    13,   17,   25,
                                                         33,  49,  65,  97,  129, 193,  257,  385,  513,  769,
                                                         1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
constexpr std::array<std::uint8_t, 30> kDistanceExtra = {0, 0, 0, 0, 1, 1, 2, 2,  3,  3,  4,  4,  5,  5,  6,
                                                         6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
// The order the code-length code's lengths are sent in (§3.2.7).
constexpr std::array<std::uint8_t, 19> kCodeLengthOrder = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};

// A block's symbols are 32-bit words: bits 0–8 the literal/length symbol (0…285), 9–13 the
// length's extra bits, 14–18 the distance code, 19–31 the distance's extra bits. A literal
// has distance code 30, which is no code: its code and extra bits are 0 bits long, so that
// literals and matches are written by the same branch-free steps.
constexpr std::uint32_t kSymbolMask = 0x1ff;
constexpr std::uint32_t kNoDistance = 30;
constexpr std::uint32_t kLiteral = kNoDistance << 14;

// Per match length 3…258: its symbol and extra bits, packed as above.
constexpr auto kLengthPack = [] {
  std::array<std::uint32_t, kMaxMatch + 1> pack{};
  for (std::size_t len = kMinMatch; len <= kMaxMatch; ++len) {
    std::size_t c = 28;
    while (kLengthBase[c] > len) --c;
    pack[len] = std::uint32_t(257 + c) | std::uint32_t(len - kLengthBase[c]) << 9;
  }
  return pack;
}();

// Distance codes by table, as zlib's encoder does: distance − 1 below 256 indexes the first
// half, otherwise its top bits (distance − 1) >> 7 the second (codes 16 and up change only
// at multiples of 128 there).
constexpr auto kDistanceCodes = [] {
  std::array<std::uint8_t, 512> codes{};
  for (std::uint32_t c = 0; c < 30; ++c) {
    const std::uint32_t first = kDistanceBase[c] - 1, end = c + 1 < 30 ? kDistanceBase[c + 1] - 1u : 32768u;
    for (std::uint32_t x = first; x < end; ++x) {
      if (x < 256) codes[x] = std::uint8_t(c);
      else codes[256 + (x >> 7)] = std::uint8_t(c);
    }
  }
  return codes;
}();

// A distance (1…32768, required: the table has no other entries) packed as above.
std::uint32_t distance_pack(std::size_t distance) {
  const std::size_t x = distance - 1;
  const std::uint32_t c = x < 256 ? kDistanceCodes[x] : kDistanceCodes[256 + (x >> 7)];
  return c << 14 | std::uint32_t(distance - kDistanceBase[c]) << 19;
}

std::uint32_t load32(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  if constexpr (std::endian::native == std::endian::big) v = __builtin_bswap32(v);
  return v;
}

// The hash table's index for 4 bytes (Knuth's multiplicative hash, top bits).
constexpr int kHashBits = 14;
constexpr std::size_t kHashSize = std::size_t(1) << kHashBits;
std::uint32_t hash4(std::uint32_t v) { return (v * 2654435761u) >> (32 - kHashBits); }

// 8 bytes, the first in the lowest bits on any machine (so countr_zero of a difference
// counts equal leading bytes).
std::uint64_t load64(const std::uint8_t* p) {
  std::uint64_t v;
  std::memcpy(&v, p, 8);
  if constexpr (std::endian::native == std::endian::big) v = __builtin_bswap64(v);
  return v;
}

// How many of the 8 bytes at `p` (loaded as `here`) equal those at `q`: 0…8.
std::size_t equal_bytes8(std::uint64_t here, const std::uint8_t* q) {
  return std::size_t(std::countr_zero(here ^ load64(q))) / 8;
}

// How many of the first `limit` bytes at `a` and `b` are equal.
std::size_t common_prefix(const std::uint8_t* a, const std::uint8_t* b, std::size_t limit) {
  std::size_t n = 0;
  for (; n + 8 <= limit; n += 8) {
    const std::uint64_t diff = load64(a + n) ^ load64(b + n);
    if (diff != 0) return n + std::size_t(std::countr_zero(diff)) / 8;
  }
  while (n < limit && a[n] == b[n]) ++n;
  return n;
}

// Bits out least significant first (§3.1.1), through a 64-bit buffer. `put` needs the
// buffer's bits plus the new ones to fit in 64; `drain` after each symbol (≤ 48 bits) keeps
// fewer than 8 pending. Drain stores 8 bytes at once, so the output has 8 bytes of slack.
struct BitWriter {
  std::uint8_t* out;
  std::uint64_t bits = 0;
  unsigned count = 0;

  void put(std::uint64_t value, unsigned n) {
    bits |= value << count;
    count += n;
  }
  void drain() {
    std::uint64_t v = bits;
    if constexpr (std::endian::native == std::endian::big) v = __builtin_bswap64(v);
    std::memcpy(out, &v, 8);
    out += count / 8;
    bits >>= count & ~7u;  // < 64: count stays below 64
    count &= 7;
  }
  // Zero bits up to the next byte boundary, everything drained.
  void align() {
    count = (count + 7) & ~7u;
    drain();
  }
};

// Code lengths of the literal/length and distance alphabets, as the run-length coded
// sequence of §3.2.7: symbols 0–15 (a length), 16 (repeat the previous 3–6 times, 2 extra
// bits), 17 (3–10 zeros, 3 bits), 18 (11–138 zeros, 7 bits).
struct CodeLengthRuns {
  std::array<std::uint8_t, 286 + 30> symbol;
  std::array<std::uint8_t, 286 + 30> extra;
  std::size_t size = 0;

  void add(std::uint8_t s, std::uint8_t e = 0) {
    symbol[size] = s;
    extra[size++] = e;
  }
  explicit CodeLengthRuns(const std::uint8_t* lengths, std::size_t count) {
    for (std::size_t i = 0; i < count;) {
      const std::uint8_t v = lengths[i];
      std::size_t run = 1;
      while (i + run < count && lengths[i + run] == v) ++run;
      i += run;
      if (v == 0) {
        for (; run >= 11; run -= std::min<std::size_t>(run, 138)) add(18, std::uint8_t(std::min<std::size_t>(run, 138) - 11));
        if (run >= 3) {
          add(17, std::uint8_t(run - 3));
          run = 0;
        }
      } else {
        add(v);
        --run;
        for (; run >= 3; run -= std::min<std::size_t>(run, 6)) add(16, std::uint8_t(std::min<std::size_t>(run, 6) - 3));
      }
      for (; run > 0; --run) add(v);
    }
  }
};

constexpr std::array<unsigned, 19> kCodeLengthExtraBits = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 3, 7};

// One block's statistics and its encoding, dynamic Huffman or stored.
struct Block {
  std::array<std::uint32_t, 286> lit_freq{};
  std::array<std::uint32_t, 31> dist_freq{};  // [kNoDistance]: the literals, not a code

  // Writes the block of `symbols` covering input [begin, end), BFINAL = `final`.
  void write(BitWriter& w, const std::uint32_t* symbols, std::size_t n, const std::uint8_t* begin,
             const std::uint8_t* end, bool final) {
    lit_freq[256] = 1;  // end of block
    // Every code gets two symbols at least (dummies of frequency 1 where needed), so all
    // codes are complete: the simplest form for any inflater. Symbol 256 is always used.
    auto used = [](const std::uint32_t* freq, std::size_t count) {
      return std::count_if(freq, freq + count, [](std::uint32_t f) { return f != 0; });
    };
    if (used(lit_freq.data(), 286) < 2) lit_freq[0] = 1;
    for (std::size_t d = 0; used(dist_freq.data(), 30) < 2; ++d)
      if (dist_freq[d] == 0) dist_freq[d] = 1;

    std::array<std::uint8_t, 286 + 30> lengths{};
    huffman_lengths(lit_freq.data(), 286, 15, lengths.data());
    huffman_lengths(dist_freq.data(), 30, 15, lengths.data() + 286);
    std::size_t hlit = 286, hdist = 30;
    while (hlit > 257 && lengths[hlit - 1] == 0) --hlit;
    while (hdist > 1 && lengths[286 + hdist - 1] == 0) --hdist;
    std::array<std::uint8_t, 286 + 30> sent;  // HLIT literal/length lengths, then HDIST distance ones
    std::copy_n(lengths.begin(), hlit, sent.begin());
    std::copy_n(lengths.begin() + 286, hdist, sent.begin() + hlit);
    const CodeLengthRuns runs(sent.data(), hlit + hdist);

    std::array<std::uint32_t, 19> cl_freq{};
    for (std::size_t i = 0; i < runs.size; ++i) ++cl_freq[runs.symbol[i]];
    std::array<std::uint8_t, 19> cl_len{};
    huffman_lengths(cl_freq.data(), 19, 7, cl_len.data());
    std::size_t hclen = 19;
    while (hclen > 4 && cl_len[kCodeLengthOrder[hclen - 1]] == 0) --hclen;

    // The block's size both ways, in bits; the stored estimate is rounded up.
    std::uint64_t dynamic_bits = 3 + 14 + 3 * hclen;
    for (std::size_t i = 0; i < runs.size; ++i) dynamic_bits += cl_len[runs.symbol[i]] + kCodeLengthExtraBits[runs.symbol[i]];
    for (std::size_t s = 0; s < 286; ++s)
      dynamic_bits += std::uint64_t(lit_freq[s]) * (lengths[s] + (s > 256 ? kLengthExtra[s - 257] : 0));
    for (std::size_t d = 0; d < 30; ++d) dynamic_bits += std::uint64_t(dist_freq[d]) * (lengths[286 + d] + kDistanceExtra[d]);
    const std::size_t bytes = std::size_t(end - begin);
    const std::size_t chunks = std::max<std::size_t>(1, (bytes + kStoredMax - 1) / kStoredMax);
    const std::uint64_t stored_bits = 8 * (std::uint64_t(bytes) + 5 * chunks) + 8;
    if (stored_bits <= dynamic_bits) {
      write_stored(w, begin, bytes, final);
      return;
    }

    std::array<std::uint16_t, 286 + 30> codes;
    canonical_codes(lengths.data(), 286, codes.data());
    canonical_codes(lengths.data() + 286, 30, codes.data() + 286);
    std::array<std::uint16_t, 19> cl_codes;
    canonical_codes(cl_len.data(), 19, cl_codes.data());

    w.put(final ? 1 : 0, 1);
    w.put(2, 2);  // BTYPE 10: dynamic Huffman codes
    w.put(hlit - 257, 5);
    w.put(hdist - 1, 5);
    w.put(hclen - 4, 4);
    w.drain();
    for (std::size_t i = 0; i < hclen; ++i) {
      w.put(cl_len[kCodeLengthOrder[i]], 3);
      w.drain();
    }
    for (std::size_t i = 0; i < runs.size; ++i) {
      const std::uint8_t s = runs.symbol[i];
      w.put(cl_codes[s], cl_len[s]);
      w.put(runs.extra[i], kCodeLengthExtraBits[s]);
      w.drain();
    }

    // Per literal/length symbol its code, length and extra bits' count; per distance code
    // (and kNoDistance, 0 bits) the same. Each symbol is then two writes of code and extra
    // bits together, whether it is a literal or a match.
    std::array<std::uint8_t, 286> lit_extra{};
    for (std::size_t s = 257; s < 286; ++s) lit_extra[s] = kLengthExtra[s - 257];
    std::array<std::uint16_t, 31> dist_codes{};
    std::array<std::uint8_t, 31> dist_lengths{}, dist_extra{};
    std::copy_n(codes.begin() + 286, 30, dist_codes.begin());
    std::copy_n(lengths.begin() + 286, 30, dist_lengths.begin());
    std::copy_n(kDistanceExtra.begin(), 30, dist_extra.begin());
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t sym = symbols[i];
      const std::uint32_t lit = sym & kSymbolMask, dcode = (sym >> 14) & 31;
      w.put(codes[lit] | ((sym >> 9) & 31) << lengths[lit], lengths[lit] + lit_extra[lit]);
      w.put(dist_codes[dcode] | std::uint64_t(sym >> 19) << dist_lengths[dcode], dist_lengths[dcode] + dist_extra[dcode]);
      w.drain();
    }
    w.put(codes[256], lengths[256]);
    w.drain();
  }

  // Stored blocks (BTYPE 00) of at most 65535 bytes each; only the last may be final.
  static void write_stored(BitWriter& w, const std::uint8_t* data, std::size_t bytes, bool final) {
    do {
      const std::size_t n = std::min(bytes, kStoredMax);
      bytes -= n;
      w.put(final && bytes == 0 ? 1 : 0, 1);
      w.put(0, 2);
      w.align();
      w.put(n, 16);
      w.put(~n & 0xffff, 16);
      w.drain();
      std::memcpy(w.out, data, n);
      w.out += n;
      data += n;
    } while (bytes > 0);
  }
};

}  // namespace

void ScanlineDeflater::deflate(const std::uint8_t* in, std::size_t size, const ScanlineLayout& layout, bool last,
                               std::vector<std::uint8_t>& out) {
  // Each block is no bigger than its bytes stored plus 5 bytes per 65535 and 1 of
  // alignment; the blocks number at most size / kBlockSymbols + 1 (a symbol covers at least
  // a byte); then the ending (≤ 6 bytes) and the bit writer's 8 bytes of slack.
  const std::size_t bound = size + 6 * (size / kStoredMax + size / kBlockSymbols + 3) + 16;
  if (buffer_.size() < bound) buffer_.resize(bound);
  if (symbols_.size() < kBlockSymbols) symbols_.resize(kBlockSymbols);
  BitWriter w{buffer_.data()};

  // The three distances tried, ascending; one not to try (a repeat, or past the window)
  // is never reached: kNever > any position.
  constexpr std::size_t kNever = ~std::size_t(0);
  std::array<std::size_t, 3> distances = {layout.short_distance, layout.pixel_bytes, layout.line_bytes};
  std::sort(distances.begin(), distances.end());
  const std::array<std::size_t, 3> sorted = distances;
  for (std::size_t k = 0; k < 3; ++k)
    if (sorted[k] == 0 || sorted[k] > kWindow || (k > 0 && sorted[k] == sorted[k - 1]))
      distances[k] = kNever;
  std::sort(distances.begin(), distances.end());
  std::array<std::uint32_t, 3> packs{};
  for (std::size_t k = 0; k < 3; ++k) packs[k] = distances[k] == kNever ? 0 : distance_pack(distances[k]);

  // The fast steps try every distance without tests: a distance not tried stands in as
  // a repeat of the shortest one (which wins ties, coming first), or of 1 when none is
  // tried; they start past the longest.
  const std::size_t stand_in = distances[0] == kNever ? 1 : distances[0];
  std::array<std::size_t, 3> fast_distances{};
  std::array<std::uint32_t, 3> fast_packs{};
  std::size_t fast_from = 1;
  for (std::size_t k = 0; k < 3; ++k) {
    fast_distances[k] = distances[k] == kNever ? stand_in : distances[k];
    fast_packs[k] = distance_pack(fast_distances[k]);
    fast_from = std::max(fast_from, fast_distances[k]);
  }

  // The hash table: per hash of 4 bytes, the last position tried that had them. Entries
  // start at 0, a real position: a candidate is only ever a position whose bytes are
  // compared, so a stale one costs a comparison, never a wrong match.
  if (head_.size() != kHashSize) head_.resize(kHashSize);
  std::fill(head_.begin(), head_.end(), 0u);
  std::uint32_t* head = head_.data();

  Block block;
  std::uint32_t* symbols = symbols_.data();
  std::size_t n = 0, i = 0, block_begin = 0;
  while (i < size) {
    if (n == kBlockSymbols) {
      block.write(w, symbols, n, in + block_begin, in + i, false);
      block = Block{};
      n = 0;
      block_begin = i;
    }
    const std::uint8_t* p = in + i;
    const std::size_t limit = std::min(size - i, kMaxMatch);
    // Greedy: the longest match at a fixed distance, the shortest distance on ties; unless
    // the last position tried with the same first 4 bytes gives a match of kMinHashMatch
    // and longer by 2 at least (its distance's code costs more): repeated structure at any
    // distance. The hash table is updated only at the positions tried.
    std::size_t best = 0;
    std::uint32_t best_pack = 0;
    if (i >= fast_from && limit >= 8) {
      // Most positions: up to 8 equal bytes at each candidate, with no data-dependent
      // branch but the rare one for longer matches, so noise does not mispredict.
      const std::uint64_t here = load64(p);
      std::uint32_t& slot = head[hash4(std::uint32_t(here))];
      const std::size_t seen = slot, hash_distance = i - seen;
      slot = std::uint32_t(i);
      std::size_t l0 = equal_bytes8(here, p - fast_distances[0]), l1 = equal_bytes8(here, p - fast_distances[1]),
                  l2 = equal_bytes8(here, p - fast_distances[2]), lh = equal_bytes8(here, in + seen);
      lh &= -std::size_t(hash_distance - 1 < kWindow);  // 0 unless 1 ≤ distance ≤ 32768
      if (((l0 | l1 | l2 | lh) & 8) != 0) {  // 8 (the only value with bit 3) at one of them at least
        auto extend = [&](std::size_t len, const std::uint8_t* q) {
          return len < 8 ? len : 8 + common_prefix(p + 8, q + 8, limit - 8);
        };
        l0 = extend(l0, p - fast_distances[0]);
        l1 = extend(l1, p - fast_distances[1]);
        l2 = extend(l2, p - fast_distances[2]);
        lh = extend(lh, in + seen);
      }
      // The longest as the largest of length·4 + (3 − k): ties go to the lower k.
      const std::size_t key = std::max({l0 << 2 | 3, l1 << 2 | 2, l2 << 2 | 1});
      best = key >> 2;
      best_pack = fast_packs[3 - (key & 3)];
      const bool hash_wins = (lh >= kMinHashMatch) & (lh > best + 1);
      // Packed whether it wins or not (a select, not a branch), so the distance is kept in
      // the table's range: one out of the window (lh is then 0) packs as 1, never used.
      const std::uint32_t hash_pack = distance_pack(hash_distance - 1 < kWindow ? hash_distance : 1);
      best = hash_wins ? lh : best;
      best_pack = hash_wins ? hash_pack : best_pack;
    } else if (limit >= kMinMatch) {
      // The first row or so, where not all distances are in reach, and the last bytes.
      for (std::size_t k = 0; k < 3; ++k) {
        if (distances[k] > i) continue;
        const std::size_t len = common_prefix(p, p - distances[k], limit);
        if (len > best) best = len, best_pack = packs[k];
      }
      if (limit >= 4) {
        std::uint32_t& slot = head[hash4(load32(p))];
        const std::size_t seen = slot, hash_distance = i - seen;
        slot = std::uint32_t(i);
        if (hash_distance - 1 < kWindow) {
          const std::size_t len = common_prefix(p, in + seen, limit);
          if (len >= kMinHashMatch && len > best + 1) best = len, best_pack = distance_pack(hash_distance);
        }
      }
    }
    const bool match = best >= kMinMatch;
    const std::uint32_t sym = match ? kLengthPack[best] | best_pack : std::uint32_t(*p) | kLiteral;
    symbols[n++] = sym;
    ++block.lit_freq[sym & kSymbolMask];
    ++block.dist_freq[(sym >> 14) & 31];
    i += match ? best : 1;
  }
  if (n > 0) {
    block.write(w, symbols, n, in + block_begin, in + size, last);
  } else if (last) {
    // No input: one empty final block with the fixed codes (BTYPE 01, end of block = 7 zero bits).
    w.put(1, 1);
    w.put(1, 2);
    w.put(0, 7);
    w.drain();
  }
  if (!last) {
    // The sync flush: an empty stored block ending on a byte boundary.
    w.put(0, 3);
    w.align();
    w.put(0xffff0000u, 32);
    w.drain();
  }
  w.align();
  out.assign(buffer_.data(), w.out);
}

}  // namespace solidray::detail
