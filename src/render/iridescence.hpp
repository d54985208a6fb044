#pragma once

#include <cmath>
#include <numbers>

#include "core/color.hpp"
#include "core/vec3.hpp"
#include "scene/material.hpp"
#include "scene/noise.hpp"

namespace solidray {

// POV-Ray 3.7's iridescence (`finish { irid { A thickness T turbulence U } }`), fitted to its
// 16-bit linear renders of a diffuse and a phong sphere under parallel lights from several
// directions (to 10⁻⁴ of the light for A from 0.25 to 1.5 and T from 0.05 to 1.3): each
// light's contribution — diffuse and highlights, not ambient — is scaled per channel by
//
//   1 + A·cos(2π·T'·(cos θ_l + cos θ_e)/λ),
//
// θ_l and θ_e the angles of the light and of the eye to the (perturbed) normal, λ the
// channel's `irid_wavelength` (default <0.70, 0.52, 0.48>). The factor is not clamped: with
// A > 1 a light can darken what other lights add, as in POV-Ray.
//
// The film's thickness T' = T·(1 + U·t(p)) varies with the point p by `turbulence U`. In
// POV-Ray's renders t has mean 1.0 and standard deviation 0.56 over a large surface (its
// noise tables are its own, so only that is matched): here t = 1 + 4·Σₖ 0.5ᵏ·(n(2ᵏ·p) − ½)
// over five octaves of solidray's noise n (standard deviation 0.125, so t's is 0.58).
inline double irid_thickness_at(const Finish& finish, const Vec3& p) {
  if (finish.irid_turbulence == 0) return finish.irid_thickness;
  double sum = 0, weight = 1, scale = 1;
  for (int k = 0; k < 5; ++k, weight *= 0.5, scale *= 2) sum += weight * (noise(p * scale) - 0.5);
  return finish.irid_thickness * (1 + finish.irid_turbulence * (1 + 4 * sum));
}

// The factor for one light; cos_light and cos_eye are taken by their size.
inline Color irid_factor(const Finish& finish, double thickness, double cos_light, double cos_eye,
                         const Color& wavelength) {
  const double phase = 2 * std::numbers::pi * thickness * (std::abs(cos_light) + std::abs(cos_eye));
  return Color(1 + finish.irid * std::cos(phase / wavelength.r), 1 + finish.irid * std::cos(phase / wavelength.g),
               1 + finish.irid * std::cos(phase / wavelength.b));
}

}  // namespace solidray
