// reference: povray 240x180
// Mesh textures: a mesh2 whose texture_list colours some faces one texture each and others
// one texture per vertex (POV-Ray blends those across the face), faces without an index
// keeping the mesh's own texture; a mesh of triangles with texture { T } and
// texture_list { A B C }; a uv-mapped lathe and sor (v along their segments, the sor's caps
// disc-mapped) and a mesh2 of uv_vectors without uv_indices.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6.5> look_at <0, 0.2, 0> angle 55 }
light_source { <-3, 7, -6> color rgb 1 }
light_source { <5, 3, -4> color rgb 0.3 }
background { rgb <0.15, 0.15, 0.2> }
plane { y, -1.2 pigment { color rgb 0.5 } }

#declare Red = texture { pigment { rgb <1, 0.1, 0.1> } finish { ambient 0.2 diffuse 0.7 } }
#declare Green = texture { pigment { rgb <0.1, 0.9, 0.2> } finish { ambient 0.2 diffuse 0.7 } }
#declare Blue = texture { pigment { rgb <0.1, 0.2, 1> } finish { ambient 0.2 diffuse 0.7 phong 0.5 } }

mesh2 {
  vertex_vectors { 9, <-1, -1, 0>, <0, -1, 0>, <1, -1, 0>, <-1, 0, 0>, <0, 0, 0.3>, <1, 0, 0>,
                      <-1, 1, 0>, <0, 1, 0>, <1, 1, 0> }
  texture_list { 3, texture { Red }, texture { Green }, texture { Blue } }
  face_indices { 8,
    <0, 1, 4>, 0, <0, 4, 3>, 1,
    <1, 2, 5>, 0, 1, 2, <1, 5, 4>, 2, 1, 0,
    <3, 4, 7>, <3, 7, 6>, 2,
    <4, 5, 8>, 1, 1, 2, <4, 8, 7>, 0, 2, 2 }
  pigment { rgb 0.9 }
  rotate <10, 25, 0> translate <-2.1, 0.3, 0>
}

mesh {
  triangle { <-1, -1, 0>, <1, -1, 0>, <0, 0.8, 0> texture { Blue } }
  triangle { <-1, -1, 0.01>, <0, 0.8, 0.01>, <-1.5, 1, 0.5> texture_list { Red Green Blue } }
  triangle { <1, -1, 0>, <1.6, 0.9, 0.4>, <0, 0.8, 0> }
  pigment { rgb <0.9, 0.8, 0.3> }
  rotate <0, -20, 0> translate <0.3, 0.1, 0.5>
}

lathe { cubic_spline 6, <0.3, -0.2>, <0.6, 0>, <0.8, 0.5>, <0.4, 1>, <0.5, 1.5>, <0.6, 1.7>
  texture { pigment { uv_mapping checker rgb <0.9, 0.5, 0.1> rgb 0.1 scale <1/10, 1/6, 1> } finish { ambient 0.2 } }
  translate <2.4, -0.9, 0.8> }
sor { 5, <0.6, -0.5>, <0.6, 0>, <0.3, 0.5>, <0.5, 1>, <0.5, 1.5>
  texture { pigment { uv_mapping gradient y color_map { [0 rgb <0.1, 0.2, 0.8>] [1 rgb <1, 1, 0.2>] } } finish { ambient 0.25 } }
  rotate x*-30 translate <1.4, -0.6, -1.9> }
mesh2 {
  vertex_vectors { 4, <0, 0, 0>, <1, 0, 0>, <1, 1, 0>, <0, 1, 0> }
  uv_vectors { 4, <0, 0>, <2, 0>, <2, 1>, <0, 1> }
  face_indices { 2, <0, 1, 2>, <0, 2, 3> }
  texture { uv_mapping pigment { checker rgb 1 rgb <0.6, 0, 0.6> scale 0.25 } finish { ambient 0.2 } }
  rotate x*60 translate <-1.2, -1.15, -2.3>
}
