// no_image and no_reflection: a red sphere the camera does not see (its shadow and its image
// in the mirror remain), a green box the mirror does not show (seen directly, shadow cast),
// a blue cone hidden from both (only its shadow), one seen through glass (no_image hides it
// there too), a plane floor with no_reflection. (On a part of a CSG object
// solidray warns and ignores them: not in this scene.)
// reference: povray 320x240
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -7> look_at <0, 0.8, 0> angle 50 }
light_source { <-4, 8, -6> color rgb 1 }
background { color rgb <0.6, 0.7, 0.9> }
plane { y, 0 pigment { checker color rgb 0.8 color rgb 0.3 } no_reflection }
box { <-3.5, 0, 2>, <3.5, 3, 2.2> pigment { color rgb 0.1 } finish { reflection 0.9 ambient 0 diffuse 0.1 } }
sphere { <-1.6, 0.7, -0.5>, 0.7 pigment { color rgb <1, 0.2, 0.1> } no_image }
box { <-0.4, 0, -0.9>, <0.4, 1.2, -0.1> pigment { color rgb <0.2, 0.9, 0.2> } no_reflection }
cone { <1.6, 0, -0.5>, 0.6, <1.6, 1.4, -0.5>, 0 pigment { color rgb <0.2, 0.3, 1> } no_image no_reflection }
sphere { <2.3, 0.5, -2.5>, 0.5 pigment { color rgb <1, 0.8, 0> } no_image }
sphere { <2.0, 0.6, -3.5>, 0.6 pigment { color rgbf <1, 1, 1, 0.9> } interior { ior 1.0 } }
