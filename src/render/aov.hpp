#pragma once

#include <atomic>
#include <optional>

#include "image/float_image.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"

namespace solidray {

// Which first-hit images ("arbitrary output variables") to make, for denoisers and
// compositing.
struct AovRequest {
  bool albedo = false;
  bool normal = false;
  bool depth = false;
};

// The first-hit images of a render, each the size of the image:
// - albedo (R, G, B): the pigment colour at the first surface a camera ray hits, in the
//   scene's working values like the image itself (before lighting, filter and transmit not
//   applied); a ray that hits nothing gives the sky or background colour it sees.
// - normal (R, G, B = x, y, z): the unit world-space surface normal turned towards the
//   camera (the side that is seen); 0 where nothing is hit.
// - depth (Z): the distance along the camera ray from the eye to the first hit (world
//   units); +∞ where nothing is hit. Never averaged: the pixel centre's ray.
// At edges (a pixel whose centre sample differs from a neighbour's in surface, albedo,
// normal or distance) albedo and normal are the mean of an n × n unjittered sub-pixel grid,
// n being the antialiasing depth when antialiasing is on, else `samples` — so edges are
// smoothed as in the image; elsewhere they are the centre sample's. Every pixel depends only on the scene and its position, so
// the images are the same for any thread count.
struct AovImages {
  std::optional<FloatImage> albedo, normal, depth;
};

AovImages render_aovs(const Scene& scene, const RenderOptions& options, const AovRequest& request);

}  // namespace solidray
