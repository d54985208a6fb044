#include "render/fog.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "scene/noise.hpp"

namespace solidray {

namespace {

// ∫ density dh from a reference height up to h (see fog.hpp): the height h itself below the
// offset, where the density is 1, and offset + alt·atan((h − offset)/alt) above it. With
// alt = 0 the fog ends sharply at the offset (POV-Ray renders no fog above it then).
double ground_height_integral(const Fog& fog, double h) {
  if (h <= fog.offset) return h;
  if (fog.alt == 0) return fog.offset;
  return fog.offset + fog.alt * std::atan((h - fog.offset) / fog.alt);
}

double ground_density(const Fog& fog, double h) {
  if (h <= fog.offset) return 1;
  if (fog.alt == 0) return 0;
  const double x = (h - fog.offset) / fog.alt;
  return 1 / (1 + x * x);
}

// The optical depth of a ground fog along the segment.
double ground_optical_depth(const Fog& fog, const Vec3& origin, const Vec3& dir, double depth) {
  const double h1 = dot(origin, fog.up);
  const double climb = dot(dir, fog.up);  // height gained per unit of length
  if (std::isinf(depth)) {
    // Below the offset (or level at a height with fog) a ray never leaves the fog.
    if (climb <= 0) return ground_density(fog, h1) > 0 ? std::numeric_limits<double>::infinity() : 0.0;
    const double top = fog.alt == 0 ? fog.offset : fog.offset + fog.alt * (M_PI / 2);
    return std::max(0.0, top - ground_height_integral(fog, h1)) / (climb * fog.distance);
  }
  const double h2 = h1 + climb * depth;
  // Nearly level segments: the mean density is the density at the middle (the difference
  // quotient would lose its digits to cancellation).
  const double span = h2 - h1;
  const double mean = std::abs(span) > 1e-9 * std::max(1.0, std::abs(h1))
                          ? (ground_height_integral(fog, h2) - ground_height_integral(fog, h1)) / span
                          : ground_density(fog, 0.5 * (h1 + h2));
  return depth * mean / fog.distance;
}

// The turbulence value N of a segment (fog.hpp): octaves of noise in [0, 1] at the midpoint
// scaled by the turbulence amount, octave k at λᵏ times the point and weighted by ωᵏ. The
// gain spreads one octave as POV-Ray's fog spreads it (a standard deviation of 0.23 over
// many points, clamped to [0, 1]: twice its patterns' noise).
constexpr double stir_gain = 0.9;

double stir(const Turbulence& turbulence, const Vec3& midpoint) {
  const TurbulenceParams& params = turbulence.params;
  Vec3 q = turbulence.amount * midpoint;
  double sum = 0, weight = 1;
  for (int k = 0; k < params.octaves; ++k) {
    sum += weight * std::clamp(0.5 + stir_gain * gradient_noise(q), 0.0, 1.0);
    weight *= params.omega;
    q = q * params.lambda;
  }
  return sum;
}

}  // namespace

double fog_transmittance(const Fog& fog, const Vec3& origin, const Vec3& dir, double depth) {
  double tau = fog.ground ? ground_optical_depth(fog, origin, dir, depth) : depth / fog.distance;
  if (fog.turbulence.active() && std::isfinite(depth)) {
    const double n = stir(fog.turbulence, origin + dir * (0.5 * depth));
    tau *= 1 - std::exp(-depth / fog.distance) * std::min(1.0, fog.turb_depth * n);
  }
  return std::exp(-tau);  // exp(−∞) = 0
}

Color apply_fogs(std::span<const Fog> fogs, const Color& c, const Vec3& origin, const Vec3& dir, double depth) {
  Color passed(1.0), added(0.0);
  for (const Fog& fog : fogs) {
    const Color& rgb = fog.colour.rgb;
    const double k = std::max(fog_transmittance(fog, origin, dir, depth), fog.colour.transmit);
    passed *= k * (Color(1 - fog.colour.filter) + fog.colour.filter * rgb);
    added += (1 - k) * rgb;
  }
  return c * passed + added;
}

}  // namespace solidray
