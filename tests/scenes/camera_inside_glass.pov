// reference: povray 160x120
// A camera inside a glass box (ior 1.4). Camera rays start inside the objects that hold the
// eye, as in POV-Ray: the box's far wall is left, not entered, so the rays bend away from
// its normal and the spheres beyond look smaller (before, solidray bent them the other way,
// and a camera under water saw no Snell's window).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1, -3> look_at <0, 1, 0> angle 60 }
light_source { <2, 5, -3>, rgb 1 }
background { rgb <0.3, 0.45, 0.8> }
box { <-0.6, 0.4, -3.5>, <0.6, 1.6, -2> pigment { rgbf <0.9, 1, 0.95, 0.95> } interior { ior 1.4 } }
sphere { <0, 1, 2>, 1 pigment { rgb <1, 0.3, 0.2> } }
sphere { <-2, 0.5, 1>, 0.5 pigment { rgb <0.2, 0.5, 1> } }
plane { y, 0 pigment { checker rgb 1 rgb 0.2 } }
