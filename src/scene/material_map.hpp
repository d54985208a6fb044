#pragma once

#include "core/vec3.hpp"
#include "scene/image_map.hpp"

namespace solidray {

// `texture { material_map { png "file" [map_type M] [once] texture {…} … } }`: the image
// chooses among `count` textures. A pixel's number is its palette index, or for an image
// without a palette its red sample as 8 bits (0–255: the file read with gamma 1). Measured
// from POV-Ray 3.7's renders: a number above `count` is taken modulo `count`, one equal to
// it picks the last texture (so with 4 textures, 4 picks the fourth and 5 the second), and
// outside a `once` image the first texture shows. The pixel is the one holding the point
// (as an image_map's without interpolation). Returns 0 … count − 1.
int material_map_index(const ImageMap& map, const Vec3& pattern_point, int count);

// The rule above for a pixel's number.
int material_index_of(int number, int count);

}  // namespace solidray
