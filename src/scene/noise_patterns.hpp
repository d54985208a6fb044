#pragma once

#include "core/vec3.hpp"
#include "scene/noise.hpp"

namespace solidray {

struct Pattern;

// The raw value, before frequency and wave, of a noise-based pattern (bozo, spotted, marble,
// wood, agate, granite, wrinkles, ripples, waves, crackle) at a point of pattern space.
double noise_pattern_value(const Pattern& pattern, const Vec3& p);

// crackle's cells: the distances from p to the nearest and second-nearest feature points (one
// pseudo-random point per unit cube).
void crackle_distances(const Vec3& p, double& nearest, double& second);

// crackle's value at p: form·(d1, d2, d3), the distances to the three nearest feature points
// (one per unit cube) measured as (|Δx|ᴹ + |Δy|ᴹ + |Δz|ᴹ + |offset|ᴹ)^(1/M) — the offset a
// fourth coordinate — clamped to [0, 1]; with `solid` the noise at the nearest feature point
// instead, one value per cell. Checked against POV-Ray 3.7's statistics over 3000 random
// points (its cells are its own): the means of d1, d2, d3 (0.51, 0.71, 0.84), of d1 under
// metric 1 and 3 (0.73, 0.46), the least d1 with offset 0.5 (0.5002 = √(d1² + 0.25)), and
// solid's spread (mean 0.50, deviation 0.12: noise-like, not uniform).
double crackle_value(const CrackleParams& c, const Vec3& p);

}  // namespace solidray
