// Surfaces of revolution: a vase, an open goblet (the inside shows), one turned on its side
// with sturm, and one in a difference.
// reference: povray 320x240
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.5, -7> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 4, -4> color rgb 0.35 }
background { color rgb <0.6, 0.7, 0.9> }
plane { y, -1 pigment { checker color rgb 0.85 color rgb 0.4 } }
sor { 7, <0.0, -0.6>, <0.55, -1>, <0.8, -0.4>, <0.45, 0.5>, <0.35, 0.9>, <0.6, 1.6>, <0.4, 2.2>
  pigment { color rgb <0.85, 0.4, 0.25> } finish { phong 0.6 }
  translate <-2.3, 0, 0.5>
}
sor { 6, <0.1, -1.2>, <0.5, -1>, <0.2, -0.6>, <0.2, 0.2>, <0.8, 1.2>, <0.9, 1.5>
  open
  pigment { color rgb <0.3, 0.7, 0.45> } finish { phong 0.5 }
  translate <0, 0, 0.8>
}
difference {
  sor { 5, <0.3, -1>, <0.7, -0.8>, <0.5, 0>, <0.7, 0.8>, <0.3, 1> sturm rotate z * 70 }
  box { <-2, 0, -2>, <2, 2, -0.2> }
  pigment { color rgb <0.45, 0.5, 0.95> }
  translate <2.3, 0, 0.5>
}
