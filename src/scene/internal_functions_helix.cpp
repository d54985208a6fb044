// functions.inc's coils: f_helix1, f_helix2, f_spiral and f_helical_torus, as POV-Ray 3.7
// evaluates them. They are not true distances to a swept tube: each measures the point's
// offset from the coil in a simple local frame (vertical, horizontal or radial, as below)
// with the cross-section's norm, which is what POV-Ray's values show (measured at random
// points to 1e-9).

#include <algorithm>
#include <cmath>

#include "scene/internal_functions_families.hpp"

namespace solidray::internal_functions {

namespace {

// The cross-section types of the coils: the p-norm of (u, v) with p = 2/c, so that c = 0 is
// the square (max |u|, |v|), 1 the circle, 2 the diamond (|u| + |v|) and 3 the concave
// diamond; the values between round them off.
double cross_section(double u, double v, double c) {
  u = std::abs(u);
  v = std::abs(v);
  if (c == 0) return std::max(u, v);
  if (c == 1) return std::sqrt(u * u + v * v);
  if (c == 2) return u + v;
  const double p = 2 / c;
  return std::pow(std::pow(u, p) + std::pow(v, p), c / 2);
}

// x reduced into [−period/2, period/2).
double wrap(double x, double period) { return x - period * std::floor(x / period + 0.5); }

}  // namespace

// f_helix1(x, y, z, n, k, r, R, s, c, angle): n helices of radius R, each turning by k radians
// per unit of height, with tubes of radius r. At the point's azimuth θ = atan2(z, x) the
// nearest helix passes at the height where k·y + θ ≡ π/n (mod 2π/n); the cross-section is
// measured in the radial plane: u = √(x² + z²) − R across, v = (that height offset) / s up,
// (u, v) turned by `angle` degrees, and the value is min(norm(u, v), √(x² + z²) + R) − r
// (the cap is the distance across the axis, beyond which POV-Ray stops caring).
double helix1(const double* a) {
  const double n = a[3], k = a[4], r = a[5], R = a[6], s = a[7], c = a[8];
  const double rho = std::sqrt(a[0] * a[0] + a[2] * a[2]);
  const double phase = wrap(k * a[1] + std::atan2(a[2], a[0]) - M_PI / n, 2 * M_PI / n);
  const double u0 = rho - R, v0 = phase / k / s;
  const double t = a[9] * (M_PI / 180), ct = std::cos(t), st = std::sin(t);
  const double d = cross_section(u0 * ct - v0 * st, u0 * st + v0 * ct, c);
  return std::min(d, rho + R) - r;
}

// f_helix2(x, y, z, -, k, r, R, -, c, -): one coil of radius R turning by k radians per unit
// of height, measured in the horizontal plane: (x, z) turned by −k·y about y, less (R, 0),
// under the cross-section's norm, less r. POV-Ray 3.7 ignores P0, P4 and the rotation angle.
double helix2(const double* a) {
  const double k = a[4], r = a[5], R = a[6], c = a[8];
  const double t = k * a[1], ct = std::cos(t), st = std::sin(t);
  const double u = a[0] * ct + a[2] * st - R, w = -a[0] * st + a[2] * ct;
  return cross_section(u, w, c) - r;
}

// f_spiral(x, y, z, p, r, D, -, -, c): a flat Archimedean spiral about y whose turns lie p
// apart (r = p·(½ − θ/2π) + p·j at azimuth θ = atan2(z, x)), with tubes of radius r, cut
// off by a sphere of radius D (POV-Ray's "outer diameter" acts as a radius): the radial
// offset from the nearest turn and y under the cross-section's norm (capped, like f_helix1's,
// at the distance from the centre), less r, or the distance outside the sphere where that
// is larger.
double spiral(const double* a) {
  const double p = a[3], r = a[4], D = a[5], c = a[8];
  const double x = a[0], y = a[1], z = a[2];
  const double rho = std::sqrt(x * x + z * z);
  const double u = wrap(rho + p * std::atan2(z, x) / (2 * M_PI) - p / 2, p);
  const double centre = std::sqrt(rho * rho + y * y);
  const double coil = std::min(cross_section(u, y, c), centre) - r;
  return std::max(coil, centre - D);
}

// f_helical_torus(x, y, z, R, N, T, F, t, r, F2, gp, ga, gph): a torus (major radius R about
// the y axis) wound with N loops, as POV-Ray 3.7 evaluates it (measured piece by piece; 300
// random points match to 1e-9). With ρ = √(x² + z²), the distance from the ring
// d = √((ρ − R)² + y²), the azimuth θ = atan2(x, z) and the angle around the ring's
// cross-section φ = atan2(R − ρ, y):
//  - the loops sit at the azimuths (k + ½)·2π/N + T·φ/N: circles of radius r around the ring
//    for T = 0, each twisting into the T-th next one for T > 0; Δ is the azimuth offset from
//    the nearest, and W = √((d − r)² + F2·(N·Δ)²) the (scaled) distance from it;
//  - grooves: G = cos(gp·β + gph·θ), with β = atan2(ga·N·Δ, d − r) the angle around the
//    loop (ga stretches it along the ring), thin the loops to F·G;
//  - the value is min(d + r − F·G, W − F·G, ρ + R − r) − t: the central torus (of minor
//    radius −r where r < 0), the loops, and the vertical column that replaces them as r grows.
double helical_torus(const double* a) {
  const double x = a[0], y = a[1], z = a[2], R = a[3], N = a[4], T = a[5], F = a[6], t = a[7];
  const double r = a[8], F2 = a[9], gp = a[10], ga = a[11], gph = a[12];
  const double rho = std::sqrt(x * x + z * z), d = std::hypot(rho - R, y);
  const double theta = std::atan2(x, z), phi = std::atan2(R - rho, y);
  // N·Δ, the offset in units of the loops' spacing. For N = 0 its limit as N → 0,
  // wrap(−(π + T·φ), 2π), which is what POV-Ray gives (measured: 0 loops leave the central
  // torus, the column and a loop term that does not depend on the azimuth).
  double scaled_offset;
  if (N == 0) {
    scaled_offset = wrap(-(M_PI + T * phi), 2 * M_PI);
  } else {
    const double spacing = 2 * M_PI / N;
    scaled_offset = N * wrap(theta - (spacing / 2 + T * phi / N), spacing);
  }
  const double W = std::sqrt((d - r) * (d - r) + F2 * scaled_offset * scaled_offset);
  const double fatness = F * std::cos(gp * std::atan2(ga * scaled_offset, d - r) + gph * theta);
  return std::min({d + r - fatness, W - fatness, rho + R - r}) - t;
}

}  // namespace solidray::internal_functions
