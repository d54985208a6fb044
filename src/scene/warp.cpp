// The warps of patterns (warp.hpp): formulas fitted to POV-Ray 3.7's values.

#include "scene/warp.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace solidray {

namespace {

constexpr double two_pi = 2 * std::numbers::pi;

double component(const Vec3& v, int i) { return i == 0 ? v.x : (i == 1 ? v.y : v.z); }
void set_component(Vec3& v, int i, double x) { (i == 0 ? v.x : (i == 1 ? v.y : v.z)) = x; }

// The angle of (x, z) around y from +x towards +z, in turns [0, 1).
double turns_around_y(double x, double z) {
  if (x == 0 && z == 0) return 0;
  const double t = std::atan2(z, x) / two_pi;
  return t < 0 ? t + 1 : t;
}

}  // namespace

Vec3 orient(const Vec3& n, const Vec3& abc) {
  return Vec3(n.y + n.z, 0, -n.x) * abc.x + Vec3(0, n.x + n.z, n.y) * abc.y + Vec3(n.x, -n.y, n.z) * abc.z;
}

Vec3 repeat_warp(const RepeatWarp& w, const Vec3& p) {
  const double along = component(p, w.axis);
  const double copy = std::floor(along / w.width);
  if (!std::isfinite(copy)) return p;
  Vec3 q = p;
  set_component(q, w.axis, along - copy * w.width);
  if (std::fmod(copy, 2.0) != 0) {  // an odd copy (fmod keeps the sign: ±1)
    for (int i = 0; i < 3; ++i) {
      if (!w.flip[i]) continue;
      set_component(q, i, i == w.axis ? w.width - component(q, i) : -component(q, i));
    }
  }
  return q + w.offset * copy;
}

Vec3 black_hole_warp(const BlackHoleWarp& w, const Vec3& p) {
  Vec3 centre = w.centre;
  if (w.repeated()) {
    // The box of p along each repeated axis, and the hole's copy in it.
    double box[3] = {0, 0, 0};
    for (int i = 0; i < 3; ++i) {
      const double r = component(w.repeat, i);
      if (r == 0) continue;
      box[i] = std::floor(component(p, i) / r);
      if (!std::isfinite(box[i]) || std::abs(box[i]) > 1e15) return p;
      set_component(centre, i, component(centre, i) + box[i] * r);
    }
    if (w.jitter.x != 0 || w.jitter.y != 0 || w.jitter.z != 0)
      centre = centre + w.jitter * cell_point(static_cast<long long>(box[0]), static_cast<long long>(box[1]),
                                              static_cast<long long>(box[2]), 0x6b1a);
  }
  const Vec3 d = p - centre;
  const double dist = length(d);
  if (!(dist < w.radius) || dist == 0) return p;
  const double closeness = 1 - dist / w.radius;
  const double force = std::min(1.0, w.strength * std::pow(closeness, w.falloff));
  return centre + d * (w.inverse ? 1 - force : 1 + force);
}

Vec3 mapping_warp(WarpKind kind, const MappingWarp& w, const Vec3& p) {
  Vec3 abc;
  switch (kind) {
    case WarpKind::planar:
      abc = {p.x, p.y, w.distance};
      break;
    case WarpKind::cylindrical: {
      const double rho = std::sqrt(p.x * p.x + p.z * p.z);
      abc = {turns_around_y(p.x, p.z) * std::pow(rho, w.dist_exp), p.y, rho};
      break;
    }
    case WarpKind::spherical: {
      const double r = length(p);
      const double latitude = r > 0 ? 0.5 + std::asin(std::clamp(p.y / r, -1.0, 1.0)) / std::numbers::pi : 0.0;
      const double scale = std::pow(r, w.dist_exp);
      abc = {turns_around_y(p.x, p.z) * scale, latitude * scale, r};
      break;
    }
    case WarpKind::toroidal: {
      const double across = std::sqrt(p.x * p.x + p.z * p.z) - w.major_radius;
      const double delta = std::sqrt(across * across + p.y * p.y);
      const double around = across == 0 && p.y == 0 ? 0.5 : 0.5 + std::atan2(p.y, across) / two_pi;
      const double scale = std::pow(delta, w.dist_exp);
      abc = {turns_around_y(p.x, p.z) * scale, around * scale, delta};
      break;
    }
    default:
      return p;
  }
  return orient(w.orientation, abc);
}

Vec3 cubic_warp(const Vec3& p) {
  const double m = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  if (!(m > 0)) return {0, 0, 0};
  // The point on the cube's face, each coordinate in [−1, 1]; a face's quarter (side faces)
  // or its third (rows) is then taken by (1 ± c)/2 across it.
  const double x = p.x / m, y = p.y / m, z = p.z / m;
  constexpr double third = 1.0 / 3, quarter = 0.25;
  const double side_v = third + (1 + y) / 6;  // the middle row: the four side faces
  if (p.x == m) return {2 * quarter + (1 - z) / 8, side_v, m};
  if (p.y == m) return {quarter + (1 + x) / 8, 2 * third + (1 - z) / 6, m};
  if (-p.x == m) return {(1 + z) / 8, side_v, m};
  if (-p.y == m) return {quarter + (1 + x) / 8, (1 + z) / 6, m};
  if (p.z == m) return {quarter + (1 + x) / 8, side_v, m};
  return {3 * quarter + (1 - x) / 8, side_v, m};  // −z
}

Vec3 PatternWarp::warp_point(const Vec3& p) const {
  switch (kind) {
    case WarpKind::turbulence:
      return turbulence.displace(p);
    case WarpKind::repeat:
      return repeat_warp(repeat, p);
    case WarpKind::black_hole:
      return black_hole_warp(black_hole, p);
    case WarpKind::cubic:
      return cubic_warp(p);
    default:
      return mapping_warp(kind, mapping, p);
  }
}

}  // namespace solidray
