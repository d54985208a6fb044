// reference: povray 160x120
// average texture_map and normal_map: every texture entry lit on its own (its finish,
// normal and reflection) and the colours weighted by the entries' values; the normals'
// perturbed normals weighted and normalised. Weights optional (1), in the order written.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -6> look_at <0, 0.2, 0> right x * image_width / image_height angle 50 }
light_source { <-3, 4, -6> color rgb 1 }
#declare Blue = texture { pigment { rgb <0.1, 0.6, 1> } finish { ambient 0.2 diffuse 0.3 brilliance 3 specular 0.6 roughness 0.02 }
  normal { gradient x 30 scale 20 translate -10 * x } }
sphere { <-1.4, 0.3, 0>, 1.1
  texture { average texture_map {
    [1 pigment { rgb <1, 0.2, 0.1> } finish { ambient 0 diffuse 0.9 phong 1 phong_size 30 }]
    [3 Blue]
    [pigment { gradient y color_map { [0 rgb 0] [1 rgb 1] } } finish { diffuse 0.6 reflection 0.3 }]
  } }
}
box { <0.4, -0.8, -0.5>, <2.6, 1.4, 0.5>
  pigment { rgb 0.9 } finish { ambient 0.05 diffuse 0.8 phong 0.5 }
  normal { average normal_map {
    [1 gradient x 30 scale 20 translate -10 * x]
    [3 gradient y 20 scale 20 translate -10 * y]
    [0.5 gradient z 40 scale 20 translate -10 * z]
  } rotate z * 20 }
}
plane { y, -0.8 pigment { checker rgb 1 rgb 0.2 } }
