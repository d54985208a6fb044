// reference: povray 200x150
// List patterns as normals with a bump amount (no entries): checker, hexagon, brick, square
// and triangular, whose entry numbers are differentiated numerically, so the surfaces stay
// flat inside the cells and show lit grooves along the edges (POV-Ray's normals, measured).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.3, 0> angle 50 }
light_source { <-5, 9, -6> color rgb 1 }
light_source { <6, 4, -5> color rgb 0.4 }
plane { y, -1 pigment { rgb 0.7 } normal { hexagon 1.6 scale 0.3 rotate y * 15 } finish { phong 0.8 phong_size 60 } }
sphere { <-2.2, 0.2, 0>, 1 pigment { rgb <0.9, 0.5, 0.3> } normal { checker 0.8 scale 0.35 } finish { phong 0.6 } }
sphere { <0, 0.2, 0>, 1 pigment { rgb <0.4, 0.7, 0.9> } normal { brick 1.2 brick_size <0.4, 0.2, 0.3> mortar 0.03 } finish { phong 0.6 } }
sphere { <2.2, 0.2, 0>, 1 pigment { rgb <0.6, 0.9, 0.4> } normal { square, 0.6 scale 0.3 rotate <20, 30, 0> } finish { phong 0.6 } }
box { <-1.2, -1, 1.5>, <1.2, 0.2, 2.5> pigment { rgb <0.9, 0.8, 0.5> } normal { triangular scale 0.25 rotate x * 90 } finish { phong 0.6 } }
