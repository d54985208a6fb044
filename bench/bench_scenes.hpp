#pragma once
// Scenes the micro-benchmarks share: built in code, so that they need no file.
#include "scene/scene_description.hpp"

namespace solidray::bench {

// n shaded spheres in rows of ten over a checkered floor, two lights.
inline SceneDescription spheres_on_a_plane(int n) {
  SceneDescription d;
  for (int i = 0; i < n; ++i) {
    ObjectDesc s{SphereDesc{{(i % 10) - 4.5, 0.5, 3.0 + i / 10}, 0.4}};
    s.texture = Texture{};
    s.texture->pigment.colors = {ColorFT{Color(0.8, 0.3, 0.2)}};
    s.texture->finish.phong = 0.5;
    d.objects.push_back(s);
  }
  ObjectDesc floor{PlaneDesc{{0, 1, 0}, 0}};
  floor.texture = Texture{};
  floor.texture->pigment.kind = Pigment::Kind::checker;
  floor.texture->pigment.colors = {ColorFT{Color(1)}, ColorFT{Color(0.2)}};
  d.objects.push_back(floor);
  d.lights.push_back({{-5, 10, -5}, Color(1), false});
  d.lights.push_back({{5, 8, -5}, Color(0.5), false});
  d.camera = CameraDesc{};
  d.camera->location = {0, 3, -6};
  d.camera->look_at = Vec3{0, 0.5, 3};
  d.assumed_gamma = 1.0;
  return d;
}

}  // namespace solidray::bench
