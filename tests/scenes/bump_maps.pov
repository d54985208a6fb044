// reference: povray 240x180
// bump_map normals (src/scene/bump_map.hpp): the images of the other image tests as height
// fields. Top row, tiles facing the camera: image_map.png (8×6, colour) by brightness,
// bump_size 2; the same interpolated (interpolate 2); palette.png (16×8, a palette) by its
// indices (use_index, bump_size 0.05). Bottom row: a ball with a planar, once, interpolated
// map (as POV-Ray's textures/normals/bumpmap.pov); a tile turned under an unturned map (the
// frame across a tilted normal); a floor facing +y under the height_field image (the frame's
// fallback along y: every point reads the image's bottom row, repeating), lit low.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0.3, -10> look_at <0, 0, 0> angle 44 }
light_source { <-40, 12, -12> color rgb 1 }
light_source { <10, 40, -10> color rgb 0.4 }
background { color rgb <0.1, 0.12, 0.2> }

#declare Tile = box { <-1, -1, 0>, <1, 1, 0.2> };
#declare Shiny = finish { ambient 0.05 diffuse 0.8 specular 0.4 roughness 0.03 };

object { Tile pigment { rgb 0.8 } finish { Shiny }
  normal { bump_map { png "image_map.png" bump_size 6 } translate <-0.5, -0.5, 0> scale 1.9 }
  translate <-2.4, 1.25, 0> }
object { Tile pigment { rgb 0.8 } finish { Shiny }
  normal { bump_map { png "image_map.png" interpolate 2 } bump_size 6 translate <-0.5, -0.5, 0> scale 1.9 }
  translate <0, 1.25, 0> }
object { Tile pigment { rgb <0.9, 0.8, 0.6> } finish { Shiny }
  normal { bump_map { png "palette.png" use_index bump_size 0.05 } translate <-0.5, -0.5, 0> scale <1.9, 0.95, 1> }
  translate <2.4, 1.25, 0> }

sphere { 0, 0.95 pigment { rgb 1 } finish { Shiny }
  normal { bump_map { png "image_map.png" bump_size 8 interpolate 2 once } translate <-0.5, -0.5, 0> scale 1.9 }
  translate <-2.4, -1.1, 0> }
object { Tile rotate <30, -40, 0>
  pigment { rgb 0.8 } finish { Shiny }
  normal { bump_map { png "image_map.png" bump_size 4 } translate <-0.5, -0.5, 0> scale 1.2 }
  translate <0, -1.1, 0> }
box { <1.3, -2.3, -1>, <3.5, -2.1, 1.5> pigment { rgb <0.7, 0.8, 0.9> } finish { Shiny }
  normal { bump_map { png "height_field.png" bump_size 4 } scale <0.3, 1, 1> } }
