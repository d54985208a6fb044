// functions.inc's algebraic surfaces: polynomials in x, y, z (and their parameters), each
// as POV-Ray 3.7 evaluates it. The formulas are the classic surfaces' equations; where
// POV-Ray arranges them its own way (which axis is which, which constant goes where) the
// arrangement was measured: POV-Ray's values at lattice points were fitted by polynomials
// (tools/probe-internal-functions) and then checked at random points to 1e-9.
//
// Almost all of them return the field strength P0 times the polynomial, clamped to ±10:
// POV-Ray caps these fields so that points far from the surface all have the same value.
// The "_2d" ones are plane curves f(u, v) = 0 in their own (u, v) plane, extruded along z or,
// with the SOR switch on, swept around the y axis (sweep_2d below).

#include "scene/internal_functions_families.hpp"

#include <algorithm>
#include <cmath>

namespace solidray::internal_functions {

namespace {

// The clamp POV-Ray applies to the algebraic fields.
double limit10(double v) { return std::clamp(v, -10.0, 10.0); }

double sq(double v) { return v * v; }

}  // namespace

// The point at which a "_2d" curve is evaluated. sor > 0: the surface of revolution about
// y, u = √(x² + z²) − offset, v = y, then (u, v) turned by `angle` degrees about the z axis;
// otherwise the curve is extruded along z: (u, v) = (x, y).
Point2 sweep_2d(const double* a, double sor, double offset, double angle) {
  if (!(sor > 0)) return {a[0], a[1]};
  const double u = std::sqrt(a[0] * a[0] + a[2] * a[2]) - offset, v = a[1];
  const double t = angle * (M_PI / 180), c = std::cos(t), s = std::sin(t);
  return {u * c - v * s, u * s + v * c};
}

namespace {

// The curves of f_algbr_cyl1…4, in the (u, v) plane (P1: the field limit they are clamped to).
double algbr_cyl(const double* a, double curve) {
  return std::clamp(a[3] * curve, -a[4], a[4]);
}

}  // namespace

// v² = u² − |u|³: a figure of eight.
double algbr_cyl1(const double* a) {
  const auto [u, v] = sweep_2d(a, a[5], a[6], a[7]);
  const double u2 = u * u;
  return algbr_cyl(a, v * v + u2 * std::abs(u) - u2);
}

// 2v³ + 3u²v = v⁴ + v² + 2u⁴.
double algbr_cyl2(const double* a) {
  const auto [u, v] = sweep_2d(a, a[5], a[6], a[7]);
  const double u2 = u * u, v2 = v * v;
  return algbr_cyl(a, 2 * v2 * v + 3 * u2 * v - v2 * v2 - v2 - 2 * u2 * u2);
}

// uv² + 2u²v = u²v² + v² + u⁴.
double algbr_cyl3(const double* a) {
  const auto [u, v] = sweep_2d(a, a[5], a[6], a[7]);
  const double u2 = u * u, v2 = v * v;
  return algbr_cyl(a, u * v2 + 2 * u2 * v - u2 * v2 - v2 - u2 * u2);
}

// v³ − 3u²v = (u² + v²)² (a trefoil).
double algbr_cyl4(const double* a) {
  const auto [u, v] = sweep_2d(a, a[5], a[6], a[7]);
  const double u2 = u * u, v2 = v * v;
  return algbr_cyl(a, v2 * v - 3 * u2 * v - sq(u2 + v2));
}

// The bicorn, swept about y (r² = x² + z², P1 = a): y²(a² − r²) = (r² + 2ay − a²)².
double bicorn(const double* a) {
  const double y = a[1], r2 = a[0] * a[0] + a[2] * a[2], s = a[4];
  return limit10(a[3] * (y * y * (s * s - r2) - sq(r2 + 2 * s * y - s * s)));
}

// The bifolia, swept about y (P1 = a): (x² + y² + z²)² = a·y·(x² + z²).
double bifolia(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
  return limit10(a[3] * (a[4] * a[1] * (x2 + z2) - sq(x2 + y2 + z2)));
}

// The crossed trough y = x²z².
double crossed_trough(const double* a) {
  return limit10(a[3] * (a[0] * a[0] * a[2] * a[2] - a[1]));
}

// A cubic saddle z = x³ − y³.
double cubic_saddle(const double* a) {
  const double x = a[0], y = a[1];
  return limit10(-a[3] * (x * x * x - y * y * y - a[2]));
}

// The cushion: x² + y² − 2z² + 2z³ + 2y²z − z⁴ − y²z² − y⁴ + x²z² − 2x²y² − x⁴ = 0.
// f_odd is the same polynomial in POV-Ray 3.7.
double cushion(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z = a[2], z2 = z * z;
  return limit10(a[3] * (x2 + y2 - 2 * z2 + 2 * z2 * z + 2 * y2 * z - z2 * z2 - y2 * z2 - y2 * y2 +
                         x2 * z2 - 2 * x2 * y2 - x2 * x2));
}

// The devil's curve swept about y: y⁴ − 0.25y² = (x² + z²)² − 0.36x².
double devils_curve(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
  return limit10(a[3] * (y2 * y2 - 0.25 * y2 - sq(x2 + z2) + 0.36 * x2));
}

// The devil's curve (P1 = a, P2 = b): v⁴ − b²v² = u⁴ − a²u².
double devils_curve_2d(const double* a) {
  const auto [u, v] = sweep_2d(a, a[6], a[7], a[8]);
  const double u2 = u * u, v2 = v * v;
  return limit10(a[3] * (v2 * v2 - a[5] * a[5] * v2 - u2 * u2 + a[4] * a[4] * u2));
}

// The folium (P1 = n, the neck, P2 = d, the divergence), swept about x (r² = y² + z²):
// (4n − d)·x·r² = r² + (d + 1)x².
double folium_surface(const double* a) {
  const double x = a[0], r2 = a[1] * a[1] + a[2] * a[2], n = a[4], d = a[5];
  return limit10(a[3] * (r2 + (d + 1) * x * x - (4 * n - d) * x * r2));
}

// The same curve in the (u, v) plane: (4n − d)·u·v² = v² + (d + 1)u².
double folium_surface_2d(const double* a) {
  const auto [u, v] = sweep_2d(a, a[6], a[7], a[8]);
  const double n = a[4], d = a[5];
  return limit10(a[3] * ((4 * n - d) * u * v * v - v * v - (d + 1) * u * u));
}

// The glob: y² + z² = 0.5x⁵ + 0.5x⁴ (x⁴ + x⁵ would go off to infinity without a container).
double glob(const double* a) {
  const double x = a[0], x4 = x * x * x * x;
  return limit10(a[3] * (0.5 * x4 * x + 0.5 * x4 - a[1] * a[1] - a[2] * a[2]));
}

// The heart: (2x² + y² + z² − 1)³ = 0.1x²z³ + y²z³.
double heart(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z = a[2], z3 = z * z * z;
  const double k = 2 * x2 + y2 + z * z - 1;
  return limit10(-a[3] * (k * k * k - 0.1 * x2 * z3 - y2 * z3));
}

// Hunt's surface: 4(x² + y² + z² − 13)³ + 27(3x² + y² − 4z² − 12)² = 0.
double hunt_surface(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
  const double k = x2 + y2 + z2 - 13;
  return limit10(-a[3] * (4 * k * k * k + 27 * sq(3 * x2 + y2 - 4 * z2 - 12)));
}

// The hyperbolic torus (P1 = R, P2 = r): (x² + y² − z² + R² − r²)² = 4R²(x² − z²).
double hyperbolic_torus(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2], R2 = a[4] * a[4];
  return limit10(a[3] * (4 * R2 * (x2 - z2) - sq(x2 + y2 - z2 + R2 - a[5] * a[5])));
}

// The kampyle of Eudoxus (P1 = a, the dimple, P2 = b, the closeness): b²x⁴ = a²b²x² + y² + z².
double kampyle_of_eudoxus(const double* a) {
  const double x2 = a[0] * a[0], b2 = a[5] * a[5];
  return limit10(a[3] * (b2 * x2 * x2 - a[4] * a[4] * b2 * x2 - a[1] * a[1] - a[2] * a[2]));
}

// Its curve in the (u, v) plane, with POV-Ray's own scaling: b²u⁴ = a·b³·u² + v².
double kampyle_of_eudoxus_2d(const double* a) {
  const auto [u, v] = sweep_2d(a, a[6], a[7], a[8]);
  const double u2 = u * u, b = a[5];
  return limit10(a[3] * (b * b * u2 * u2 - a[4] * b * b * b * u2 - v * v));
}

// The figure-8 Klein bottle (ρ² = x² + y² + z²):
// (ρ² + 2y − 1)((ρ² − 2y − 1)² − 8z²) + 16xz(ρ² − 2y − 1) = 0.
double klein_bottle(const double* a) {
  const double x = a[0], y = a[1], z = a[2], r2 = x * x + y * y + z * z;
  const double m = r2 - 2 * y - 1;
  return limit10(-a[3] * ((r2 + 2 * y - 1) * (m * m - 8 * z * z) + 16 * x * z * m));
}

// Kummer's quartic: x⁴ + y⁴ + z⁴ − (x² + y² + z²) − (x²y² + x²z² + y²z²) + 1 = 0.
double kummer_surface_v1(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
  return limit10(
      -a[3] * (x2 * x2 + y2 * y2 + z2 * z2 - (x2 + y2 + z2) - (x2 * y2 + x2 * z2 + y2 * z2) + 1));
}

// Its family: x⁴ + y⁴ + z⁴ + P1(x² + y² + z²) + P2(x²y² + x²z² + y²z²) + P3·xyz − 1 = 0.
double kummer_surface_v2(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
  return limit10(-a[3] * (x2 * x2 + y2 * y2 + z2 * z2 + a[4] * (x2 + y2 + z2) +
                          a[5] * (x2 * y2 + x2 * z2 + y2 * z2) + a[6] * a[0] * a[1] * a[2] - 1));
}

// The lemniscate of Gerono swept about x: x⁴ = x² − y² − z².
double lemniscate_of_gerono(const double* a) {
  const double x2 = a[0] * a[0];
  return limit10(-a[3] * (x2 * x2 - x2 + a[1] * a[1] + a[2] * a[2]));
}

// Its curve (P1 = a, the size, P2 = b, the width): b²u⁴ = a²b²u² − v².
double lemniscate_of_gerono_2d(const double* a) {
  const auto [u, v] = sweep_2d(a, a[6], a[7], a[8]);
  const double u2 = u * u, b2 = a[5] * a[5];
  return limit10(a[3] * (a[4] * a[4] * b2 * u2 - b2 * u2 * u2 - v * v));
}

// The mitre: 4x²(x² + y² + z²) = y²(1 − y² − z²).
double mitre(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
  return limit10(a[3] * (y2 * (1 - y2 - z2) - 4 * x2 * (x2 + y2 + z2)));
}

// The nodal cubic (the folium of Descartes extruded along x): y³ + z³ = 6yz.
double nodal_cubic(const double* a) {
  const double y = a[1], z = a[2];
  return limit10(-a[3] * (y * y * y + z * z * z - 6 * y * z));
}

// The ovals of Cassini swept about y (P1 = R, P2 = the filling f, P3 = the thickness t):
// (x² + y² + z² + R²)² = t·R²(x² + z²) + f² (t = 4 gives Cassini's ovals).
double ovals_of_cassini(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2], R2 = a[4] * a[4];
  return limit10(a[3] * (a[5] * a[5] + a[6] * R2 * (x2 + z2) - sq(x2 + y2 + z2 + R2)));
}

// The paraboloid y = x² + z².
double paraboloid(const double* a) {
  return limit10(-a[3] * (a[0] * a[0] + a[2] * a[2] - a[1]));
}

// The parabolic torus (P1 = R, P2 = r): (x² + y² − z)² + (R² − r²)(y² + R² − r²) = (R² + r²)(x² − z).
double parabolic_torus(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z = a[2];
  const double R2 = a[4] * a[4], r2 = a[5] * a[5], d = R2 - r2;
  return limit10(a[3] * ((R2 + r2) * (x2 - z) - sq(x2 + y2 - z) - d * (y2 + d)));
}

// The pillow: x⁴ + y⁴ + z⁴ = x² + y² + z².
double pillow(const double* a) {
  const double x2 = a[0] * a[0], y2 = a[1] * a[1], z2 = a[2] * a[2];
  return limit10(a[3] * (x2 * x2 + y2 * y2 + z2 * z2 - (x2 + y2 + z2)));
}

// The piriform swept about x: x⁴ − x³ + y² + z² = 0.
double piriform(const double* a) {
  const double x = a[0], x2 = x * x;
  return limit10(a[3] * (x2 * x2 - x2 * x + a[1] * a[1] + a[2] * a[2]));
}

// Its curve (P1 = a, P2 = b, P3 = c, the fatness): c²(b·u⁴ + a·u³) = v².
double piriform_2d(const double* a) {
  const auto [u, v] = sweep_2d(a, a[7], a[8], a[9]);
  const double u3 = u * u * u;
  return limit10(a[3] * (a[6] * a[6] * (a[5] * u3 * u + a[4] * u3) - v * v));
}

// The quartic paraboloid y = x⁴ + z⁴.
double quartic_paraboloid(const double* a) {
  const double x2 = a[0] * a[0], z2 = a[2] * a[2];
  return limit10(-a[3] * (x2 * x2 + z2 * z2 - a[1]));
}

// The quartic saddle y = x⁴ − z⁴.
double quartic_saddle(const double* a) {
  const double x2 = a[0] * a[0], z2 = a[2] * a[2];
  return limit10(-a[3] * (x2 * x2 - z2 * z2 - a[1]));
}

// The quartic cylinder, an egg on a tube (P1 = a, P2 = b): (x² + z²)(y² + b²) = a²b².
double quartic_cylinder(const double* a) {
  const double r2 = a[0] * a[0] + a[2] * a[2], b2 = a[5] * a[5];
  return limit10(a[3] * (a[4] * a[4] * b2 - r2 * (a[1] * a[1] + b2)));
}

// Steiner's Roman surface: x²y² + x²z² + y²z² + xyz = 0.
double steiners_roman(const double* a) {
  const double x = a[0], y = a[1], z = a[2], x2 = x * x, y2 = y * y, z2 = z * z;
  return limit10(-a[3] * (x2 * y2 + x2 * z2 + y2 * z2 + x * y * z));
}

// The strophoid swept about x (P1 = a, the bulb, P2 = b, the sharpness, P3 = c, the fatness;
// r² = y² + z²): c²x³ + a·c²x² + x·r² = b·r².
double strophoid(const double* a) {
  const double x = a[0], r2 = a[1] * a[1] + a[2] * a[2], c2 = a[6] * a[6];
  return limit10(a[3] * (c2 * x * x * (x + a[4]) + x * r2 - a[5] * r2));
}

// Its curve: c²u³ + a·c²u² + u·v² = b·v².
double strophoid_2d(const double* a) {
  const auto [u, v] = sweep_2d(a, a[7], a[8], a[9]);
  const double c2 = a[6] * a[6], v2 = v * v;
  return limit10(a[3] * (c2 * u * u * (u + a[4]) + u * v2 - a[5] * v2));
}

// The torus as a quartic (P1 = R, P2 = r): (x² + y² + z² + R² − r²)² = 4R²(x² + z²).
double torus2(const double* a) {
  const double x2 = a[0] * a[0], z2 = a[2] * a[2], R2 = a[4] * a[4];
  return limit10(-a[3] * (sq(x2 + a[1] * a[1] + z2 + R2 - a[5] * a[5]) - 4 * R2 * (x2 + z2)));
}

// The torus gumdrop: 4(x⁴ + (y² + z²)²) + 17x²(y² + z²) − 20(x² + y² + z²) + 17 = 0.
double torus_gumdrop(const double* a) {
  const double x2 = a[0] * a[0], r2 = a[1] * a[1] + a[2] * a[2];
  return limit10(-a[3] * (4 * (x2 * x2 + r2 * r2) + 17 * x2 * r2 - 20 * (x2 + r2) + 17));
}

// Whitney's umbrella: x² = y·z².
double umbrella(const double* a) {
  return limit10(-a[3] * (a[0] * a[0] - a[1] * a[2] * a[2]));
}

// The witch of Agnesi swept about y (P1 = a): y(x² + z² + a) = a.
double witch_of_agnesi(const double* a) {
  return limit10(-a[3] * (a[1] * (a[0] * a[0] + a[2] * a[2] + a[4]) - a[4]));
}

// Its curve (P1 = a, P2 = b): v(u² + a²) = b.
double witch_of_agnesi_2d(const double* a) {
  const auto [u, v] = sweep_2d(a, a[6], a[7], a[8]);
  return limit10(-a[3] * (v * (u * u + a[4] * a[4]) - a[5]));
}

}  // namespace solidray::internal_functions

namespace solidray::internal_functions {

// Boy's surface in Apéry's sextic form (ρ² = x² + y²; POV-Ray's "scale" P1 multiplies the
// field like a second strength, so the shape does not change):
// 64(1 − z)³z³ − 48(1 − z)²z²(3ρ² + 2z²) + 12(1 − z)z(27ρ⁴ − 24z²ρ² + 36√2·yz(y² − 3x²) + 4z⁴)
//   + (9ρ² − 2z²)(−81ρ⁴ − 72z²ρ² + 108√2·xz(x² − 3y²) + 4z⁴) = 0.
double boy_surface(const double* a) {
  const double x = a[0], y = a[1], z = a[2];
  const double x2 = x * x, y2 = y * y, z2 = z * z, r2 = x2 + y2, w = 1 - z;
  const double root2 = std::sqrt(2.0);
  const double f = 64 * w * w * w * z2 * z - 48 * w * w * z2 * (3 * r2 + 2 * z2) +
                   12 * w * z * (27 * r2 * r2 - 24 * z2 * r2 + 36 * root2 * y * z * (y2 - 3 * x2) + 4 * z2 * z2) +
                   (9 * r2 - 2 * z2) * (-81 * r2 * r2 - 72 * z2 * r2 + 108 * root2 * x * z * (x2 - 3 * y2) + 4 * z2 * z2);
  return limit10(a[3] * a[4] * f);
}

}  // namespace solidray::internal_functions

namespace solidray::internal_functions {

// f_dupin_cyclid(x, y, z, F, R, r, X, Y, k): a Dupin cyclide as the inversion of a torus
// (major radius R about the y axis, minor radius r, centred at (X, Y, 0)) in the sphere of
// radius k about the origin. With q = k²p/|p|² the torus is
// (|q − c|² + R² − r²)² = 4R²((q − c)ₓ² + (q − c)_z²); times s² (s = |p|², so |q|² = k⁴/s) it
// is the quartic in p below. POV-Ray 3.7's polynomial differs from that in one term: its y·s term
// has the sign of R² − r² turned (the 8k²Y(R² − r²)·y·s added below, measured), so its
// surface is the inverted torus only for Y = 0. −F times the quartic, clamped to ±10.
double dupin_cyclid(const double* a) {
  const double x = a[0], y = a[1], z = a[2], F = a[3], R = a[4], r = a[5], X = a[6], Y = a[7], k = a[8];
  const double s = x * x + y * y + z * z, k2 = k * k, k4 = k2 * k2, e = R * R - r * r;
  const double A = k4 - 2 * k2 * (X * x + Y * y) + (X * X + Y * Y + e) * s;
  const double quartic =
      A * A - 4 * R * R * (sq(k2 * x - X * s) + k4 * z * z) + 8 * k2 * Y * e * y * s;
  return limit10(-F * quartic);
}

}  // namespace solidray::internal_functions

namespace solidray::internal_functions {

// f_enneper(x, y, z, F): Enneper's minimal surface in the rational implicit form
// P³ = 6Q², with u = y² − x², P = u/(2z) + 2z²/9 and Q = u/(4z) (the classic form less its
// constant and x² + y² terms, as POV-Ray 3.7's values show). Near z = 0 the z in the
// denominators is held at 0.2 (for |z| < 0.2, measured), so the field stays finite there.
// F·(6Q² − P³), clamped to ±10.
double enneper(const double* a) {
  const double x = a[0], y = a[1], z = a[2];
  const double d = std::abs(z) < 0.2 ? 0.2 : z, u = y * y - x * x;
  const double P = u / (2 * d) + 2 * z * z / 9, Q = u / (4 * d);
  return limit10(a[3] * (6 * Q * Q - P * P * P));
}

}  // namespace solidray::internal_functions
