// reference: povray 320x240
// Splines: beads along the same five points as each of the four kinds (linear, quadratic,
// cubic, natural, bottom to top), and a cone carried along the cubic one by transforms.inc's
// Spline_Trans (which also needs #local from a macro's value, and vector functions of
// splines). The beads' placement is the spline's value to the last digit, so any difference
// in a formula moves them visibly.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "transforms.inc"
camera { location <0, 1.5, -14> look_at <0, 1.4, 0> angle 50 }
light_source { <-10, 15, -12> color rgb 1 }
background { color rgb <0.3, 0.35, 0.45> }
plane { y, -2.5 pigment { checker color rgb 0.8 color rgb 0.55 } }

#macro Beads(S, Lift, Colour)
  #local I = 0;
  #while (I <= 60)
    sphere { S(-0.5 + 5 * I / 60) + Lift * y, 0.09 pigment { color rgb Colour } }
    #local I = I + 1;
  #end
#end
#declare L = spline { linear_spline -0.5, <-4, 0, 0>, 1, <-2, 1.2, 0>, 2.5, <0, -0.6, 0>, 3, <2, 0.8, 0>, 4.5, <4, 0, 0> }
#declare Q = spline { L quadratic_spline }
#declare C = spline { L cubic_spline }
#declare N = spline { L natural_spline }
Beads(L, -2, <0.9, 0.3, 0.2>)
Beads(Q, 0, <0.9, 0.8, 0.2>)
Beads(C, 2, <0.3, 0.8, 0.3>)
Beads(N, 4, <0.3, 0.5, 0.9>)
cone { <0, 0, -0.5>, 0.35, <0, 0, 0.6>, 0
  pigment { color rgb <0.95, 0.95, 0.9> } finish { phong 0.5 }
  Spline_Trans(C, 1.8, y, 0.1, 0.5) translate 2 * y }
// A float-valued spline read as a vector: heights of three pillars.
#declare H = spline { natural_spline 0, 0.5, 1, 1.6, 2, 0.8, 3, 1.9 }
#declare I = 0;
#while (I < 3)
  cylinder { <-1 + I, -2.5, 3>, <-1 + I, -2.5 + H(I + 0.5).x, 3>, 0.3 pigment { color rgb <0.7, 0.6, 0.9> } }
  #declare I = I + 1;
#end
