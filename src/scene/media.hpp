#pragma once

#include <memory>
#include <vector>

#include "core/color.hpp"
#include "core/vec3.hpp"
#include "scene/material.hpp"

namespace solidray {

// POV-Ray's scattering phase functions (`scattering { TYPE, COLOR … }`); none: no scattering.
enum class ScatteringType { none = 0, isotropic = 1, mie_haze = 2, mie_murky = 3, rayleigh = 4, henyey_greenstein = 5 };

// A participating medium: `media { … }` in an interior (the object's inside) or at scene
// level (atmospheric media, the space outside objects). Coefficients are per unit of length
// and scaled at each point by the density, the product of the `density { … }` blocks (each a
// pattern through its colour or density map, evaluated as a pigment's colour; none: 1).
//  - absorption σa and the scattering colour σs times `extinction` take light away;
//  - emission adds light of its own; scattering adds the lights' light turned towards the
//    ray by the phase function.
// The sampling parameters follow POV-Ray (render/media.hpp says how method 3 samples); the
// ones solidray parses and does not use (confidence, variance, ratio, aa_threshold, aa_level,
// samples' maximum) are kept for the record.
struct Media {
  int method = 3;
  int intervals = 1;
  // POV-Ray 3.7 documents `samples 1, 1` as the default, but a media without `samples`
  // renders as with samples 10 (or 11: the same steps): a constant medium of emission 0.1 and
  // absorption 1 over depth 2 gives 0.10167 without `samples`, 0.13678 with `samples 1, 1`.
  int samples_min = 10, samples_max = 10;
  double confidence = 0.9;
  double variance = 1.0 / 128;
  double ratio = 0.9;
  double jitter = 0;
  double aa_threshold = 0.1;
  int aa_level = 3;
  Color absorption{0.0};
  Color emission{0.0};
  ScatteringType scattering_type = ScatteringType::none;
  Color scattering{0.0};
  double eccentricity = 0;
  double extinction = 1;
  std::vector<Pigment> densities;  // all multiply; empty: density 1 everywhere

  bool scatters() const { return scattering_type != ScatteringType::none && max_component(scattering) > 0; }
  // σa + σs·extinction: what one unit of length at density 1 takes away.
  Color extinction_coefficient() const {
    return absorption + (scattering_type == ScatteringType::none ? Color(0.0) : scattering * extinction);
  }
  // The density at a world point: the product of the density blocks' colours.
  Color density_at(const Vec3& p) const {
    Color d(1.0);
    for (const Pigment& density : densities) d *= density.at(p).rgb;
    return d;
  }
  // Moves the densities written so far (POV-Ray: a transformation in a media block applies to
  // the density blocks before it, not to later ones).
  void transform(const Transform& t) {
    for (Pigment& density : densities) density.transform(t);
  }
};

// Moves shared media (an interior's, with its object): each is copied, moved and shared anew.
inline void transform_media(std::vector<std::shared_ptr<const Media>>& media, const Transform& t) {
  for (auto& m : media) {
    auto moved = std::make_shared<Media>(*m);
    moved->transform(t);
    m = std::move(moved);
  }
}

}  // namespace solidray
