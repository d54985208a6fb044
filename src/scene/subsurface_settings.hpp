#pragma once

namespace solidray {

// global_settings { mm_per_unit F  subsurface { samples A, B  radiosity B } }: POV-Ray 3.7's
// subsurface light transport settings, with its documented defaults. solidray reads and
// checks them; it does not draw subsurface transport yet (docs/scene-language.md).
struct SubsurfaceSettings {
  // The scene's length unit in millimetres, the scale of a finish's `translucency`.
  double mm_per_unit = 10;
  int diffuse_samples = 50;  // samples A: points on the surface for the diffusion term
  int single_samples = 50;   // samples B: points along the refracted ray for single scattering
  bool radiosity = false;    // radiosity's indirect light also enters subsurface transport
};

}  // namespace solidray
