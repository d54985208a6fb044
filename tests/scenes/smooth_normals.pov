// reference: povray 160x120
// Interpolated normals that turn away from the viewer while the true surface faces it:
// meshes whose vertex normals point to both sides of their triangles (POV-Ray keeps them as
// written and shades the interpolated normal turned to the ray), lit from in front and from
// beyond the true surface (no self-shadowing), with highlights and a mirror whose ray goes
// on through the surface; a smooth_triangle with all its vertex normals against the winding
// (kept), and a steep smooth height_field seen edge-on.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.6, -6> look_at <0, 0.2, 0> angle 50 }
light_source { <-4, 5, -6> color rgb 0.8 }
light_source { <8, 1, 3> color rgb 0.6 }
plane { y, -1.6 pigment { checker color rgb 0.8 color rgb 0.4 scale 0.6 } }
plane { z, 6 pigment { gradient x color_map { [0 rgb <1, 0.3, 0.1>] [1 rgb <0.1, 0.5, 1>] } scale 8 } finish { ambient 1 diffuse 0 } }

// A quad whose normal turns from facing the camera (left) to facing away (right).
#declare Turning = mesh {
  smooth_triangle { <-1, -1, 0>, <1, 0, -1>, <1, -1, 0>, <1, 0, 1>, <1, 1, 0>, <1, 0, 1> }
  smooth_triangle { <-1, -1, 0>, <1, 0, -1>, <1, 1, 0>, <1, 0, 1>, <-1, 1, 0>, <1, 0, -1> }
}
object { Turning pigment { rgb <1, 0.9, 0.7> } finish { ambient 0.05 diffuse 0.9 phong 0.6 phong_size 8 }
  scale 0.8 translate <-2.2, 0.9, 0> }
object { Turning pigment { rgb <0.2, 0.2, 0.2> } finish { ambient 0 diffuse 0.2 reflection 0.8 }
  scale 0.8 translate <0, 0.9, 0> }
// Normals turning about y, seen from the back of the winding.
mesh2 {
  vertex_vectors { 4, <-1, -1, 0>, <1, -1, 0>, <1, 1, 0>, <-1, 1, 0> }
  normal_vectors { 4, <0, -1, -0.6>, <0, -1, -0.6>, <0, 1, 0.4>, <0, 1, 0.4> }
  face_indices { 2, <0, 2, 1>, <0, 3, 2> }
  pigment { rgb <0.6, 1, 0.6> } finish { ambient 0.05 diffuse 0.9 specular 0.5 roughness 0.05 }
  scale 0.8 translate <2.2, 0.9, 0>
}
smooth_triangle { <-1, -1, 0>, <0.4, 0, -1>, <1, -1, 0>, <-0.4, 0, -1>, <0, 1, 0>, <0, 0.3, -1>
  pigment { rgb <0.8, 0.6, 1> } finish { phong 0.5 } scale 0.7 translate <-2.2, -0.9, 0> }
height_field {
  function 24, 24 { 0.5 + 0.5 * sin(x * 9) * cos(y * 7) }
  smooth
  translate <-0.5, 0, -0.5> scale <2.2, 1.4, 1.2> rotate <-35, 0, 0> translate <0.3, -1.2, 0>
  pigment { rgb <1, 0.8, 0.5> } finish { ambient 0.05 diffuse 0.8 phong 0.4 }
}
