#pragma once

#include <optional>

namespace solidray {

// global_settings { photons { … } } as POV-Ray 3.7 documents it, with its defaults. How
// solidray shoots and gathers photons is in render/photon_shooting.hpp and
// render/photon_map.hpp; docs/scene-language.md lists what is read and not used.
struct PhotonSettings {
  // Exactly one of spacing and count is given: spacing > 0 is the distance between photons
  // on a surface square to the light at a target's distance; count > 0 asks for about that
  // many photons shot, and the spacing is derived from it (render/photon_shooting.cpp).
  double spacing = 0;
  int count = 0;
  int gather_min = 20, gather_max = 100;  // photons gathered per estimate
  double jitter = 0.4;                    // of a step of the shooting grid, in both directions
  int max_trace_level = -1;               // < 0: the scene's max_trace_level
  double adc_bailout = -1;                // < 0: the scene's adc_bailout
  double autostop = 0;                    // read, not used (solidray shoots a target's whole cone)
  double expand_increase = 0.2;           // expand_thresholds: the density rise that rejects an expansion
  int expand_min = 40;                    // … and the count below which an expansion is always kept
  double radius = 0;                      // the gather radius; 0: derived from the photons shot
  double radius_multiplier = 1;           // scales the gather radius, given or derived
  // media M [, F]: photons are also stored along their paths through scattering media, at
  // most media_steps per segment, F × their spacing apart (render/photon_shooting.hpp).
  int media_steps = 0;                    // 0: no media photons
  double media_factor = 1;
  double media_radius = 0;                // the media gather radius; 0: the surfaces' radius
  double media_radius_multiplier = 1;
};

// An object's photons { … } (ObjectAttributes::photons holds the flags of each shape,
// photon_flags in geometry/shape.hpp).
struct ObjectPhotons {
  bool target = false;
  double spacing_multiplier = 1;  // target's value: the photons' spacing at this object × it
  bool reflection = false, refraction = false;
  bool collect = true;
  // Absent: on exactly when the object is no_shadow (POV-Ray's rule).
  std::optional<bool> pass_through;
};

}  // namespace solidray
