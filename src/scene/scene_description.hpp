#pragma once

// The scene description: plain data produced by the parser/evaluator and consumed by the
// builder. Nothing here knows about Embree or rendering; a test can construct one by hand.

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/color.hpp"
#include "core/source_loc.hpp"
#include "core/transform.hpp"
#include "core/vec3.hpp"
#include "scene/material.hpp"

namespace solidray {

struct SphereDesc {
  Vec3 centre;
  double radius = 1;
};

// plane { <normal>, distance }: the surface normal·p = distance; the solid is the half-space
// normal·p < distance. `normal` as written (the builder normalises, as POV-Ray does).
struct PlaneDesc {
  Vec3 normal{0, 1, 0};
  double distance = 0;
};

using PrimitiveDesc = std::variant<SphereDesc, PlaneDesc>;

struct ObjectDesc {
  PrimitiveDesc primitive;
  Transform world_from_object;
  // Absent: the object has no texture of its own and gets the default one (black pigment,
  // default finish) — or, once CSG lands, its parent's.
  std::optional<Texture> texture;
  bool no_shadow = false;
  bool inverse = false;
  SourceLoc loc;
};

struct LightDesc {
  Vec3 position;
  Color color{1.0};
  bool shadowless = false;
  SourceLoc loc;
};

// POV-Ray's camera as written (its defaults); the builder converts it to eye, view direction,
// up and right following POV-Ray's fixed modifier order. See research/povray.md §1.
struct CameraDesc {
  Vec3 location{0, 0, 0};
  Vec3 direction{0, 0, 1};
  Vec3 up{0, 1, 0};
  Vec3 right{1.33, 0, 0};
  Vec3 sky{0, 1, 0};
  std::optional<Vec3> look_at;
  std::optional<double> angle;           // horizontal field of view in degrees, across `right`
  std::optional<double> vertical_angle;  // extension: vertical field of view in degrees, across `up`
  Transform transform;                   // translate/rotate/scale/matrix inside the camera block
  SourceLoc loc;
};

struct SceneDescription {
  std::optional<CameraDesc> camera;  // absent: POV-Ray's default camera
  std::vector<LightDesc> lights;
  std::vector<ObjectDesc> objects;
  ColorFT background;  // default black
  std::optional<double> assumed_gamma;
  Color ambient_light{1.0};
  int max_trace_level = 5;
  // The effective language version at the end of parsing: the last #version, or 3.62
  // when the scene never set one (POV-Ray's rule; it decides the gamma handling).
  double language_version = 3.62;
  // Formatted warnings (file:line:col: warning: …), in the order they were found.
  std::vector<std::string> warnings;
};

}  // namespace solidray
