// The pattern pipeline and the patterns that need no noise. The definitions follow POV-Ray
// 3.7's documentation; where it is silent (cell geometry, colour order) they were measured from
// POV-Ray's renders of flat planes (see tests/scenes/patterns.pov).

#include "scene/pattern.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "geometry/shape.hpp"
#include "scene/block_patterns.hpp"
#include "scene/cube_patterns.hpp"
#include "scene/material.hpp"
#include "scene/material_map.hpp"
#include "scene/noise_patterns.hpp"
#include "scene/tiling.hpp"

namespace solidray {

namespace {

constexpr double two_pi = 2 * std::numbers::pi;

// x − size·⌊x/size⌋: the position inside a period, in [0, size).
double wrap(double x, double size) { return x - size * std::floor(x / size); }

}  // namespace

// Hexagons in the x–z plane, infinitely long in y: cells of circumradius 1 with two corners on
// the x axis, centred on the lattice (1.5·i, (√3/2)·j) with i + j even (the cells are exactly
// the points nearest to each centre). The cell at the origin takes entry 0, the one at
// (0, √3) entry 1, and the entry grows by one per cell along +z: (j + 3i)/2 mod 3.
int hexagon_index(const Vec3& p) {
  constexpr double row = std::numbers::sqrt3 / 2;
  const double ci = std::floor(p.x / 1.5);
  double best = INFINITY;
  long long best_i = 0, best_j = 0;
  for (double i = ci; i <= ci + 1; i += 1) {
    // The nearest j with the parity of i.
    const double j = 2 * std::round((p.z / row - i) / 2) + i;
    for (double jj = j - 2; jj <= j + 2; jj += 2) {
      const double dx = p.x - 1.5 * i, dz = p.z - row * jj;
      const double d = dx * dx + dz * dz;
      if (d < best) {
        best = d;
        best_i = static_cast<long long>(i);
        best_j = static_cast<long long>(jj);
      }
    }
  }
  const long long entry = (best_j + 3 * best_i) / 2;  // i + j is even
  return static_cast<int>(((entry % 3) + 3) % 3);
}

// Bricks of brick_size laid in courses along y. The mortar is the last `mortar` units of each
// period in x, y and z; every other course is shifted by half a brick along x, and the
// courses between by half a brick along z, so no joint runs through two courses. Entry 0 is
// the mortar, entry 1 the brick.
int brick_index(const Vec3& q, const Vec3& size, double mortar) {
  // The checker's bias: a face lying exactly on a joint (z = 0) is brick, not mortar, whichever
  // way the hit point rounds.
  constexpr double eps = 1e-10;
  const Vec3 p = q + Vec3(eps, eps, eps);
  const double course = std::floor(p.y / size.y);
  const bool odd = wrap(course, 2.0) >= 1;
  const double x = wrap(p.x + (odd ? size.x / 2 : 0), size.x);
  const double y = wrap(p.y, size.y);
  const double z = wrap(p.z + (odd ? 0 : size.z / 2), size.z);
  const bool in_mortar = x >= size.x - mortar || y >= size.y - mortar || z >= size.z - mortar;
  return in_mortar ? 0 : 1;
}

double raw_pattern_value(const Pattern& pattern, const Vec3& p) {
  if (!usable_pattern_point(p)) return 0;
  switch (pattern.kind) {
    case PatternKind::solid:
      return 0;
    case PatternKind::checker:
      return checker_index(p);
    case PatternKind::hexagon:
      return hexagon_index(p);
    case PatternKind::brick:
      return brick_index(p, pattern.brick_size, pattern.mortar);
    case PatternKind::square:
      return square_index(p);
    case PatternKind::triangular:
      return triangular_index(p);
    case PatternKind::object:
      return pattern.object && pattern.object->inside(p) ? 1 : 0;
    case PatternKind::density_file:
      return pattern.density_grid ? density_file_value(*pattern.density_grid, pattern.density_interpolate, p) : 0;
    case PatternKind::quilted:
      return quilted_value(p, pattern.control0, pattern.control1);
    case PatternKind::cells:
      return cells_value(p);
    case PatternKind::slope:  // no surface here (a function of the pattern): a zero normal
      return pattern.slope ? slope_value(*pattern.slope, p, pattern.world_from_pattern.point(p), Vec3(0, 0, 0)) : 0;
    case PatternKind::gradient: {
      // POV-Ray reduces values above 1 here, modulo exactly 1 (negative values wrap later).
      const double v = dot(p, pattern.gradient_axis);
      return v > 1 ? std::fmod(v, 1.0) : v;
    }
    case PatternKind::radial: {
      // The angle around y, 0 on +x, growing towards −z (clockwise seen from above).
      if (p.x == 0 && p.z == 0) return 0;
      return wrap(std::atan2(-p.z, p.x) / two_pi, 1.0);
    }
    case PatternKind::function:
      return pattern.function ? (*pattern.function)(p.x, p.y, p.z) : 0;
    case PatternKind::tiling:
      return tiling_value(pattern.tiling_type, p);  // tiling.hpp
    case PatternKind::pavement:
      return pavement_value(pattern.pavement_sides, pattern.pavement_tiles, p);
    case PatternKind::spiral1: {
      // Unwrapped (shape_value reduces it as POV-Ray does, modulo 1.00001): fitted to
      // POV-Ray's pattern function to 6·10⁻⁵ at 40 points.
      const double r = std::sqrt(p.x * p.x + p.y * p.y);
      const double turn = r > 0 ? wrap((std::atan2(p.y, p.x) + std::numbers::pi / 2) / two_pi, 1.0) : 0.0;
      return p.z + r + pattern.spiral_arms * turn;
    }
    case PatternKind::spiral2: {
      // Two spirals of opposite sense: spiral1's z + r + N·θ/2π through a triangle wave of
      // period 1 (0 → 1 → 0), plus the same wave of r alone; the sum (0 … 2) is reduced
      // modulo 1.00001 by shape_value like every value. Measured from POV-Ray's pattern
      // function (ramp_wave, N = ±2, 1, 3, 5, and fractional N, which it truncates): equal
      // to 3·10⁻⁹ at 150 random points.
      auto fold = [](double v) {
        const double f = v - std::floor(v);
        return f < 0.5 ? 2 * f : 2 * (1 - f);
      };
      const double r = std::sqrt(p.x * p.x + p.y * p.y);
      const double turn = r > 0 ? wrap((std::atan2(p.y, p.x) + std::numbers::pi / 2) / two_pi, 1.0) : 0.0;
      return fold(p.z + r + pattern.spiral_arms * turn) + fold(r);
    }
    case PatternKind::fractal:
      return fractal_value(pattern.fractal, p);
    case PatternKind::pigment_pattern:
      return pattern.sub_pigment ? greyscale(pattern.sub_pigment->at(p).rgb) : 0;
    case PatternKind::onion:
      return length(p);
    case PatternKind::leopard: {
      const double s = (std::sin(p.x) + std::sin(p.y) + std::sin(p.z)) / 3;
      return s * s;
    }
    case PatternKind::spherical:
      return std::max(0.0, 1 - length(p));
    case PatternKind::cylindrical:
      return std::max(0.0, 1 - std::sqrt(p.x * p.x + p.z * p.z));
    case PatternKind::planar:
      return std::max(0.0, 1 - std::abs(p.y));
    case PatternKind::boxed:
      return std::max(0.0, 1 - std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}));
    case PatternKind::image_pattern:
      return pattern.image_map.brightness(p);
    default:
      return noise_pattern_value(pattern, p);
  }
}

double shape_value(double v, double frequency, double phase, WaveType wave, double exponent) {
  if (frequency != 0) {
    // POV-Ray reduces modulo 1.00001 rather than 1, so a value of exactly 1 (the centre of a
    // spherical pattern) keeps the last colour instead of wrapping to the first.
    v = std::fmod(v * frequency + phase, 1.00001);
    if (v < 0) v -= std::floor(v);
  }
  if (!std::isfinite(v)) return 0;
  switch (wave) {
    case WaveType::ramp:
      return v;
    case WaveType::sine:
      return 0.5 * (1 + std::sin(two_pi * v));
    case WaveType::triangle: {
      const double f = v - std::floor(v);
      return f < 0.5 ? 2 * f : 2 * (1 - f);
    }
    case WaveType::scallop:
      return std::abs(std::sin(std::numbers::pi * v));
    case WaveType::cubic:
      return v * v * (3 - 2 * v);
    case WaveType::poly:
      return std::pow(std::clamp(v, 0.0, 1.0), exponent);
  }
  return v;
}

int Pattern::list_size() const {
  switch (kind) {
    case PatternKind::checker:
    case PatternKind::brick:
    case PatternKind::object:
      return 2;
    case PatternKind::hexagon:
      return 3;
    case PatternKind::square:
      return 4;
    case PatternKind::triangular:
      return 6;
    case PatternKind::material_map:
      return material_count;
    default:
      return 0;
  }
}

Vec3 Pattern::displaced(Vec3 p) const {
  // The warps act from the outermost (written last) inwards.
  for (auto w = warps.rbegin(); w != warps.rend(); ++w) p = w->apply(p);
  const bool internal_turbulence = kind == PatternKind::marble || kind == PatternKind::wood || kind == PatternKind::agate;
  if (turbulence.active() && !internal_turbulence) p = turbulence.displace(p);
  return p;
}

double Pattern::value(const Vec3& world_point, const Vec3& normal) const {
  const Vec3 p = pattern_point(world_point);
  const double raw = kind == PatternKind::slope && slope ? slope_value(*slope, p, world_point, normal)
                                                         : raw_pattern_value(*this, p);
  return shape_value(raw, frequency, phase, wave, wave_exponent);
}

int Pattern::index(const Vec3& world_point) const {
  const Vec3 p = pattern_point(world_point);
  if (!usable_pattern_point(p)) return 0;
  switch (kind) {
    case PatternKind::checker:
      return checker_index(p);
    case PatternKind::hexagon:
      return hexagon_index(p);
    case PatternKind::brick:
      return brick_index(p, brick_size, mortar);
    case PatternKind::square:
      return square_index(p);
    case PatternKind::triangular:
      return triangular_index(p);
    case PatternKind::object:
      return object && object->inside(p) ? 1 : 0;
    case PatternKind::material_map:
      return material_map_index(image_map, p, material_count);
    default:
      return 0;
  }
}

}  // namespace solidray
