// reference: povray 160x120
// A camera inside a large hollow sphere of scattering and absorbing media: camera rays
// start inside every object that holds the eye, as in POV-Ray, so the haze shows over the
// whole picture and the sky beyond the sphere dims (before, solidray drew no media at all).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1, -3> look_at <0, 1, 0> angle 60 }
light_source { <2, 5, -3>, rgb 1 }
background { rgb <0.3, 0.45, 0.8> }
sphere { 0, 20 hollow pigment { rgbt 1 } interior { media { scattering { 1, 0.04 } absorption 0.02 } } }
sphere { <0, 1, 2>, 1 pigment { rgb <1, 0.3, 0.2> } }
sphere { <-2, 0.5, 1>, 0.5 pigment { rgb <0.2, 0.5, 1> } }
plane { y, 0 pigment { checker rgb 1 rgb 0.2 } }
