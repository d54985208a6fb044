// reference: povray 160x120
// Media in CSG interiors: a sphere minus a slab (two pieces with a gap between them) of
// emitting and absorbing media with a gradient density, and a union of two overlapping
// spheres sharing one emitting medium (counted once where they overlap, as in POV-Ray).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1, -6> look_at <0, 0, 0> angle 40 }
light_source { <-5, 8, -6> rgb 1 }
plane { -z, -3 hollow pigment { checker rgb 0.9 rgb 0.3 scale 0.5 } }
difference {
  sphere { 0, 1.2 }
  box { <-0.4, -2, -2>, <0.4, 2, 2> }
  pigment { rgbt 1 } hollow
  interior { media { emission <0.3, 0.5, 1> absorption 0.5 density { gradient y scale 2 translate -y } } }
  translate -x * 0.8
}
union {
  sphere { <1.2, 0.3, 0>, 0.7 } sphere { <1.7, -0.3, 0>, 0.7 }
  pigment { rgbt 1 } hollow
  interior { media { emission <1, 0.5, 0.2> } }
}
