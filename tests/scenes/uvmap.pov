// reference: povray 240x180
// uv_mapping: checkers in the surfaces' own coordinates (u, v, 0) on a sphere, a box (the
// unfolded cross of POV-Ray's box map), a torus, a mesh2 with uv_vectors and a
// bicubic_patch, each turned and moved after its texture (uv lives in object space: the
// object's transformations move the surface under a fixed uv map), plus a sphere whose
// uv-mapped gradient runs through a colour map and a uv-mapped ripples normal, and a CSG.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.2, -7> look_at <0, 0.3, 0> angle 52 }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.4 }
background { rgb <0.2, 0.25, 0.3> }
plane { y, -1.2 pigment { color rgb 0.55 } }

#declare Checks = texture {
  pigment { uv_mapping checker color rgb <0.9, 0.2, 0.1> color rgb <0.95, 0.9, 0.6> scale <1/12, 1/6, 1> }
  finish { ambient 0.15 diffuse 0.75 phong 0.4 }
}

sphere { 0, 1 texture { Checks } rotate <20, 30, 0> translate <-2.6, 0, 0.6> }
box { <-0.8, -0.7, -0.9>, <0.8, 0.7, 0.9>
  texture { pigment { uv_mapping checker color rgb <0.1, 0.3, 0.9> color rgb 0.95 scale 1/16 } finish { ambient 0.15 diffuse 0.75 } }
  rotate <-25, 35, 0> translate <0, 0, 1> }
torus { 0.8, 0.35 texture { Checks } rotate <-60, 0, 20> translate <2.5, 0.1, 0.6> }
mesh2 {
  vertex_vectors { 4, <-1, 0, -1>, <1, 0, -1>, <1, 0, 1>, <-1, 0, 1> }
  uv_vectors { 4, <0, 0>, <1, 0>, <1, 1>, <0, 1> }
  face_indices { 2, <0, 1, 2>, <0, 2, 3> }
  texture { pigment { uv_mapping checker color rgb <0.2, 0.7, 0.2> color rgb 0.9 scale 0.2 } finish { ambient 0.2 } }
  scale 0.7 rotate <-50, 20, 0> translate <-1.4, -0.5, -2.0>
}
bicubic_patch { type 1 flatness 0 u_steps 4 v_steps 4
  <0, 0, 0>, <1, 0, 0.5>, <2, 0, 0.5>, <3, 0, 0>,
  <0, 1, 0.5>, <1, 1, 1.2>, <2, 1, 1.2>, <3, 1, 0.5>,
  <0, 2, 0.5>, <1, 2, 1.2>, <2, 2, 1.2>, <3, 2, 0.5>,
  <0, 3, 0>, <1, 3, 0.5>, <2, 3, 0.5>, <3, 3, 0>
  texture { uv_mapping pigment { checker color rgb <0.8, 0.4, 0.9> color rgb 0.1 scale 0.25 } finish { ambient 0.2 } }
  scale 0.45 rotate <0, 0, 10> translate <0.9, -0.9, -2.4>
}
sphere { 0, 0.6
  texture {
    pigment { uv_mapping gradient x color_map { [0 rgb <1, 0.8, 0>] [0.5 rgb <0, 0.4, 1>] [1 rgb <1, 0.8, 0>] } }
    normal { uv_mapping ripples 0.6 scale 0.3 }
    finish { ambient 0.15 specular 0.4 }
  }
  rotate y*-40 translate <2.2, -0.4, -1.9>
}
// CSG: each surface takes the uv of the primitive it belongs to (the sphere's, the cut box's).
difference {
  sphere { 0, 1 }
  box { <0, 0, -2>, <2, 2, 0.2> }
  texture { pigment { uv_mapping checker rgb 1 rgb <0.9, 0.1, 0.1> scale 0.125 } finish { ambient 0.25 } }
  scale 0.6 rotate <-20, 20, 0> translate <-0.6, 1.75, 2.5>
}
