// reference: povray 320x240
// Normal patterns (issue 6, item 6): bumps, dents, wrinkles, ripples and waves with their
// amounts and bump_size, a gradient normal (differentiated numerically), on lit spheres over a
// rippled floor. The noise normals use solidray's own noise, so the scene is compared blurred
// (see tests/CMakeLists.txt).
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3, -9> look_at <0, 0.8, 0> angle 50 }
light_source { <-5, 10, -8> color rgb 1 }
light_source { <6, 4, -6> color rgb 0.3 }
background { color rgb <0.1, 0.15, 0.3> }

#declare Paint = texture { pigment { rgb <0.9, 0.7, 0.4> } finish { phong 0.6 phong_size 30 } };

plane { y, 0 pigment { rgb <0.4, 0.5, 0.6> } normal { ripples 0.6 frequency 3 scale 2 } finish { phong 0.3 } }
sphere { <-3, 1, 0>, 1 texture { Paint normal { bumps 0.8 scale 0.15 } } }
sphere { <0, 1, 0>, 1 texture { Paint normal { dents bump_size 1.5 scale 0.3 } } }
sphere { <3, 1, 0>, 1 texture { Paint normal { wrinkles 0.8 scale 0.4 } } }
sphere { <-1.5, 1, 3>, 1 texture { Paint normal { waves 0.5 frequency 4 scale 1.5 } } }
sphere { <1.5, 1, 3>, 1 texture { Paint normal { gradient y 0.6 sine_wave scale 0.25 } } }
