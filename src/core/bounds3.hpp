#pragma once

#include <limits>

#include "core/ray.hpp"
#include "core/vec3.hpp"

namespace solidray {

// An axis-aligned box. The default box is empty (lo > hi), so that growing it by points
// or boxes needs no special first case.
struct Bounds3 {
  Vec3 lo{std::numeric_limits<double>::infinity()};
  Vec3 hi{-std::numeric_limits<double>::infinity()};

  static Bounds3 infinite() {
    const double inf = std::numeric_limits<double>::infinity();
    return {Vec3(-inf), Vec3(inf)};
  }

  bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
  // A box may be finite along some axes only (a half-space, an infinite cylinder): such a
  // box is neither finite nor infinite. Only is_infinite() boxes bound nothing at all.
  bool is_infinite() const {
    constexpr double inf = std::numeric_limits<double>::infinity();
    return lo.x == -inf && lo.y == -inf && lo.z == -inf && hi.x == inf && hi.y == inf && hi.z == inf;
  }
  bool is_finite() const {
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(lo[i]) || !std::isfinite(hi[i])) return false;
    return true;
  }
  void grow(const Vec3& p) { lo = min(lo, p); hi = max(hi, p); }
  void grow(const Bounds3& b) { lo = min(lo, b.lo); hi = max(hi, b.hi); }
  bool contains(const Vec3& p) const {
    return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
  }
  Vec3 centre() const { return 0.5 * (lo + hi); }
  Vec3 corner(int i) const { return {(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z}; }

  // Slab test: the parameter interval [t0, t1] where the ray is inside the box, clipped to
  // [t_min, t_max]. Returns false when the interval is empty.
  bool clip(const Ray& ray, double& t0, double& t1) const {
    for (int i = 0; i < 3; ++i) {
      const double inv = 1.0 / ray.direction[i];
      double near = (lo[i] - ray.origin[i]) * inv;
      double far = (hi[i] - ray.origin[i]) * inv;
      if (near > far) std::swap(near, far);
      // NaN (0·inf for a ray in the slab's plane) must not shrink the interval.
      if (near > t0) t0 = near;
      if (far < t1) t1 = far;
      if (t0 > t1) return false;
    }
    return true;
  }
};

inline Bounds3 united(Bounds3 a, const Bounds3& b) {
  a.grow(b);
  return a;
}

// The common part of two boxes (empty, lo > hi somewhere, when they do not overlap).
inline Bounds3 overlap(const Bounds3& a, const Bounds3& b) { return {max(a.lo, b.lo), min(a.hi, b.hi)}; }

}  // namespace solidray
