// reference: povray 320x240
// The cylinder 1 camera (vertical cylinder, fixed eye): angle 220 across, up's length up.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { cylinder 1 angle 220 right 4/3*x up 1.5*y location <0, 1, 0> look_at <2, 1.3, 3> sky <0.1, 1, 0> }
#include "camera_surroundings.inc"
