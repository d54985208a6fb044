// reference: povray 240x180
// Area lights: a 5 × 5 circular, oriented grid with jitter (POV-Ray jitters with a random
// number generator, solidray with a hash of the point: compared loosely), and a 3 × 1 line
// light, whose uneven grid POV-Ray's subdivision weights unevenly.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 6, -8>
  look_at <0, 0.5, 0>
  right x * image_width / image_height
  angle 50
}

background { color rgb 0.1 }

light_source {
  <-2, 8, -3> color rgb <0.8, 0.8, 0.7>
  area_light <3, 0, 0>, <0, 0, 3>, 5, 5 adaptive 2 jitter circular orient
}
light_source {
  <6, 5, 2> color rgb <0.3, 0.3, 0.5>
  area_light <0, 0, 4>, <0, 0, 0>, 3, 1
}

plane { y, 0 pigment { color rgb 0.85 } finish { diffuse 0.8 ambient 0.05 } }
sphere { <-1, 1, 0>, 1 pigment { color rgb <0.9, 0.4, 0.2> } finish { phong 0.4 } }
box { <1, 0, -0.5>, <2.2, 2, 0.7> pigment { color rgb <0.3, 0.6, 0.3> } }
sphere { <0.8, 0.5, -2>, 0.5 pigment { color rgbf <0.3, 0.4, 1, 0.8> } }
