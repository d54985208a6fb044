// reference: povray 200x150 +UA
// Alpha output (+UA) of a #version 3.7 scene: the default background is clear black, and a
// sky_sphere whose colour map fades from opaque orange to a clear blue lies over it; a ball
// with transmit 0.5, one with a hued filter, a refracting glass ball over a floor that ends
// before the horizon, a mirror (opaque, showing the sky's colour) and an opaque ball. The
// colour channels are straight alpha, as POV-Ray's PNG holds them.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }

camera {
  location <0, 2.2, -9>
  look_at <0, 0.6, 0>
  right x * image_width / image_height
  angle 45
}

light_source { <-5, 10, -6> color rgb 1 }
sky_sphere {
  pigment { gradient y color_map { [0 rgbt <0.9, 0.5, 0.2, 0>] [0.35 rgbt <0.2, 0.3, 0.8, 1>] } }
}

// A floor that covers only the middle, so that the balls are seen both against it and
// against the background.
box {
  <-3, -0.2, -2>, <3, 0, 3>
  pigment { checker color rgb <0.9, 0.9, 0.9> color rgb <0.1, 0.1, 0.4> scale 0.75 }
  finish { diffuse 0.8 }
}

sphere { <-3.2, 1.6, 0>, 0.8 pigment { color rgb <1, 0.2, 0.1> transmit 0.5 } finish { phong 0.5 } }
sphere { <-1.2, 1.9, 1>, 0.8 pigment { color rgbf <1, 0.6, 0.1, 0.6> } finish { phong 0.5 } }
sphere {
  <1.0, 1.0, 0>, 1.0
  pigment { color rgbf <1, 1, 1, 0.95> }
  finish { ambient 0 diffuse 0 phong 0.8 reflection 0.05 }
  interior { ior 1.5 }
}
sphere { <3.1, 1.8, 0.5>, 0.7 pigment { color rgb 0.1 } finish { reflection 0.7 } }
sphere { <-0.4, 0.5, -1.2>, 0.5 pigment { color rgb <0.2, 0.8, 0.3> } finish { phong 0.6 } }
