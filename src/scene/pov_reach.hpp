#pragma once

#include "scene/scene_description.hpp"

namespace solidray {

// How far POV-Ray 3.7 sees a primitive of this kind (Shape::reach), as probed with trace()
// and camera, reflected, refracted and shadow rays, which all follow the same rule:
//   - sphere, disc, torus, quadric, superellipsoid, blob, sor, lathe, prism, sphere_sweep:
//     hits closer than pov_max_distance (1e7) to the ray's start, in world units whatever
//     the object's scale;
//   - plane, triangle, smooth_triangle, mesh, mesh2, polygon: closer than or at 1e7;
//   - box, poly/cubic/quartic, height_field, bicubic_patch, isosurface, julia_fractal,
//     parametric, text, lemon, ovus, NURBS patches: no limit;
//   - cylinder and cone: 1e7 in their own unit space (Cylinder::intersect applies it there;
//     their reach as operands of CSG is unlimited);
//   - CSG: no limit of its own; its primitives keep theirs (intersect_within_reach).
double pov_reach(const PrimitiveDesc& primitive);

}  // namespace solidray
