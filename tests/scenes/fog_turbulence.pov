// reference: povray 240x180
// Turbulent fogs, whose noise is solidray's own (only the strength and size of the wisps
// can match POV-Ray): a ground fog stirred with POV-Ray's foglayr.pov turbulence settings and
// a thin constant fog with turbulence 0.8, over a checker plane with a few spheres.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -6> look_at <0, 0.5, 4> right x * image_width / image_height angle 60 }
background { color rgb <0.3, 0.45, 0.75> }
light_source { <-20, 30, -20> color rgb 1 }
fog { distance 40 color rgb <0.8, 0.8, 0.8> turbulence 0.8 }
fog {
  fog_type 2 distance 4 color rgbt <0.7, 0.7, 0.7, 0.1> fog_offset 0.1 fog_alt 0.3 turb_depth 0.8
  turbulence <0.5, 0.5, 0.5> omega 0.35 lambda 1.25 octaves 5
}
plane { y, 0 pigment { checker color rgb <0.9, 0.9, 0.85> color rgb <0.15, 0.2, 0.15> } }
sphere { <-2, 0.7, 0>, 0.7 pigment { color rgb <0.9, 0.3, 0.2> } finish { phong 0.6 } }
sphere { <1.5, 1, 4>, 1 pigment { color rgb <0.2, 0.5, 0.9> } }
sphere { <4, 1.5, 12>, 1.5 pigment { color rgb <0.9, 0.8, 0.2> } }
