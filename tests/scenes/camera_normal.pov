// reference: povray 240x180
// A camera normal (onion rings, whose slope solidray computes as POV-Ray does): every
// camera ray's direction is tilted as a surface normal would be, in the camera's frame, by
// the pattern at the image point (x0, y0, 0) with x0, y0 in [-1/2, 1/2] — the view seen
// through ringed glass. The pixels that differ lie on the rings' one-pixel edges, where the
// pattern jumps and the two numerical slopes straddle the jump differently.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera {
  location <0, 1.6, -6> look_at <0, 0.8, 4> right x * image_width / image_height angle 50
  normal { onion 0.4 scale 0.3 translate <0.12, -0.05, 0> }
}
background { color rgb <0.3, 0.45, 0.75> }
light_source { <-20, 30, -20> color rgb 1 }
plane { y, 0 pigment { checker color rgb <0.9, 0.9, 0.85> color rgb <0.15, 0.2, 0.15> } }
sphere { <-0.8, 0.6, -0.5>, 0.6 pigment { color rgb <0.9, 0.8, 0.2> } }
sphere { <0.6, 0.9, 2>, 0.9 pigment { checker color rgb <0.2, 0.5, 0.9> color rgb 1 scale 0.3 } }
sphere { <2.2, 1.2, 6>, 1.2 pigment { color rgb <0.3, 0.8, 0.3> } finish { phong 0.6 } }
box { <-4, 0, 10>, <4, 3, 10.5> pigment { checker color rgb 1 color rgb 0.1 scale 0.5 } }
