// Lemons (POV-Ray 3.7.1's object; Debian's POV-Ray 3.7.0 cannot draw them, so the reference
// is solidray's own render, looked at, and checked against POV-Ray isosurfaces of the same
// lemon functions: 67.8 dB without the open lemon, which an isosurface cannot show): a pointed lemon, one with flat ends of different radii, an open one seen into,
// one with an inner radius too small (a spherical segment, with a warning), one in CSG.
// reference: solidray 320x240
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.3, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 4, -4> color rgb 0.4 }
background { color rgb <0.6, 0.7, 0.9> }
plane { y, -1 pigment { checker color rgb 0.85 color rgb 0.4 } }
lemon { <-2.6, -1, 0.5>, 0, <-2.6, 1.5, 0.5>, 0, 1.6 pigment { color rgb <0.9, 0.8, 0.2> } finish { phong 0.6 } }
lemon { <-0.8, -1, 0.8>, 0.5, <-0.8, 1, 0.8>, 0.3, 1.5 pigment { color rgb <0.3, 0.7, 0.45> } finish { phong 0.5 } }
lemon { <1, -0.2, 1>, 0.45, <1, 1.4, 0.4>, 0.35, 1.3 open pigment { color rgb <0.85, 0.4, 0.25> } }
lemon { <2.7, -1, 0.6>, 0.5, <2.7, 0, 0.6>, 0.4, 0.1 pigment { color rgb <0.45, 0.5, 0.95> } finish { phong 0.6 } }
difference {
  lemon { <-0.6, 0, 0>, 0.2, <0.8, 0, 0>, 0.2, 1.2 }
  box { <0, 0, -1>, <1, 1, 0> }
  pigment { color rgb <0.8, 0.5, 0.8> }
  translate <0, -0.6, -2>
}
