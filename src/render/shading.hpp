#pragma once

#include "core/color.hpp"
#include "core/ray.hpp"
#include "geometry/shape.hpp"
#include "render/ray_counters.hpp"
#include "scene/scene.hpp"

namespace solidray {

// The colour seen along `ray`: the shaded nearest hit, or the background.
Color trace(const Scene& scene, const Ray& ray, RayCounters& counters);

// POV-Ray 3.7's local illumination at a hit (ambient, emission, and per light: diffuse
// with brilliance, Phong and Blinn specular highlights, shadows by occlusion rays).
Color shade_hit(const Scene& scene, const Ray& ray, const Hit& hit, RayCounters& counters);

// Where a ray leaving a surface point should start so that it cannot find the surface it
// leaves: `p` moved off the surface along `side` (the unit normal on the side the new ray
// goes), by a distance relative to the magnitude of p's coordinates.
Vec3 offset_from_surface(const Vec3& p, const Vec3& side);

}  // namespace solidray
