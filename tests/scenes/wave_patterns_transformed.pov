// reference: povray 160x120
// ripples and waves moved with the patterns: scaled, rotated and translated pigments and
// normals, a layered texture (the normal in its bottom layer), and number_of_waves 3 (the
// first three of POV-Ray's sources).
#version 3.7;
global_settings { assumed_gamma 1.0 number_of_waves 3 }
camera { location <0, 3, -6> look_at <0, 0.3, 0> angle 55 }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, -1
  pigment { waves frequency 1.3 phase 0.1 color_map { [0 rgb <0.1, 0.1, 0.4>] [1 rgb <0.9, 1, 0.9>] }
            scale <2, 1, 0.7> rotate y * 35 translate <0.5, 0, 1> } }
sphere { <-1.3, 0.4, 0>, 1.1
  pigment { rgb <0.8, 0.7, 0.3> } normal { ripples 0.7 scale 0.35 rotate <30, 20, 0> translate x } finish { phong 0.6 } }
sphere { <1.3, 0.4, 0>, 1.1
  texture { pigment { ripples scale 0.5 rotate x * 60 color_map { [0 rgb <0.2, 0.6, 0.3>] [1 rgb 1] } } normal { waves 0.4 scale 0.6 } }
  texture { pigment { waves scale 0.3 color_map { [0 rgbt <1, 0, 0, 0.5>] [1 rgbt 1] } } } }
