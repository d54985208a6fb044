// reference: povray 240x180
// Function normals: `normal { function { … } amount }` tilts the surface by the numerical
// slope of the function's value, wrapped into [0, 1) as a pigment's is — a smooth bump field
// (left), a ramp whose wrap draws grooves (right), an abs() crease field on the floor and a
// saddle with bump_size (front). The few pixels that differ lie on the wraps' edges, where the
// value jumps and the two numerical slopes straddle the jump differently.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -4> look_at 0 angle 50 }
light_source { <-5, 8, -10> color rgb 1 }
sphere { <-1.1, 0.6, 0>, 0.9 pigment { rgb <1, 0.8, 0.6> } finish { phong 0.8 }
  normal { function { 0.5 + 0.5 * sin(10 * x) * sin(10 * y) } 0.6 } }
sphere { <1.1, 0.6, 0>, 0.9 pigment { rgb <0.6, 0.8, 1> } finish { phong 0.8 }
  normal { function { 2.5 * x + y * y } 0.4 } }
plane { y, -0.4 pigment { rgb 0.8 } normal { function { abs(sin(x * 3) + cos(z * 3)) } 1 scale 0.5 } }
sphere { <0, -0.1, -1>, 0.5 pigment { rgb 1 } finish { phong 1 }
  normal { function { x * y * 4 } bump_size 1.5 scale 0.3 } }
