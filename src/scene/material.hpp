#pragma once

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
  bool operator==(const Finish&) const = default;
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
};

struct Texture {
  Pigment pigment;
  Finish finish;
};

}  // namespace solidray
