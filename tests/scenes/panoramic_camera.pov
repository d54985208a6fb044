// reference: povray 320x240
// The panoramic camera: 180° of longitude across, tan of the latitude up; right, up and
// direction of unequal lengths (the axes of its ellipsoid), turned by look_at.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { panoramic right 1.5*x up 0.8*y direction 1.2*z location <0, 1, 0> look_at <2, 1.3, 3> sky <0.1, 1, 0> }
#include "camera_surroundings.inc"
