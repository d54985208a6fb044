// reference: povray 240x180
// Light kinds: a spotlight with a soft edge and tightness, a parallel light, a point light
// with distance fade, and an area light (no jitter, so POV-Ray's samples are the same).
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 5, -9>
  look_at <0, 0.5, 0>
  right x * image_width / image_height
  angle 55
}

background { color rgb 0.05 }

light_source {
  <-3, 6, -2> color rgb <1, 0.9, 0.7>
  spotlight point_at <-2, 0, 0> radius 12 falloff 22 tightness 5
}
light_source { <10, 10, 5> color rgb <0.15, 0.15, 0.25> parallel point_at <0, 0, 0> }
light_source { <2.5, 1.5, -2> color rgb <0.4, 1, 0.4> fade_distance 1.5 fade_power 2 }
light_source {
  <3, 7, 2> color rgb <0.6, 0.6, 0.9>
  area_light <2, 0, 0>, <0, 0, 2>, 4, 4 adaptive 1
}

plane { y, 0 pigment { color rgb 0.8 } finish { diffuse 0.8 ambient 0.05 } }
sphere { <-2, 0.8, 0>, 0.8 pigment { color rgb <0.9, 0.3, 0.2> } finish { phong 0.6 } }
box { <1.5, 0, 1>, <3, 1.5, 2.5> rotate y * 20 pigment { color rgb <0.3, 0.5, 0.9> } }
cylinder { <0.5, 0, -1>, <0.5, 2, -1>, 0.25 pigment { color rgb 0.9 } finish { specular 0.5 } }
