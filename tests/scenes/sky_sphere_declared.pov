// reference: povray 240x180
// A declared sky from skies.inc (S_Cloud1: a gradient y pigment_map of a horizon colour and
// two bozo/wrinkles cloud pigments), named in a sky_sphere with a half-transparent tint on
// top and a turn of its own; seen directly and in a mirror ball.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
#include "skies.inc"

camera {
  location <0, 1, -6>
  look_at <0, 2.5, 0>
  right x * image_width / image_height
  angle 80
}

light_source { <-5, 8, -6> color rgb 1 }

sky_sphere {
  S_Cloud1
  pigment { gradient y color_map { [0 rgbt <1, 0.6, 0.3, 0.7>] [0.3 rgbt <1, 1, 1, 1>] } }
  rotate y * 20
}

sphere { <0, 1, 0>, 1 pigment { color rgb 0.9 } finish { reflection 0.8 ambient 0 diffuse 0.2 } }
