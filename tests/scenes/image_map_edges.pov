// reference: povray 64x32
// Image pixels whose edges fall exactly on render pixel centres: the orthographic camera
// (at 64×32, sizes that are powers of two so that POV-Ray's and solidray's ray arithmetic
// are both exact) puts a render pixel centre on every multiple of 1/16 in x and y, so the
// boundaries of the 4×4 image_map_edges.png (make_image_map_edges_png.py), at multiples of
// ¼, are hit exactly.
// Left to right, each `once` over the unit square, planar (map_type 0), not interpolated:
// image_map, image_pattern (greyscale through a colour map) and bump_map. POV-Ray 3.7 gives
// a point on a boundary the pixel right of / above it, and still shows the edges u = 1 and
// v = 1 of a once image, where the place taken modulo 1 reads the first column and the
// bottom row (not the last ones).
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  orthographic
  location <1.71875, 0.46875, -1>
  direction z
  right 4 * x
  up 2 * y
}
background { color rgb <0.1, 0.1, 0.6> }
light_source { <0.3, 0.8, -3> color rgb 1 }

plane { z, 0
  pigment { image_map { png "image_map_edges.png" once } }
  finish { ambient 1 diffuse 0 }
  clipped_by { box { <-0.1, -0.1, -1>, <1.1, 1.1, 1> } }
}
plane { z, 0
  pigment { image_pattern { png "image_map_edges.png" once } color_map { [0 rgb 0] [1 rgb <1, 0.8, 0.6>] } }
  finish { ambient 1 diffuse 0 }
  clipped_by { box { <-0.1, -0.1, -1>, <1.1, 1.1, 1> } }
  translate 1.25 * x
}
plane { z, 0
  pigment { rgb 1 }
  normal { bump_map { png "image_map_edges.png" once bump_size 3 } }
  finish { ambient 0 diffuse 1 }
  clipped_by { box { <-0.1, -0.1, -1>, <1.1, 1.1, 1> } }
  translate 2.5 * x
}
