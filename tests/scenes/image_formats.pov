// reference: povray 320x240
// image_map from every file type solidray reads besides PNG's colours (make_image_formats.py
// writes the pictures; image_formats.jpg is a POV-Ray render), lit flat (ambient 1, diffuse 0)
// over a checkered wall, so that alpha and transmit show what lies behind.
// Top row: a colour JPEG (by keyword), the same JPEG by its extension alone and
// interpolated; a GIF with a transparent entry (3) and `filter 2, 0.8` on its blue entry; a
// Radiance HDR (colours up to 4, shown at ambient 0.25).
// Bottom row: an RGBA PNG whose alpha falls to 0 at the right, plain and with `transmit all
// 0.3`; a 32-bit TGA with four bands of alpha; image_pattern's use_alpha of the PNG (black
// where opaque, white where clear).
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 0, -100>
  direction <0, 0, 100>
  right x * 8
  up y * 6
}
background { color rgb <0.2, 0.3, 0.5> }
plane { z, 1 pigment { checker rgb <0.9, 0.9, 0.9> rgb <0.8, 0.1, 0.5> scale 0.4 } finish { ambient 1 diffuse 0 } }

#declare Flat = finish { ambient 1 diffuse 0 };
#declare Tile = box { <-0.9, -0.9, 0>, <0.9, 0.9, 0.1> };
// (1.79, not 1.8: pixel centres of the render then never fall exactly on an image column
// boundary, where the two renderers round differently)
#macro Place(P) translate <-0.5, -0.5, 0> scale 1.79 #end

// Top row
object { Tile pigment { image_map { jpeg "image_formats.jpg" } Place(0) } finish { Flat } translate <-3, 1.5, 0> }
object { Tile pigment { image_map { "image_formats.jpg" interpolate 2 } Place(0) } finish { Flat } translate <-1, 1.5, 0> }
object { Tile pigment { image_map { gif "image_formats.gif" filter 2, 0.8 } Place(0) } finish { Flat } translate <1, 1.5, 0> }
object { Tile pigment { image_map { hdr "image_formats.hdr" } Place(0) } finish { ambient 0.25 diffuse 0 } translate <3, 1.5, 0> }

// Bottom row
object { Tile pigment { image_map { png "image_formats_alpha.png" } Place(0) } finish { Flat } translate <-3, -1.5, 0> }
object { Tile pigment { image_map { png "image_formats_alpha.png" transmit all 0.3 } Place(0) } finish { Flat }
  translate <-1, -1.5, 0> }
object { Tile pigment { image_map { tga "image_formats_alpha.tga" } Place(0) } finish { Flat } translate <1, -1.5, 0> }
object { Tile
  pigment { image_pattern { png "image_formats_alpha.png" use_alpha } colour_map { [0 rgb 0] [1 rgb 1] } Place(0) }
  finish { Flat } translate <3, -1.5, 0> }
