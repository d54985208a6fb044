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

// sky_colour for a ray that can see past the sky to what lies behind the image (alpha output
// of a #version 3.7 scene, render/shading.cpp): the background is one more layer under the
// sky's, adding rgb·(1 − filter − transmit) and letting the rest through as the others do;
// `clear` gets the share of the result that is clear — the product of the layers'
// greyscale(rgb·filter + transmit) (POV-Ray 3.7, measured: `background { rgbf <0.2, 0.4,
// 0.6, 0.5> }` writes alpha 0.8183 = 1 − 0.5·greyscale(rgb) and straight colour 0.5·rgb /
// 0.8183; a sky_sphere of transmit 0.5 over a background of transmit 0.5, alpha 0.75).
Color sky_colour_with_share(const Scene& scene, const Vec3& direction, double& clear);

}  // namespace solidray
