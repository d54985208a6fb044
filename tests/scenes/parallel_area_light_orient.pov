// reference: povray 240x180
// orient on a slanted parallel area light: the grid faces along the light's axis, the way
// its light comes, not towards the light's position (59.4 dB; 49.7 dB when it turned to
// face the position; circular alone is 59.8 dB, the rest being POV-Ray's own disc map).
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 14, -9> look_at <0, 0, 0.5> angle 60 }

light_source { <0, 10, 0>, rgb 0.8 parallel point_at <-3, 0, 2>
  area_light 6*x, 6*z, 7, 7 circular orient }

plane { y, 0 pigment { rgb 1 } finish { ambient 0.1 diffuse 0.9 } }
#for (I, 0, 4)
  sphere { <-6 + 3 * I, 1.2, mod(I, 2) * 3 - 1>, 0.6 pigment { rgb <1, 0.3, 0.2> } }
#end
box { <3, 0, 3>, <4, 2.5, 4> pigment { rgb <0.3, 0.5, 1> } }
