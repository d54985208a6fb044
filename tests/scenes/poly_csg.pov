// reference: povray 320x240
// Polynomial solids in CSG: a hyperboloid of one sheet cut by a box, a cone-like quadric poly
// minus a sphere, a box intersected with an inverted quartic rounded cube (x⁴ + y⁴ + z⁴ < ½),
// which breaks through the box's faces.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.3, 0> }
light_source { <-5, 8, -6> color rgb 1 }
intersection { poly { 2, <1, 0, 0, 0, -1, 0, 0, 1, 0, -0.2> } box { -1, 1 } translate <-2, 0.2, 0> pigment { rgb <1, 0.5, 0.2> } }
difference { intersection { poly { 2, <1, 0, 0, 0, 0, 0, -1, 1, 0, 0> } box { <-1, 0, -1>, <1, 1, 1> } } sphere { <0, 1, -0.5>, 0.5 } pigment { rgb <0.2, 0.5, 1> } }
intersection { box { -0.8, 0.8 } poly { 4, <1,0,0,0,0,0,0,0,0,0, 0,0,0,0,0,0,0,0,0,0, 1,0,0,0,0,0,0,0,0,0, 1,0,0,0,-0.5> inverse } translate <2, 0.5, 0> pigment { rgb <0.3, 0.9, 0.3> } }
plane { y, -1 pigment { checker color rgb 0.9 color rgb 0.4 } }
