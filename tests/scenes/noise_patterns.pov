// reference: povray 320x240
// Noise-based pigment patterns (issue 6, item 5), one per tile, lit flat (ambient 1, diffuse 0).
// solidray's noise is its own (POV-Ray's tables are not copied), so this scene is compared by
// structure: box-blurred PSNR and mean colour (see tests/CMakeLists.txt).
// Row 1: bozo, spotted, marble with turbulence, wood with turbulence.
// Row 2: agate, granite, wrinkles, crackle.
// Row 3: ripples, waves, gradient with warp { turbulence }, bozo with turbulence and octaves.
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
#declare Grey = color_map { [0 rgb 0] [1 rgb 1] };

// Row 1
object { Tile pigment { bozo color_map { [0 rgb <0.1, 0.2, 0.6>] [1 rgb <1, 0.9, 0.5>] } scale 0.2 }
  finish { Flat } translate <-3, 2, 0> }
object { Tile pigment { spotted color_map { Grey } scale 0.15 } finish { Flat } translate <-1, 2, 0> }
object { Tile pigment { marble turbulence 0.8 color_map { [0 rgb <0.9, 0.9, 0.85>] [0.8 rgb <0.5, 0.45, 0.4>] [1 rgb 0.1] }
  scale 0.5 } finish { Flat } translate <1, 2, 0> }
object { Tile pigment { wood turbulence 0.05 color_map { [0 rgb <0.8, 0.5, 0.25>] [1 rgb <0.4, 0.2, 0.05>] }
  scale 0.15 rotate x * 30 } finish { Flat } translate <3, 2, 0> }

// Row 2
object { Tile pigment { agate color_map { [0 rgb <0.95, 0.9, 0.8>] [1 rgb <0.5, 0.25, 0.1>] } scale 0.5 }
  finish { Flat } translate <-3, 0, 0> }
object { Tile pigment { granite color_map { [0 rgb 0.1] [0.5 rgb <0.6, 0.5, 0.5>] [1 rgb 1] } scale 1 }
  finish { Flat } translate <-1, 0, 0> }
object { Tile pigment { wrinkles color_map { Grey } scale 0.3 } finish { Flat } translate <1, 0, 0> }
object { Tile pigment { crackle color_map { [0 rgb 0] [0.3 rgb <0.8, 0.6, 0.2>] [1 rgb 1] } scale 0.2 }
  finish { Flat } translate <3, 0, 0> }

// Row 3
object { Tile pigment { ripples color_map { Grey } scale 0.1 } finish { Flat } translate <-3, -2, 0> }
object { Tile pigment { waves color_map { Grey } scale 0.1 } finish { Flat } translate <-1, -2, 0> }
object { Tile pigment { gradient x color_map { [0 rgb <1, 0.2, 0.1>] [0.5 rgb 1] [1 rgb <1, 0.2, 0.1>] }
  warp { turbulence 0.6 } scale 0.4 } finish { Flat } translate <1, -2, 0> }
object { Tile pigment { bozo turbulence 0.5 octaves 3 omega 0.6 lambda 2.5 color_map { Grey } scale 0.3 }
  finish { Flat } translate <3, -2, 0> }
