// reference: povray 160x120
// A waves normal (each of POV-Ray's ten sources with its own measured frequency) on a lit
// floor and ball, and a ripples normal with frequency and phase on the back wall.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <5, 3, -4> color rgb 0.4 }
plane { y, -1 pigment { rgb <0.7, 0.8, 0.9> } normal { waves 0.6 } finish { phong 0.6 phong_size 40 } }
plane { -z, -3 pigment { rgb <0.9, 0.7, 0.5> } normal { ripples 0.8 frequency 1.5 phase 0.25 } }
sphere { <0, 0.5, 0>, 1.4 pigment { rgb <0.9, 0.4, 0.3> } normal { waves 0.5 frequency 2 } finish { phong 0.5 } }
