#pragma once

#include <optional>
#include <vector>

#include "core/color.hpp"
#include "core/transform.hpp"
#include "core/vec3.hpp"

namespace solidray {

// POV-Ray's `finish { … }` with its 3.7 defaults (see research/povray.md §2).
struct Finish {
  Color ambient{0.1};
  Color emission{0.0};
  double diffuse = 0.6;
  double brilliance = 1.0;
  double phong = 0.0;
  double phong_size = 40.0;
  double specular = 0.0;
  double roughness = 0.05;
  // Highlights tinted by the pigment (0: the light's colour, 1: the pigment's).
  double metallic = 0.0;
  // reflection: the share of the mirror ray added, from reflection_min at normal incidence
  // to reflection_max at grazing incidence (by (1 − cos θ)^falloff, or by Fresnel).
  Color reflection_min{0.0};
  Color reflection_max{0.0};
  bool reflection_fresnel = false;
  double reflection_falloff = 1.0;
  double reflection_exponent = 1.0;
  double reflection_metallic = 0.0;
  // conserve_energy: the reflected share is taken from the light the surface lets through
  // (filter and transmit scaled by 1 − reflection, per channel, at the ray's angle). As in
  // POV-Ray 3.7 (checked against its renders), the diffuse part is not dimmed.
  bool conserve_energy = false;
  // crand: grain, the diffuse light of each light darkened by up to crand, varying from point
  // to point (POV-Ray draws it at random; solidray from a hash of the point and the light,
  // so renders are reproducible and do not depend on threads).
  double crand = 0.0;
  bool reflects() const { return max_component(reflection_min) > 0 || max_component(reflection_max) > 0; }
  bool operator==(const Finish&) const = default;
};

// POV-Ray's `interior { … }`: what is inside an object's surface.
struct Interior {
  double ior = 1.0;
  double fade_distance = 0.0;
  double fade_power = 0.0;
  Color fade_color{0.0};
  bool operator==(const Interior&) const = default;
};

// A pigment: a pattern over space mapped to colours. The first slice knows a solid colour
// and `checker`; later patterns add kinds here.
struct Pigment {
  enum class Kind { solid, checker };
  Kind kind = Kind::solid;
  // solid: colors[0]. checker: colors[0] where ⌊x⌋+⌊y⌋+⌊z⌋ is even, colors[1] where odd.
  // POV-Ray's default pigment is black; its default checker colours are blue then green.
  std::vector<ColorFT> colors{ColorFT{}};
  // Maps pattern space to world space: the pigment's own transforms, then those of the
  // texture, then the object transforms written after the texture was attached.
  Transform world_from_pattern;

  ColorFT at(const Vec3& world_point) const;
  // Whether some point of the pigment lets light through (filter or transmit above 0).
  bool can_transmit() const;
};

struct Texture {
  Pigment pigment;
  Finish finish;
};

// material { texture {…} interior {…} }: either part may be absent (the object keeps its own).
struct Material {
  std::optional<Texture> texture;
  std::optional<Interior> interior;
};

}  // namespace solidray
