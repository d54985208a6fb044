#pragma once
// A bounding volume hierarchy over the operands of a CSG node (the children of a union or a
// merge, the cutters of a difference), so that a ray evaluates only the operands whose
// boxes its query window crosses: a golf ball with 10,000 dimples tests a handful per ray.
//
// Four-wide: a node holds up to four children's boxes in float, one SIMD slab test for all
// four. The tree is built binary (surface area heuristic, one operand a leaf) and then
// collapsed, each node taking its binary children and grandchildren.
//
// The float test is conservative: it never drops a box that the exact test of the ray
// against the box (padded as below) would keep. Boxes are stored relative to the root
// box's centre c and rounded outwards. Per ray, the origin o − c and the reciprocal
// direction are rounded to float; the direction is first scaled by a power of two so that
// its largest component lies in [0.5, 1) (t scales with it, exactly). Each rounding and
// each float operation errs by at most 2⁻²⁴ relative; in space that is within
// 4·2⁻²⁴·(|o − c|∞ + M) of the exact value, M the largest box coordinate, and the test
// moves each box's planes out by δ = 2⁻²⁰·(|o − c|∞ + M), 4× that bound, which costs
// nothing per node: the lower planes are tested against o + δ and the upper against o − δ.
// (M also holds 2⁻³⁰·|c|∞, far more than the rounding of the double differences to c.)
// No operation can give NaN: the reciprocals are finite (an axis-parallel direction gets
// ±FLT_MAX), so no 0·∞ arises. A ray whose origin lies beyond 10³⁰ visits every operand.

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include "core/float_rounding.hpp"
#include "geometry/composite_shape.hpp"

namespace solidray::csg_detail {

// The pad added to operand boxes: 10⁻⁹ of the box's extent and magnitude, over its finite
// sides, so that a ray grazing a child's box still reaches the child, whose own roots carry
// rounding error of their own.
double pad_for(const Bounds3& b);
// b grown by its pad (at least min_pad); infinite sides stay infinite.
Bounds3 padded(const Bounds3& b, double min_pad = 0);

// A ray prepared for the float box tests of one tree. With SSE each value is broadcast to
// the four lanes of a node once per query, not once per node.
struct BoxRay {
#if defined(__SSE__)
  __m128 lo_origin[3], hi_origin[3], inv[3];
#else
  float lo_origin[3], hi_origin[3], inv[3];
#endif
  double t_scale = 1;   // t of the test = t_scale · t of the ray (a power of two)
  bool culls = false;   // false: the ray cannot be tested in float, visit everything
};

class OperandBvh {
 public:
  OperandBvh() = default;
  // The boxes are the operands' solid_bounds(), padded. Operands whose boxes are not
  // finite (also those bounded along some axes only) are kept aside and always visited;
  // operands with empty boxes are dropped (they have no volume).
  explicit OperandBvh(const std::vector<Operand>& operands);

  bool empty() const { return nodes_.empty() && unbounded_.empty(); }

  // Calls f(operand) for each operand whose box meets the segment [t0, t1] of the line.
  template <class F>
  void visit(const Ray& ray, double t0, double t1, F&& f) const {
    for (const Operand& o : unbounded_) f(o);
    if (nodes_.empty()) return;
    const BoxRay r = box_ray(ray);
    if (!r.culls) {
      for (const Operand& o : items_) f(o);
      return;
    }
    const float a = float_below(t0 * r.t_scale), b = float_above(t1 * r.t_scale);
    std::uint32_t stack[stack_size];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& node = nodes_[stack[--top]];
      float near[4];
      for (unsigned bits = node.hits(r, a, b, near); bits != 0; bits &= bits - 1) {
        const int k = __builtin_ctz(bits);
        if (node.count[k] > 0)
          for (std::uint32_t i = 0; i < node.count[k]; ++i) f(items_[node.child[k] + i]);
        else
          stack[top++] = node.child[k];
      }
    }
  }

  // Nearest-first traversal for a closest-hit query: calls f(operand, t_max) for operands
  // whose boxes meet [t_min, t_max]; f lowers t_max when it finds a nearer hit, and boxes
  // entered beyond t_max are skipped.
  template <class F>
  void nearest(const Ray& ray, double t_min, double& t_max, F&& f) const {
    for (const Operand& o : unbounded_) f(o, t_max);
    if (nodes_.empty()) return;
    const BoxRay r = box_ray(ray);
    if (!r.culls) {
      for (const Operand& o : items_) f(o, t_max);
      return;
    }
    struct Entry {
      float t_enter;       // in the test's t
      std::uint32_t node;  // a node, or (with count > 0) the first of `count` items
      std::uint32_t count;
    };
    Entry stack[stack_size];
    int top = 0;
    stack[top++] = {-std::numeric_limits<float>::infinity(), 0, 0};
    const float a = float_below(t_min * r.t_scale);
    while (top > 0) {
      const Entry e = stack[--top];
      if (static_cast<double>(e.t_enter) > t_max * r.t_scale) continue;
      if (e.count > 0) {
        for (std::uint32_t i = 0; i < e.count; ++i) f(items_[e.node + i], t_max);
        continue;
      }
      const Node& node = nodes_[e.node];
      float near[4];
      const unsigned bits = node.hits(r, a, float_above(t_max * r.t_scale), near);
      // Pushed farthest first, so that the nearest is taken next.
      const int first = top;
      for (unsigned rest = bits; rest != 0; rest &= rest - 1) {
        const int k = __builtin_ctz(rest);
        Entry entry{near[k], node.child[k], node.count[k]};
        int i = top++;
        for (; i > first && stack[i - 1].t_enter < entry.t_enter; --i) stack[i] = stack[i - 1];
        stack[i] = entry;
      }
    }
  }

  // Whether pred(operand) holds for some operand whose box contains p.
  template <class F>
  bool any_containing(const Vec3& p, F&& pred) const {
    for (const Operand& o : unbounded_)
      if (pred(o)) return true;
    if (nodes_.empty()) return false;
    const Vec3 q = p - frame_origin_;
    if (!(max_component(abs(q)) < 1e30)) {
      for (const Operand& o : items_)
        if (pred(o)) return true;
      return false;
    }
    // The point as a box of ±δ (see above) in float.
    const float delta = float_above(0x1p-20 * (max_component(abs(q)) + magnitude_));
    float lo[3], hi[3];
    for (int i = 0; i < 3; ++i) {
      lo[i] = float_below(q[i]) - delta;
      hi[i] = float_above(q[i]) + delta;
    }
    std::uint32_t stack[stack_size];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& node = nodes_[stack[--top]];
      for (unsigned bits = node.contains(lo, hi); bits != 0; bits &= bits - 1) {
        const int k = __builtin_ctz(bits);
        if (node.count[k] > 0) {
          for (std::uint32_t i = 0; i < node.count[k]; ++i)
            if (pred(items_[node.child[k] + i])) return true;
        } else {
          stack[top++] = node.child[k];
        }
      }
    }
    return false;
  }

 private:
  // Four children's boxes in float (relative to frame_origin_), as structure of arrays.
  struct alignas(16) Node {
    float lo[3][4], hi[3][4];
    std::uint32_t child[4];  // an inner node, or the first of count[k] items
    std::uint32_t count[4];  // 0 for an inner node
    unsigned lanes = 0;      // bit k: lane k holds a child

    // Bit k set where child k's box meets the segment [a, b] of the test's t; near[k]
    // is then its (conservative) entry t.
    unsigned hits(const BoxRay& r, float a, float b, float near[4]) const;
    // Bit k set where child k's box meets the box [lo, hi].
    unsigned contains(const float lo_point[3], const float hi_point[3]) const;
  };
  static constexpr int max_depth = 48;  // of the binary tree; the stacks below hold it
  static constexpr int stack_size = 3 * max_depth + 8;

  BoxRay box_ray(const Ray& ray) const;

  std::vector<Node> nodes_;
  std::vector<Operand> items_;
  std::vector<Operand> unbounded_;
  Vec3 frame_origin_;     // the root box's centre
  double magnitude_ = 0;  // the largest |coordinate| of a box relative to frame_origin_, plus
                          // 2⁻³⁰·|frame_origin_|∞ for the rounding of the double differences
};

inline unsigned OperandBvh::Node::hits(const BoxRay& r, float a, float b, float near[4]) const {
#if defined(__SSE__)
  __m128 t_near = _mm_set1_ps(a), t_far = _mm_set1_ps(b);
  for (int i = 0; i < 3; ++i) {
    const __m128 t_lo = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(lo[i]), r.lo_origin[i]), r.inv[i]);
    const __m128 t_hi = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(hi[i]), r.hi_origin[i]), r.inv[i]);
    t_near = _mm_max_ps(t_near, _mm_min_ps(t_lo, t_hi));
    t_far = _mm_min_ps(t_far, _mm_max_ps(t_lo, t_hi));
  }
  _mm_storeu_ps(near, t_near);
  return static_cast<unsigned>(_mm_movemask_ps(_mm_cmple_ps(t_near, t_far))) & lanes;
#else
  unsigned bits = 0;
  for (int k = 0; k < 4; ++k) {
    float t_near = a, t_far = b;
    for (int i = 0; i < 3; ++i) {
      const float t_lo = (lo[i][k] - r.lo_origin[i]) * r.inv[i], t_hi = (hi[i][k] - r.hi_origin[i]) * r.inv[i];
      t_near = std::max(t_near, std::min(t_lo, t_hi));
      t_far = std::min(t_far, std::max(t_lo, t_hi));
    }
    near[k] = t_near;
    if (t_near <= t_far) bits |= 1u << k;
  }
  return bits & lanes;
#endif
}

inline unsigned OperandBvh::Node::contains(const float lo_point[3], const float hi_point[3]) const {
  unsigned bits = lanes;
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 3; ++i)
      if (!(lo[i][k] <= hi_point[i] && lo_point[i] <= hi[i][k])) bits &= ~(1u << k);
  return bits;
}

}  // namespace solidray::csg_detail
