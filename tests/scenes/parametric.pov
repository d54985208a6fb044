// reference: povray 240x180
// parametric surfaces: a Moebius strip (POV-Ray's allobjects.pov), a torus, and a sphere cut
// by a sphere container (the shell is open where the container cuts it), over a checker
// plane with shadows. Silhouettes differ by a pixel where POV-Ray stops at its accuracy.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 3, -6> look_at <0, 0, 0> angle 50 }
light_source { <-5, 10, -10> rgb 1 }
parametric {
  function { cos(u) + v*cos(u/2)*cos(u) }
  function { sin(u) + v*cos(u/2)*sin(u) }
  function { v*sin(u/2) }
  <0, -0.3>, <2*pi, 0.3>
  contained_by { box { <-2, -2, -2>, <2, 2, 2> } }
  accuracy 0.001
  precompute 10, x, y, z
  rotate 90*x
  translate <-1.8, 0, 0>
  pigment { rgb <1, 0.8, 0.3> } finish { specular 0.4 }
}
parametric {
  function { (1 + 0.35*cos(v))*cos(u) }
  function { 0.35*sin(v) }
  function { (1 + 0.35*cos(v))*sin(u) }
  <0, 0>, <2*pi, 2*pi>
  contained_by { box { -2, 2 } }
  translate <1.5, 0, 0.5>
  pigment { rgb <0.3, 0.6, 1> } finish { phong 0.5 }
}
parametric {
  function { 0.8*sin(u)*cos(v) }
  function { 0.8*cos(u) }
  function { 0.8*sin(u)*sin(v) }
  <0, 0>, <pi, 2*pi>
  contained_by { sphere { <0.5, 0.3, 0>, 0.9 } }
  translate <0, 0.2, -1.6>
  pigment { rgb <0.9, 0.3, 0.3> }
}
plane { y, -1 pigment { checker rgb 0.9, rgb 0.5 } }
