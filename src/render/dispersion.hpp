#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/color.hpp"

namespace solidray {

// POV-Ray 3.7's dispersion (`interior { ior I dispersion D dispersion_samples N }`),
// measured through a prism with 16-bit linear renders: a ray that refracts into or out of a
// dispersive interior is split into N rays, one per band of the visible spectrum (380 …
// 730 nm in N equal bands, band 0 the violet end). Band k is traced with its own ior and
// its result tinted with the band's colour (dispersion_hue); the tints add up to (nearly)
// white, so a dispersive object seen head-on looks as a plain one.
//
// Band k's ior is geometric in the wavelength about the nominal ior, which the middle of
// the spectrum keeps: with x = (k + ½)/N the band's centre (0 … 1 from violet to red;
// spectral_band below),
//
//   ior_k = I · D^(½ − x),
//
// so the extreme violet and red ends (x = 0 and 1) would refract at iors whose ratio is D;
// the samples' centres span D^(1 − 1/N). Measured for I = 1.5, D = 1.2 and N = 2, 3, 7, 140
// to 10⁻⁴ of the ior. A ray once split keeps its band: every dispersive interior it meets
// later refracts it at that band's ior for its own D, and does not split it again.
inline double dispersed_ior(double ior, double dispersion, double x) { return ior * std::pow(dispersion, 0.5 - x); }

// Band k of n as a ray carries it (RayState::spectral_band): its centre (k + ½)/n as a
// multiple of 2⁻¹⁶, never 0 (white). The middle band of an odd count is exactly ½.
inline std::uint16_t spectral_band(int band, int bands) {
  const double x = (band + 0.5) / bands * 65536.0;
  return static_cast<std::uint16_t>(std::clamp(std::lround(x), 1l, 65535l));
}
inline double spectral_position(std::uint16_t band) { return band * 0x1p-16; }

// The colour of band `band` of `bands`: the part of the spectrum's colour that lies in it
// (render/dispersion.cpp's measured table, integrated over the band). Σ over the bands is
// spectrum_total() for every N.
Color dispersion_hue(int band, int bands);

// The whole spectrum's colour, <0.9938, 1, 0.9962> (POV-Ray's tints sum to this, not to
// exact white).
Color spectrum_total();

}  // namespace solidray
