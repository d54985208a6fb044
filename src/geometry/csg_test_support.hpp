#pragma once
// Helpers shared by the CSG and clipping tests.

#include <limits>
#include <memory>
#include <vector>

#include "geometry/shape.hpp"

namespace solidray::testing {

// Every hit along the ray, each query starting at the previous hit.
inline std::vector<double> all_hits(const Shape& shape, const Ray& ray) {
  std::vector<double> hits;
  double t = 0;
  while (const auto hit = shape.intersect(ray, t, std::numeric_limits<double>::infinity())) hits.push_back(t = hit->t);
  return hits;
}

using Shapes = std::vector<std::unique_ptr<Shape>>;

// The owned shapes a Csg or Clipped takes, from a list of unique_ptrs.
template <class... S>
Shapes owned(std::unique_ptr<S>... s) {
  Shapes c;
  (c.push_back(std::move(s)), ...);
  return c;
}

}  // namespace solidray::testing
