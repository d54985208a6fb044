// reference: povray 240x180
// Glass: a clear sphere (ior 1.5) and a hollow-looking tinted one on a checker floor,
// filter and transmit pigments without refraction, faded interior, coloured shadows.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }

camera {
  location <0, 3.5, -8>
  look_at <0, 0.8, 0>
  right x * image_width / image_height
  angle 50
}

light_source { <-5, 10, -6> color rgb 1 }
background { color rgb <0.3, 0.35, 0.45> }

plane {
  y, 0
  pigment { checker color rgb <0.9, 0.9, 0.9> color rgb <0.1, 0.1, 0.4> scale 0.75 }
  finish { diffuse 0.8 }
}
// Clear glass.
sphere {
  <-1.8, 1.1, 0>, 1.1
  pigment { color rgbf <1, 1, 1, 0.95> }
  finish { ambient 0 diffuse 0 phong 0.9 phong_size 120 reflection 0.05 }
  interior { ior 1.5 }
}
// Green glass with fade: thicker parts are darker.
sphere {
  <0.6, 0.9, 1>, 0.9
  pigment { color rgbf <0.4, 1, 0.5, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.6 phong_size 60 }
  interior { ior 1.33 fade_distance 0.8 fade_power 2 fade_color <0.2, 0.5, 0.3> }
}
// A red filter sheet and a transmitting box without refraction (ior 1): coloured shadows.
box {
  <1.6, 0.01, -1.8>, <2.8, 1.6, -1.7>
  pigment { color rgbf <1, 0.2, 0.2, 0.8> }
  finish { diffuse 0.2 }
}
box {
  <-0.6, 0.01, -2.4>, <0.4, 0.6, -1.4>
  pigment { color rgbt <0.2, 0.3, 1, 0.6> }
  finish { diffuse 0.6 }
}
// A glass ball inside which light reflects totally at the rim.
sphere {
  <2.6, 0.6, 0.6>, 0.6
  material {
    texture { pigment { color rgbf <0.9, 0.9, 1, 1> } finish { ambient 0 diffuse 0 } }
    interior { ior 2.0 }
  }
}
