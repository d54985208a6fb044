// reference: povray 240x180
// area_illumination under a slanted parallel area light: each lightlet lights the floor and
// the balls along its own line from point_at (lightlet_way in src/render/shading.cpp), also
// beyond the plane through the light, unshadowed there (22.2 dB when the lightlets were
// points around the shadow ray's end; the far floor's bands).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -10> look_at <0, 0.5, 0> angle 50 }
light_source { <2, 4, -1>, rgb 1 parallel point_at <-1, 0, 1>
  area_light 8*x, 8*z, 5, 5 area_illumination }
plane { y, 0 pigment { rgb 1 } finish { ambient 0 diffuse 0.8 phong 0.5 phong_size 20 } }
sphere { <-3, 1, 0>, 1 pigment { rgb <1, 0.4, 0.3> } finish { ambient 0 phong 0.8 phong_size 40 } }
sphere { <3, 1, 2>, 1 pigment { rgb <0.3, 0.4, 1> } finish { ambient 0 phong 0.8 phong_size 40 } }
