// reference: povray 160x120
// Flat boxes (two equal corner coordinates), which POV-Ray draws as rectangles: one facing
// the camera, one lying flat, one standing sideways, one in a union, and their reflections
// in a mirror (POV-Ray's Basic_Scenes template Orthographic_scene.pov shows nothing but such
// a box).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0.3, 0.8, -3> look_at <0, 0, 0> }
light_source { <5, 10, -5> rgb 1 }
box { <-1, -1, 0>, <0, 0, 0> pigment { checker rgb <1, 0, 0> rgb 1 scale 0.25 } }
box { <0, 0, 0>, <1, 0, 1> pigment { rgb <0, 1, 0> } }
box { <-1, 0.2, 0>, <-1, 1, 1> pigment { rgb <0, 0, 1> } }
union { box { <0.2, -1, 0>, <1, -0.2, 0> } sphere { <2, 2, 2>, 0.1 } pigment { rgb <1, 1, 0> } }
box { <-2, -1, 2>, <2, 1.5, 2> pigment { rgb 0.1 } finish { reflection 0.8 } }
plane { y, -1.2 pigment { checker rgb 0.3 rgb 0.6 } }
