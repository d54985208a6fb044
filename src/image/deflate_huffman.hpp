#pragma once
// Length-limited canonical Huffman codes for deflate (RFC 1951 §3.2.2).
//
// huffman_lengths gives each symbol a code length from its frequency (0 for a frequency of
// 0) such that no length exceeds `limit` and, when at least two symbols occur, the code is
// complete (Kraft sum exactly 1), which zlib's inflate requires of the code-length code.
// canonical_codes then numbers the codes as RFC 1951 prescribes: shorter codes first, codes
// of one length in symbol order. Both depend only on their arguments.

#include <cstdint>

namespace solidray::detail {

// `count` symbols' frequencies → `lengths` (1…limit, or 0 for unused symbols). One symbol
// used: length 1. `count` ≤ 320; `limit` must allow a balanced code (2^limit ≥ used symbols).
void huffman_lengths(const std::uint32_t* freq, int count, int limit, std::uint8_t* lengths);

// Canonical codes for `lengths`, each bit-reversed: deflate sends a Huffman code starting
// from its most significant bit, and the bit writer sends values least significant bit
// first, so the reversed code can be written as an ordinary value of `length` bits.
void canonical_codes(const std::uint8_t* lengths, int count, std::uint16_t* codes);

}  // namespace solidray::detail
