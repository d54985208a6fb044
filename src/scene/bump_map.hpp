#pragma once

// `normal { bump_map { png "file" [map_type M] [once] [interpolate I] [bump_size F]
// [use_index | use_color] } }`: an image as a height field that tilts the normal.

#include "core/vec3.hpp"
#include "scene/image_map.hpp"

namespace solidray {

// POV-Ray 3.7's rule, measured from its perturbed normals (read back through slope pigments
// in 16-bit linear renders of planes facing +z, −z, <0.6, 0, 0.8>, <0, 0.6, 0.8> and +y,
// under impulse, ramp, edge and palette images; reproduced there to 10⁻⁴):
//  - the height of a pixel is the brightness 0.297 r + 0.589 g + 0.114 b of the file's
//    values taken as they are (gamma 1), or with `use_index` a palette image's index itself
//    (0 … 255, not scaled);
//  - each pixel (i, j), j counted up from the image's bottom row, has a tilt
//      a = ½·(h(i+1, j−1) − h(i−1, j−1)),  b = ½·(h(i+1, j−1) + h(i−1, j−1)) − h(i, j):
//    the slopes of the plane through the pixel and its two diagonal neighbours below it,
//    with b's sign turned (POV-Ray's image rows run downwards). The neighbours wrap round
//    the image's edges, also for a `once` image;
//  - the point's pixel gives the tilt. With `interpolate` the same stencil reads heights at
//    the point itself and one pixel down to either side, each interpolated bilinearly between
//    pixel centres after its place is taken modulo the image's size — wrapping round the
//    edges for a repeating image (the tilts of the four pixels around the point, mixed), and
//    clamped at the edges for a `once` image. Outside a `once` image: no tilt;
//  - the unit normal n (in pattern space, turned to face the ray) leans in the frame
//    U = ŷ × n / |ŷ × n| (ẑ × n where n lies along y), V = n × U:
//      n' = n + bump_size·(a·U + b·V), normalised by the caller.
//    For a plane facing the image (n = ẑ) that is n + bump_size·(a, b, 0). The strength
//    does not depend on the image's size or the pattern's scale: a and b are differences
//    between neighbouring pixels.
// Returns n itself where the map has no pixel. No allocation: at most twelve pixel reads.
Vec3 bump_map_normal(const ImageMap& map, bool use_index, double bump_size, const Vec3& n, const Vec3& p);

// The tilt (a, b) of pixel (i, j) (wrapping indices), exposed for tests.
void bump_map_pixel_tilt(const ImageMapPixels& pixels, bool use_index, long long i, long long j, double& a, double& b);

}  // namespace solidray
