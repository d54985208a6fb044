// reference: povray 320x240
// The cylinder 4 camera (horizontal cylinder, the eye moves along it): angle 160 up, the
// eye moving 4 units from the left column to the right.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { cylinder 4 angle 160 right 4*x up y location <0, 1, 0> look_at <2, 1.3, 3> sky <0.1, 1, 0> }
#include "camera_surroundings.inc"
