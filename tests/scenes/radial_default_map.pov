// reference: povray 160x160
// radial without a colour map: POV-Ray 3.7 gives it a hue wheel of its own (yellow, cyan,
// magenta), not the grey ramp of most patterns. Seen from straight above by an orthographic
// camera, beside a bare onion (the grey ramp) in the inner disc.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { orthographic location <0, 10, 0> look_at 0 right 2 * x up 2 * z }

plane { y, 0 pigment { radial } finish { ambient 1 diffuse 0 } }
disc { <0, 0.01, 0>, y, 0.35 pigment { onion frequency 4 } finish { ambient 1 diffuse 0 } }
