#include "image/deflate_huffman.hpp"

#include <algorithm>
#include <array>
#include <cassert>

namespace solidray::detail {

namespace {

constexpr int kMaxSymbols = 320;

// Huffman's construction with two queues (the leaves sorted by weight, then the merged
// nodes, which come out in nondecreasing weight), so no heap is needed. Node i < used is
// the i-th leaf in `order`; node used + k is the k-th merge. Returns the deepest leaf.
int unlimited_lengths(const std::uint32_t* weight, const std::uint16_t* order, int used, std::uint8_t* lengths) {
  std::array<std::uint64_t, 2 * kMaxSymbols> node_weight;
  std::array<int, 2 * kMaxSymbols> parent;
  for (int i = 0; i < used; ++i) node_weight[i] = weight[order[i]];
  int next_leaf = 0, next_merged = used, made = used;
  auto take = [&]() {
    // Ties go to the leaf: any rule gives a valid code; a fixed one keeps the bytes fixed.
    if (next_leaf < used && (next_merged == made || node_weight[next_leaf] <= node_weight[next_merged]))
      return next_leaf++;
    return next_merged++;
  };
  while (made < 2 * used - 1) {
    const int a = take(), b = take();
    node_weight[made] = node_weight[a] + node_weight[b];
    parent[a] = parent[b] = made;
    ++made;
  }
  // Parents are made after their children: one pass from the root down gives all depths.
  std::array<int, 2 * kMaxSymbols> depth;
  depth[made - 1] = 0;
  for (int i = made - 2; i >= 0; --i) depth[i] = depth[parent[i]] + 1;
  int deepest = 0;
  for (int i = 0; i < used; ++i) {
    lengths[order[i]] = std::uint8_t(depth[i]);
    deepest = std::max(deepest, depth[i]);
  }
  return deepest;
}

}  // namespace

void huffman_lengths(const std::uint32_t* freq, int count, int limit, std::uint8_t* lengths) {
  assert(count <= kMaxSymbols);
  std::array<std::uint16_t, kMaxSymbols> order;
  std::array<std::uint32_t, kMaxSymbols> weight;
  int used = 0;
  for (int s = 0; s < count; ++s) {
    lengths[s] = 0;
    weight[s] = freq[s];
    if (freq[s] != 0) order[used++] = std::uint16_t(s);
  }
  if (used == 0) return;
  if (used == 1) {
    lengths[order[0]] = 1;
    return;
  }
  // Too deep a tree: halve the weights (keeping each at least 1) and build again. The
  // weights flatten towards all equal, whose tree is balanced, so this ends; it is not the
  // optimal limited code (package-merge) but deflate's limits are rarely reached at all.
  for (;;) {
    std::stable_sort(order.begin(), order.begin() + used,
                     [&](std::uint16_t a, std::uint16_t b) { return weight[a] < weight[b]; });
    if (unlimited_lengths(weight.data(), order.data(), used, lengths) <= limit) return;
    for (int i = 0; i < used; ++i) weight[order[i]] = (weight[order[i]] + 1) / 2;
  }
}

void canonical_codes(const std::uint8_t* lengths, int count, std::uint16_t* codes) {
  // RFC 1951 §3.2.2: count the codes of each length, the first code of each length, then
  // number the symbols in order.
  std::array<std::uint16_t, 16> per_length{};
  for (int s = 0; s < count; ++s) ++per_length[lengths[s]];
  per_length[0] = 0;
  std::array<std::uint16_t, 16> next{};
  unsigned code = 0;
  for (int bits = 1; bits < 16; ++bits) {
    code = (code + per_length[bits - 1]) << 1;
    next[bits] = std::uint16_t(code);
  }
  for (int s = 0; s < count; ++s) {
    const int len = lengths[s];
    if (len == 0) {
      codes[s] = 0;
      continue;
    }
    unsigned value = next[len]++, reversed = 0;
    for (int b = 0; b < len; ++b, value >>= 1) reversed = reversed << 1 | (value & 1);
    codes[s] = std::uint16_t(reversed);
  }
}

}  // namespace solidray::detail
