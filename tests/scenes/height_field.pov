// Height fields from tests/scenes/make_height_field_png.py's images: 8-bit grey hills, flat
// and smooth; the same with water_level; a 16-bit ripple, smooth; one in CSG (the hills as a
// PGM, in an intersection with a sphere: the field is a solid column below its surface), one in a
// difference, and one made from a function.
// reference: povray 320x240
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -7.5> look_at <0, 0, 0.3> angle 50 }
light_source { <-5, 9, -6> color rgb 1 }
light_source { <6, 4, -4> color rgb 0.35 }
background { color rgb <0.6, 0.7, 0.9> }
plane { y, -0.6 pigment { checker color rgb 0.85 color rgb 0.4 } }
height_field { png "height_field.png"
  pigment { color rgb <0.9, 0.6, 0.3> } translate <-0.5, 0, -0.5> scale <2.2, 1, 2.2> translate <-2.4, 0, 1.3>
}
height_field { png "height_field.png" smooth water_level 0.15
  pigment { color rgb <0.4, 0.8, 0.4> } finish { phong 0.4 } translate <-0.5, 0, -0.5> scale <2.2, 1, 2.2> translate <0, 0, 1.3>
}
height_field { png "height_field16.png" smooth hierarchy off
  pigment { color rgb <0.5, 0.6, 0.95> } finish { phong 0.5 } translate <-0.5, 0, -0.5> scale <2.2, 0.7, 2.2> translate <2.4, 0, 1.3>
}
intersection {
  height_field { pgm "height_field.pgm" translate <-0.5, -0.3, -0.5> scale <2.4, 1.2, 2.4> }
  sphere { 0, 1 }
  pigment { color rgb <0.95, 0.85, 0.3> } translate <-1.3, 0, -1.6>
}
difference {
  box { <-0.9, -0.5, -0.9>, <0.9, 0.5, 0.9> }
  height_field { png "height_field16.png" translate <-0.5, -0.2, -0.5> scale <2.2, 0.8, 2.2> }
  pigment { color rgb <0.85, 0.5, 0.85> } rotate y * 20 translate <1.4, 0, -1.6>
}
height_field { function 30, 20 { 0.5 + 0.45 * sin(x * 9) * cos(y * 7) } smooth
  pigment { color rgb <0.9, 0.9, 0.9> } translate <-0.5, 0, -0.5> scale <1.2, 0.4, 0.7> translate <0.05, -0.3, -0.25>
}
