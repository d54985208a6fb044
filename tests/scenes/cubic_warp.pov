// reference: povray 240x180
// warp { cubic }: POV-Ray's box uv net mapped around the origin onto any object (p to the
// net's (u, v) of p / max |p|, and max |p| as the third coordinate). Left: image_map.png
// (8×6 pixels, every pixel its own colour) on a sphere, so each face's quarter or third of
// the net shows where it lands; middle: a checker of the net's 4 × 3 faces on a box turned
// to show three faces; right: gradients across u and v on a torus, cut by rings of m.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 2.5, -7>
  look_at <0, 0, 0>
  right x * image_width / image_height
  angle 50
}
background { color rgb <0.2, 0.3, 0.5> }
light_source { <-30, 40, -100> color rgb 1 }
#declare Flat = finish { ambient 1 diffuse 0 };

sphere { 0, 1
  pigment { image_map { png "image_map.png" } warp { cubic } }
  finish { Flat } rotate <-20, 35, 0> translate <-2.4, 0, 0> }
box { -0.9, 0.9
  pigment { checker rgb <1, 0.3, 0.2>, rgb 0.95 scale <1 / 4, 1 / 3, 100> warp { cubic } }
  finish { Flat } rotate <-25, 30, 0> }
torus { 0.8, 0.35
  pigment { function { mod(x * 4, 1) * 0.7 + mod(y * 3, 1) * 0.3 } color_map { [0 rgb <0, 0.2, 0.6>] [1 rgb <1, 0.9, 0.3>] }
    warp { cubic } }
  finish { Flat } rotate <-60, 0, 20> translate <2.4, 0, 0> }
