#pragma once

#include <cstdint>
#include <span>

#include "core/color.hpp"
#include "core/vec3.hpp"
#include "scene/scene.hpp"

namespace solidray {

// POV-Ray 3.7's rainbow, fitted to its 16-bit linear renders (docs/scene-language.md).
//
// A ray of unit direction d meets a rainbow when the angle θ between d and the rainbow's
// direction lies in [angle − width/2, angle + width/2]; the colour is then the colour map's at
// the index (θ − (angle − width/2)) / width — 0 at the inner ring, 1 at the outer — plus
// jitter·(2u − 1) for a u in [0, 1) hashed from the ray (POV-Ray's is random: uniform within
// ±jitter, the band's edges themselves not jittered).
//
// The arc: φ, the angle around the direction between d and `up` (both taken perpendicular
// to the direction), from 0 to 180°. Within falloff_angle/2 the rainbow is whole; from there
// to arc_angle/2 it fades by 1 − smoothstep (s = 3x² − 2x³ of the share x of the way,
// matched to POV-Ray to 10⁻³); beyond arc_angle/2 it is not met.
//
// What the ray sees: the colour c of its hit at depth d (d = ∞ for a ray that leaves the
// scene) and the map's colour (rgb, filter f, transmit t). The fade w raises the transmit to
// t' = 1 − (1 − t)·w, and with k = max(exp(−d/distance), t'):
//   c·k·((1 − f·(1 − k)) + f·(1 − k)·rgb) + (1 − k)·rgb.
// (Not quite the fog's formula: the filter's share grows with 1 − k. Checked at k = 0.3 and
// 0.34 with filters 0, 0.5 and 1, and on the fading arc over the sky and over a wall at
// depths where exp(−d/distance) and t' each win.)
// Several rainbows the ray meets each give that colour of c, and the ray sees their mean
// (POV-Ray's renders: two overlapping rainbows show the average of what each alone would,
// a third that the ray does not meet changes nothing).
Color apply_rainbows(std::span<const Rainbow> rainbows, const Color& c, const Vec3& dir, double depth,
                     std::uint64_t seed);

}  // namespace solidray
