#pragma once

#include <algorithm>

#include "core/ray.hpp"

namespace solidray {

// The point where `inside` changes along the ray between lo (where it is lo_inside) and hi,
// bisected to 10⁻¹¹ of the point's magnitude — below the renderer's 10⁻⁹ offset off a
// surface, so that rays leaving the point start on the right side of it. For the shapes
// found by sampling (isosurfaces, julia fractals): `inside(p)` says which side p is on.
template <class Inside>
double bisect_change(const Ray& r, double lo, double hi, bool lo_inside, Inside&& inside) {
  const double speed = length(r.direction);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    const Vec3 p = r.at(mid);
    if ((hi - lo) * speed <= 1e-11 * std::max(1.0, max_component(abs(p)))) break;
    if (inside(p) == lo_inside)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace solidray
