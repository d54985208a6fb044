#pragma once
// Cubic curves in a plane, in powers of their parameter s ∈ [0, 1] — the segments of prisms
// and lathes: straight, Bézier and Catmull–Rom pieces all take this form.

#include <array>

namespace solidray {

struct PlaneCurve {
  // u(s) = u[0]·s³ + u[1]·s² + u[2]·s + u[3], likewise v(s).
  std::array<double, 4> u{}, v{};

  static double at(const std::array<double, 4>& c, double s) { return ((c[0] * s + c[1]) * s + c[2]) * s + c[3]; }
  static double slope(const std::array<double, 4>& c, double s) { return (3 * c[0] * s + 2 * c[1]) * s + c[2]; }

  // The straight segment from (u0, v0) to (u1, v1).
  static PlaneCurve line(double u0, double v0, double u1, double v1) {
    return {{0, 0, u1 - u0, u0}, {0, 0, v1 - v0, v0}};
  }
  // The Bézier with control points p0 … p3 (pairs u, v).
  static PlaneCurve bezier(const std::array<std::array<double, 2>, 4>& p);
  // The uniform Catmull–Rom piece from p1 to p2, its tangents from p0 and p3 (POV-Ray's
  // cubic_spline).
  static PlaneCurve catmull_rom(const std::array<std::array<double, 2>, 4>& p);
  // POV-Ray's quadratic_spline piece from p1 to p2: the parabola leaving p1 along
  // (p2 − p0)/2, as Catmull–Rom's tangent, and ending where it ends (fitted to trace()).
  static PlaneCurve quadratic_spline(const std::array<std::array<double, 2>, 3>& p);

  // The same curve's four Bézier control points (any cubic has them).
  std::array<std::array<double, 2>, 4> bezier_points() const;

  // The parameter of the point of the curve nearest to (pu, pv): the nearest of 33 samples,
  // refined by Newton steps on the squared distance.
  double nearest(double pu, double pv) const;
};

// Roots in [0, 1) of c[0]·s³ + c[1]·s² + c[2]·s + c[3], ascending, without repeats; none
// when it is identically zero. Returns how many.
int unit_cubic_roots(const double c[4], double out[3]);

}  // namespace solidray
