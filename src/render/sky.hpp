#pragma once

#include "core/color.hpp"
#include "core/vec3.hpp"
#include "scene/scene.hpp"

namespace solidray {

// The colour a ray sees when it leaves the scene along `direction` (any length): the
// sky_sphere's pigments evaluated at the unit direction, layered over the background, or the
// background alone when the scene has no sky_sphere.
//
// Layers compose as POV-Ray 3.7 composes texture layers, the last pigment on top: going down
// from the top, each layer adds rgb·(1 − filter − transmit) times the light that passes the
// layers above it, and lets rgb·filter + transmit of it through to the layers below; what
// passes the bottom layer shows the background.
Color sky_colour(const Scene& scene, const Vec3& direction);

}  // namespace solidray
