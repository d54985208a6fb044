// reference: povray 320x240
// Bicubic Bézier patches: a wavy sheet, a dome-like bump and a twisted ribbon. POV-Ray
// tessellates them (here 2^5 × 2^5 pieces); solidray intersects them exactly, so edges and
// silhouettes may differ by a fraction of a pixel.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.5, -6> look_at <0, 0.3, 0> }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.4 }
bicubic_patch { type 1 flatness 0 u_steps 5 v_steps 5
  <-1.5, 0, -1.5>, <-0.5, 1, -1.5>, <0.5, -0.5, -1.5>, <1.5, 0.2, -1.5>,
  <-1.5, 0.8, -0.5>, <-0.5, -1.2, -0.5>, <0.5, 1.8, -0.5>, <1.5, 0, -0.5>,
  <-1.5, -0.3, 0.5>, <-0.5, 1.5, 0.5>, <0.5, -1, 0.5>, <1.5, 0.6, 0.5>,
  <-1.5, 0.2, 1.5>, <-0.5, -0.6, 1.5>, <0.5, 0.6, 1.5>, <1.5, 0, 1.5>
  scale 0.7 translate <-1.6, 0.6, 0.5> pigment { color rgb <1, 0.5, 0.2> } finish { phong 0.5 }
}
bicubic_patch { type 0 u_steps 5 v_steps 5
  <-1, 0, -1>, <-0.33, 0, -1>, <0.33, 0, -1>, <1, 0, -1>,
  <-1, 0, -0.33>, <-0.33, 2, -0.33>, <0.33, 2, -0.33>, <1, 0, -0.33>,
  <-1, 0, 0.33>, <-0.33, 2, 0.33>, <0.33, 2, 0.33>, <1, 0, 0.33>,
  <-1, 0, 1>, <-0.33, 0, 1>, <0.33, 0, 1>, <1, 0, 1>
  translate <1.6, -0.2, 0.3> pigment { color rgb <0.2, 0.5, 1> } finish { phong 0.6 }
}
bicubic_patch { type 1 u_steps 5 v_steps 5
  <-1, 0, 0>, <-0.3, 0, 0>, <0.3, 0, 0>, <1, 0, 0>,
  <-1, 0.3, 0.1>, <-0.3, 0.3, 0.3>, <0.3, 0.3, -0.3>, <1, 0.3, -0.1>,
  <-1, 0.6, 0.1>, <-0.3, 0.6, -0.3>, <0.3, 0.6, 0.3>, <1, 0.6, -0.1>,
  <-1, 0.9, 0>, <-0.3, 0.9, -0.6>, <0.3, 0.9, 0.6>, <1, 0.9, 0>
  rotate y * 30 translate <0, -0.5, -1.8> pigment { color rgb <0.3, 0.9, 0.3> }
}
plane { y, -0.5 pigment { checker color rgb 0.9 color rgb 0.4 } }
