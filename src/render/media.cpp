#include "render/media.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>

#include "core/mix64.hpp"

namespace solidray {

namespace {

// A number in [−0.5, 0.5) from the ray's seed and the sample's index.
double jitter_of(std::uint64_t seed, std::uint64_t sample) {
  return static_cast<double>(mix64(seed ^ mix64(sample)) >> 11) * 0x1.0p-53 - 0.5;
}

struct Sampling {
  int intervals = 1;
  int steps = 2;  // Q per interval
  double jitter = 0;
};

Sampling sampling_of(std::span<const Media* const> media) {
  Sampling s;
  int samples = 1;
  for (const Media* m : media) {
    // POV-Ray ignores the intervals of a medium without a density block (a constant
    // medium renders the same for any; with `density { rgb 1 }` they count).
    if (!m->densities.empty()) s.intervals = std::max(s.intervals, m->intervals);
    samples = std::max(samples, m->samples_min);
    s.jitter = std::max(s.jitter, m->jitter);
  }
  s.steps = std::max(2, samples / 2 + 1);
  return s;
}

// Walks the samples of the segment (media.hpp): calls at(step_length, {three points}) per
// step, in order from the segment's start.
template <class Step>
void for_each_step(const Sampling& s, double length, std::uint64_t seed, Step&& step) {
  const double interval = length / s.intervals;
  const double step_length = interval / s.steps;
  const double spacing = interval / (2.0 * (s.steps + 1));
  std::uint64_t sample = 0;
  for (int i = 0; i < s.intervals; ++i) {
    const double start = i * interval;
    for (int k = 0; k < s.steps; ++k) {
      double at[3];
      for (int j = 0; j < 3; ++j) {
        double d = start + (2 * k + j) * spacing;
        if (s.jitter > 0) d = std::clamp(d + s.jitter * jitter_of(seed, sample) * spacing, 0.0, length);
        ++sample;
        at[j] = d;
      }
      step(step_length, at);
    }
  }
}

Color exp_of(const Color& c) { return Color(std::exp(c.r), std::exp(c.g), std::exp(c.b)); }

}  // namespace

double media_phase(ScatteringType type, double g, double c) {
  switch (type) {
    case ScatteringType::none:
      return 0;
    case ScatteringType::isotropic:
      return 1;
    case ScatteringType::mie_haze:
      return 0.5766 * (1 + 9 * std::pow(0.5 * (1 + c), 8));
    case ScatteringType::mie_murky:
      return 0.4958 * (1 + 50 * std::pow(0.5 * (1 + c), 32));
    case ScatteringType::rayleigh:
      return 0.7992 * (1 + c * c);
    case ScatteringType::henyey_greenstein: {
      const double denominator = 1 + g * g - 2 * g * c;
      return (1 - g * g) / (denominator * std::sqrt(denominator));
    }
  }
  return 0;
}

namespace {

MediaSegment integrate_piece(std::span<const Media* const> media, const Vec3& origin, const Vec3& dir, double length,
                             std::uint64_t seed, MediaLights* lights) {
  MediaSegment out;
  if (media.empty() || !(length > 0)) return out;
  bool scatters = false;
  for (const Media* m : media) scatters |= m->scatters();
  const std::size_t light_count = scatters && lights ? lights->count() : 0;
  const bool photons = scatters && lights && lights->has_photons();
  // The lights that light nothing on this piece (the first 64 lights are asked).
  std::uint64_t dark = 0;
  const Vec3 middle = origin + dir * (0.5 * length);
  for (std::size_t l = 0; l < std::min<std::size_t>(light_count, 64); ++l)
    if (lights->dark(l, middle)) dark |= std::uint64_t{1} << l;
  for_each_step(sampling_of(media), length, seed, [&](double step_length, const double (&at)[3]) {
    Color emitted(0.0), scattered(0.0), extinction(0.0);
    for (double d : at) {
      const Vec3 p = origin + dir * d;
      for (const Media* m : media) {
        const Color density = m->densities.empty() ? Color(1.0) : m->density_at(p);
        if (density.r == 0 && density.g == 0 && density.b == 0) continue;
        emitted += m->emission * density;
        extinction += m->extinction_coefficient() * density;
        if ((light_count == 0 && !photons) || !m->scatters()) continue;
        Color in = photons ? lights->photon_light(p, dir, *m) : Color(0.0);
        for (std::size_t l = 0; l < light_count; ++l) {
          if (l < 64 && (dark >> l & 1)) continue;
          Vec3 to_light;
          const Color light = lights->incoming(l, p, to_light);
          if (max_component(light) <= 0) continue;
          in += light * media_phase(m->scattering_type, m->eccentricity, dot(to_light, dir));
        }
        scattered += in * m->scattering * density;
      }
    }
    out.added += out.transmittance * ((emitted + scattered) * (step_length / 3));
    out.transmittance *= exp_of(extinction * (-step_length / 3));
  });
  return out;
}

}  // namespace

MediaSegment integrate_media(std::span<const Media* const> media, const Vec3& origin, const Vec3& dir, double length,
                             std::uint64_t seed, MediaLights* lights, std::span<const double> cuts) {
  if (cuts.empty()) return integrate_piece(media, origin, dir, length, seed, lights);
  std::array<double, 66> at;
  std::size_t n = 0;
  at[n++] = 0;
  for (double c : cuts)
    if (c > 0 && c < length && n < at.size() - 1) at[n++] = c;
  std::sort(at.begin() + 1, at.begin() + n);
  at[n++] = length;
  MediaSegment out;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (!(at[i + 1] > at[i])) continue;
    // A piece's first sample lies on the beam's surface, where the light's factor is 0:
    // start a hair inside (POV-Ray counts that sample lit: a beam adds its full chord).
    const double nudge = 1e-9 * std::max(1.0, at[i + 1] - at[i]);
    const MediaSegment piece =
        integrate_piece(media, origin + dir * (at[i] + nudge), dir, at[i + 1] - at[i], seed ^ mix64(i), lights);
    out.added += out.transmittance * piece.added;
    out.transmittance *= piece.transmittance;
  }
  return out;
}

int light_boundaries(const Light& light, const Vec3& origin, const Vec3& dir, double length, double (&out)[2]) {
  double a, b, c;
  const Vec3 w = origin - light.position;
  const Vec3& u = light.axis;
  if (light.kind == LightKind::spotlight) {
    // (w·u + s·d·u)² = cos²φ·|w + s·d|² on the cone's forward half (w·u + s·d·u ≥ 0).
    const double k = light.cos_falloff * light.cos_falloff;
    const double du = dot(dir, u), wu = dot(w, u);
    a = du * du - k;
    b = 2 * (du * wu - k * dot(dir, w));
    c = wu * wu - k * dot(w, w);
  } else if (light.kind == LightKind::cylinder) {
    // |w⊥ + s·d⊥|² = R², ⊥ across the axis.
    const Vec3 dp = dir - u * dot(dir, u), wp = w - u * dot(w, u);
    a = dot(dp, dp);
    b = 2 * dot(dp, wp);
    c = dot(wp, wp) - light.beam_falloff * light.beam_falloff;
  } else {
    return 0;
  }
  double roots[2];
  int found = 0;
  if (std::abs(a) < 1e-14) {
    if (b != 0) roots[found++] = -c / b;
  } else {
    const double disc = b * b - 4 * a * c;
    if (disc < 0) return 0;
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    if (q != 0) roots[found++] = c / q;
    roots[found++] = q / a;
  }
  int n = 0;
  for (int i = 0; i < found; ++i) {
    const double s = roots[i];
    if (!(s > 0 && s < length)) continue;
    if (light.kind == LightKind::spotlight && dot(w + dir * s, u) < 0) continue;  // the mirror cone
    out[n++] = s;
  }
  return n;
}

Color media_transmittance(std::span<const Media* const> media, const Vec3& origin, const Vec3& dir, double length,
                          std::uint64_t seed) {
  if (media.empty() || !(length > 0)) return Color(1.0);
  Color depth(0.0);
  for_each_step(sampling_of(media), length, seed, [&](double step_length, const double (&at)[3]) {
    for (double d : at) {
      const Vec3 p = origin + dir * d;
      for (const Media* m : media)
        depth += m->extinction_coefficient() * (m->densities.empty() ? Color(1.0) : m->density_at(p)) * (step_length / 3);
    }
  });
  return exp_of(depth * -1.0);
}

}  // namespace solidray
