// reference: povray 160x120
// Two copies of one declared light_group: each copy's red light lights only its own ball
// (POV-Ray 3.7); they shared one group before, and each ball took both lights.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 3, -8> look_at <0, 0.5, 0> angle 50 }
light_source { <0, 10, -5> rgb 0.1 }
plane { y, 0 pigment { rgb 1 } }
#declare LG = light_group {
  light_source { <0, 1.5, -1.5> rgb <1, 0.3, 0.2> }
  sphere { <0, 0.6, 0>, 0.6 pigment { rgb 1 } }
  global_lights off
}
object { LG translate -2*x }
object { LG translate 2*x }
