// Lathes: a cubic_spline vase, a linear profile (a cone on a cylinder), a bezier_spline pod,
// one turned in a difference.
// reference: povray 320x240
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.5, -7> look_at <0, 0.5, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 4, -4> color rgb 0.35 }
background { color rgb <0.6, 0.7, 0.9> }
plane { y, -1 pigment { checker color rgb 0.85 color rgb 0.4 } }
lathe { cubic_spline 8, <0, -1.2>, <0, -1>, <0.7, -0.9>, <0.9, 0>, <0.4, 0.8>, <0.6, 1.5>, <0.5, 1.6>, <0.4, 1.7>
  pigment { color rgb <0.85, 0.4, 0.25> } finish { phong 0.6 } translate <-2.3, 0, 0.5>
}
lathe { linear_spline 4, <0, -1>, <0.8, -1>, <0.8, 0.2>, <0, 1.2>
  pigment { color rgb <0.3, 0.7, 0.45> } finish { phong 0.5 } translate <0, 0, 1>
}
lathe { bezier_spline 8, <0, -1>, <1, -1>, <0.9, 0>, <0.5, 0.3>, <0.5, 0.3>, <0.2, 0.5>, <0.6, 1>, <0, 1.2>
  pigment { color rgb <0.95, 0.85, 0.3> } finish { phong 0.5 } translate <0, 0, -1.3>
}
difference {
  lathe { 5, <0, -0.8>, <0.7, -0.8>, <0.7, 0.8>, <0.3, 0.8>, <0, 0.3> rotate z * 60 }
  sphere { <0, 0, -0.6>, 0.5 }
  pigment { color rgb <0.45, 0.5, 0.95> }
  translate <2.3, 0, 0.5>
}
