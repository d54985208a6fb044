// reference: povray 320x240
// The ultra_wide_angle camera: 240° across, 240·|up|/|right| = 180° up, wrapped on
// POV-Ray's quartic, turned by look_at and sky.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { ultra_wide_angle angle 240 right 4/3*x up y location <0, 1, 0> look_at <2, 1.3, 3> sky <0.1, 1, 0> }
#include "camera_surroundings.inc"
