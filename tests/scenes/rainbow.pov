// reference: povray 240x180
// Rainbows: a primary bow with an arc that fades at both ends (arc_angle, falloff_angle,
// up tilted), a secondary bow overlapping the primary (where both are met, POV-Ray shows
// the mean of the two), filter and
// transmit in the colours, a distance short enough that the far spheres are tinted, a mirror
// ball showing the bows behind the camera, a glass ball (not hollow: no rainbow inside
// it), and a thin fog in front of everything (a fog dims the rainbow behind it). No jitter,
// so the comparison is exact.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }
camera { location <0, 1.5, -6> look_at <0, 3, 4> right x * image_width / image_height angle 75 }
light_source { <-20, 30, -20> color rgb 1 }
sky_sphere { pigment { gradient y color_map { [0 color rgb <0.55, 0.65, 0.85>] [1 color rgb <0.15, 0.25, 0.6>] } } }
#declare Bow_Colours = color_map {
  [0.00 color rgbf <1.0, 0.5, 1.0, 1.0>]
  [0.15 color rgbf <0.5, 0.5, 1.0, 0.7>]
  [0.35 color rgbf <0.2, 1.0, 1.0, 0.6>]
  [0.55 color rgbt <0.2, 1.0, 0.2, 0.3>]
  [0.75 color rgbf <1.0, 1.0, 0.2, 0.6>]
  [0.90 color rgbf <1.0, 0.2, 0.2, 0.5>]
  [1.00 color rgbt <1.0, 0.2, 0.2, 1.0>]
}
rainbow {
  angle 30 width 8 distance 60 direction <0.2, -0.4, 1>
  up <0, 1, 0.3> arc_angle 150 falloff_angle 60
  color_map { Bow_Colours }
}
// (Not declared: POV-Ray 3.7.0 draws a declared rainbow named in a rainbow statement as a
// thin dark line, and fails freeing memory at exit.)
#declare Secondary_Colours = color_map {
  [0 color rgbt <1, 0.2, 0.2, 0.5>] [0.5 color rgbf <0.2, 1, 0.2, 0.8>] [1 color rgbt <0.5, 0.5, 1, 0.4>]
}
rainbow { angle 36 width 7 distance 1e5 direction <0.2, -0.4, 1> color_map { Secondary_Colours } }
// A bow behind the camera, for a mirror ball to show.
rainbow { angle 20 width 12 distance 1e5 direction <0, -0.3, -1> color_map { Secondary_Colours } }
fog { distance 400 color rgbt <0.8, 0.8, 0.85, 0.3> }
plane { y, 0 pigment { checker color rgb <0.85, 0.85, 0.8> color rgb <0.2, 0.35, 0.2> scale 2 } finish { diffuse 0.8 ambient 0.1 } }
sphere { <-2.5, 1, 0>, 1 pigment { color rgb 0.05 } finish { reflection 0.85 ambient 0 diffuse 0.1 } }
sphere { <2.2, 1.1, -0.5>, 1.1 pigment { color rgbf <0.95, 1, 0.95, 0.9> } finish { ambient 0 diffuse 0.05 phong 0.8 } interior { ior 1.3 } }
sphere { <6, 6, 40>, 4 pigment { color rgb <0.9, 0.8, 0.3> } }
sphere { <-14, 9, 50>, 5 pigment { color rgb <0.3, 0.5, 0.9> } }
