// The function pattern and pattern and pigment functions: a pigment { function { … } } floor,
// a pattern function (onion) as a pigment and inside an isosurface (leopard bumps), and a
// pigment function's component shaping an isosurface.
// reference: povray 320x240
#version 3.7;
#include "functions.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6.5> look_at <0, 0.4, 0> angle 48 }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 5, -4> color rgb 0.35 }
background { color rgb <0.6, 0.7, 0.9> }
plane { y, -1
  pigment { function { 0.5 + 0.5 * sin(2 * x) * cos(2 * z) }
            color_map { [0 rgb <0.2, 0.3, 0.5>] [0.5 rgb 0.9] [1 rgb <0.7, 0.4, 0.2>] } }
}
#declare Rings = function { pattern { onion scale 0.25 } }
#declare Spots = function { pattern { leopard scale 0.1 } }
#declare Ramp = function { pigment { gradient x color_map { [0 rgb <0, 0.5, 1>] [1 rgb <1, 0.5, 0>] } } }
sphere { <-2.2, 0, 0.5>, 0.9
  pigment { function { Rings(x, y, z) } color_map { [0 rgb <0.9, 0.8, 0.2>] [1 rgb <0.6, 0.1, 0.1>] } }
  finish { phong 0.5 }
}
isosurface {
  function { f_sphere(x, y, z, 0.85) - 0.08 * Spots(x, y, z) }
  contained_by { sphere { 0, 1 } }
  max_gradient 3
  pigment { color rgb <0.3, 0.7, 0.4> }
  finish { phong 0.4 }
  translate <0, 0, 0.5>
}
isosurface {
  function { y - 0.35 * Ramp(0.5 + 0.5 * x, 0, z).red - 0.2 * Ramp(0.5 + 0.5 * z, 0, x).blue }
  contained_by { box { <-0.9, -0.9, -0.9>, <0.9, 0.3, 0.9> } }
  max_gradient 1.5
  pigment { color rgb <0.8, 0.6, 0.9> }
  translate <2.2, -0.1, 0.5>
}
