// reference: povray 160x120
// Normals of value patterns (no formula of their own: tilted by 2/15 of the pattern's
// gradient, POV-Ray's measured factor), at the large amounts POV-Ray's textures/patterns
// examples use (`onion 3.6`): gradients along and across the surface, onion, leopard and
// radial, on spheres, a box and a plane, with phong highlights and a little reflection.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1.2, -9> look_at <0, 0.2, 0> angle 36 }
light_source { <300, 200, -700> rgb 1 }
light_source { <-30, 40, -20> rgb 0.3 }
#declare F = finish { phong 1 phong_size 400 reflection { 0.1 } }
sphere { <-2.2, 1.2, 0>, 1 pigment { rgb 1 } normal { onion 3.6 scale 0.24 } finish { F } }
sphere { <0, 1.2, 0>, 1 pigment { rgb <1, 0.9, 0.7> } normal { leopard 2 scale 0.2 } finish { F } }
sphere { <2.2, 1.2, 0>, 1 pigment { rgb <0.7, 0.9, 1> } normal { gradient <1, 1, 0> 1.5 scale 0.7 } finish { F } }
box { -0.75, 0.75 rotate <-30, 30, 0> translate <-2.2, -1, 0> pigment { rgb 1 }
  normal { radial 2 frequency 6 } finish { F } }
sphere { <0, -1, 0>, 0.9 pigment { rgb 1 } normal { gradient y 3 scale 0.3 } finish { F } }
box { -0.75, 0.75 rotate <-30, 30, 0> translate <2.2, -1, 0> pigment { rgb <1, 0.8, 0.8> }
  normal { onion 1 scale 0.3 translate <0.2, 0.1, -0.3> } finish { F } }
plane { y, -2 pigment { checker rgb 0.9 rgb 0.2 } normal { gradient x 0.8 scale 0.5 } }
