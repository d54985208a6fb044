#include "geometry/csg.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/span_algebra.hpp"

namespace solidray {
using csg_detail::Operand;

Csg::Csg(CsgOperation operation, std::vector<std::unique_ptr<Shape>> children, bool inverted)
    : operation_(operation), inverted_(inverted), children_(std::move(children)) {
  if (children_.empty()) throw std::invalid_argument("a CSG node needs at least one child");
  for (const auto& c : children_)
    if (!c) throw std::invalid_argument("a CSG child is null");

  std::vector<Operand> operands;
  for (const auto& c : children_) operands.emplace_back(c.get());

  switch (operation_) {
    case CsgOperation::union_:
    case CsgOperation::merge:
      bvh_ = csg_detail::OperandBvh(operands);
      for (const auto& c : children_) {
        bounds_.grow(c->bounds());
        solid_bounds_.grow(c->solid_bounds());
      }
      break;
    case CsgOperation::intersection: {
      bounds_ = Bounds3::infinite();
      // The solid lies in every child's box, so in their component-wise overlap: finite as
      // soon as each axis is bounded by some child (an infinite cylinder along y between
      // the half-spaces y ≤ 0.75 and y ≥ 0.25).
      for (const Operand& o : operands) bounds_ = overlap(bounds_, o.shape->solid_bounds());
      // Then each child is bounded within that overlap, which can do better than its own
      // box: a hyperboloid between two planes (shapes.inc's, in chess2.pov's pieces) is
      // finite across them (Shape::solid_bounds_within). Twice: an axis one child narrows
      // can narrow another's.
      for (int pass = 0; pass < 2 && !bounds_.empty(); ++pass)
        for (const Operand& o : operands) bounds_ = overlap(bounds_, o.shape->solid_bounds_within(bounds_));
      // A partly bounded box (a half-space's) is padded at least as much as the overlap:
      // the points it is asked about lie in the overlap, and the rounding of its child's
      // inside test grows with their coordinates along its unbounded axes. Each child's box
      // is its part of the overlap (where the product's spans all lie).
      for (const Operand& o : operands) {
        const Bounds3 own = o.shape->solid_bounds();
        const Bounds3 b = bounds_.empty() ? own : o.shape->solid_bounds_within(bounds_);
        const double min_pad = own.is_finite() || bounds_.empty() ? 0 : csg_detail::pad_for(bounds_);
        factors_.emplace_back(b.is_infinite() ? b : csg_detail::padded(b, min_pad), o);
      }
      // Bounded children first, then the partly bounded ones: their boxes are the cheap
      // test that usually ends a miss. Children with no bounds at all come last.
      std::stable_partition(factors_.begin(), factors_.end(), [](const auto& f) { return f.first.is_finite(); });
      std::stable_partition(factors_.begin(), factors_.end(), [](const auto& f) { return !f.first.is_infinite(); });
      if (bounds_.empty()) bounds_ = Bounds3{};
      solid_bounds_ = bounds_;  // the spans are clipped to every factor's box
      break;
    }
    case CsgOperation::difference:
      base_ = operands.front();
      bvh_ = csg_detail::OperandBvh(std::vector<Operand>(operands.begin() + 1, operands.end()));
      bounds_ = base_.shape->bounds();
      solid_bounds_ = base_.shape->solid_bounds();
      break;
  }
  if (inverted_) bounds_ = solid_bounds_ = Bounds3::infinite();  // the complement of a bounded solid is not bounded
}

void Csg::operator_spans(const Ray& ray, const Vec3& inv_direction, double t0, double t1, SpanList& out) const {
  switch (operation_) {
    case CsgOperation::union_:
    case CsgOperation::merge: {
      const std::size_t first = out.size();
      bvh_.visit(ray, t0, t1, [&](const Operand& o) { o.spans(ray, t0, t1, out); });
      unite_in_place(out, first);
      return;
    }
    case CsgOperation::intersection: {
      // Every factor's box must meet the window, which shrinks to the boxes' common part.
      double lo = t0, hi = t1;
      for (const auto& [box, operand] : factors_) {
        if (box.is_infinite()) break;  // the unbounded factors come last
        if (!csg_detail::clip_to_box(box, ray.origin, inv_direction, lo, hi)) return;
      }
      if (factors_.size() == 1) {  // (a clip region of one shape): no scratch lists
        factors_.front().second.spans(ray, lo, hi, out);
        return;
      }
      ScratchSpans product, factor, next;
      factors_.front().second.spans(ray, lo, hi, *product);
      for (std::size_t i = 1; i < factors_.size() && !product->empty(); ++i) {
        lo = std::max(lo, product->front().enter.t);
        hi = std::min(hi, product->back().exit.t);
        factor->clear();
        factors_[i].second.spans(ray, lo, hi, *factor);
        next->clear();
        intersect_spans(*product, *factor, *next);
        std::swap(*product, *next);
      }
      out.insert(out.end(), product->begin(), product->end());
      return;
    }
    case CsgOperation::difference: {
      ScratchSpans base, cutters;
      base_.spans(ray, t0, t1, *base);
      if (base->empty()) return;
      // Only cutters that reach into the base's spans matter.
      const double lo = std::max(t0, base->front().enter.t), hi = std::min(t1, base->back().exit.t);
      bvh_.visit(ray, lo, hi, [&](const Operand& o) { o.spans(ray, lo, hi, *cutters); });
      unite_in_place(*cutters);
      subtract_spans(*base, *cutters, out);
      return;
    }
  }
}

void Csg::window_spans(const Ray& ray, double t0, double t1, SpanList& out) const {
  const std::size_t first = out.size();
  operator_spans(ray, reciprocal(ray.direction), t0, t1, out);
  if (inverted_) complement_spans(out, first);
}

std::optional<Hit> Csg::nearest_child_hit(const Ray& ray, double t_min, double t_max) const {
  std::optional<Hit> best;
  bvh_.nearest(ray, t_min, t_max, [&](const Operand& o, double& t_limit) {
    if (auto hit = o.shape->intersect(ray, t_min, t_limit)) {
      best = hit;
      t_limit = hit->t;
    }
  });
  return best;
}

std::optional<Hit> Csg::nearest_difference_hit(const Ray& ray, double t_min, double t_max) const {
  ScratchSpans base, cutters, rest;
  base_.spans(ray, t_min, t_max, *base);
  // The spans of the base solid in order: the first whose remains have a surface end in
  // (t_min, t_max) holds the hit, and the cutters near later spans are never looked at.
  // A span that the ray enters is searched near part first (its first quarter), as the hit
  // usually lies there, and the far part only if that finds nothing.
  // The remains are exact on the closed segment searched, because the box tests that
  // pick the cutters are inclusive, so a boundary at the seam is found by the near part.
  for (const Span& s : *base) {
    if (s.enter.t >= t_max) break;
    if (s.exit.t <= t_min) continue;
    const double lo = std::max(t_min, s.enter.t), hi = std::min(t_max, s.exit.t);
    // (Rays that start inside the span, shadow rays leaving a surface, search it whole.)
    const double seam = s.enter.t > t_min && std::isfinite(hi - lo) ? lo + 0.25 * (hi - lo) : hi;
    for (const auto& [a, b] : {std::pair{lo, seam}, std::pair{seam, hi}}) {
      if (a >= hi) break;
      cutters->clear();
      // (Copies of the bindings: clang 14, which builds the fuzzer, cannot capture them.)
      bvh_.visit(ray, a, b, [&, a0 = a, b0 = b](const Operand& o) { o.spans(ray, a0, b0, *cutters); });
      unite_in_place(*cutters);
      rest->clear();
      subtract_spans(std::span<const Span>(&s, 1), *cutters, *rest);
      const double accept_below = b < hi ? std::nextafter(b, hi) : t_max;
      if (const SpanEnd* e = first_surface_end(*rest, std::max(t_min, a == lo ? t_min : a), accept_below))
        return hit_at(*e);
    }
  }
  return std::nullopt;
}

std::optional<Hit> Csg::intersect(const Ray& ray, double t_min, double t_max) const {
  if (!inverted_) {
    // A union keeps its inner surfaces: its nearest hit is the nearest hit of any child.
    if (operation_ == CsgOperation::union_) return nearest_child_hit(ray, t_min, t_max);
    if (operation_ == CsgOperation::difference) return nearest_difference_hit(ray, t_min, t_max);
  }
  ScratchSpans spans;
  window_spans(ray, t_min, t_max, *spans);
  if (const SpanEnd* e = first_surface_end(*spans, t_min, t_max)) return hit_at(*e);
  return std::nullopt;
}

bool Csg::inside(const Vec3& p) const {
  bool in = false;
  switch (operation_) {
    case CsgOperation::union_:
    case CsgOperation::merge:
      in = bvh_.any_containing(p, [&](const Operand& o) { return o.shape->inside(p); });
      break;
    case CsgOperation::intersection:
      in = std::all_of(factors_.begin(), factors_.end(), [&](const auto& f) {
        return (f.first.is_infinite() || f.first.contains(p)) && f.second.shape->inside(p);
      });
      break;
    case CsgOperation::difference:
      in = base_.shape->inside(p) && !bvh_.any_containing(p, [&](const Operand& o) { return o.shape->inside(p); });
      break;
  }
  return in != inverted_;
}

}  // namespace solidray
