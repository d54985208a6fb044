// functions.inc's internal functions in isosurfaces: a double f_helix1 with a rounded
// cross-section, f_torus2, f_superellipsoid, f_heart, f_spiral and a
// f_witch_of_agnesi_2d swept about y (the SOR switch), as POV-Ray 3.7 renders them.
// reference: povray 320x240
#version 3.7;
#include "functions.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -8.5> look_at <0, 0.2, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.4 }
background { color rgb <0.6, 0.7, 0.9> }
plane { y, -1.3 pigment { checker color rgb 0.85 color rgb 0.35 } }

isosurface {
  function { f_helix1(x, y, z, 2, 5, 0.12, 0.45, 1, 0.5, 20) }
  contained_by { box { <-0.7, -1.2, -0.7>, <0.7, 1.2, 0.7> } }
  max_gradient 4
  pigment { color rgb <0.9, 0.3, 0.2> }
  translate <-2.8, 0, 0.8>
}
isosurface {
  function { -f_torus2(x, y, z, 1, 0.7, 0.25) }
  contained_by { box { -1.2, 1.2 } }
  max_gradient 25
  pigment { color rgb <0.2, 0.6, 0.9> }
  rotate x*-50 translate <0, 0, 1.5>
}
isosurface {
  function { -f_superellipsoid(x, y, z, 0.3, 0.6) }
  contained_by { box { -1.1, 1.1 } }
  max_gradient 3
  pigment { color rgb <0.3, 0.8, 0.3> }
  scale 0.7 rotate y*30 translate <2.6, -0.4, 0.8>
}
isosurface {
  function { f_heart(x, y, z, -1) }
  contained_by { box { <-0.8, -1, -1>, <0.8, 1, 1.3> } }
  max_gradient 30
  pigment { color rgb <0.95, 0.85, 0.3> }
  scale 0.7 rotate <-90, 20, 0> translate <-1.2, -0.4, -1.8>
}
isosurface {
  function { f_spiral(x, y, z, 0.25, 0.08, 0.9, 0, 0, 1) }
  contained_by { box { <-1, -0.2, -1>, <1, 0.2, 1> } }
  max_gradient 2
  pigment { color rgb <0.8, 0.4, 0.9> }
  rotate x*-60 translate <1.4, -0.1, -1.8>
}
isosurface {
  function { -f_witch_of_agnesi_2d(x, y, z, 1, 0.6, 0.4, 1, 0, 0) }
  contained_by { box { <-1, 0, -1>, <1, 1.5, 1> } }
  max_gradient 8
  pigment { color rgb <0.9, 0.6, 0.3> }
  scale 0.8 translate <0, -1.3, -3>
}
