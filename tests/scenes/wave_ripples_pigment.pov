// reference: povray 160x120
// A ripples pigment around POV-Ray's ten default wave sources (wave_sources.hpp): on a floor,
// a wall facing the camera and a ball, with frequency and phase on the wall (they act inside
// the rings and again on the colour map). The rings' centres are POV-Ray's measured ones.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, -1 pigment { ripples color_map { [0 rgb <0.1, 0.2, 0.5>] [1 rgb <0.9, 0.9, 0.7>] } } }
plane { -z, -3 pigment { ripples frequency 0.7 phase 0.2 color_map { [0 rgb 0.1] [0.5 rgb <0.8, 0.3, 0.1>] [1 rgb 1] } } }
sphere { <0, 0.5, 0>, 1.4 pigment { ripples color_map { [0 rgb <0.2, 0.5, 0.1>] [1 rgb <1, 1, 0.8>] } } finish { phong 0.4 } }
