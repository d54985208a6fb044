#pragma once
// The ray written as the intersection of two planes, and Newton's method on a parametric
// surface against it — the root polish shared by bicubic_patch and nurbs_patch (the method
// the ray casting notes give for patches).

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/ray.hpp"
#include "core/vec3.hpp"

namespace solidray {

// The ray as two planes n1·x = d1, n2·x = d2 that both contain it (n1, n2 unit, ⟂ the ray and
// each other), with the interval's start the hits must lie beyond.
struct RayPlanes {
  Ray ray;
  Vec3 n1, n2;
  double d1, d2;
  double t_min;

  // `unit_direction` is r.direction normalised (the caller has checked it is not zero).
  static RayPlanes through(const Ray& r, const Vec3& unit_direction, double t_min) {
    const Vec3& d = unit_direction;
    const Vec3 helper = std::abs(d.x) < 0.6 ? Vec3(1, 0, 0) : (std::abs(d.y) < 0.6 ? Vec3(0, 1, 0) : Vec3(0, 0, 1));
    const Vec3 n1 = normalize(cross(d, helper));
    const Vec3 n2 = cross(d, n1);
    return {r, n1, n2, dot(n1, r.origin), dot(n2, r.origin), t_min};
  }
};

// Solves n1·S(u, v) = d1, n2·S(u, v) = d2 by Newton's method from (u, v), in place.
// `evaluate(u, v, p, pu, pv)` gives S and its two partial derivatives. Converged when both
// residuals are within `tolerance`; gives up on a singular Jacobian, after 24 steps, or when
// (u, v) leaves [−0.5, 1.5]² — far outside the piece, where the start belongs to no root of
// it (and a rational surface may have a pole where its weights' sum vanishes).
template <class Evaluate>
bool newton_on_ray_planes(const RayPlanes& planes, double tolerance, const Evaluate& evaluate, double& u, double& v) {
  for (int iteration = 0; iteration < 24; ++iteration) {
    Vec3 p, pu, pv;
    evaluate(u, v, p, pu, pv);
    const double f1 = dot(planes.n1, p) - planes.d1, f2 = dot(planes.n2, p) - planes.d2;
    if (std::abs(f1) <= tolerance && std::abs(f2) <= tolerance) return true;
    const double j00 = dot(planes.n1, pu), j01 = dot(planes.n1, pv);
    const double j10 = dot(planes.n2, pu), j11 = dot(planes.n2, pv);
    const double det = j00 * j11 - j01 * j10;
    if (!(std::abs(det) > 1e-300)) return false;
    u -= (j11 * f1 - j01 * f2) / det;
    v -= (j00 * f2 - j10 * f1) / det;
    if (!(u > -0.5 && u < 1.5 && v > -0.5 && v < 1.5)) return false;
  }
  return false;
}

// A hit's surface parameters (u, v) ∈ [0, 1]², quantised to 15 bits each, carried in
// Hit::part (bicubic_patch, parametric); refine_parameters() recovers them exactly.
inline std::int32_t encode_parameters(double u, double v) {
  const auto qu = static_cast<std::int32_t>(std::lround(u * 32767));
  const auto qv = static_cast<std::int32_t>(std::lround(v * 32767));
  return (qu << 16) | qv;
}

// The parameters of the surface point p from its encoded hit parameters, refined by
// Gauss–Newton on |S(u, v) − p|² (a few steps: the start is within 2⁻¹⁵ of the answer) and
// kept in [0, 1]².
template <class Evaluate>
void refine_parameters(const Evaluate& evaluate, const Vec3& p, std::int32_t part, double& u, double& v) {
  u = ((part >> 16) & 0x7fff) / 32767.0;
  v = (part & 0xffff) / 32767.0;
  Vec3 q, pu, pv;
  for (int iteration = 0; iteration < 4; ++iteration) {
    evaluate(u, v, q, pu, pv);
    const Vec3 r = p - q;
    const double a = dot(pu, pu), b = dot(pu, pv), c = dot(pv, pv);
    const double det = a * c - b * b;
    if (!(det > 0)) break;
    const double ru = dot(pu, r), rv = dot(pv, r);
    u = std::clamp(u + (c * ru - b * rv) / det, 0.0, 1.0);
    v = std::clamp(v + (a * rv - b * ru) / det, 0.0, 1.0);
  }
}

}  // namespace solidray
