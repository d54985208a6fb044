// reference: povray 240x180
// The facets normal: spheres faceted by `size` (the default 0.1, and 0.25), and a slab and a
// sphere faceted by `coords`. The facets' places come from solidray's own hash, not
// POV-Ray's tables: compared blurred, by structure and mean colour.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.3, 0> angle 45 }
light_source { <-5, 10, -8> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.3 }
background { color rgb <0.2, 0.3, 0.5> }
box { <-4, -1.5, -2>, <4, -0.6, 4> pigment { rgb 0.8 } normal { facets coords 0.4 scale 2 } finish { phong 0.6 } }
sphere { <-2.2, 0.4, 0>, 1 pigment { rgb <0.8, 0.6, 0.3> } normal { facets } finish { phong 0.8 phong_size 60 } }
sphere { <0, 0.4, 0>, 1 pigment { rgb <0.5, 0.7, 0.9> } normal { facets size 0.25 } finish { phong 0.8 phong_size 60 } }
sphere { <2.2, 0.4, 0>, 1 pigment { rgb <0.9, 0.5, 0.5> } normal { facets coords 0.8 scale 3 } finish { phong 0.8 phong_size 60 } }
