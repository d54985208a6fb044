// reference: povray 160x120
// uv_mapping as an object modifier (portfolio/allobjects.pov's form): the texture written
// after it is uv-mapped — a bicubic_patch's checker follows its corner uv_vectors, a
// sphere's and a box's checkers their surfaces' uv — and the transformations after the
// texture move the surface under its uv map, not the map.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.2, 0> angle 50 }
light_source { <-4, 8, -6> color rgb 1 }
background { rgb <0.2, 0.25, 0.3> }
bicubic_patch {
  type 1 flatness 0.001 u_steps 4 v_steps 4
  uv_vectors <0,0> <1,0> <1,1> <0,1>
  <0, 0, 0>, <1, 0.5, 0>, <2, 0.5, 0>, <3, 0, 0>,
  <0, 0.5, 1>, <1, 1.5, 1>, <2, 1.5, 1>, <3, 0.5, 1>,
  <0, 0.5, 2>, <1, 1.5, 2>, <2, 1.5, 2>, <3, 0.5, 2>,
  <0, 0, 3>, <1, 0.5, 3>, <2, 0.5, 3>, <3, 0, 3>
  uv_mapping
  texture { pigment { checker color rgb <0.9, 0.1, 0.1> color rgb 0.95 scale 1/3 } finish { phong 0.6 phong_size 20 } }
  translate <-1.5, -1, -1.5> scale 0.8 rotate y*20 translate <-1.6, 0, 0.5>
}
sphere { 0, 1 uv_mapping pigment { checker color rgb <0.1, 0.3, 0.9> color rgb 0.95 scale <1/12, 1/6, 1> }
  rotate <30, 20, 0> scale 0.9 translate <1.6, 0.3, 0.3> }
box { -0.5, 0.5 uv_mapping texture { pigment { checker color rgb <0.2, 0.7, 0.2> color rgb 0.95 scale 1/16 } }
  rotate <-20, 40, 0> translate <0.2, -0.3, -1.6> }
