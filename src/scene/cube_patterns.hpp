#pragma once

// Patterns of the unit cubes of space: quilted and cells.

#include "core/vec3.hpp"

namespace solidray {

// quilted control0 c0 control1 c1: with d the offset of p from the centre of its unit cube
// and B the cubic Bézier 3(1−t)²t·c0 + 3(1−t)t²·c1 + t³,
//   |B(|d|)| · (|d_x| + |d_y| + |d_z|) / (3·√¾),
// 0 at the centre, (c0 = c1 = 1, POV-Ray's defaults) 0.576 in the corners. Fitted to POV-Ray
// 3.7's pattern function to 10⁻⁸ (cube_patterns_test.cpp).
double quilted_value(const Vec3& p, double control0, double control1);

// The quilted normal's own tilt (POV-Ray's specialised quilted normal): the offset d from
// the cube's centre scaled by the Bézier, d·B(|d|).
Vec3 quilted_tilt(const Vec3& p, double control0, double control1);

// cells: one pseudo-random value in [0, 1) for each unit cube. POV-Ray's values come from its
// own random table; these from solidray's hash (noise.hpp's cell_point), with the same
// uniform distribution but other values.
double cells_value(const Vec3& p);

}  // namespace solidray
