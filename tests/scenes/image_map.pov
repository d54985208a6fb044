// reference: povray 320x240
// image_map pigments (issue 6, item 5) from image_map.png (8×6 pixels, sRGB, written by
// make_image_map_png.py), lit flat (ambient 1, diffuse 0) so the image is the pigment itself.
// Top row, on tiles of the wall z = 0 (planar, map_type 0): the image repeating twice per
// tile; once over the background (clear outside, drawn moved so the edges show); bilinear
// interpolation (interpolate 2), repeating; transmit all over the background.
// Bottom row: a sphere with map_type 1 (spherical, turned so the seam and a pole show); a
// cylinder with map_type 2 (cylindrical, once: clear above and below the image); a sphere
// with a planar map, interpolated, under a light.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 0, -100>
  direction <0, 0, 100>
  right x * 8
  up y * 6
}
background { color rgb <0.2, 0.3, 0.5> }
light_source { <-30, 40, -100> color rgb 1 }

#declare Flat = finish { ambient 1 diffuse 0 };
#declare Tile = box { <-0.9, -0.9, 0>, <0.9, 0.9, 0.1> };

// Top row
object { Tile
  pigment { image_map { png "image_map.png" } translate <-0.5, -0.5, 0> scale 0.93 }
  finish { Flat } translate <-3, 1.5, 0> }
object { Tile
  pigment { image_map { png "image_map.png" once } translate <-0.4, -0.6, 0> scale 1.6 }
  finish { Flat } translate <-1, 1.5, 0> }
object { Tile
  pigment { image_map { png "image_map.png" interpolate 2 } translate <-0.5, -0.5, 0> scale 1.8 }
  finish { Flat } translate <1, 1.5, 0> }
object { Tile
  pigment { image_map { "image_map.png" map_type 0 transmit all 0.5 } translate <-0.5, -0.5, 0> scale 1.8 }
  finish { Flat } translate <3, 1.5, 0> }

// Bottom row
sphere { 0, 1.1
  pigment { image_map { png "image_map.png" map_type 1 } }
  finish { Flat } rotate y * 60 rotate x * -30 translate <-2.6, -1.4, 0> }
cylinder { <0, -1.3, 0>, <0, 1.3, 0>, 0.9
  pigment { image_map { png "image_map.png" map_type 2 once } scale <1, 1.6, 1> translate <0, -0.8, 0> }
  finish { Flat } rotate y * -30 rotate x * -15 translate <0, -1.4, 0> }
sphere { 0, 1.1
  pigment { image_map { png "image_map.png" map_type 0 interpolate 2 } translate <-0.5, -0.5, 0> scale 2.2 }
  finish { ambient 0.2 diffuse 0.8 } translate <2.6, -1.4, 0> }
