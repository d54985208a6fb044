#include "render/rainbow.hpp"

#include <algorithm>
#include <cmath>

#include "core/mix64.hpp"

namespace solidray {

namespace {

constexpr double degrees_per_radian = 180.0 / M_PI;

// How much of the rainbow shows at the ray's place around its direction (see rainbow.hpp):
// 1 within ±half_falloff of `up`, 0 beyond ±half_arc, a smoothstep between.
double arc_weight(const Rainbow& r, const Vec3& dir) {
  if (r.half_falloff >= 180) return 1;
  const Vec3 across = dir - r.direction * dot(dir, r.direction);
  const double len = length(across);
  // Along the direction itself (the centre of the circle) the place is undefined: POV-Ray
  // would see a point of zero size; take the arc's middle.
  const double phi = len > 0 ? std::acos(std::clamp(dot(across, r.up) / len, -1.0, 1.0)) * degrees_per_radian : 0;
  if (phi <= r.half_falloff) return 1;
  if (phi > r.half_arc) return 0;
  const double x = (phi - r.half_falloff) / (r.half_arc - r.half_falloff);
  return 1 - x * x * (3 - 2 * x);
}

}  // namespace

Color apply_rainbows(std::span<const Rainbow> rainbows, const Color& c, const Vec3& dir, double depth,
                     std::uint64_t seed) {
  Color sum(0.0);
  int met = 0;
  for (std::size_t i = 0; i < rainbows.size(); ++i) {
    const Rainbow& r = rainbows[i];
    const double theta = std::acos(std::clamp(dot(dir, r.direction), -1.0, 1.0)) * degrees_per_radian;
    if (!(theta >= r.start && theta <= r.start + r.width)) continue;
    const double w = arc_weight(r, dir);
    if (!(w > 0)) continue;
    double index = (theta - r.start) / r.width;
    if (r.jitter != 0) {
      const double u = static_cast<double>(mix64(seed ^ (0x7261696eull + i)) >> 11) * 0x1.0p-53;
      index += r.jitter * (2 * u - 1);
    }
    const ColorFT m = r.colours.at(index);
    // The fading arc raises the colour's transmit; the depth's share may be larger still.
    const double transmit = 1 - (1 - m.transmit) * w;
    const double k = std::max(std::isinf(depth) ? 0.0 : std::exp(-depth / r.distance), transmit);
    const double f = m.filter * (1 - k);
    sum += c * k * (Color(1 - f) + f * m.rgb) + (1 - k) * m.rgb;
    ++met;
  }
  return met == 0 ? c : sum * (1.0 / met);
}

}  // namespace solidray
