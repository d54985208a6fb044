// reference: povray 160x120 +FNg
// Grey output (+FNg): one 16-bit grey channel, the greyscale 0.297 R + 0.589 G + 0.114 B of
// the linear colour, taken before clamping (the bright red box at the back, rgb <3, 0.2, 0>,
// is white) and then encoded as a colour is. Red, green and blue balls under one light, a
// gradient sky and a checkered floor.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1.5, -5> look_at <0, 0.6, 0> angle 55 }
light_source { <-6, 10, -8> color rgb 1 }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.9, 0.6, 0.3>] [1 rgb <0.1, 0.3, 0.9>] } } }
plane { y, 0 pigment { checker rgb <0.8, 0.2, 0.2> rgb <0.1, 0.5, 0.9> } }
sphere { <-1.4, 0.6, 0>, 0.6 pigment { rgb <1, 0, 0> } finish { phong 0.6 } }
sphere { <0, 0.6, 0>, 0.6 pigment { rgb <0, 1, 0> } finish { phong 0.6 } }
sphere { <1.4, 0.6, 0>, 0.6 pigment { rgb <0, 0, 1> } finish { phong 0.6 } }
box { <-2.5, 0, 2>, <-1.5, 1.5, 2.5> pigment { rgb <3, 0.2, 0> } finish { ambient 1 diffuse 0 } }
