// reference: povray 320x240
// Polynomial surfaces in POV-Ray's coefficient order: a tilted ellipsoid with a linear term
// (poly 2), a torus written as a quartic, a piriform (a teardrop, asymmetric in x) given by exponents, a
// monkey-saddle cubic clipped by a box and a sextic rounded cube through Sturm sequences.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.3, 0> }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.4 }
poly { 2, <1, 0.8, 0, 0.3, 4, 0, 0, 9, 0, -1>
  scale 0.9 translate <-2.2, 1.3, 0> pigment { color rgb <1, 0.5, 0.2> } finish { phong 0.5 } }
quartic { <1, 0, 0, 0, 2, 0, 0, 2, 0, -1.0768, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 2, 0, 0.8832, 0, 0, 0, 0, 1, 0, -1.0768, 0, 0.195011>
  rotate x * -60 translate <0, 1.4, 0> pigment { color rgb <0.2, 0.5, 1> } finish { phong 0.5 } }
polynomial { 4, xyz(4, 0, 0): 4, xyz(3, 0, 0): -4, xyz(0, 2, 0): 1, xyz(0, 0, 2): 1
  scale 1.2 rotate z * 30 translate <1.6, 1.0, 0> pigment { color rgb <0.3, 0.9, 0.3> } finish { phong 0.5 } }
cubic { <1, 0, 0, 0, 0, 0, 0, -3, 0, 0, 0, 0, 0, 0, 0, -1, 0, 0, 0, 0>
  clipped_by { box { <-0.8, -0.8, -0.8>, <0.8, 0.8, 0.8> } }
  rotate y * 20 translate <-1.3, -0.2, -1.2> pigment { color rgb <0.9, 0.9, 0.3> } }
poly { 6, <1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.3, 1, 0, 0, 0, 0, 0, -1> sturm
  scale 0.45 translate <1.3, -0.2, -1.5> pigment { color rgb <0.9, 0.3, 0.6> } finish { phong 0.5 } }
plane { y, -1 pigment { checker color rgb 0.9 color rgb 0.4 } }
