// reference: povray 240x180
// sky_sphere: two layered pigments (an opaque checker at the bottom, turned and scaled by the
// sky's own transformations, under a half-transparent tinted layer), seen directly and in
// a mirror ball; a glass ball shows it through refraction. The background colour is hidden
// behind the opaque bottom layer.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 1.5, -6>
  look_at <0, 1.2, 0>
  right x * image_width / image_height
  angle 70
}

light_source { <-5, 8, -6> color rgb 1 }
background { color rgb <1, 0, 1> }

sky_sphere {
  pigment { checker color rgb <0.2, 0.4, 0.9> color rgb <0.9, 0.9, 1> scale 0.25 }
  pigment { color rgbt <1, 0.6, 0.2, 0.6> }
  rotate <0, 30, 10>
  scale <1, 2, 1>
}

plane { y, 0 pigment { color rgb <0.5, 0.45, 0.4> } finish { diffuse 0.8 } }
sphere {
  <-1.3, 1, 0>, 1
  pigment { color rgb 0 }
  finish { ambient 0 diffuse 0 reflection 1 }
}
sphere {
  <1.3, 1, 0>, 1
  pigment { color rgbf <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.1 }
  interior { ior 1.4 }
}
