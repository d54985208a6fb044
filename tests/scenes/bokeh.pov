// reference: povray 160x120
// bokeh { pigment {…} }: the focal-blur lens shaped by a pigment over the unit square — an
// L of white boxes (asymmetric both ways, so a flip shows) on a dim grey square (0.15 of the
// weight). Bright balls near the camera and far beyond the focal plane show
// the lens as their blur (mirrored for the near ones, upright for the far ones). POV-Ray's
// lens samples are its own, so the images are compared blurred (tests/CMakeLists.txt).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera {
  location <0, 0, -6> look_at <0, 0, 0> right x * image_width / image_height angle 50
  aperture 1.6 blur_samples 150, 150 variance 0 focal_point <0, 0, 0>
  bokeh { pigment { object { union { box { <0.1, 0.1, -1>, <0.35, 0.9, 1> } box { <0.1, 0.1, -1>, <0.9, 0.35, 1> } }
                             rgb 0.15, rgb 1 } } }
}
background { color rgb 0 }
#declare Glow = finish { ambient 1 diffuse 0 };
sphere { <-0.9, 0.5, -3.5>, 0.08 pigment { rgb <1, 0.6, 0.2> * 8 } finish { Glow } }
sphere { <2.5, 0.8, 14>, 0.3 pigment { rgb <0.4, 0.7, 1> * 8 } finish { Glow } }
sphere { <0, 0, 0>, 0.3 pigment { rgb 0.8 } finish { Glow } }
box { <-3, -1.6, 2>, <3, -1.4, 30> pigment { checker rgb 0.7, rgb 0.1 } finish { Glow } }
