#pragma once

namespace solidray {

// Real roots of a·t² + b·t + c = 0, written to roots[] in ascending order; returns how many
// (0, 1 or 2; a double root is reported twice so that a tangent ray yields an empty span).
// Numerically stable: the larger-magnitude root comes from q = −(b + sign(b)·√disc)/2 and
// the other from c/q, so neither suffers cancellation. a == 0 degrades to the linear case.
int solve_quadratic(double a, double b, double c, double roots[2]);

}  // namespace solidray
