#pragma once

// The formulas of POV-Ray 3.7's light transport (research/povray.md §2), free of scene and
// ray bookkeeping so that tests can check each against hand-computed values.

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "core/color.hpp"
#include "core/vec3.hpp"
#include "scene/material.hpp"
#include "scene/scene.hpp"

namespace solidray {

// Unpolarised Fresnel reflectance of a dielectric boundary for light arriving at angle θ
// (cos_i = cos θ ≥ 0) where n = n_to / n_from. 1 under total internal reflection; 0 where
// the iors are equal (no boundary: the formula's a = 0 for cos_i > 0, and 0/0 at grazing
// incidence, which a Fresnel reflection leaving nested interiors meets: fresnel_ior_ratio).
inline double fresnel_reflectance(double cos_i, double n) {
  if (n == 1.0) return 0.0;
  const double g2 = n * n + cos_i * cos_i - 1.0;
  if (g2 < 0) return 1.0;
  const double g = std::sqrt(g2);
  const double a = (g - cos_i) / (g + cos_i);
  const double b = (cos_i * (g + cos_i) - 1.0) / (cos_i * (g - cos_i) + 1.0);
  return std::clamp(0.5 * a * a * (1.0 + b * b), 0.0, 1.0);
}

// Heckbert's refraction: unit direction d through a surface with unit normal n facing the
// incoming ray (dot(d, n) < 0), eta = n_from / n_to. Empty under total internal reflection.
inline std::optional<Vec3> refract_direction(const Vec3& d, const Vec3& n, double eta) {
  const double c = -dot(d, n);
  const double t = 1.0 + eta * eta * (c * c - 1.0);
  if (t < 0) return std::nullopt;
  return eta * d + (eta * c - std::sqrt(t)) * n;
}

// The direction a mirror ray leaves a surface in, as POV-Ray 3.7 traces it: the unit eye
// direction d mirrored about the shading normal n (tilted by a `normal`), unless that sends
// it behind the surface, g being the untilted normal on the eye's side. Measured from
// POV-Ray's 16-bit renders of a plane under a constant-slope normal, its sky encoding each
// mirror ray's direction: where the ray dips below the surface while n still faces the eye,
// it is mirrored once more, about the surface (a dip of some angle becomes a rise of the
// same angle); where n itself faces away from the eye (the ray is behind n too), the
// untilted mirror direction is taken. Highlights keep the plain mirror of d about n.
inline Vec3 mirror_direction(const Vec3& d, const Vec3& n, const Vec3& g) {
  const Vec3 r = d - 2.0 * dot(d, n) * n;
  const double dip = dot(r, g);
  if (dip >= 0) [[likely]]
    return r;
  if (dot(d, n) > 0) return d - 2.0 * dot(d, g) * g;
  return r - 2.0 * dip * g;
}

// The normal a ray refracts by: the shading normal n, turned to face the unit direction d
// where a `normal` tilted it away (POV-Ray 3.7, measured from its renders of a glass slab
// under a constant-slope normal: the refracted ray then bends back out of the surface, and
// runs on as a ray inside the object, seeing what lies above).
inline Vec3 refraction_normal(const Vec3& d, const Vec3& n) { return dot(d, n) > 0 ? -n : n; }

// The side a refracted ray or photon leaves its surface on, for offset_from_surface: `n` is
// the unit geometric normal on the side the ray arrived from (dot(d, n) ≤ 0 for its
// direction d) and `dir` the new direction (refracted, or d where the iors match).
//  - A direction that heads out of that side — a `normal` pattern tilted the surface so
//    that refraction_normal bent it back out — leaves along itself: the ray runs on above
//    the surface, as POV-Ray's does.
//  - On a surface whose normal is interpolated (ObjectAttributes::smooth_normals) n may lie
//    on either side of the true surface, so the ray always leaves along its own direction:
//    on whatever side it heads to.
//  - Anything else starts just behind the surface, along −n, however grazing it is (a
//    direction almost in the tangent plane would otherwise start on the surface itself).
// Shading's refracted rays and photon shooting's refracted photons both start so.
inline Vec3 refracted_start_side(const Vec3& dir, const Vec3& n, bool smooth) {
  return smooth || dot(dir, n) > 0 ? dir : -n;
}

// POV-Ray's empirical metallic curve F(x), x = angle / (π/2) in [0, 1].
// The share of the mirror ray a finish adds where light meets it at cos_i (≥ 0) from a
// medium of ior n_from into one of n_to (ior_ratio = n_to / n_from), before `metallic`
// tints it: Fresnel's reflectance between reflection_min and reflection_max, or the falloff
// (1 − cos θ)^falloff between them, or the one value when they are the same.
inline Color mirror_share(const Finish& finish, double cos_i, double ior_ratio) {
  if (finish.reflection_fresnel) {
    const double fr = fresnel_reflectance(cos_i, ior_ratio);
    return fr * finish.reflection_max + (1 - fr) * finish.reflection_min;
  }
  if (finish.reflection_min == finish.reflection_max) return finish.reflection_max;
  const double frac = finish.reflection_falloff == 1.0 ? 1.0 - cos_i : std::pow(1.0 - cos_i, finish.reflection_falloff);
  return frac * finish.reflection_max + (1 - frac) * finish.reflection_min;
}

inline double metallic_curve(double x) {
  const double f = 0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903;
  return std::clamp(f, 0.0, 1.0);
}

// The factor `metallic m` gives a highlight or reflection: 1 + m·(1 − F)·(C − 1).
inline Color metallic_tint(double m, double cos_angle, const Color& pigment) {
  const double x = std::acos(std::clamp(cos_angle, -1.0, 1.0)) / (M_PI / 2);
  const double k = m * (1.0 - metallic_curve(x));
  return Color(1.0) + k * (pigment - Color(1.0));
}

// What an interior lets through over a distance travelled inside it.
inline Color interior_fade(const Interior& interior, double distance) {
  if (!(interior.fade_power > 0) || !(std::abs(interior.fade_distance) > 1e-10)) return Color(1.0);
  const Color& fc = interior.fade_color;
  if (interior.fade_power >= 1000) {
    const double k = -distance / interior.fade_distance;
    return Color(std::exp(k * (1 - fc.r)), std::exp(k * (1 - fc.g)), std::exp(k * (1 - fc.b)));
  }
  const double s = 1.0 / (1.0 + std::pow(distance / interior.fade_distance, interior.fade_power));
  return fc + (Color(1.0) - fc) * s;
}

// What a ray carries out of a faded interior after `distance` inside it (shading's exit
// fade). As interior_fade, except that a fade_distance with fade_power 0 (not written)
// still fades: POV-Ray 3.7 lets fade_color + (1 − fade_color)/(1 + (d/D)⁰) = (1 +
// fade_color)/2 through at every exit, whatever the distance (measured: rgb 0.5 behind a
// ball comes through as 0.25 for D = 0.1, 1 and 10; fade_color <1, 0.5, 0> lets <1, 0.75,
// 0.5> through). Its shadow rays are not faded so (fade_power 0 shadows as no fade).
inline Color interior_exit_fade(const Interior& interior, double distance) {
  if (interior.fade_power == 0 && std::abs(interior.fade_distance) > 1e-10)
    return (Color(1.0) + interior.fade_color) * 0.5;
  return interior_fade(interior, distance);
}

// A light's distance attenuation: 2 / (1 + (d/D)^P) when fade_power P > 0 and D ≠ 0.
inline double light_fade(const Light& light, double distance) {
  if (!(light.fade_power > 0) || light.fade_distance == 0) return 1.0;
  return 2.0 / (1.0 + std::pow(distance / light.fade_distance, light.fade_power));
}

// A spotlight's cone: cos φ^tightness, smoothed between the radius and falloff cones, 0
// outside. `from_light` is the unit direction from the light to the lit point.
inline double spotlight_factor(const Light& light, const Vec3& from_light) {
  const double cos_phi = dot(light.axis, from_light);
  if (cos_phi <= light.cos_falloff) return 0.0;
  double k = light.tightness == 0 ? 1.0 : std::pow(cos_phi, light.tightness);
  if (cos_phi < light.cos_radius) {
    const double u = std::clamp((cos_phi - light.cos_falloff) / (light.cos_radius - light.cos_falloff), 0.0, 1.0);
    k *= u * u * (3.0 - 2.0 * u);
  }
  return k;
}

// A cylinder light's beam at distance `d` from its axis line: (1 − d/falloff)^tightness,
// smoothed between the radius and the falloff, 0 at and beyond the falloff; points behind
// the light (`along` ≤ 0, the distance along the axis) are not lit.
inline double cylinder_factor(const Light& light, double along, double d) {
  if (!(along > 0) || !(d < light.beam_falloff)) return 0.0;
  const double x = 1.0 - d / light.beam_falloff;
  double k = light.tightness == 0 ? 1.0 : std::pow(x, light.tightness);
  if (d > light.beam_radius) {
    const double u = std::clamp((light.beam_falloff - d) / (light.beam_falloff - light.beam_radius), 0.0, 1.0);
    k *= u * u * (3.0 - 2.0 * u);
  }
  return k;
}

// POV-Ray's adaptive area-light sampling over the lightlet grid [0, size1) × [0, size2):
// the four corners of a block are sampled; the block is split into quadrants (at the floor
// and ceiling of its midpoint) while the level is below `adaptive` or any two neighbouring
// corners differ by more than 0.1 (sum of channel differences); the result is the mean of
// the four quadrant results. `sample(u, v)` is called at most once per lightlet.
template <class Sample>
Color area_light_mean(int size1, int size2, int adaptive, Sample&& sample) {
  size1 = std::clamp(size1, 1, 64);  // the parser limits the grid to 64 × 64
  size2 = std::clamp(size2, 1, 64);
  // The lightlets sampled so far: on the stack for grids up to 16 × 16, else on the heap.
  constexpr int inline_cells = 16 * 16;
  struct Cell {
    Color colour;
    bool done = false;
  };
  std::array<Cell, inline_cells> inline_grid{};
  std::vector<Cell> heap_grid;
  Cell* grid = inline_grid.data();
  if (size1 * size2 > inline_cells) {
    heap_grid.resize(std::size_t(size1) * size2);
    grid = heap_grid.data();
  }
  auto at = [&](int u, int v) -> const Color& {
    Cell& cell = grid[v * size1 + u];
    if (!cell.done) {
      cell.colour = sample(u, v);
      cell.done = true;
    }
    return cell.colour;
  };
  auto distance = [](const Color& a, const Color& b) {
    return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b);
  };
  auto block = [&](auto& self, int u1, int v1, int u2, int v2, int level) -> Color {
    Color c[4] = {at(u1, v1), at(u2, v1), at(u1, v2), at(u2, v2)};
    if ((u2 - u1 > 1 || v2 - v1 > 1) &&
        (level < adaptive || distance(c[0], c[1]) > 0.1 || distance(c[1], c[3]) > 0.1 ||
         distance(c[3], c[2]) > 0.1 || distance(c[2], c[0]) > 0.1)) {
      const int ul = (u1 + u2) / 2, uh = (u1 + u2 + 1) / 2;  // floor and ceil of the midpoint
      const int vl = (v1 + v2) / 2, vh = (v1 + v2 + 1) / 2;
      c[0] = self(self, u1, v1, ul, vl, level + 1);
      c[1] = self(self, uh, v1, u2, vl, level + 1);
      c[2] = self(self, u1, vh, ul, v2, level + 1);
      c[3] = self(self, uh, vh, u2, v2, level + 1);
    }
    return 0.25 * (c[0] + c[1] + c[2] + c[3]);
  };
  return block(block, 0, 0, size1 - 1, size2 - 1, 0);
}

}  // namespace solidray
