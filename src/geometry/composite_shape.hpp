#pragma once
// Shapes built from other shapes (CSG nodes, clipped shapes), and an operand as such a node
// evaluates it.

#include <limits>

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

  explicit Operand(const Shape* s = nullptr) : shape(s), composite(dynamic_cast<const CompositeShape*>(s)) {}
  void spans(const Ray& ray, double t0, double t1, SpanList& out) const {
    if (composite)
      composite->window_spans(ray, t0, t1, out);
    else
      shape->spans(ray, out);
  }
};

}  // namespace csg_detail
}  // namespace solidray
