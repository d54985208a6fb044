#pragma once
// Constructive solid geometry: union, merge, intersection and difference of solids, nested
// to any depth, with POV-Ray's `inverse`. A node combines its children's span lists with
// the span algebra (core/span_algebra.hpp); the hit is the first span end past the ray's
// start, and each end remembers the primitive surface it lies on. The semantics are POV-Ray
// 3.7's (research/povray.md §4):
//
//   union         keeps every surface of every child, also those inside another child (they
//                 show through transparent materials), so its nearest hit is the nearest hit
//                 of any child. Its spans (as an operand of another node) are the merged
//                 solid. Inside = OR.
//   merge         the same solid without the inner surfaces. Inside = OR.
//   intersection  surfaces inside all other children. Inside = AND.
//   difference    {A, B, C, …} = A ∩ ¬B ∩ ¬C …: computed as A − (B ∪ C ∪ …). The walls of
//                 a hole lie on B, C, …; their hits carry `flip`, so the normal points out of
//                 the remaining solid.
//   inverted      the complement (De Morgan: an inverted union is the intersection of the
//                 inverted children, so it has no inner surfaces either).
//
// Known deviation: a union nested as an operand of another node contributes its merged
// solid, so its inner surfaces that POV-Ray keeps inside the other operands (visible only
// through transparency) are not kept. For a Clipped operand in a complemented position see
// clipped.hpp.
//
// Speed: the children of a union, a merge and the subtracted children of a difference sit in
// a small BVH over their bounding boxes, so a ray only evaluates the children whose boxes
// its query window crosses (a golf ball with 10,000 dimples tests a handful per ray), and
// nested composite nodes are queried on that window only. The nearest-hit query of a
// difference stops at the first span of A that survives. Per-ray scratch span lists are
// per-thread and reused: no heap allocation per ray once warm.

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "geometry/shape.hpp"

namespace solidray {

// A shape built from other shapes (CSG node, clipped shape). Besides spans() on the whole
// line it answers for a window of the line, which lets a parent skip work.
class CompositeShape : public Shape {
 public:
  // The spans, appended to `out`, correct on the open window (t0, t1): every point of the
  // window is inside a span exactly when it is inside the solid, and every span end inside
  // the window is a true one. Outside the window spans may be missing or cut short.
  virtual void window_spans(const Ray& ray, double t0, double t1, SpanList& out) const = 0;

  void spans(const Ray& ray, SpanList& out) const final {
    constexpr double inf = std::numeric_limits<double>::infinity();
    window_spans(ray, -inf, inf, out);
  }
  // Hits of composite shapes name the primitive that was hit, so the normal is that
  // primitive's (flipped where the hit says so).
  Vec3 normal(const Ray& ray, const Hit& hit) const final { return surface_normal(ray, hit); }
};

namespace csg_detail {

// A child as the node evaluates it: composite children are asked for a window only.
struct Operand {
  const Shape* shape = nullptr;
  const CompositeShape* composite = nullptr;  // shape, if it is one

  explicit Operand(const Shape* s = nullptr);
  void spans(const Ray& ray, double t0, double t1, SpanList& out) const {
    if (composite)
      composite->window_spans(ray, t0, t1, out);
    else
      shape->spans(ray, out);
  }
};

// The slab test with a precomputed reciprocal direction: narrows [t0, t1] to the box.
inline bool clip_to_box(const Bounds3& b, const Vec3& origin, const Vec3& inv_direction, double& t0, double& t1) {
  for (int i = 0; i < 3; ++i) {
    double near = (b.lo[i] - origin[i]) * inv_direction[i];
    double far = (b.hi[i] - origin[i]) * inv_direction[i];
    if (near > far) std::swap(near, far);
    // NaN (0·∞ for a ray lying in a slab's plane) must not shrink the interval.
    if (near > t0) t0 = near;
    if (far < t1) t1 = far;
    if (t0 > t1) return false;
  }
  return true;
}

// A bounding volume hierarchy over the boxes of some operands (binary, split on the longest
// axis of the box centres where the surface area heuristic is lowest, one operand a leaf).
// The boxes are the operands' solid_bounds(). Operands whose boxes are not finite (also
// those bounded along some axes only) are kept aside and always visited; operands with
// empty boxes are dropped (they have no volume).
class OperandBvh {
 public:
  OperandBvh() = default;
  explicit OperandBvh(const std::vector<Operand>& operands);

  bool empty() const { return nodes_.empty() && unbounded_.empty(); }

  // Calls f(operand) for each operand whose box meets the segment [t0, t1] of the line.
  template <class F>
  void visit(const Ray& ray, const Vec3& inv_direction, double t0, double t1, F&& f) const {
    for (const Operand& o : unbounded_) f(o);
    if (nodes_.empty()) return;
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const std::uint32_t index = stack[--top];
      const Node& node = nodes_[index];
      double a = t0, b = t1;
      if (!clip_to_box(node.box, ray.origin, inv_direction, a, b)) continue;
      if (node.count > 0) {
        for (std::uint32_t i = 0; i < node.count; ++i) f(items_[node.offset + i]);
      } else {
        stack[top++] = index + 1;
        stack[top++] = node.offset;
      }
    }
  }

  // Nearest-first traversal for a closest-hit query: calls f(operand, t_max) for operands
  // whose boxes meet [t_min, t_max]; f lowers t_max when it finds a nearer hit, and boxes
  // entered beyond t_max are skipped.
  template <class F>
  void nearest(const Ray& ray, const Vec3& inv_direction, double t_min, double& t_max, F&& f) const {
    for (const Operand& o : unbounded_) f(o, t_max);
    if (nodes_.empty()) return;
    struct Entry {
      std::uint32_t node;
      double t_enter;
    };
    Entry stack[64];
    int top = 0;
    {
      double a = t_min, b = t_max;
      if (!clip_to_box(nodes_[0].box, ray.origin, inv_direction, a, b)) return;
      stack[top++] = {0, a};
    }
    while (top > 0) {
      const Entry e = stack[--top];
      if (e.t_enter > t_max) continue;
      const Node& node = nodes_[e.node];
      if (node.count > 0) {
        for (std::uint32_t i = 0; i < node.count; ++i) f(items_[node.offset + i], t_max);
        continue;
      }
      const std::uint32_t children[2] = {e.node + 1, node.offset};
      double enter[2];
      bool crossed[2];
      for (int k = 0; k < 2; ++k) {
        double a = t_min, b = t_max;
        crossed[k] = clip_to_box(nodes_[children[k]].box, ray.origin, inv_direction, a, b);
        enter[k] = a;
      }
      // Push the farther child first so that the nearer one is taken next.
      const int near = (crossed[0] && crossed[1] && enter[1] < enter[0]) ? 1 : 0;
      for (int k : {1 - near, near})
        if (crossed[k]) stack[top++] = {children[k], enter[k]};
    }
  }

  // Whether pred(operand) holds for some operand whose box contains p.
  template <class F>
  bool any_containing(const Vec3& p, F&& pred) const {
    for (const Operand& o : unbounded_)
      if (pred(o)) return true;
    if (nodes_.empty()) return false;
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& node = nodes_[stack[--top]];
      if (!node.box.contains(p)) continue;
      if (node.count > 0) {
        for (std::uint32_t i = 0; i < node.count; ++i)
          if (pred(items_[node.offset + i])) return true;
      } else {
        stack[top++] = static_cast<std::uint32_t>(&node - nodes_.data()) + 1;
        stack[top++] = node.offset;
      }
    }
    return false;
  }

 private:
  struct Node {
    Bounds3 box;
    std::uint32_t offset = 0;  // leaf: first item; inner: the second child (the first is next)
    std::uint32_t count = 0;   // items in a leaf; 0 for an inner node
  };
  std::uint32_t build(std::vector<std::pair<Bounds3, Operand>>& boxed, std::size_t begin, std::size_t end, int depth);

  std::vector<Node> nodes_;
  std::vector<Operand> items_;
  std::vector<Operand> unbounded_;
};

}  // namespace csg_detail

enum class CsgOperation { union_, merge, intersection, difference };

class Csg final : public CompositeShape {
 public:
  // Takes ownership of the children (at least one). For a difference, children[0] is the
  // solid the others are cut from. `inverted` is POV-Ray's `inverse` on the node.
  Csg(CsgOperation operation, std::vector<std::unique_ptr<Shape>> children, bool inverted = false);

  Bounds3 bounds() const override { return bounds_; }
  Bounds3 solid_bounds() const override { return solid_bounds_; }
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;
  bool inside(const Vec3& p) const override;
  void window_spans(const Ray& ray, double t0, double t1, SpanList& out) const override;

  CsgOperation operation() const { return operation_; }
  bool inverted() const { return inverted_; }
  const std::vector<std::unique_ptr<Shape>>& children() const { return children_; }

 private:
  // The operator's spans before inversion, correct on (t0, t1).
  void operator_spans(const Ray& ray, const Vec3& inv_direction, double t0, double t1, SpanList& out) const;
  std::optional<Hit> nearest_child_hit(const Ray& ray, double t_min, double t_max) const;
  std::optional<Hit> nearest_difference_hit(const Ray& ray, double t_min, double t_max) const;

  CsgOperation operation_;
  bool inverted_;
  std::vector<std::unique_ptr<Shape>> children_;
  Bounds3 bounds_;
  Bounds3 solid_bounds_;  // bounds_, grown where a child's spans reach beyond its bounds
  // union, merge: all children; difference: children 1…n-1 (the cutters).
  csg_detail::OperandBvh bvh_;
  // difference: children[0]; intersection: every child with its box, bounded ones first.
  csg_detail::Operand base_;
  std::vector<std::pair<Bounds3, csg_detail::Operand>> factors_;
};

// The Hit for a span end that lies on a surface.
inline Hit hit_at(const SpanEnd& e) { return Hit{e.t, e.shape, e.part, e.flip}; }

inline Vec3 reciprocal(const Vec3& d) { return {1.0 / d.x, 1.0 / d.y, 1.0 / d.z}; }

}  // namespace solidray
