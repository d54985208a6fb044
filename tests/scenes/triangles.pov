// reference: povray 320x240
// Triangles: flat triangles of both windings, smooth triangles with interpolated normals (a
// faceted octant of a sphere shaded smooth), a mesh of triangles (a pyramid), a triangle in
// a union with a sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.5, 0> }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.4 }
triangle { <-3, 0, 0>, <-1.5, 0, 0.5>, <-2.4, 2, 0> pigment { color rgb <1, 0.5, 0.2> } finish { phong 0.6 } }
triangle { <-3, 0, -1>, <-2.2, 1.2, -1.2>, <-1.6, 0, -1.5> pigment { color rgb <0.9, 0.9, 0.3> } }
#declare S = 1.1;
#declare P1 = <S, 0, 0>; #declare P2 = <0, S, 0>; #declare P3 = <0, 0, -S>;
#declare M12 = vnormalize(P1 + P2) * S; #declare M23 = vnormalize(P2 + P3) * S; #declare M13 = vnormalize(P1 + P3) * S;
union {
  smooth_triangle { P1, P1, M12, M12, M13, M13 }
  smooth_triangle { M12, M12, P2, P2, M23, M23 }
  smooth_triangle { M13, M13, M23, M23, P3, P3 }
  smooth_triangle { M12, M12, M23, M23, M13, M13 }
  rotate y * -20 translate <-0.2, 0, 0>
  pigment { color rgb <0.2, 0.5, 1> } finish { phong 0.8 phong_size 30 }
}
mesh {
  triangle { <-0.8, 0, -0.8>, <0.8, 0, -0.8>, <0, 1.4, 0> }
  triangle { <0.8, 0, -0.8>, <0.8, 0, 0.8>, <0, 1.4, 0> }
  triangle { <0.8, 0, 0.8>, <-0.8, 0, 0.8>, <0, 1.4, 0> }
  triangle { <-0.8, 0, 0.8>, <-0.8, 0, -0.8>, <0, 1.4, 0> }
  rotate y * 25 translate <2.2, 0, 0.5>
  pigment { color rgb <0.3, 0.9, 0.3> } finish { phong 0.4 }
}
union {
  sphere { <0, 0.4, 0>, 0.4 }
  triangle { <-0.7, 0.4, -0.7>, <0.7, 0.4, -0.7>, <0, 0.4, 0.7> pigment { color rgb <1, 1, 1> } }
  translate <1.2, 0, -1.8> pigment { color rgb <0.9, 0.3, 0.6> }
}
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.4 } }
