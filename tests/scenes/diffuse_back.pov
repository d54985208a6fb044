// reference: povray 160x120
// diffuse Front, Back: lights on a surface's other side light it by Back·(−n·l)^brilliance
// (no highlights). Leaves (discs) lit from behind and in front, a no_shadow sphere lit from
// behind, a thin box whose far face shadows the face in view, a double_illuminate disc that
// takes the front amount alone, a triangle lit from behind only, and `diffuse albedo`.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -9> look_at <0, 0, 0> right x * image_width / image_height angle 50 }
light_source { <1, 2, 8> color rgb 0.9 }
light_source { <-8, 1, -3> color rgb 0.5 }
#declare Leaf = finish { ambient 0.05 diffuse 0.5, 0.4 phong 0.6 phong_size 8 specular 0.4 roughness 0.2 }
disc { <-2.6, 1.4, 0>, -z, 1.1 pigment { rgb <0.4, 0.9, 0.2> } finish { Leaf } rotate y * 25 }
disc { <0, 1.4, 0>, -z, 1.1 pigment { rgb <0.4, 0.9, 0.2> } finish { Leaf } double_illuminate rotate y * 25 }
disc { <2.6, 1.4, 0>, -z, 1.1 pigment { rgb <1, 0.8, 0.5> } finish { ambient 0 diffuse albedo 0.3, 0.4 brilliance 2 }
       rotate -y * 30 }
sphere { <-2.6, -1.5, 1>, 1 pigment { rgb <1, 0.6, 0.4> } finish { ambient 0.02 diffuse 0.3, 0.6 brilliance 1.5 } no_shadow }
box { <-0.9, -2.4, 0>, <0.9, -0.6, 0.05> pigment { rgb 0.9 } finish { diffuse 0.6, 0.5 } }
triangle { <1.6, -2.4, 0>, <3.6, -2.4, 0.5>, <2.6, -0.6, 0> pigment { rgb <0.6, 0.7, 1> } finish { ambient 0 diffuse 0, 0.8 } }
