// reference: povray 320x240
// The cylinder 3 camera (vertical cylinder, the eye moves up its axis): angle 220 across,
// the eye rising 3 units from the bottom row (0.2 above the floor) to the top.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { cylinder 3 angle 220 right 4/3*x up 3*y location <0, 1.7, 0> look_at <2, 1.3, 3> sky <0.1, 1, 0> }
#include "camera_surroundings.inc"
