// functions.inc's blob-like fields: sums of bumps (polynomial or Gaussian) around a few
// centres, less a threshold, as POV-Ray 3.7 evaluates them. Each was pinned down from
// POV-Ray's values along the axes and for one parameter at a time (tools/probe-internal-
// functions), then checked at random points to 1e-9.

#include <algorithm>
#include <cmath>

#include "scene/internal_functions_families.hpp"

namespace solidray::internal_functions {

namespace {

double sq(double v) { return v * v; }

// A blob component's field: s·(1 − (d/R)²)² within R, 0 beyond (d² the squared distance,
// inverse = 1/R), the field of POV-Ray's blob object.
double blob_component(double d2, double strength, double inverse) {
  const double t = 1 - d2 * inverse * inverse;
  return t > 0 ? strength * t * t : 0;
}

}  // namespace

// f_blob(x, y, z, D, s1, 1/R1, s2, 1/R2): two blob components at (∓D/2, 0, 0), with strengths
// s1 and s2 and radii R1 and R2: minus their summed field (negative inside, 0 far away).
double blob(const double* a) {
  const double h = a[3] / 2, yz = a[1] * a[1] + a[2] * a[2];
  return -blob_component(sq(a[0] + h) + yz, a[4], a[5]) - blob_component(sq(a[0] - h) + yz, a[6], a[7]);
}

// f_blob2(x, y, z, D, k, s, t): two Gaussian bumps, at the origin and at (D, 0, 0):
// t − s·(e^(−k·d₁²) + e^(−k·d₂²)).
double blob2(const double* a) {
  const double yz = a[1] * a[1] + a[2] * a[2], k = a[4];
  const double d1 = a[0] * a[0] + yz, d2 = sq(a[0] - a[3]) + yz;
  return a[6] - a[5] * (std::exp(-k * d1) + std::exp(-k * d2));
}

// f_spikes(x, y, z, a, b, c, d, e): c·(Σᵢ e^(−b·(xᵢ² + a·(r² − xᵢ²))) − e·e^(−d·r²)), over the
// three axes i: a Gaussian stretched along each axis by 1/√a (spikes along the axes for
// small a, one round bump for a = 1), less a round one; b sets how fast the spikes fall off
// (their hollowness), d and e the subtracted bump's width and weight, c scales the field.
double spikes(const double* a) {
  const double s = a[3], b = a[4], r2 = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
  double sum = 0;
  for (int i = 0; i < 3; ++i) {
    const double along = a[i] * a[i];
    sum += std::exp(-b * (along + s * (r2 - along)));
  }
  return a[5] * (sum - a[7] * std::exp(-a[6] * r2));
}

}  // namespace solidray::internal_functions

namespace solidray::internal_functions {

// f_flange_cover(x, y, z, a, k, F, t): the same three stretched Gaussians as f_spikes, with
// no bump taken away: t − F·Σᵢ e^(−k·(xᵢ² + a·(r² − xᵢ²))). F ("flange") only scales the
// field in POV-Ray 3.7 (measured), which at a fixed threshold widens the webs between the
// spikes.
double flange_cover(const double* a) {
  const double s = a[3], k = a[4], r2 = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
  double sum = 0;
  for (int i = 0; i < 3; ++i) {
    const double along = a[i] * a[i];
    sum += std::exp(-k * (along + s * (r2 - along)));
  }
  return a[6] - a[5] * sum;
}

}  // namespace solidray::internal_functions

namespace solidray::internal_functions {

namespace {

// The three Gaussian ellipsoids of f_cross_ellipsoids and f_isect_ellipsoids: axis i's is
// e^(−k·(xᵢ² + e·(r² − xᵢ²))), stretched along axis i by 1/√e (prolate for e < 1, oblate
// for e > 1, all the same sphere for e = 1). `largest` picks the greatest of the three (the
// union of the blobs, at a threshold), otherwise the least (their intersection).
double ellipsoids(const double* a, bool largest) {
  const double e = a[3], k = a[4], r2 = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
  double pick = largest ? 0 : 1;
  for (int i = 0; i < 3; ++i) {
    const double along = a[i] * a[i];
    const double g = std::exp(-k * (along + e * (r2 - along)));
    pick = largest ? std::max(pick, g) : std::min(pick, g);
  }
  return a[6] - a[5] * pick;
}

}  // namespace

// f_cross_ellipsoids(x, y, z, e, k, D, t): t − D·(the greatest of the three).
double cross_ellipsoids(const double* a) { return ellipsoids(a, true); }

// f_isect_ellipsoids(x, y, z, e, k, D, t): t − D·(the least of the three).
double isect_ellipsoids(const double* a) { return ellipsoids(a, false); }

}  // namespace solidray::internal_functions
