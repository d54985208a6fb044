// reference: povray 160x120 File_Gamma=2.2
// A power-law File_Gamma (POV-Ray's INI option, which solidray's command line takes too):
// light L is written as L^(1/2.2) instead of sRGB-encoded, over a range of greys and colours.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -6> look_at 0 right x * image_width / image_height angle 60 }
light_source { <-4, 6, -6> color rgb 1 }
background { color rgb 0.002 }
#for (I, 0, 4)
  sphere { <-3 + 1.5 * I, 0.9, 0>, 0.65 pigment { color rgb 0.05 + 0.2 * I } }
  sphere { <-3 + 1.5 * I, -0.9, 0>, 0.65 pigment { color rgb <0.9, 0.5 - 0.1 * I, 0.1 + 0.2 * I> } finish { phong 0.6 } }
#end
