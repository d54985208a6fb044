#pragma once

#include "core/vec3.hpp"

namespace solidray {

struct Pattern;

// The raw value, before frequency and wave, of a noise-based pattern (bozo, spotted, marble,
// wood, agate, granite, wrinkles, ripples, waves, crackle) at a point of pattern space.
double noise_pattern_value(const Pattern& pattern, const Vec3& p);

// The sources of ripples and waves (POV-Ray's default number_of_waves: 10): centres on the
// unit sphere, and for waves each source's own frequency factor.
inline constexpr int wave_sources = 10;
Vec3 wave_source(int i);
double wave_frequency(int i);

// crackle's cells: the distances from p to the nearest and second-nearest feature points (one
// pseudo-random point per unit cube).
void crackle_distances(const Vec3& p, double& nearest, double& second);

}  // namespace solidray
