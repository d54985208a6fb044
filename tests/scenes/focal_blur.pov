// reference: povray 240x180
// Focal blur: a row of spheres receding over a checker plane, the focal plane on the third
// (sharp), the nearer and farther ones and the checks spread over discs of radius
// (aperture/4)·|1 − f/z| on the focal plane, as POV-Ray 3.7's lens. Its samples are random
// and its adaptive test is its own, so the images are compared blurred (tests/CMakeLists.txt).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera {
  location <0, 1.6, -6> look_at <0, 0.8, 4> right x * image_width / image_height angle 50
  aperture 0.8 blur_samples 20, 80 focal_point <0.6, 0.9, 2> confidence 0.95 variance 1/4000
}
background { color rgb <0.3, 0.45, 0.75> }
light_source { <-20, 30, -20> color rgb 1 }
plane { y, 0 pigment { checker color rgb <0.9, 0.9, 0.85> color rgb <0.15, 0.2, 0.15> } }
sphere { <-2.2, 0.5, -3>, 0.5 pigment { color rgb <0.9, 0.3, 0.2> } finish { phong 0.6 } }
sphere { <-0.8, 0.6, -0.5>, 0.6 pigment { color rgb <0.9, 0.8, 0.2> } }
sphere { <0.6, 0.9, 2>, 0.9 pigment { checker color rgb <0.2, 0.5, 0.9> color rgb 1 scale 0.3 } }
sphere { <2.2, 1.2, 6>, 1.2 pigment { color rgb <0.3, 0.8, 0.3> } finish { phong 0.6 } }
box { <-4, 0, 10>, <4, 3, 10.5> pigment { checker color rgb 1 color rgb 0.1 scale 0.5 } }
