#include "geometry/clipped.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/span_algebra.hpp"

namespace solidray {

Clipped::Clipped(std::unique_ptr<Shape> shape, std::vector<std::unique_ptr<Shape>> clips)
    : shape_(std::move(shape)), body_(shape_.get()) {
  if (!shape_) throw std::invalid_argument("clipped_by needs a shape to clip");
  if (clips.empty()) throw std::invalid_argument("clipped_by needs at least one clipping shape");
  clip_region_ = std::make_unique<Csg>(CsgOperation::intersection, std::move(clips));
  if (clip_region_->children().size() == 1) single_clip_ = csg_detail::Operand(clip_region_->children().front().get());
  // The region's spans lie in its box; the body's may reach beyond its bounds (a disc).
  // Within the region's box the body's solid may be bounded where the body alone is not
  // (a hyperboloid clipped by two planes, Shape::solid_bounds_within), and its surface lies
  // in its solid's box.
  const Bounds3 b = clip_region_->bounds();
  solid_bounds_ = shape_->solid_bounds_within(b);
  if (solid_bounds_.empty()) solid_bounds_ = Bounds3{};
  bounds_ = overlap(overlap(shape_->bounds(), b), solid_bounds_);
  if (bounds_.empty()) bounds_ = Bounds3{};
}

void Clipped::window_spans(const Ray& ray, double t0, double t1, SpanList& out) const {
  ScratchSpans region, body;
  region_spans(ray, t0, t1, *region);
  if (region->empty()) return;
  open_ends(*region);  // the cuts have no caps
  const double lo = std::max(t0, region->front().enter.t), hi = std::min(t1, region->back().exit.t);
  body_.spans(ray, lo, hi, *body);
  // The body's ends win ties, so a surface that coincides with a cut stays a surface.
  intersect_spans(*body, *region, out);
}

std::optional<Hit> Clipped::intersect(const Ray& ray, double t_min, double t_max) const {
  // The nearest hit of the shape's own surface (all of it: a union's inner surfaces too)
  // that lies inside the clip region: searched for span by span of the region, nearest first.
  ScratchSpans region;
  region_spans(ray, t_min, t_max, *region);
  for (const Span& s : *region) {
    if (s.enter.t >= t_max) break;
    const double lo = std::max(t_min, s.enter.t), hi = std::min(t_max, s.exit.t);
    if (!(lo < hi)) continue;
    if (auto hit = shape_->intersect(ray, lo, hi)) return hit;
  }
  return std::nullopt;
}

bool Clipped::inside(const Vec3& p) const { return clip_region_->inside(p) && shape_->inside(p); }

}  // namespace solidray
