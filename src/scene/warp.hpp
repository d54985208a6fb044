#pragma once

// The warps of a pattern (`warp { … }`): maps of pattern space applied at their place among
// the pattern's transformations. Each was measured from POV-Ray 3.7 at many points through
// `function { pattern { gradient x … warp { … } } }` (the numbers are in warp_test.cpp).

#include "core/transform.hpp"
#include "core/vec3.hpp"
#include "scene/noise.hpp"

namespace solidray {

// `turbulence <t> octaves n omega ω lambda λ`: the point is displaced by t ⊙ Σ ωᵏ·noise(λᵏ p).
struct Turbulence {
  Vec3 amount{0, 0, 0};
  TurbulenceParams params;
  bool active() const { return amount.x != 0 || amount.y != 0 || amount.z != 0; }
  Vec3 displace(const Vec3& p) const { return p + amount * vector_turbulence(p, params); }
};

enum class WarpKind { turbulence, repeat, black_hole, planar, cylindrical, spherical, toroidal, cubic };

// `repeat <w·axis> [offset <o>] [flip <f>]`: the slab [0, w) along the axis is copied side
// by side: copy n (n = ⌊p_axis / w⌋) is moved back by n·w and shifted by n·offset; odd copies
// are mirrored first in the flipped axes (the repeat axis as w − local, the others negated).
struct RepeatWarp {
  int axis = 0;
  double width = 1;  // signed, as written
  Vec3 offset{0, 0, 0};
  bool flip[3] = {false, false, false};
};

// `black_hole <c>, r [strength s] [falloff f] [inverse] [repeat <R>] [turbulence <t>]`:
// within r of the centre, with closeness c = 1 − d/r, the point moves away from the centre
// (towards it with inverse) by d·min(1, s·c^f), so the pattern is drawn in (pushed out).
// repeat copies the hole into every box of size R (axes with R = 0 are not repeated), each
// copy's centre moved by turbulence ⊙ a pseudo-random vector in [0, 1)³ of its box.
struct BlackHoleWarp {
  Vec3 centre{0, 0, 0};
  double radius = 1;
  double strength = 1;
  double falloff = 2;
  bool inverse = false;
  Vec3 repeat{0, 0, 0};
  Vec3 jitter{0, 0, 0};
  bool repeated() const { return repeat.x != 0 || repeat.y != 0 || repeat.z != 0; }
};

// The mapping warps, of a point p to (u, v, w) and then re-oriented:
//  - planar <n>, d: (x, y, d) — the pattern of a plane extruded along z;
//  - cylindrical: (θ·ρᵉ, y, ρ), θ the angle around y from +x towards +z in turns [0, 1),
//    ρ the distance from the y axis;
//  - spherical: (θ·rᵉ, φ·rᵉ, r), φ = ½ + asin(y/r)/π the latitude, r = |p|;
//  - toroidal: (θ·δᵉ, ψ·δᵉ, δ), δ the distance from the circle of major_radius around y and
//    ψ = ½ + atan2(y, ρ − R)/2π its angle around that circle;
// e being dist_exp. The result is then taken through POV-Ray's orientation map for the unit
// vector n (planar's normal or the orientation, +z by default, the identity):
//   (a, b, c) ↦ a·(n_y + n_z, 0, −n_x) + b·(0, n_x + n_z, n_y) + c·(n_x, −n_y, n_z),
// measured, not a rotation for directions off the axes (it is what POV-Ray 3.7 does).
struct MappingWarp {
  Vec3 orientation{0, 0, 1};  // unit
  double distance = 0;        // planar's
  double dist_exp = 0;
  double major_radius = 1;
};

struct PatternWarp {
  WarpKind kind = WarpKind::turbulence;
  // The transformations written before the warp: the warp acts in their space, so that
  // later transformations move the warped pattern as a whole.
  Transform warp_from_pattern;
  Turbulence turbulence;
  RepeatWarp repeat;
  BlackHoleWarp black_hole;
  MappingWarp mapping;

  // The point of pattern space (inside the earlier transformations) the warped pattern
  // looks up for `p`.
  Vec3 apply(const Vec3& p) const { return warp_from_pattern.inverse_point(warp_point(warp_from_pattern.point(p))); }
  // The warp itself, in its own space.
  Vec3 warp_point(const Vec3& p) const;
};

Vec3 repeat_warp(const RepeatWarp& w, const Vec3& p);
Vec3 black_hole_warp(const BlackHoleWarp& w, const Vec3& p);
Vec3 mapping_warp(WarpKind kind, const MappingWarp& w, const Vec3& p);
// `cubic`: p to (u, v, m), m = max(|x|, |y|, |z|), (u, v) the point p/m of the cube
// [−1, 1]³ on POV-Ray's box uv net (four side faces in a row across v ∈ [⅓, ⅔], −x, +z,
// +x, −z, each a quarter of u; +y above +z, −y below it). Measured from POV-Ray 3.7's
// pattern functions (warp_test.cpp); where two faces meet, the first of +x, +y, −x, −y, +z,
// −z whose coordinate equals m is taken (the only ties whose (u, v) differ are the top and
// bottom faces' edges with −x, +x and −z). The origin maps to the origin.
Vec3 cubic_warp(const Vec3& p);
// POV-Ray's orientation map (see MappingWarp) for the unit vector n.
Vec3 orient(const Vec3& n, const Vec3& abc);

}  // namespace solidray
