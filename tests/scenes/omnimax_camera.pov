// reference: povray 320x240
// The omnimax camera: right : up = 4:3 is wider than the dome's frame, so the image is as
// tall as the frame (from 45° below the view to the circle's top) and black beside the
// circle and below the 45° cut, turned by look_at and sky.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { omnimax right 4/3*x up y location <0, 1, 0> look_at <2, 1.3, 3> sky <0.1, 1, 0> }
#include "camera_surroundings.inc"
