// The ripples and waves patterns around POV-Ray's measured wave sources (wave_sources.hpp).

#include "scene/wave_sources.hpp"

#include <cmath>
#include <numbers>

#include "scene/noise.hpp"

namespace solidray {

namespace {

constexpr double two_pi = 2 * std::numbers::pi;

// Source i, the table's while it lasts: the loops below read the table directly and call
// this only past its end.
inline const WaveSource& source_at(int i, WaveSource& extra) {
  if (i < static_cast<int>(measured_wave_sources.size())) return measured_wave_sources[static_cast<std::size_t>(i)];
  extra = wave_source(i);
  return extra;
}

}  // namespace

WaveSource wave_source(int i) {
  if (i >= 0 && i < static_cast<int>(measured_wave_sources.size()))
    return measured_wave_sources[static_cast<std::size_t>(i)];
  // Past the measured ones: a point of solidray's own cell noise, taken onto the unit sphere.
  const Vec3 c = cell_point(i, 0, 0, 77) - Vec3(0.5, 0.5, 0.5);
  const double len = length(c);
  return {len > 1e-6 ? c * (1 / len) : Vec3(1, 0, 0), 0.5 + cell_point(i, 1, 0, 78).x};
}

double ripples_value(const Vec3& p, double frequency, double phase, int count) {
  double sum = 0;
  WaveSource extra;
  for (int i = 0; i < count; ++i) {
    const double d = length(p - source_at(i, extra).centre);
    sum += std::sin(two_pi * (d * frequency + phase));
  }
  return 0.5 * (1 + sum / count);
}

double waves_value(const Vec3& p, double frequency, double phase, int count) {
  double sum = 0;
  WaveSource extra;
  for (int i = 0; i < count; ++i) {
    const WaveSource& s = source_at(i, extra);
    const double d = length(p - s.centre);
    sum += std::sin(two_pi * (d * s.frequency * frequency + phase)) / s.frequency;
  }
  return 0.5 + 0.2 * sum / count;
}

namespace {

// The normal's tilt: each source pushes along the unit vector from it by the sine of its
// wave (for waves divided by the source's frequency, as in the value); at a source itself
// (no direction) it pushes nothing.
template <bool own_frequencies>
Vec3 wave_slope(const Vec3& p, double frequency, double phase, int count) {
  Vec3 sum{0, 0, 0};
  WaveSource extra;
  for (int i = 0; i < count; ++i) {
    const WaveSource& s = source_at(i, extra);
    const Vec3 r = p - s.centre;
    const double d = length(r);
    if (d < 1e-12) continue;
    if constexpr (own_frequencies) {
      sum = sum + r * (std::sin(two_pi * (d * frequency * s.frequency + phase)) / (d * s.frequency));
    } else {
      sum = sum + r * (std::sin(two_pi * (d * frequency + phase)) / d);
    }
  }
  return sum * (1.0 / count);
}

}  // namespace

Vec3 ripples_slope(const Vec3& p, double frequency, double phase, int count) {
  return wave_slope<false>(p, frequency, phase, count);
}

Vec3 waves_slope(const Vec3& p, double frequency, double phase, int count) {
  return wave_slope<true>(p, frequency, phase, count);
}

}  // namespace solidray
