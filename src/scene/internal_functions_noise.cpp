// functions.inc's fractal noises: f_ridged_mf and f_hetero_mf, written from Musgrave's
// published multifractals ("Texturing & Modeling: A Procedural Approach", ch. 16), and
// f_ridge, whose arrangement was measured, all on solidray's noise. That noise is not
// POV-Ray's lattice (scene/noise.hpp), so these match POV-Ray 3.7's in character (ranges,
// how the parameters shape them, as measured at 400 points), not in value. The signed noise is 2·noise − 1, POV-Ray's f_snoise3d, in
// [−1, 1]; the noise generator parameter is ignored (solidray has one).

#include <algorithm>
#include <cmath>

#include "scene/internal_functions_families.hpp"
#include "scene/noise.hpp"

namespace solidray::internal_functions {

namespace {

double signed_noise(const Vec3& p) { return 2 * noise(p) - 1; }

// POV-Ray's octave counts are floats; whole octaves are summed, a fraction adds that share
// of the next one (as Musgrave's code does). At most 64 octaves are looked at.
int whole_octaves(double octaves) { return static_cast<int>(std::clamp(std::floor(octaves), 0.0, 64.0)); }

}  // namespace

// f_ridged_mf(x, y, z, H, lacunarity, octaves, offset, gain, -): Musgrave's ridged
// multifractal. s₀ = (offset − |n(p)|)², and octave i (frequency λⁱ, amplitude λ^(−iH)) adds
// sᵢ = (offset − |n(λⁱp)|)²·clamp(gain·sᵢ₋₁, 0, 1): ridges where the noise crosses zero,
// rougher the higher they are. In [0, offset²·Σ λ^(−iH)]; POV-Ray's values span about the same.
double ridged_mf(const double* a) {
  const double H = a[3], lacunarity = a[4], offset = a[6], gain = a[7];
  const int octaves = std::max(whole_octaves(a[5]), 1);
  Vec3 p(a[0], a[1], a[2]);
  double signal = offset - std::abs(signed_noise(p));
  signal *= signal;
  // The amplitudes λ^(−iH) as a running product of λ^(−H): one pow a call, not one an octave
  // (pow was 15% of advanced/benchmark's time); they agree with pow to a few ulps.
  const double amplitude_step = std::pow(lacunarity, -H);
  double result = signal, amplitude = 1;
  for (int i = 1; i < octaves; ++i) {
    p = p * lacunarity;
    amplitude *= amplitude_step;
    const double weight = std::clamp(signal * gain, 0.0, 1.0);
    signal = offset - std::abs(signed_noise(p));
    signal *= signal * weight;
    result += signal * amplitude;
  }
  return result;
}

// f_hetero_mf(x, y, z, H, lacunarity, octaves, offset, T, -): Musgrave's heterogeneous terrain.
// v₀ = offset + n(p), and octave i adds (offset + n(λⁱp))·λ^(−iH)·vᵢ₋₁: detail grows with
// altitude. POV-Ray 3.7's values do not depend on T (measured), so neither do these.
double hetero_mf(const double* a) {
  const double H = a[3], lacunarity = a[4], octaves = std::clamp(a[5], 0.0, 64.0), offset = a[6];
  const int whole = whole_octaves(octaves);
  Vec3 p(a[0], a[1], a[2]);
  const double amplitude_step = std::pow(lacunarity, -H);  // λ^(−iH) as in ridged_mf
  double value = offset + signed_noise(p), amplitude = 1;
  for (int i = 1; i <= whole; ++i) {
    p = p * lacunarity;
    amplitude *= amplitude_step;
    const double increment = (signed_noise(p) + offset) * amplitude * value;
    if (i < whole) {
      value += increment;
    } else {
      value += (octaves - whole) * increment;  // the fractional last octave
    }
  }
  return value;
}

// f_ridge(x, y, z, λ, octaves, ω, offset, ridge, -): a weighted mean of folded noise over
// octaves at frequencies λⁱ with weights ωⁱ (a fractional last octave counts with that
// share of its weight). Each octave's noise n in [0, 1] is folded about `ridge`,
// t = 1 − |n − ridge| / max(ridge, 1 − ridge) (1 at n = ridge, falling linearly both ways:
// for ridge = 0.5 sharp ridges where the noise crosses its middle; for ridge ≥ 1 just
// n / ridge), then shifted by the offset: ((1 − offset) − t) / max(offset, 1 − offset). This
// is POV-Ray 3.7's arrangement exactly, measured against its own noise (f_noise_generator
// at the octaves' points, to 1e-9); the noise is solidray's, so the values differ.
double ridge(const double* a) {
  const double lambda = a[3], omega = a[5], offset = a[6], fold = a[7];
  const double octaves = std::clamp(a[4], 1.0, 64.0);
  const double fold_scale = std::max(fold, 1 - fold), offset_scale = std::max(offset, 1 - offset);
  Vec3 p(a[0], a[1], a[2]);
  double sum = 0, weights = 0, weight = 1;
  for (int i = 0; i < 64 && i < octaves; ++i) {
    const double share = std::min(octaves - i, 1.0);  // the last octave's fraction
    const double t = 1 - std::abs(noise(p) - fold) / fold_scale;
    sum += share * weight * ((1 - offset) - t) / offset_scale;
    weights += share * weight;
    p = p * lambda;
    weight *= omega;
  }
  return sum / weights;
}

}  // namespace solidray::internal_functions
