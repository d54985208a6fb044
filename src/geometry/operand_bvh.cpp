#include "geometry/operand_bvh.hpp"

#include <bit>
#include <cmath>
#include <utility>

namespace solidray::csg_detail {

double pad_for(const Bounds3& b) {
  if (b.is_finite())
    return 1e-9 * (max_component(b.hi - b.lo) + max_component(abs(b.lo)) + max_component(abs(b.hi)));
  double extent = 0, magnitude = 0;
  for (int i = 0; i < 3; ++i) {
    if (std::isfinite(b.hi[i] - b.lo[i])) extent = std::max(extent, b.hi[i] - b.lo[i]);
    for (double x : {b.lo[i], b.hi[i]})
      if (std::isfinite(x)) magnitude = std::max(magnitude, std::abs(x));
  }
  return 1e-9 * (extent + 2 * magnitude);
}

Bounds3 padded(const Bounds3& b, double min_pad) {
  const double pad = std::max(pad_for(b), min_pad);
  return {b.lo - Vec3(pad), b.hi + Vec3(pad)};  // ±∞ ∓ pad stays ±∞
}

namespace {

// One operand per leaf: a node's box test costs less than a child's spans, and a leaf of
// four dimples had boxes loose enough to make a ray evaluate ~14 dimples per query
// (golfball.pov at 400×300: 380.6 M instructions with leaves of 4 and median splits, 371.0 M
// with leaves of 1; with the SAH split below 368.8 M, and leaves of 2 370.3 M). Leaves of 1
// with median splits were worse with 10,000 overlapping dimples (render +6%); with SAH
// splits they are 5% better than leaves of 4 there. (Measured with the binary tree of
// double boxes that came before the four-wide one.)
constexpr std::size_t leaf_size = 1;

// Half the surface area of a box: the surface area heuristic compares only ratios.
double half_area(const Bounds3& b) {
  const Vec3 e = b.hi - b.lo;
  return e.x * e.y + e.y * e.z + e.z * e.x;
}

// The binary tree the four-wide one is collapsed from.
struct BinaryNode {
  Bounds3 box;
  std::uint32_t second = 0;  // inner: the second child (the first is next)
  std::uint32_t offset = 0;  // leaf: the first item
  std::uint32_t count = 0;   // items in a leaf; 0 for an inner node
};

struct BinaryBuilder {
  std::vector<std::pair<Bounds3, Operand>>& boxed;
  std::vector<BinaryNode> nodes;
  std::vector<Operand> items;
  int max_depth;

  std::uint32_t build(std::size_t begin, std::size_t end, int depth) {
    const auto index = static_cast<std::uint32_t>(nodes.size());
    nodes.emplace_back();
    Bounds3 box, centres;
    for (std::size_t i = begin; i < end; ++i) {
      box.grow(boxed[i].first);
      centres.grow(boxed[i].first.centre());
    }
    nodes[index].box = box;
    if (end - begin <= leaf_size || depth >= max_depth) {
      nodes[index].offset = static_cast<std::uint32_t>(items.size());
      nodes[index].count = static_cast<std::uint32_t>(end - begin);
      for (std::size_t i = begin; i < end; ++i) items.push_back(boxed[i].second);
      return index;
    }
    const Vec3 extent = centres.hi - centres.lo;
    const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
    // Sorted along the longest axis of the centres, split where the surface area heuristic
    // is lowest: the expected number of boxes a random ray crosses, Σ area(side)·count(side).
    std::sort(boxed.begin() + static_cast<std::ptrdiff_t>(begin), boxed.begin() + static_cast<std::ptrdiff_t>(end),
              [axis](const auto& a, const auto& b) { return a.first.centre()[axis] < b.first.centre()[axis]; });
    const std::size_t n = end - begin;
    std::vector<double> right_area(n + 1, 0.0);
    Bounds3 grown;
    for (std::size_t i = n; i-- > 1;) {
      grown.grow(boxed[begin + i].first);
      right_area[i] = half_area(grown);
    }
    grown = Bounds3{};
    std::size_t middle = begin + n / 2;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i < n; ++i) {
      grown.grow(boxed[begin + i - 1].first);
      const double cost = half_area(grown) * static_cast<double>(i) + right_area[i] * static_cast<double>(n - i);
      if (cost < best) {
        best = cost;
        middle = begin + i;
      }
    }
    build(begin, middle, depth + 1);  // lands at index + 1
    nodes[index].second = build(middle, end, depth + 1);
    return index;
  }
};

}  // namespace

OperandBvh::OperandBvh(const std::vector<Operand>& operands) {
  std::vector<std::pair<Bounds3, Operand>> boxed;
  for (const Operand& o : operands) {
    const Bounds3 b = o.shape->solid_bounds();
    if (b.empty()) continue;  // no volume: contributes nothing to a union
    if (!b.is_finite())
      unbounded_.push_back(o);
    else
      boxed.emplace_back(padded(b), o);
  }
  if (boxed.empty()) return;
  BinaryBuilder binary{boxed, {}, {}, max_depth};
  binary.nodes.reserve(2 * boxed.size());
  binary.build(0, boxed.size(), 0);
  items_ = std::move(binary.items);

  const Bounds3& root = binary.nodes.front().box;
  frame_origin_ = root.centre();
  magnitude_ = max_component(max(abs(root.lo - frame_origin_), abs(root.hi - frame_origin_))) +
               0x1p-30 * max_component(abs(frame_origin_));

  // Collapse: a node takes the binary node's two children and opens the largest inner
  // one among them until it has four.
  const auto collapse = [&](auto& self, std::uint32_t binary_index) -> std::uint32_t {
    std::uint32_t lanes[4];
    int n = 0;
    const BinaryNode& top = binary.nodes[binary_index];
    if (top.count > 0) {
      lanes[n++] = binary_index;  // a single leaf at the root
    } else {
      lanes[n++] = binary_index + 1;
      lanes[n++] = top.second;
    }
    while (n < 4) {
      int widest = -1;
      for (int k = 0; k < n; ++k)
        if (binary.nodes[lanes[k]].count == 0 &&
            (widest < 0 || half_area(binary.nodes[lanes[k]].box) > half_area(binary.nodes[lanes[widest]].box)))
          widest = k;
      if (widest < 0) break;
      const std::uint32_t opened = lanes[widest];
      lanes[widest] = opened + 1;
      lanes[n++] = binary.nodes[opened].second;
    }
    const auto index = static_cast<std::uint32_t>(nodes_.size());
    nodes_.emplace_back();
    Node node{};
    for (int k = 0; k < 4; ++k)
      for (int i = 0; i < 3; ++i) node.lo[i][k] = node.hi[i][k] = 0;
    for (int k = 0; k < n; ++k) {
      const BinaryNode& b = binary.nodes[lanes[k]];
      for (int i = 0; i < 3; ++i) {
        node.lo[i][k] = float_below(b.box.lo[i] - frame_origin_[i]);
        node.hi[i][k] = float_above(b.box.hi[i] - frame_origin_[i]);
      }
      node.count[k] = b.count;
      node.child[k] = b.count > 0 ? b.offset : self(self, lanes[k]);
      node.lanes |= 1u << k;
    }
    nodes_[index] = node;
    return index;
  };
  nodes_.reserve(binary.nodes.size() / 2 + 1);
  collapse(collapse, 0);
}

BoxRay OperandBvh::box_ray(const Ray& ray) const {
  BoxRay r;
  const Vec3 o = ray.origin - frame_origin_;
  const double reach = max_component(abs(o));
  const double longest = max_component(abs(ray.direction));
  if (!(reach < 1e30) || !(longest > 1e-300 && longest < 1e300)) return r;  // culls = false
  // t_scale = 2^(e+1) for 2^e ≤ longest < 2^(e+1) (the exponent bits of longest): the
  // direction scaled by 1/t_scale has its longest component in [0.5, 1), so the reciprocals
  // are at least 1 in magnitude; at most FLT_MAX once clamped (±∞ for a zero component).
  r.t_scale = 2 * std::bit_cast<double>(std::bit_cast<std::uint64_t>(longest) & 0x7ff0000000000000ull);
  const double delta = 0x1p-20 * (reach + magnitude_);
  constexpr double largest = std::numeric_limits<float>::max();
  for (int i = 0; i < 3; ++i) {
    const auto lo = static_cast<float>(o[i] + delta), hi = static_cast<float>(o[i] - delta);
    const auto inv = static_cast<float>(std::clamp(r.t_scale / ray.direction[i], -largest, largest));
#if defined(__SSE__)
    r.lo_origin[i] = _mm_set1_ps(lo);
    r.hi_origin[i] = _mm_set1_ps(hi);
    r.inv[i] = _mm_set1_ps(inv);
#else
    r.lo_origin[i] = lo;
    r.hi_origin[i] = hi;
    r.inv[i] = inv;
#endif
  }
  r.culls = true;
  return r;
}

}  // namespace solidray::csg_detail
