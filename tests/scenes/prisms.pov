// Prisms: a frame (two linear sub-prisms, the even-odd rule), an unclosed polygon closed by
// itself, a bezier_spline outline, a conic_sweep pyramid, an open one, one in CSG.
// reference: povray 320x240
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.3, 0> angle 52 }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 4, -4> color rgb 0.35 }
background { color rgb <0.6, 0.7, 0.9> }
plane { y, -1 pigment { checker color rgb 0.85 color rgb 0.4 } }
prism { linear_spline -1, 0.2, 10,
  <0, 0>, <1.4, 0>, <1.4, 1.6>, <0, 1.6>, <0, 0>,
  <0.4, 0.4>, <1, 0.4>, <1, 1.2>, <0.4, 1.2>, <0.4, 0.4>
  pigment { color rgb <0.9, 0.4, 0.25> } translate <-3, 0, -0.2>
}
prism { -1, 0.6, 5, <0, 0>, <1, 0.2>, <0.7, 1>, <0.2, 0.9>, <-0.2, 0.4>
  pigment { color rgb <0.3, 0.7, 0.4> } finish { phong 0.4 } translate <-1, 0, -1.2>
}
prism { bezier_spline -1, 0.4, 16,
  <1, 0>, <1, 0.55>, <0.55, 1>, <0, 1>,
  <0, 1>, <-0.55, 1>, <-1, 0.55>, <-1, 0>,
  <-1, 0>, <-1, -0.3>, <-0.3, -1>, <0, -1>,
  <0, -1>, <0.55, -1.2>, <1, -0.55>, <1, 0>
  pigment { color rgb <0.4, 0.5, 0.95> } finish { phong 0.5 } scale 0.7 translate <0.6, 0, 0.8>
}
prism { conic_sweep linear_spline 0, 1, 5, <-1, -1>, <1, -1>, <1, 1>, <-1, 1>, <-1, -1>
  rotate x * 180 translate y * 1.4 scale 0.7 pigment { color rgb <0.95, 0.85, 0.3> } translate <2.6, -0.3, 0>
}
prism { -1, -0.2, 4, <0, 0>, <0.8, 0>, <0.8, 0.8>, <0, 0.8> open
  pigment { color rgb <0.8, 0.5, 0.9> } translate <1.2, 0, -1.6>
}
difference {
  prism { -0.9, 0.9, 4, <-0.5, -0.5>, <0.5, -0.5>, <0.5, 0.5>, <-0.5, 0.5> }
  sphere { <0, 0.9, -0.5>, 0.5 }
  pigment { color rgb <0.5, 0.9, 0.9> } rotate y * 30 translate <-0.9, 0, 1.6>
}
