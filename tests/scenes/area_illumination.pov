// reference: povray 240x180
// area_illumination: a large 5 × 5 area light close above a floor, a ball and a box lights
// them from its lightlets (wider highlights, a darker floor under its edges, a softer
// terminator on the ball, each lightlet's own fade), a spotlight area light with its
// cone taken per lightlet, and a plain area light beside them for contrast. Without
// area_illumination the scene renders visibly differently (the area_illumination_off
// test checks that). No jitter or circular, so POV-Ray's lightlets are solidray's.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 5, -8>
  look_at <0, 0.6, 0>
  right x * image_width / image_height
  angle 50
}

background { color rgb 0.05 }

#ifndef (Illumination) #declare Illumination = on; #end

light_source {
  <-1, 2.2, -0.5> color rgb <1, 0.95, 0.85>
  area_light <5, 0, 0>, <0, 0, 5>, 5, 5 adaptive 1
  fade_distance 2 fade_power 1
  area_illumination Illumination
}
light_source {
  <3.5, 3, -1> color rgb <0.3, 0.4, 0.9>
  spotlight point_at <3, 0, 0> radius 15 falloff 35
  area_light <3, 0, 0>, <0, 3, 0>, 4, 4
  area_illumination Illumination
}
light_source {
  <-6, 6, -6> color rgb 0.15
  area_light <1, 0, 0>, <0, 0, 1>, 3, 3
}

plane { y, 0 pigment { color rgb 0.8 } finish { diffuse 0.9 ambient 0.02 specular 0.3 roughness 0.05 } }
sphere { <-1, 0.8, 0.3>, 0.8 pigment { color rgb <0.9, 0.45, 0.2> } finish { phong 0.8 phong_size 60 } }
box { <0.6, 0, -0.4>, <1.6, 1.4, 0.6> rotate y * 20 pigment { color rgb <0.3, 0.7, 0.4> } finish { specular 0.5 } }
sphere { <3, 0.5, 0>, 0.5 pigment { color rgb 0.9 } finish { phong 0.5 } }
