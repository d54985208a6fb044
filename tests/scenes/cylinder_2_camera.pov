// reference: povray 320x240
// The cylinder 2 camera (horizontal cylinder, fixed eye): angle 160 up, right's length across.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { cylinder 2 angle 160 right 2*x up y location <0, 1, 0> look_at <2, 1.3, 3> sky <0.1, 1, 0> }
#include "camera_surroundings.inc"
