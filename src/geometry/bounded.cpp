#include "geometry/bounded.hpp"

#include <limits>
#include <stdexcept>

namespace solidray {

Bounded::Bounded(std::unique_ptr<Shape> shape, std::vector<std::unique_ptr<Shape>> bounds, std::optional<Bounds3> box)
    : shape_(std::move(shape)), body_(shape_.get()), bounds_(std::move(bounds)), box_(box) {
  if (!shape_) throw std::invalid_argument("bounded_by needs a shape to bound");
  if (bounds_.empty() && !box_) throw std::invalid_argument("bounded_by needs a bounding shape or box");
}

bool Bounded::ray_meets_bounds(const Ray& ray) const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (box_) {
    double t0 = 0, t1 = inf;
    if (!box_->clip(ray, t0, t1)) return false;
  }
  for (const auto& bound : bounds_)
    if (!bound->inside(ray.origin) && !bound->intersect(ray, 0, inf)) return false;
  return true;
}

std::optional<Hit> Bounded::intersect(const Ray& ray, double t_min, double t_max) const {
  if (!ray_meets_bounds(ray)) return std::nullopt;
  return shape_->intersect(ray, t_min, t_max);
}

void Bounded::window_spans(const Ray& ray, double t0, double t1, SpanList& out) const {
  // A ray that misses the bound finds the object nowhere: no spans, as an operand of a CSG
  // node too (POV-Ray tests the bounds of a CSG's children as it gathers their crossings).
  if (ray_meets_bounds(ray)) body_.spans(ray, t0, t1, out);
}

}  // namespace solidray
