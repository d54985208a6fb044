// reference: povray 320x240
// The fisheye camera: angle 200 over the image circle, black outside it (right : up is the
// image's 4:3, so the circle is round), turned by look_at and sky.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { fisheye angle 200 right 4/3*x up y location <0, 1, 0> look_at <2, 1.3, 3> sky <0.1, 1, 0> }
#include "camera_surroundings.inc"
