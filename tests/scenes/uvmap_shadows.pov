// reference: povray 160x120
// Shadow rays through uv-mapped and per-vertex textured surfaces that let light through: the
// shadow of a sphere whose uv checker is half transmitting, and of a mesh2 triangle whose
// three vertex textures (two of them filtering) blend in its shadow as on its face.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0,3,-4> look_at <0,0,0> angle 50 }
light_source { <0,8,-1> rgb 1 }
plane { y, -1 pigment { rgb 1 } }
sphere { 0, 1 texture { pigment { uv_mapping checker rgbt <1,0,0,0.8> rgbt <0,0,1,0> scale <0.25,0.5,1> } finish { ambient 0.2 } } }
mesh2 { vertex_vectors { 3, <1,0.5,-1>,<2,0.5,-1>,<1,0.5,0> } texture_list { 2, texture { pigment { rgbt <0,1,0,0.7> } } texture { pigment { rgbt <1,1,0,0.2> } } } face_indices { 1, <0,1,2>, 0, 1, 1 } }
