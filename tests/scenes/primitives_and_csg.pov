// reference: povray 320x240
// Primitives and CSG: a box minus a cylinder and a sphere (the cut shows the cutter's own
// texture, or the difference's), a torus, a cone, a clipped quadric, a disc with a hole.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.5, 0> }
light_source { <-5, 8, -6> color rgb 1 }
difference {
  box { <-1, 0, -1>, <1, 2, 1> pigment { color rgb <0.6, 0.6, 0.65> } }
  cylinder { <0, -1, 0>, <0, 3, 0>, 0.6 pigment { color rgb <1, 0.8, 0.1> } }
  sphere { <1, 2, -1>, 0.7 }
  finish { phong 0.5 }
  rotate y * 30
}
torus { 0.8, 0.2 translate <-2.2, 0.2, 0> pigment { color rgb <0.2, 0.5, 1> } }
cone { <2.2, 0, 0>, 0.6, <2.2, 1.5, 0>, 0 pigment { color rgb <0.9, 0.3, 0.2> } }
quadric { <1, 0, 1>, <0, 0, 0>, <0, 0, 0>, -0.09 clipped_by { box { <-3, 0, -3>, <3, 1.2, 3> } } translate <1.5, 0, -1.3> pigment { color rgb <0.3, 0.9, 0.3> } }
disc { <0, 0.001, -2>, y, 0.8, 0.4 pigment { color rgb 1 } }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.4 } }
