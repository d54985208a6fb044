// reference: povray 160x120
// double_illuminate: lights behind a surface light the side the camera sees (diffuse by
// |n·l|, phong and specular highlights with the normal the ray sees). Discs lit from behind
// with and without it, a union whose parts inherit it, a triangle, and a thin box whose
// far face still shadows the face in view.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -9> look_at <0, 0, 0> right x * image_width / image_height angle 50 }
light_source { <1, 2, 6> color rgb 0.9 }
light_source { <-8, 1, 1> color rgb 0.5 }
#declare F = finish { ambient 0.05 diffuse 0.8 phong 0.6 phong_size 8 specular 0.4 roughness 0.2 }
disc { <-2.6, 1.4, 0>, -z, 1.1 pigment { rgb <1, 0.7, 0.3> } finish { F } double_illuminate rotate y * 25 }
disc { <0, 1.4, 0>, -z, 1.1 pigment { rgb <1, 0.7, 0.3> } finish { F } rotate y * 25 }
union {
  disc { <2.6, 1.4, 0>, -z, 1.1 rotate -y * 30 }
  triangle { <1.6, -2.4, 0>, <3.6, -2.4, 0.5>, <2.6, -0.6, 0> }
  pigment { rgb <0.4, 0.8, 1> } finish { F } double_illuminate
}
box { <-3.6, -2.4, 0>, <-1.6, -0.6, 0.05> pigment { rgb 0.9 } finish { F } double_illuminate }
triangle { <-1, -2.4, 0>, <1, -2.4, 0>, <0, -0.6, 0.4> pigment { rgb <0.6, 1, 0.5> } finish { F } double_illuminate }
