#pragma once

namespace solidray {

// global_settings { mm_per_unit F  subsurface { samples A, B  radiosity B } }: POV-Ray 3.7's
// subsurface light transport settings, with its documented defaults (render/subsurface.hpp
// draws the diffusion term; docs/scene-language.md says what is left).
struct SubsurfaceSettings {
  // The scene's length unit in millimetres, the scale of a finish's `translucency`.
  double mm_per_unit = 10;
  int diffuse_samples = 50;  // samples A: points on the surface for the diffusion term
  int single_samples = 50;   // samples B: for single scattering (read; not drawn yet)
  bool radiosity = false;    // radiosity's indirect light also enters (read; not used yet)
};

}  // namespace solidray
