#pragma once

#include <memory>
#include <vector>

#include "accel/embree_scene.hpp"
#include "core/color.hpp"
#include "geometry/shape.hpp"
#include "scene/camera.hpp"
#include "scene/material.hpp"

namespace solidray {

struct PointLight {
  Vec3 position;
  Color color{1.0};
  bool shadowless = false;  // a fill light: diffuse only, no shadow test, no highlights
};

// How linear film values become the numbers in the file (POV-Ray 3.7's gamma rules).
struct OutputEncoding {
  // false: values are written as they are (scenes older than 3.7 without assumed_gamma).
  bool gamma_correct = true;
  double working_gamma = 1.0;  // assumed_gamma: the film value v stands for v^G

  // A linear value in [0, 1] to the value written (sRGB-encoded v^G), before quantising.
  double encode(double v) const;
};

// A scene ready to render: shapes in an Embree scene, their materials, lights, camera.
struct Scene {
  Camera camera;
  std::vector<PointLight> lights;
  std::vector<std::unique_ptr<Shape>> shapes;
  std::vector<Texture> materials;  // Shape::attributes.material indexes this
  ColorFT background;
  Color ambient_light{1.0};
  int max_trace_level = 5;
  double language_version = 3.7;
  OutputEncoding encoding;
  std::unique_ptr<EmbreeScene> accel;
  int finite_objects = 0;
  int infinite_objects = 0;
  std::vector<std::string> warnings;  // from parsing and building, formatted
};

// Validates a description and builds the scene from it. Throws InputError for a description
// that cannot be built (a sphere with a negative radius, a degenerate camera).
Scene build_scene(const SceneDescription& desc);

}  // namespace solidray
