// Isosurfaces: a functions.inc torus, a ball cut by its container box (the faces show), a
// user function of four parameters in a sphere container, an open container, threshold,
// accuracy and max_gradient.
// reference: povray 320x240
#version 3.7;
#include "functions.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.2, -7> look_at <0, 0.3, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.4 }
background { color rgb <0.6, 0.7, 0.9> }
plane { y, -1.2 pigment { checker color rgb 0.85 color rgb 0.35 } }

#declare Ripple = function(x, y, z, k) { y - 0.15 * sin(k * x) * cos(k * z) };
// A torus from functions.inc, turned.
isosurface {
  function { f_torus(x, y, z, 0.8, 0.3) }
  contained_by { box { -1.2, 1.2 } }
  pigment { color rgb <0.9, 0.3, 0.2> }
  finish { phong 0.6 }
  rotate <60, 0, 20> translate <-2.3, 0.2, 0>
}
// A ball cut by its box (the faces show), threshold.
isosurface {
  function { sqrt(x*x + y*y + z*z) }
  threshold 1.15
  pigment { color rgb <0.2, 0.6, 0.9> }
  translate <0, 0, 1.5>
}
// A rippled slab in a sphere container, max_gradient raised.
isosurface {
  function { Ripple(x, y, z, 6) }
  contained_by { sphere { 0, 1 } }
  max_gradient 2
  accuracy 0.0005
  pigment { color rgb <0.3, 0.8, 0.3> }
  translate <2.3, 0.1, 0>
}
// Open: the container's faces are no surface.
isosurface {
  function { max(abs(x) + abs(y) + abs(z) - 1.1, -(x*x + z*z - 0.16)) }
  contained_by { box { <-0.8, -0.8, -0.8>, <0.8, 0.8, 0.8> } }
  open
  max_gradient 2
  pigment { color rgb <0.95, 0.85, 0.3> }
  rotate y*30 translate <0, 0.1, -1.4>
}
