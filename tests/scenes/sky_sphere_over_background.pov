// reference: povray 160x120
// A sky_sphere whose only pigment lets light through (filter and transmit): the background
// colour shows through it, tinted by the filter; the checker is in the sky's own space.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -4> look_at <0, 0, 0> right x * image_width / image_height angle 90 }
background { color rgb <0.2, 0.8, 0.3> }
sky_sphere {
  pigment { checker color rgbf <1, 0.2, 0.2, 0.5> color rgbt <0.1, 0.1, 0.6, 0.7> scale 0.3 translate <0.1, 0, 0> }
}
light_source { <0, 5, -5> color rgb 1 }
sphere { 0, 1 pigment { color rgb <0.8, 0.7, 0.2> } }
