// More of functions.inc's internal functions in isosurfaces: f_spikes on a sphere, a woven
// f_mesh1, a Dupin cyclide (f_dupin_cyclid) and f_comma, with parameters from POV-Ray's
// isosurface templates, and incdemo/i_internal.pov's grooved f_helical_torus, as POV-Ray 3.7
// renders them.
// reference: povray 160x120
#version 3.7;
#include "functions.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.5, -8> look_at <0, 0.3, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.4 }
background { color rgb <0.6, 0.7, 0.9> }
plane { y, -1.3 pigment { checker color rgb 0.85 color rgb 0.35 } }

isosurface {
  function { f_sphere(x, y, z, 0.85) + f_spikes(x, y, z, 0.0001, 1.34, 0.95, 0.7, 1) }
  contained_by { box { -2, 2 } }
  threshold 1.55
  max_gradient 8
  pigment { color rgb <1, 0.15, 0.3> }
  rotate <-40, 10, 0> scale 0.65 translate <-2.4, 0.4, 0.5>
}
isosurface {
  function { f_mesh1(x, y, z, 0.45, 0.3, 0.15, 0.05, 0.25) }
  contained_by { box { -1, 1 } }
  threshold 0.01
  max_gradient 8
  pigment { color rgb <0.65, 0.45, 0.25> }
  rotate <-45, 0, 0> translate <0, 0.6, 1.2>
}
isosurface {
  function { f_dupin_cyclid(x, y, z, -0.05, 1, 0.25, 0.25, 0, 0.75) }
  contained_by { sphere { 0, 1.25 } }
  max_gradient 4
  pigment { color rgb <0.6, 0.5, 1> }
  rotate <90, 0, 0> translate <2.3, 0.2, 0.5>
}
isosurface {
  function { f_comma(x, y, z, 1) }
  contained_by { sphere { 0, 1.5 } }
  max_gradient 4
  pigment { color rgb <0.7, 1, 0> }
  rotate <-90, 0, 0> translate <-0.3, -0.9, -2.2>
}
isosurface {
  function { f_helical_torus(x, y, z, 2, 7, 1, 0.1, 1, 0.5, 1, 6, 2, 0) }
  contained_by { box { <-3.7, -1.7, -3.7>, <3.7, 1.7, 3.7> } }
  max_gradient 12
  pigment { color rgb <0.9, 0.5, 0.2> }
  rotate x*-30 scale 0.4 translate <0, 2.3, 3>
}
