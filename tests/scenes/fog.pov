// reference: povray 240x180
// Fog: a constant fog whose colour lets at least 20 % through (transmit), and a bluish
// ground fog below y = 0.3 thinning upwards (fog_alt 0.3) whose filter tints what it lets
// through, over a checker plane running to the horizon and spheres at growing distances:
// a matte one, a mirror (its reflected rays are fogged over their own segments), a glass
// one (not hollow: its inside is not fogged) and a hollow half-transparent one (fogged
// inside). The background is seen through both fogs at infinite depth.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }
camera { location <0, 1.2, -6> look_at <0, 0.6, 4> right x * image_width / image_height angle 60 }
background { color rgb <0.25, 0.35, 0.6> }
light_source { <-20, 30, -20> color rgb 1 }
fog { distance 25 color rgbt <0.85, 0.8, 0.7, 0.2> }
#declare Ground = fog { fog_type 2 distance 5 color rgbf <0.3, 0.4, 0.9, 0.5> fog_offset 0.2 fog_alt 0.3 }
fog { Ground up <0.1, 1, 0> }
plane { y, 0 pigment { checker color rgb <0.9, 0.9, 0.85> color rgb <0.15, 0.2, 0.15> } finish { diffuse 0.8 ambient 0.1 } }
sphere { <-2.2, 0.8, -1>, 0.8 pigment { color rgb <0.9, 0.3, 0.2> } finish { phong 0.6 } }
sphere { <0, 1, 3>, 1 pigment { color rgb 0.05 } finish { reflection 0.8 ambient 0 diffuse 0.2 } }
sphere { <2.5, 1.1, 1>, 1.1 pigment { color rgbf <0.95, 1, 0.95, 0.9> } finish { ambient 0 diffuse 0.05 phong 0.8 } interior { ior 1.4 } }
sphere { <-3, 1.5, 12>, 1.5 pigment { color rgbt <0.3, 0.9, 0.4, 0.6> } hollow }
sphere { <5, 2, 30>, 2 pigment { color rgb <0.9, 0.8, 0.2> } }
