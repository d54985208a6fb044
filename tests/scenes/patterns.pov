// reference: povray 320x240
// Pigment patterns without noise (issue 6, item 5): each tile of a 4×3 wall shows one
// pattern, lit flat (ambient 1, diffuse 0) so the image is the pigment itself.
// Row 1: checker, hexagon, brick, gradient with a hard step.
// Row 2: radial with frequency, onion with a sine wave, leopard, spherical / cylindrical /
//        planar / boxed in quarters.
// Row 3: gradient with triangle / scallop / cubic / poly waves and phase; a pigment_map of
//        sub-pigments; checker of pigments; a colour map with filter and transmit over the
//        background.
#version 3.7;
global_settings { assumed_gamma 1.0 }

// Far away with a narrow view: nearly orthographic, the wall plane z = 0 spans 8 × 6 units.
camera {
  location <0, 0, -100>
  direction <0, 0, 100>
  right x * 8
  up y * 6
}
background { color rgb <0.2, 0.3, 0.5> }

#declare Flat = finish { ambient 1 diffuse 0 };
#declare Tile = box { <-0.9, -0.9, 0>, <0.9, 0.9, 0.1> };

// Row 1
object { Tile
  pigment { checker color rgb <0.9, 0.8, 0.2> color rgb <0.1, 0.2, 0.6> scale 0.3 rotate z * 30 }
  finish { Flat } translate <-3, 2, 0> }
object { Tile
  pigment { hexagon color rgb <1, 0.3, 0.2>, color rgb <0.2, 0.8, 0.3>, color rgb <0.2, 0.3, 0.9>
            scale 0.2 rotate x * -90 }
  finish { Flat } translate <-1, 2, 0> }
object { Tile
  pigment { brick color rgb 0.85, color rgb <0.7, 0.25, 0.15> brick_size <0.8, 0.3, 0.45> mortar 0.06
            translate <0.1, 0.05, 0> }
  finish { Flat } translate <1, 2, 0> }
object { Tile
  pigment { gradient <1, 0.8, 0>
            color_map { [0 rgb <1, 0, 0>] [0.5 rgb <1, 1, 0>] [0.5 rgb <0, 0, 1>] [1 rgb <0, 1, 1>] }
            scale 0.71 }
  finish { Flat } translate <3, 2, 0> }

// Row 2
object { Tile
  pigment { radial frequency 6 color_map { [0 rgb 1] [0.5 rgb <0.8, 0.2, 0.1>] [1 rgb 1] } rotate x * -90 }
  finish { Flat } translate <-3, 0, 0> }
object { Tile
  pigment { onion sine_wave color_map { [0.2 rgb <0.1, 0.1, 0.3>] [0.8 rgb <1, 0.9, 0.6>] } scale 0.25 }
  finish { Flat } translate <-1, 0, 0> }
object { Tile
  pigment { leopard color_map { [0 rgb <0.9, 0.7, 0.3>] [0.3 rgb <0.3, 0.2, 0.1>] [1 rgb 0] } scale 0.06 }
  finish { Flat } translate <1, 0, 0> }
union {
  box { <-0.9, 0, 0>, <0, 0.9, 0.1> pigment { spherical color_map { [0 rgb 0] [1 rgb <1, 0.5, 0>] } scale 0.5
          translate <-0.45, 0.45, 0> } }
  box { <0, 0, 0>, <0.9, 0.9, 0.1> pigment { cylindrical color_map { [0 rgb 0] [1 rgb <0, 1, 0.5>] } scale 0.4
          translate <0.45, 0.45, 0> } }
  box { <-0.9, -0.9, 0>, <0, 0, 0.1> pigment { planar color_map { [0 rgb 0] [1 rgb <0.5, 0.5, 1>] } scale 0.3
          translate <-0.45, -0.45, 0> } }
  box { <0, -0.9, 0>, <0.9, 0, 0.1> pigment { boxed color_map { [0 rgb 0] [1 rgb 1] } scale 0.4
          rotate z * 20 translate <0.45, -0.45, 0> } }
  finish { Flat } translate <3, 0, 0> }

// Row 3
union {
  box { <-0.9, 0.45, 0>, <0.9, 0.9, 0.1> pigment { gradient x triangle_wave scale 0.5 } }
  box { <-0.9, 0, 0>, <0.9, 0.45, 0.1> pigment { gradient x scallop_wave scale 0.5 } }
  box { <-0.9, -0.45, 0>, <0.9, 0, 0.1> pigment { gradient x cubic_wave phase 0.25 scale 0.5 } }
  box { <-0.9, -0.9, 0>, <0.9, -0.45, 0.1> pigment { gradient x poly_wave 3 frequency 2 scale 0.5 } }
  finish { Flat } translate <-3, -2, 0> }
object { Tile
  pigment { gradient y
            pigment_map { [0.2 checker color rgb 1 color rgb 0 scale 0.15]
                          [0.8 rgb <0.9, 0.2, 0.2>] }
            translate y * -0.5 scale 1.8 }
  finish { Flat } translate <-1, -2, 0> }
object { Tile
  pigment { checker pigment { gradient x color_map { [0 rgb <1, 1, 0>] [1 rgb <0, 0.5, 0>] } scale 0.3 },
                    pigment { rgb <0.3, 0, 0.5> }
            scale 0.6 }
  finish { Flat } translate <1, -2, 0> }
object { Tile
  pigment { onion color_map { [0 rgbf <1, 0.2, 0.2, 0.8>] [0.5 rgbt <1, 1, 1, 0.9>] [1 rgb <0.1, 0.6, 0.1>] }
            scale 0.45 }
  finish { Flat } translate <3, -2, 0> }
