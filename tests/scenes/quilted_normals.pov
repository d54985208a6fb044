// reference: povray 240x180
// The quilted normal (POV-Ray's own tilt, not the numerical slope) on lit spheres and a
// slab, and a slope pigment that sees the perturbed normal. The slab's top lies inside the
// quilted cubes (y = 0.3 in pattern units), not on their faces, where the side of a cube
// boundary a hit point rounds to would decide the tilt.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.2, 0> angle 40 }
light_source { <-5, 10, -8> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.3 }
background { color rgb <0.2, 0.3, 0.5> }
box { <-4, -1.5, -2>, <4, -0.7, 4> pigment { rgb 0.8 } normal { quilted 0.7 control0 0.5 control1 0.5 scale 0.5 translate y * 0.2 } }
sphere { <-1.1, 0.2, 0>, 1 pigment { rgb <0.8, 0.6, 0.3> } normal { quilted 0.8 scale 0.3 } finish { phong 0.5 } }
sphere { <1.1, 0.2, 0>, 1
  pigment { slope { y } color_map { [0 rgb <0.2, 0.2, 0.6>] [1 rgb <1, 0.9, 0.6>] } }
  normal { quilted 1.5 control0 0 control1 1 scale 0.4 rotate y * 30 } }
