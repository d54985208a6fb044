// reference: povray 240x180
// interior_texture: the texture where a ray meets a surface from its inside. Back row: a
// sphere cut open by clipped_by (its inside through the hole), an open cylinder seen into,
// and a filter-1 box whose inside is a mirror in a union beside a no_shadow part (an
// "infinity box": the inside walls reflect each other). Front row: lone triangles in both
// vertex orders (POV-Ray's outside of a triangle is where −(b − a) × (c − a) points), a
// mirrored one, a smooth triangle (its outside follows the vertex normals), a mesh (outside
// as a lone triangle's but not turned over by a mirror), a polygon and a disc (outside where
// their normals point), and a difference whose cut face shows the texture, not the inside.
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 12 }
camera { location <0, 3.5, -9> look_at <0, 0.9, 0> angle 52 }
light_source { <-4, 8, -6>, rgb 1 }
light_source { <5, 3, -8>, rgb 0.4 }
plane { y, 0 pigment { checker rgb <0.2, 0.25, 0.5>, rgb 0.9 } }
#declare Out = texture { pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.6 } }
#declare In = texture { pigment { rgb <0.2, 0.8, 0.3> } finish { ambient 0.3 } }
sphere { <-3, 1.1, 2>, 1
  texture { Out } interior_texture { In }
  clipped_by { plane { z, 0.3 translate <-3, 1.1, 2> } }
  rotate -20*y
}
cylinder { <0, 0.1, 1>, <0, 1.5, 3>, 0.8 open texture { Out } interior_texture { In } }
union {
  box { <-0.8, 0, -0.8>, <0.8, 1.6, 0.8>
    texture { pigment { rgb 1 filter 1 } }
    interior_texture { pigment { rgb 0 } finish { reflection 0.8 } }
    no_shadow
  }
  sphere { <0.2, 0.5, 0.1>, 0.3 texture { pigment { rgb <1, 0.8, 0.1> } } }
  sphere { <0.8, 1.6, 0.8>, 0.08 }
  sphere { <-0.8, 1.6, -0.8>, 0.08 }
  texture { pigment { rgb 0.8 } }
  translate <3, 0.01, 2>
}
#macro Tri(P, A, B, C)
  triangle { A, B, C texture { Out } interior_texture { In } translate P }
#end
Tri(<-4.2, 0.2, -1.5>, <-0.5, 0, 0>, <0.5, 0, 0>, <0, 1, 0>)
Tri(<-3.1, 0.2, -1.5>, <-0.5, 0, 0>, <0, 1, 0>, <0.5, 0, 0>)
triangle { <-0.5, 0, 0>, <0.5, 0, 0>, <0, 1, 0> texture { Out } interior_texture { In } scale <-1, 1, 1> translate <-2, 0.2, -1.5> }
smooth_triangle { <-0.5, 0, 0>, <0, 0, 1>, <0.5, 0, 0>, <0.2, 0, 1>, <0, 1, 0>, <-0.2, 0.3, 1>
  texture { Out } interior_texture { In } translate <-0.9, 0.2, -1.5> }
mesh {
  triangle { <-0.5, 0, 0>, <0.5, 0, 0>, <0, 1, 0> }
  triangle { <0.5, 0, 0>, <1.5, 0, 0>, <1, 1, 0> }
  texture { Out } interior_texture { In }
  scale <-1, 1, 1> translate <0.8, 0.2, -1.5>
}
polygon { 5, <0, 0, 0>, <1, 0, 0>, <1, 1, 0>, <0, 1, 0>, <0, 0, 0>
  texture { Out } interior_texture { In } translate <1.6, 0.2, -1.5> }
disc { <3.3, 0.7, -1.5>, <0.3, 0, 1>, 0.5 texture { Out } interior_texture { In } }
difference {
  sphere { <4.4, 0.6, -1.6>, 0.55 }
  sphere { <4.2, 0.8, -2.1>, 0.4 }
  texture { Out } interior_texture { In }
}
