#pragma once

#include <algorithm>

#include "core/ray.hpp"

// What the shapes found by sampling a function along rays (isosurfaces, julia fractals)
// share: the bisection of a change of side, and the gradient for the normal.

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

// The (unnormalised) gradient of f at p by central differences, the step `relative_step`
// of the point's magnitude (at least of 1).
template <class F>
Vec3 central_gradient(const Vec3& p, double relative_step, F&& f) {
  const double h = relative_step * std::max(1.0, max_component(abs(p)));
  Vec3 g;
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 d(0.0);
    d[axis] = h;
    g[axis] = f(p + d) - f(p - d);
  }
  return g;
}

}  // namespace solidray
