// reference: povray 320x240
// Warps and the patterns of issue "missing patterns and warps", lit flat (ambient 1,
// diffuse 0) so the image is the pigment itself.
// Row 1, spheres: slope y; slope <1,1,0>, 0.2, 0.8; slope -y altitude x, -1, 1; slope point_at.
// Row 2: quilted pigment (control0 0.5, control1 0.8); checker with a repeat warp (offset and
//        flip); gradient with two black holes (one inverse); a sphere of checkers through a
//        spherical warp.
// Row 3: the object pattern (a sphere and a box inside the tile); a tiles texture; hexagons
//        through a planar warp; a cylinder of checkers through a cylindrical warp and a torus
//        of hexagons through a toroidal warp.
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
#declare Ball = sphere { 0, 0.85 };
#declare Grey = color_map { [0 rgb 0] [1 rgb 1] };

// Row 1: slope
object { Ball pigment { slope { y } color_map { Grey } } finish { Flat } translate <-3, 2, 0> }
object { Ball pigment { slope { <1, 1, 0>, 0.2, 0.8 } color_map { [0 rgb <0.1, 0.1, 0.6>] [1 rgb <1, 0.9, 0.2>] } }
  finish { Flat } translate <-1, 2, 0> }
object { Ball pigment { slope { -y altitude x, -1, 1 } color_map { [0 rgb <0.8, 0, 0>] [0.5 rgb 1] [1 rgb <0, 0.5, 0>] } }
  finish { Flat } translate <1, 2, 0> }
object { Ball pigment { slope { point_at <5, 5, -10> } color_map { Grey } } finish { Flat } translate <3, 2, 0> }

// Row 2: quilted, repeat, black_hole, spherical
object { Tile pigment { quilted control0 0.5 control1 0.8 color_map { [0 rgb <0.9, 0.8, 0.6>] [0.5 rgb <0.2, 0.1, 0.4>] }
  scale 0.45 } finish { Flat } translate <-3, 0, 0> }
object { Tile
  pigment { gradient x color_map { [0 rgb <1, 0.2, 0.1>] [0.6 rgb <1, 1, 0.3>] [1 rgb <0.1, 0.2, 0.8>] } scale 0.5
            warp { repeat 0.4 * x offset <0, 0.15, 0> flip <1, 1, 0> } rotate z * 10 }
  finish { Flat } translate <-1, 0, 0> }
object { Tile
  pigment { gradient y color_map { [0 rgb <0.1, 0.4, 0.2>] [0.5 rgb <0.9, 0.9, 0.7>] [1 rgb <0.1, 0.4, 0.2>] } scale 0.3
            warp { black_hole <0.4, 0.4, 0>, 0.5 } warp { black_hole <-0.4, -0.4, 0>, 0.45 strength 1.5 inverse } }
  finish { Flat } translate <1, 0, 0> }
object { Ball
  pigment { checker rgb <0.9, 0.9, 0.8> rgb <0.6, 0.1, 0.1> scale <1 / 12, 1 / 6, 1> warp { spherical orientation y dist_exp 0 } rotate y * 20 }
  finish { Flat } translate <3, 0, 0> }

// Row 3: object, tiles, planar, cylindrical and toroidal
#declare Holder = union { sphere { <-0.3, 0.3, 0>, 0.4 } box { <0, -0.7, -1>, <0.6, 0, 1> rotate z * 20 } };
object { Tile pigment { object { Holder pigment { rgb <0.2, 0.3, 0.8> } pigment { checker rgb 1 rgb <0.9, 0.5, 0.1> scale 0.15 } } }
  finish { Flat } translate <-3, -2, 0> }
object { Tile
  texture { tiles { texture { pigment { rgb <0.8, 0.8, 0.9> } finish { Flat } }
                    tile2 texture { pigment { gradient x color_map { [0 rgb <0.5, 0, 0>] [1 rgb <1, 0.8, 0>] } } finish { Flat } } }
            scale 0.45 rotate z * 30 } translate <-1, -2, 0> }
object { Tile
  pigment { hexagon rgb <0.9, 0.2, 0.2>, rgb <0.9, 0.9, 0.9>, rgb <0.2, 0.3, 0.7> scale 0.2 warp { planar <0, 1, 1>, 0.3 } }
  finish { Flat } translate <1, -2, 0> }
object { cylinder { -0.8 * y, 0.8 * y, 0.45 }
  pigment { checker rgb <0.2, 0.6, 0.3> rgb <0.9, 0.9, 0.6> scale <1 / 8, 0.2, 1> warp { cylindrical orientation y } rotate y * 15 }
  finish { Flat } translate <2.45, -2, 0> }
object { torus { 0.35, 0.15 rotate x * 90 }
  pigment { hexagon rgb <0.9, 0.3, 0.1>, rgb <0.2, 0.2, 0.2>, rgb <0.9, 0.9, 0.9> scale 0.05
            warp { toroidal orientation z major_radius 0.35 dist_exp 1 } }
  finish { Flat } translate <3.45, -2, 0> }
