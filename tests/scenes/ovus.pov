// Ovus: a pointed egg (bottom radius larger), an inverted one (top larger), one whose top
// sphere holds the bottom (a sphere), one lying down, and one with a sphere cut out.
// reference: povray 320x240
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.5, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 4, -4> color rgb 0.4 }
background { color rgb <0.6, 0.7, 0.9> }
plane { y, -1 pigment { checker color rgb 0.85 color rgb 0.4 } }
ovus { 1, 0.5 pigment { color rgb <0.85, 0.4, 0.25> } finish { phong 0.6 } translate <-2.6, 0, 0.5> }
ovus { 0.5, 0.9 pigment { color rgb <0.3, 0.7, 0.45> } finish { phong 0.5 } translate <0, -0.5, 1> }
ovus { 0.3, 0.7 pigment { color rgb <0.9, 0.8, 0.3> } translate <2.6, -0.3, 1.5> }
ovus { 0.6, 0.25 rotate z * 80 pigment { color rgb <0.45, 0.5, 0.95> } finish { phong 0.6 } translate <1.8, -0.4, -1.2> }
difference {
  ovus { 0.6, 0.45 }
  sphere { <-0.3, 0.6, -0.4>, 0.4 }
  pigment { color rgb <0.8, 0.5, 0.8> }
  translate <-1, -0.4, -1.8>
}
