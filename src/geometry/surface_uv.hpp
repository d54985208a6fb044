#pragma once
// The surface coordinates POV-Ray 3.7 gives its shapes for `uv_mapping`, as functions of the
// object-space point (found by rendering uv-mapped gradients with POV-Ray and reading the
// pixels back; see docs/scene-language.md). Each returns the point (u, v, 0) at which a
// uv-mapped pattern is evaluated.

#include <cstdint>

#include "core/vec3.hpp"

namespace solidray {

// The angle around the y axis as a fraction of a turn, 0 at +x, ¼ at +z: atan2(z, x)/2π in
// [0, 1). The u of spheres, lathes and surfaces of revolution.
double turn_around_y(const Vec3& p);

// The unit sphere at the origin: u = turn_around_y, v = ½ + asin(y)/π (0 at the south pole,
// 1 at the north pole).
Vec3 sphere_uv(const Vec3& p);

// The box [lo, hi] hit on face `face` (Box::Face: 0 −x, 1 +x, 2 −y, 3 +y, 4 −z, 5 +z) as the
// unfolded cross of POV-Ray's box map: the four sides in a belt of quarters of u, in the
// middle third of v (−x, +z, +x, −z from u = 0), the top above and the bottom below the
// +z side. X, Y, Z are the point's place in the box, 0 to 1 along each axis.
Vec3 box_uv(const Vec3& p, const Vec3& lo, const Vec3& hi, std::int32_t face);

// The torus of major radius R around y: u = atan2(z, −x)/2π (0 at −x, ¼ at +z), v the angle
// around the tube from the inner equator, ½ + atan2(y, √(x² + z²) − R)/2π (½ outside, ¾ on top).
Vec3 torus_uv(const Vec3& p, double major_radius);

// The (u, v) of a bilinear patch between four corner uvs at the parameters (s, t): c00 at
// (0, 0), c10 at (1, 0), c11 at (1, 1), c01 at (0, 1) (a bicubic_patch's uv_vectors).
Vec3 bilinear_uv(const Vec3 corners[4], double s, double t);

}  // namespace solidray
