#include "render/radiosity.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include "core/mix64.hpp"

namespace solidray {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

}  // namespace

double reuse_error(const IrradianceSample& s, const Vec3& p, const Vec3& n) {
  const double cos_n = dot(n, s.n);
  if (!(cos_n > 0)) return infinity;  // the sample faces away: it gathered another hemisphere
  const Vec3 offset = p - s.p;
  if (dot(offset, n + s.n) < -0.1 * s.radius) return infinity;  // in front of p: (·)/2 < −0.05 R
  return std::sqrt(length_squared(offset)) / s.radius + std::sqrt(std::max(0.0, 1.0 - cos_n));
}

void IrradianceEstimate::add(const IrradianceSample& s, double error, double error_bound) {
  if (!(error < error_bound)) return;
  // 1/ε − 1/a, with ε floored so that a lookup at the sample's own point stays finite.
  const double w = 1.0 / std::max(error, 1e-6) - 1.0 / error_bound;
  e += s.e * w;
  weight += w;
  ++count;
}

int IrradianceCache::level_of(double influence) {
  // The smallest power of two ≥ 2ρ, as an exponent (frexp: 2ρ = m·2^k, m in [0.5, 1)).
  int k;
  const double m = std::frexp(2 * influence, &k);
  return m == 0.5 ? k - 1 : k;
}

std::uint64_t IrradianceCache::key(int level, std::int64_t x, std::int64_t y, std::int64_t z) {
  std::uint64_t h = mix64(std::uint64_t(std::int64_t(level)));
  h = mix64(h ^ std::uint64_t(x));
  h = mix64(h ^ std::uint64_t(y));
  return mix64(h ^ std::uint64_t(z));
}

void IrradianceCache::add(std::span<const IrradianceSample> samples) {
  for (const IrradianceSample& s : samples) {
    const auto index = static_cast<std::uint32_t>(samples_.size());
    samples_.push_back(s);
    const int level = level_of(depth_error_bound(error_bound_, s.depth) * s.radius);
    const double size = std::ldexp(1.0, level);
    cells_[key(level, std::int64_t(std::floor(s.p.x / size)), std::int64_t(std::floor(s.p.y / size)),
               std::int64_t(std::floor(s.p.z / size)))]
        .push_back(index);
    if (!std::binary_search(levels_.begin(), levels_.end(), level))
      levels_.insert(std::lower_bound(levels_.begin(), levels_.end(), level), level);
  }
}

void IrradianceCache::lookup_into(IrradianceEstimate& estimate, const Vec3& p, const Vec3& n, int depth,
                                  double error_bound) const {
  for (const int level : levels_) {
    // A sample that can reach p is within ρ ≤ size/2 of it, so in one of the cells that
    // [p − size/2, p + size/2] touches: two per axis.
    const double size = std::ldexp(1.0, level);
    const auto x0 = std::int64_t(std::floor(p.x / size - 0.5));
    const auto y0 = std::int64_t(std::floor(p.y / size - 0.5));
    const auto z0 = std::int64_t(std::floor(p.z / size - 0.5));
    for (int c = 0; c < 8; ++c) {
      const auto it = cells_.find(key(level, x0 + (c & 1), y0 + (c >> 1 & 1), z0 + (c >> 2)));
      if (it == cells_.end()) continue;
      for (const std::uint32_t i : it->second) {
        const IrradianceSample& s = samples_[i];
        if (s.depth != depth) continue;
        estimate.add(s, reuse_error(s, p, n), error_bound);
      }
    }
  }
}

std::vector<Vec3> cosine_directions(int count) {
  // Vogel's spiral: point k at radius √((k + ½)/N) and angle k·golden angle covers the disc
  // evenly for any N; Malley's method lifts a uniform disc to a cosine-weighted hemisphere.
  const double golden_angle = M_PI * (3.0 - std::sqrt(5.0));
  std::vector<Vec3> directions;
  directions.reserve(std::size_t(std::max(count, 0)));
  for (int k = 0; k < count; ++k) {
    const double r2 = (k + 0.5) / count;
    const double r = std::sqrt(r2), phi = k * golden_angle;
    directions.push_back({r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0, 1.0 - r2))});
  }
  return directions;
}

Vec3 hemisphere_direction(const Vec3& d, const Vec3& n, double angle) {
  // A tangent frame from n alone (Duff et al.'s branchless orthonormal basis).
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z), b = n.x * n.y * a;
  const Vec3 t{1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x};
  const Vec3 u{b, sign + n.y * n.y * a, -n.y};
  const double c = std::cos(angle), s = std::sin(angle);
  const double x = c * d.x - s * d.y, y = s * d.x + c * d.y;
  return t * x + u * y + n * d.z;
}

double sample_rotation(const Vec3& p, int depth) {
  std::uint64_t h = mix64(std::bit_cast<std::uint64_t>(p.x));
  h = mix64(h ^ std::bit_cast<std::uint64_t>(p.y));
  h = mix64(h ^ std::bit_cast<std::uint64_t>(p.z));
  h = mix64(h ^ std::uint64_t(depth));
  return static_cast<double>(h >> 11) * 0x1.0p-53 * (2 * M_PI);
}

Color grayed(const Color& e, double gray_threshold) {
  if (gray_threshold <= 0) return e;
  return e * (1 - gray_threshold) + Color(greyscale(e) * gray_threshold);
}

Color capped_sample(const Color& c, double max_sample) {
  if (max_sample <= 0) return c;
  const double m = max_component(c);
  return m > max_sample ? c * (max_sample / m) : c;
}

}  // namespace solidray
