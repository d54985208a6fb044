#pragma once

#include "core/vec3.hpp"

namespace solidray {

// Solid noise for the noise-based patterns, written from Perlin's published gradient noise
// ("Improving Noise", SIGGRAPH 2002): a pseudo-random gradient at each integer lattice point,
// the dot products with the offsets to the eight corners blended by the quintic fade
// 6t⁵ − 15t⁴ + 10t³. The permutation is solidray's own (a fixed-seed shuffle), not POV-Ray's
// tables, so patterns match POV-Ray's renders in character (range, feature size, how
// turbulence folds them), not pixel for pixel.

// Signed gradient noise, 0 at every lattice point, roughly in [−1, 1].
double gradient_noise(const Vec3& p);

// POV-Ray's noise character: in [0, 1], centred on 0.5, features about one unit across.
// The signed noise is scaled so that its spread matches POV-Ray's default noise generator
// (a standard deviation of about 0.125).
double noise(const Vec3& p);

// Vector noise: three decorrelated signed noises, each roughly in [−1, 1].
Vec3 vector_noise(const Vec3& p);

// Octaves of noise for turbulence, as Perlin defined them: octave k is sampled at λᵏ·p and
// weighted by ωᵏ (k = 0 … octaves−1).
struct TurbulenceParams {
  int octaves = 6;
  double omega = 0.5;
  double lambda = 2.0;
  bool operator==(const TurbulenceParams&) const = default;
};

// Scalar turbulence Σ ωᵏ·|n(λᵏ p)| of the signed noise n: ≥ 0, folded at the noise's zero
// crossings (the creases that marble's veins come from).
double turbulence(const Vec3& p, const TurbulenceParams& params);

// Vector turbulence Σ ωᵏ·vector_noise(λᵏ p): the displacement of `turbulence <t>`.
Vec3 vector_turbulence(const Vec3& p, const TurbulenceParams& params);

// crackle's `form <a, b, c>`, `metric M`, `offset F` and `solid` (POV-Ray's defaults).
struct CrackleParams {
  Vec3 form{-1, 1, 0};
  double metric = 2;
  double offset = 0;
  bool solid = false;
  bool operator==(const CrackleParams&) const = default;
};

// A pseudo-random point in the unit cube [0, 1)³ for the integer cell (i, j, k) and a salt:
// the feature points of crackle and the wave sources of ripples and waves.
Vec3 cell_point(long long i, long long j, long long k, unsigned salt = 0);

}  // namespace solidray
