#pragma once

// The diffusion term of subsurface light transport (finish { subsurface { translucency } }):
// Jensen et al.'s dipole profile (render/subsurface_profile.hpp) integrated over the surface
// around a hit by sampling points on the same shape. docs/scene-language.md, "Subsurface
// scattering", has the model, what it takes from POV-Ray's measured renders and what is left.

#include "core/color.hpp"
#include "core/vec3.hpp"
#include "geometry/shape.hpp"
#include "scene/material.hpp"
#include "scene/scene.hpp"

namespace solidray {

// The light a subsurface finish sends back at p, the point a ray from outside meets on
// `shape`, with unit outward normal n, the pigment's colour `surface` (its reflectance as a
// whole), `eta` the ior inside over the one outside. Replaces the finish's per-light diffuse
// term: in an evenly lit flat slab it is diffuse × surface × (n·l) × light, as POV-Ray's.
// The samples come from a hash of p, so the image does not depend on threads.
Color subsurface_diffusion(const Scene& scene, const Shape& shape, const Vec3& p, const Vec3& n,
                           const Color& surface, const Finish& finish, double eta);

}  // namespace solidray
