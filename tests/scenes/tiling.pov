// reference: povray 160x120
// tiling 1 (squares on the x–z plane: 2·max(|dx|, |dz|) from each unit square's centre) as a
// grey pigment and through colour maps, moved by transformations.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -5> look_at <0, 0, 0> right x * image_width / image_height angle 50 }
light_source { <-4, 10, -6> color rgb 1 }
plane { y, 0 pigment { tiling 1 color_map { [0 rgb 0] [1 rgb 1] } scale 1.5 rotate y * 20 } finish { ambient 0.3 diffuse 0.7 } }
box { <-1, 0, -1>, <1, 1.5, 1> pigment { tiling 1 color_map { [0 rgb <1, 0.3, 0.1>] [0.5 rgb <0.2, 0.4, 1>] [1 rgb 1] } scale 0.5 }
  finish { ambient 0.2 diffuse 0.8 } translate <-2, 0, 1> }
sphere { <2, 1, 1>, 1 pigment { tiling 1 color_map { [0 rgb <0.1, 0.8, 0.2>] [1 rgb <1, 1, 0.2>] } scale 0.4 rotate x * 30 }
  finish { ambient 0.2 diffuse 0.8 phong 0.5 } }
