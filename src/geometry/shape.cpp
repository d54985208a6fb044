#include "geometry/shape.hpp"

#include <algorithm>
#include <limits>

namespace solidray {

void TransformedShape::spans(const Ray& ray, SpanList& out) const {
  const std::size_t first = out.size();
  object_spans(object_ray(ray), out);
  if (!inverted_) return;
  // The complement of the ordered spans s_0..s_n-1 along the whole line is the gaps
  // (−∞, s_0.enter), (s_0.exit, s_1.enter), …, (s_n-1.exit, +∞). Rewritten in place (no
  // allocation per ray); gaps of zero length (touching spans, an infinite end) are dropped.
  constexpr double inf = std::numeric_limits<double>::infinity();
  SpanEnd previous_exit{-inf, this, 0};
  for (std::size_t i = first; i < out.size(); ++i) {
    const Span own = out[i];
    out[i] = {previous_exit, own.enter};
    previous_exit = own.exit;
  }
  out.push_back({previous_exit, SpanEnd{inf, this, 0}});
  out.erase(std::remove_if(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(),
                           [](const Span& s) { return !(s.enter.t < s.exit.t); }),
            out.end());
}

}  // namespace solidray
