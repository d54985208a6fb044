#pragma once

#include "core/vec3.hpp"

namespace solidray {

struct Pattern;

// The raw value, before frequency and wave, of a noise-based pattern (bozo, spotted, marble,
// wood, agate, granite, wrinkles, ripples, waves, crackle) at a point of pattern space.
double noise_pattern_value(const Pattern& pattern, const Vec3& p);

// crackle's cells: the distances from p to the nearest and second-nearest feature points (one
// pseudo-random point per unit cube).
void crackle_distances(const Vec3& p, double& nearest, double& second);

}  // namespace solidray
