// reference: povray 240x120
// image_pattern (issue 6, item 5): the brightness of image_map.png (see image_map.pov) as a
// pattern value, lit flat. Left: through a colour map, repeating. Right: interpolated, once
// (0 outside the image), choosing between two pigments of a pigment map.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 0, -100>
  direction <0, 0, 100>
  right x * 4
  up y * 2
}
background { color rgb <0.2, 0.3, 0.5> }

#declare Flat = finish { ambient 1 diffuse 0 };
#declare Tile = box { <-0.9, -0.9, 0>, <0.9, 0.9, 0.1> };

object { Tile
  pigment { image_pattern { png "image_map.png" }
    color_map { [0 rgb <0, 0, 0.3>] [0.3 rgb <1, 0.2, 0>] [0.6 rgb <1, 1, 0.4>] }
    translate <-0.5, -0.5, 0> scale 0.93 }
  finish { Flat } translate <-1, 0, 0> }
object { Tile
  pigment { image_pattern { png "image_map.png" interpolate 2 once }
    pigment_map { [0 checker rgb 0.2, rgb 0.8 scale 0.1] [0.5 rgb <0.2, 0.9, 0.3>] }
    translate <-0.4, -0.6, 0> scale 1.6 }
  finish { Flat } translate <1, 0, 0> }
