#pragma once
// Real roots of cubic, quartic and general low-degree polynomials, and the sign intervals of
// a quadratic (the span of a quadric along a ray). The quadratic itself is in core/roots.hpp.
//
// Coefficient order everywhere in this file: highest degree first,
//   c[0]·t^n + c[1]·t^(n−1) + … + c[n].
// Roots are written in ascending order. None of these functions allocates or throws.

namespace solidray {

// Real roots of c[0]·t³ + c[1]·t² + c[2]·t + c[3] = 0; returns how many (0…3). A double
// root is reported twice. Closed form (trigonometric for three real roots, Cardano for
// one), each root then polished by Newton steps on the original polynomial. c[0] == 0
// degrades to solve_quadratic.
int solve_cubic(const double c[4], double roots[3]);

// Real roots of c[0]·t⁴ + … + c[4] = 0; returns how many (0…4, always even when c[0] ≠ 0
// except where a degenerate lower-degree case is taken). Descartes' factorisation of the
// depressed quartic into two real quadratics (through the largest root of the resolvent
// cubic), each quadratic solved stably, then Newton polishing on the original polynomial.
// Callers get the best conditioning when the roots are O(1): move the ray origin near the
// surface and normalise the direction first (as Torus does).
int solve_quartic(const double c[5], double roots[4]);

// The first point of [lo, hi] (finite, lo ≤ hi) where c[0]·t⁴ + … + c[4] (c[0] ≠ 0) changes
// sign: `lo` itself if the quartic is zero there, else its first root of odd multiplicity
// past lo (a root of even multiplicity, a touch without a crossing, is found or not as
// rounding decides). Returns 1 and writes `root`, 0 when the sign never changes, and −1
// when undecided (c[0] == 0, or a near-double root the iteration budget did not settle):
// the caller then solves the whole quartic instead. For a ray that needs only its nearest
// crossing this is several times cheaper than solve_quartic: no resolvent, no cos/acos/cbrt.
// Method: the quartic's inflection points (roots of the quadratic f'') cut [lo, hi] into at
// most three pieces on each of which f is convex or concave, and there one Newton iteration
// started at the right end converges monotonically onto the piece's first crossing, or
// proves there is none, without ever stepping over a root.
int first_quartic_root(const double c[5], double lo, double hi, double& root);

// The largest degree solve_polynomial_sturm accepts.
inline constexpr int kMaxSturmDegree = 12;

// Distinct real roots in [t_min, t_max] (either may be infinite) of the polynomial
// coeffs[0]·t^degree + … + coeffs[degree], found by a Sturm sequence (root counting) with
// bisection to isolate each root and safeguarded Newton to refine it. Returns how many
// (at most `degree`); 0 for degree < 1 or > kMaxSturmDegree. A root of even multiplicity
// is found (the Sturm count sees it) and reported once; roots closer together than about
// 1e-12 relative are reported once per counted root at their common location.
int solve_polynomial_sturm(const double* coeffs, int degree, double t_min, double t_max, double* roots);

// The intervals of t where a·t² + b·t + c ≤ 0, as up to two closed intervals
// [lo[i], hi[i]] in ascending order; an end may be ±∞. Returns how many (0, 1 or 2).
// The quadratic's sign decides which side of the roots is kept (a > 0: between them;
// a < 0: outside them); a == 0 is the linear case. A tangent (double root) yields no
// interval for a > 0 and the whole line for a < 0: touching is not crossing.
int quadratic_nonpositive_intervals(double a, double b, double c, double lo[2], double hi[2]);

}  // namespace solidray
