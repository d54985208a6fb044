// reference: povray 240x180
// Light shafts through a palette image (as POV-Ray's interior/media/media3.pov): a spotlight
// above a horizontal image_map whose white entry is clear (`transmit 0, 1`) lights a box of
// scattering media below it only through the clear pixels, so the ring, bar and checkers
// stand as dark gaps in the shafts and in the light on the floor. The media samples at
// fixed places (method 3, no jitter): the picture is deterministic.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 1.2, -10> look_at <0, -0.4, 0> angle 26 }
background { color rgb 0 }

box { <-2.5, -0.999, -2>, <2.5, 0.001, 2>
  pigment { color rgbf 1 }
  hollow
  interior { media { scattering { 1, rgb 0.5 } intervals 1 samples 20 method 3 } }
}

light_source { <100, 100, -100> color rgb 0.3 media_interaction off shadowless }
light_source { <0, 5, 0> color rgb 1.5 spotlight point_at <0, 0, 0> radius 20 falloff 24 media_interaction on }

polygon { 5, <0, 0>, <1, 0>, <1, 1>, <0, 1>, <0, 0>
  pigment { image_map { png "palette.png" once transmit 0, 1 } }
  translate <-0.5, -0.5, 0> scale <4, 2, 1> rotate 90 * x
  hollow
}

plane { y, -1 pigment { color rgb 0.5 } hollow }
