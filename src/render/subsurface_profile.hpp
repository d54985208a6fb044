#pragma once

// The dipole diffusion profile of Jensen, Marschner, Levoy and Hanrahan, "A Practical Model
// for Subsurface Light Transport" (SIGGRAPH 2001), the model POV-Ray 3.7's subsurface light
// transport is built on. This file is the transport's first part: the profile R_d(r) and its
// integral, free of scene and ray bookkeeping so that tests can check them. Rendering does not
// use it yet (docs/scene-language.md, "Subsurface scattering").
//
// A medium with reduced scattering σs', absorption σa and relative ior η (inside / outside)
// is lit at one surface point; R_d(r) is the radiant exitance at distance r per unit incident
// flux. The diffusion approximation places a positive source at depth z_r = 1/σt' below the
// surface and a negative (virtual) one at height z_v = z_r·(1 + 4A/3) above it, A accounting
// for the internal reflection at the boundary, so that the fluence meets the boundary
// condition; with σt' = σs' + σa, α' = σs'/σt', σtr = √(3σaσt') and d the distances to the two
// sources:
//
//   R_d(r) = α'/(4π) · [ z_r(1 + σtr d_r) e^(−σtr d_r)/d_r³ + z_v(1 + σtr d_v) e^(−σtr d_v)/d_v³ ].
//
// Its integral over the plane, 2π∫R_d(r) r dr, has the closed form
//
//   R_d = α'/2 · (1 + e^(−(4/3)A√(3(1 − α')))) · e^(−√(3(1 − α'))),
//
// the share of the light that comes back out: 1 at α' = 1 (nothing absorbed), falling to 0 as
// α' → 0. Inverting it gives the α' that makes a material as bright as its pigment says.

namespace solidray {

// The diffuse Fresnel reflectance F_dr of a boundary with relative ior eta (Jensen's fit of
// Egan and Hilgeman's polynomial, good for 1 ≤ η ≲ 2; for η < 1 the other branch).
double diffuse_fresnel_reflectance(double eta);

// A = (1 + F_dr)/(1 − F_dr): how much the boundary reflects back in; 1 for a matched boundary.
double boundary_reflection(double eta);

struct DipoleMedium {
  double sigma_s_reduced;  // σs', per scene unit
  double sigma_a;          // σa, per scene unit
  double eta;              // ior inside / outside
};

// R_d(r), per unit area, for r ≥ 0 (finite at r = 0).
double dipole_profile(const DipoleMedium& medium, double r);

// 2π∫₀^∞ R_d(r) r dr in closed form, from the reduced albedo α' and A.
double dipole_total_reflectance(double reduced_albedo, double a);

// The reduced albedo α' in [0, 1] whose total reflectance is `reflectance` (clamped to
// [0, dipole_total_reflectance(1, a)]), by bisection on the monotone closed form.
double reduced_albedo_for(double reflectance, double a);

}  // namespace solidray
