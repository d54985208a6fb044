#pragma once

#include <span>

#include "core/color.hpp"
#include "core/vec3.hpp"
#include "scene/scene.hpp"

namespace solidray {

// POV-Ray 3.7's fog, fitted to its renders (docs/scene-language.md has the numbers).
//
// A fog of distance D dims what a ray sees over a segment of length d by the share
// k = exp(−τ) that passes it, τ the optical depth:
//   constant fog (fog_type 1):  τ = d / D;
//   ground fog (fog_type 2):    τ = (d / D) · mean density over the heights the segment spans,
//     the density at height h = dot(p, up) being 1 at or below fog_offset and
//     1 / (1 + ((h − fog_offset) / fog_alt)²) above it (POV-Ray's documentation writes
//     1 / (1 + x)², which its renders do not follow). Its integral has the closed form
//     H(h) = h below the offset, offset + alt·atan((h − offset)/alt) above, so the mean over
//     heights h₁ … h₂ is (H(h₂) − H(h₁)) / (h₂ − h₁).
// A ray that leaves the scene has d = ∞: k = 0 (a ground fog's k stays positive for a ray
// that climbs out of it: τ = (H(∞) − H(h₁)) / (D · dot(dir, up))).

//
// Turbulence (fitted in its form, matched only statistically: solidray's noise is its own).
// POV-Ray's renders show τ scaled by 1 − exp(−d/D)·min(1, turb_depth·N), for both fog types:
// the thinning is proportional to turb_depth (0 leaves the fog as it is) until the stirred τ
// reaches its floor τ·(1 − exp(−d/D)), and rays that leave the scene (d = ∞) are not stirred.
// N is a turbulence value of the segment's midpoint m taken at amount ⊙ m (the amount scales
// the noise's frequency, not its strength; doubling m and halving the amount gives POV-Ray's
// same N to 4 digits): Σₖ ωᵏ·nₖ over the octaves, nₖ a noise in [0, 1] at λᵏ·amount ⊙ m
// (one octave: mean 0.52, standard deviation 0.23, clamped at 0 and 1; six octaves with
// ω = 0.5: mean 1.0, deviation 0.27). The fog's transformations do not move it. solidray's
// nₖ is its own gradient noise spread to that deviation, so the wisps match POV-Ray's in
// strength and size, not in place.

// The share of light that passes `fog` along the segment from `origin` in the unit direction
// `dir` of length `depth` (∞ for a ray that leaves the scene), before the fog colour's
// transmit (see apply_fogs).
double fog_transmittance(const Fog& fog, const Vec3& origin, const Vec3& dir, double depth);

// The colour c seen at the end of that segment as the fogs show it. Each fog i lets through
// kᵢ = max(its transmittance, its colour's transmit tᵢ), tinted by (1 − fᵢ) + fᵢ·rgbᵢ (its
// filter fᵢ), and adds (1 − kᵢ)·rgbᵢ. The fogs do not dim one another's colour (POV-Ray's
// sum, checked with two fogs):
//   c' = c · Πᵢ kᵢ·((1 − fᵢ) + fᵢ·rgbᵢ) + Σᵢ (1 − kᵢ)·rgbᵢ.
Color apply_fogs(std::span<const Fog> fogs, const Color& c, const Vec3& origin, const Vec3& dir, double depth);

}  // namespace solidray
