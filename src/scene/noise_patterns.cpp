// The noise-based patterns, from the formulas in POV-Ray's documentation and Perlin's and
// Worley's published algorithms, on solidray's own noise (noise.hpp).

#include "scene/noise_patterns.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "scene/noise.hpp"
#include "scene/pattern.hpp"
#include "scene/wave_sources.hpp"

namespace solidray {

namespace {

constexpr double two_pi = 2 * std::numbers::pi;

// Crackle's feature points, one per unit cube, of the 3×3×3 block of cubes around the cube
// whose corner is (cx, cy, cz) (p's floor), in the order dx, dy, dz = −1 … 1 (dz fastest).
// Each thread keeps the last 8 blocks it was asked for, by a hash of the cube (so that two
// crackle patterns, of two media sampled along one ray, say, do not evict each other): the
// samples of a medium along a ray, and neighbouring pixels, mostly fall in the same cube,
// and a block is 27 hashes.
const std::array<Vec3, 27>& crackle_block(double cx, double cy, double cz) {
  struct Block {
    double cx = NAN, cy = NAN, cz = NAN;
    std::array<Vec3, 27> points;
  };
  thread_local std::array<Block, 8> blocks;
  const std::uint64_t key = std::bit_cast<std::uint64_t>(cx) * 0x9e3779b97f4a7c15ULL ^
                            std::bit_cast<std::uint64_t>(cy) * 0xc2b2ae3d27d4eb4fULL ^
                            std::bit_cast<std::uint64_t>(cz) * 0x165667b19e3779f9ULL;
  Block& block = blocks[key >> 61];
  if (block.cx == cx && block.cy == cy && block.cz == cz) return block.points;
  std::size_t n = 0;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        const double ix = cx + dx, iy = cy + dy, iz = cz + dz;
        block.points[n++] = Vec3(ix, iy, iz) + cell_point(static_cast<long long>(ix), static_cast<long long>(iy),
                                                          static_cast<long long>(iz), 5);
      }
  block.cx = cx, block.cy = cy, block.cz = cz;
  return block.points;
}

}  // namespace

void crackle_distances(const Vec3& p, double& nearest, double& second) {
  nearest = second = INFINITY;
  // One feature point per unit cube: the two nearest lie in the 3×3×3 block around p's cube
  // (a point further out is more than one unit away, and some point of the block is nearer).
  for (const Vec3& f : crackle_block(std::floor(p.x), std::floor(p.y), std::floor(p.z))) {
    const double d = length_squared(f - p);
    if (d < nearest) {
      second = nearest;
      nearest = d;
    } else if (d < second) {
      second = d;
    }
  }
  nearest = std::sqrt(nearest);
  second = std::sqrt(second);
}

double crackle_value(const CrackleParams& c, const Vec3& p) {
  const double cx = std::floor(p.x), cy = std::floor(p.y), cz = std::floor(p.z);
  const double m = c.metric;
  // The metric's power sum, its root taken only for the three kept (the order is the same).
  auto power_sum = [&](const Vec3& d) {
    if (m == 2) return d.x * d.x + d.y * d.y + d.z * d.z + c.offset * c.offset;
    if (m == 1) return std::abs(d.x) + std::abs(d.y) + std::abs(d.z) + std::abs(c.offset);
    return std::pow(std::abs(d.x), m) + std::pow(std::abs(d.y), m) + std::pow(std::abs(d.z), m) +
           std::pow(std::abs(c.offset), m);
  };
  double best[3] = {INFINITY, INFINITY, INFINITY};
  Vec3 nearest_point{0, 0, 0};
  for (const Vec3& f : crackle_block(cx, cy, cz)) {
    const double d = power_sum(f - p);
    if (d < best[0]) {
      best[2] = best[1];
      best[1] = best[0];
      best[0] = d;
      nearest_point = f;
    } else if (d < best[1]) {
      best[2] = best[1];
      best[1] = d;
    } else if (d < best[2]) {
      best[2] = d;
    }
  }
  if (c.solid) return noise(nearest_point);
  auto root = [&](double v) { return m == 2 ? std::sqrt(v) : (m == 1 ? v : std::pow(v, 1 / m)); };
  const double v = c.form.x * root(best[0]) + c.form.y * root(best[1]) + c.form.z * root(best[2]);
  return std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.0;
}

double noise_pattern_value(const Pattern& pattern, const Vec3& p) {
  const Vec3& t = pattern.turbulence.amount;
  const TurbulenceParams& tp = pattern.turbulence.params;
  switch (pattern.kind) {
    case PatternKind::bozo:
    case PatternKind::spotted:
    case PatternKind::bumps:
      return noise(p);
    case PatternKind::dents: {
      const double n = noise(p);
      return n * n * n;
    }
    case PatternKind::marble:
      // Stripes across x, bent by the scalar turbulence (its x amount).
      return p.x + t.x * turbulence(p, tp);
    case PatternKind::wood: {
      // Rings around the z axis; turbulence bends x and y.
      double px = p.x, py = p.y;
      if (pattern.turbulence.active()) {
        const Vec3 d = vector_turbulence(p, tp);
        px += t.x * d.x;
        py += t.y * d.y;
      }
      return std::sqrt(px * px + py * py);
    }
    case PatternKind::agate: {
      // Bands along z, strongly bent by turbulence that agate always has.
      const double tv = pattern.agate_turb * turbulence(p, tp);
      const double s = 0.5 * (std::sin(two_pi * (1.3 * tv + 1.1 * p.z)) + 1);
      return std::pow(std::clamp(s, 0.0, 1.0), 0.77);
    }
    case PatternKind::granite: {
      // Six octaves of folded noise, each half as strong as the one below, at 4× scale.
      double sum = 0, f = 1;
      for (int i = 0; i < 6; ++i) {
        const double n = 2 * (noise(p * (4 * f)) - 0.5);
        sum += std::min(std::abs(n), 0.5) / f;
        f *= 2;
      }
      return sum;
    }
    case PatternKind::wrinkles: {
      // Ten octaves of signed noise, each half as strong and twice as fine as the one below.
      double sum = 0.5, weight = 1;
      Vec3 q = p;
      for (int i = 0; i < 10; ++i) {
        sum += weight * (noise(q) - 0.5);
        weight *= 0.5;
        q = q * 2.0;
      }
      return std::clamp(sum, 0.0, 1.0);
    }
    case PatternKind::ripples:
      return ripples_value(p, pattern.frequency, pattern.phase, pattern.wave_count);
    case PatternKind::waves:
      return waves_value(p, pattern.frequency, pattern.phase, pattern.wave_count);
    case PatternKind::crackle: {
      if (!(pattern.crackle == CrackleParams{})) return crackle_value(pattern.crackle, p);
      // POV-Ray's default form <−1, 1, 0> with the Euclidean metric: second-nearest minus
      // nearest distance, 0 on the cell borders.
      double d1 = 0, d2 = 0;
      crackle_distances(p, d1, d2);
      return std::clamp(d2 - d1, 0.0, 1.0);
    }
    default:
      return 0;
  }
}

}  // namespace solidray
