#pragma once

// Shooting photons (POV-Ray 3.7's photon mapping, before the render).
//
// From each point light and spotlight (parallel and cylinder lights shoot along their axis
// instead), towards each target's world bounding sphere (Scene::photon_targets): the cone
// of directions from the light that holds the sphere (all directions when the light is
// inside it) is covered by rings around its axis, ring i at θ = i·Δθ with
// round(2π sin θ / Δθ) photons spread evenly in φ, so neighbouring photons are about Δθ
// apart; Δθ = spacing × the target's multiplier / the distance to the sphere's centre,
// so photons land about `spacing` apart on a surface square to the light at the target.
// Each photon's θ and φ move by up to ±jitter/2 of a step, hashed from (light, target,
// ring, index): the shooting order is fixed and nothing is random, so the map — and the
// image — do not depend on threads. A parallel light shoots a square grid of `spacing`
// over the disc the sphere casts along its axis. With `count N` the spacing is chosen so
// that about N photons leave the lights: N = Σ (solid angle of a cone) / Δθ² over lights
// and targets (for a parallel light: the disc's area / spacing²).
//
// A photon aimed at a target goes on only where the first surface it meets (past
// pass_through objects) is part of that target (ObjectAttributes::photon_target); else it is
// dropped, as in POV-Ray 3.7: where targets overlap as seen from a light each direction then
// carries one photon, not one per target. Where no photon is stored the renderer renders as
// without photons (POV-Ray's targets then shadow as without photons too).
//
// A photon follows the light's colour (dimmed by a spotlight's or cylinder's beam and the
// light's fade) into the scene. At each surface it meets:
//  - pass_through objects let it go on unchanged until its first bounce;
//  - after at least one bounce, a surface with collect on stores it (POV-Ray stores no
//    photon where light arrives directly: direct light is lit by shadow rays);
//  - a surface with reflection on (and the light's reflection on) sends on a mirror photon
//    with the finish's reflection (Fresnel, falloff, metallic as shading computes them); one
//    with refraction on (and the light's) a refracted photon with the pigment's filtered
//    light (rgb·filter + transmit, less what is reflected under conserve_energy), bent by
//    the iors as a refracted ray is (total internal reflection sends the mirror photon
//    unfiltered, as shading does), faded over its path inside an interior with fade_power;
//    both where both apply (the photon splits). The surface's normal pattern tilts both.
//  - everywhere else the photon ends.
// Photons stop after the photons' max_trace_level bounces, or when their colour falls below
// adc_bailout of the light's; at most 5·10⁶ photons are shot (a smaller spacing is raised
// to that), 5·10⁷ photon segments followed and 10⁷ photons stored, so that no scene shoots
// without end or fills the memory. Objects hidden from camera rays (no_image) do not meet
// photons, as in POV-Ray (a no_image mirror casts no caustic there).

#include "render/photon_map.hpp"
#include "scene/scene.hpp"

namespace solidray {

// A scene's photon map and how shading gathers from it.
struct PhotonLighting {
  PhotonMap map;
  PhotonGather gather;
  // Photons in media (photons { media M, F }; empty without): gathered in scattering media.
  PhotonMap media_map;
  PhotonGather media_gather;
  std::size_t shot = 0;  // photons that left the lights
};

// Shoots the scene's photons (Scene::photons must be set) and builds their map. The gather
// radius is the photons block's, else 4.4 × the median of the photons' unfocused spacings
// √(A) (photon_map.hpp) — where photons lie `spacing` apart a disc of that radius holds about
// 60 of them, between gather's default 20 and 100 — times radius' multiplier.
PhotonLighting shoot_photons(const Scene& scene);

}  // namespace solidray
