// reference: povray 320x240
// image_map's palette forms, `filter N, F` and `transmit N, T`, on palette.png (16×8, four
// palette entries, written by make_palette_png.py), lit flat over a checkered wall so what
// each entry lets through shows. Top row: entry 0 (the white ground) clear; `transmit all`
// before an entry (the entry wins) and after one (`all` wins); filter of the ring's entry
// and transmit of the bar's, interpolated. Bottom row: a palette image read under
// #version 3.6 (its values taken as linear, as POV-Ray 3.7 does for old scenes); and a
// light throwing the image's shadow onto a board through its clear entries (and the
// bar's filter colouring it).
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 0, -100>
  direction <0, 0, 100>
  right x * 8
  up y * 6
}
background { color rgb <0.2, 0.3, 0.5> }

#declare Flat = finish { ambient 1 diffuse 0 };
// The wall behind the panels: a green and grey checker.
plane { z, 1 pigment { checker rgb <0.1, 0.6, 0.2> rgb 0.4 scale 0.25 } finish { Flat } }

#macro Panel(Pigment, X, Y)
  polygon { 5, <0, 0>, <1, 0>, <1, 1>, <0, 1>, <0, 0>
    pigment { Pigment }
    finish { Flat }
    translate <-0.5, -0.5, 0> scale <2.4, 1.2, 1> translate <X, Y, 0> }
#end

// Top row
Panel(pigment { image_map { png "palette.png" once transmit 0, 1 } }, -2.6, 1.6)
Panel(pigment { image_map { png "palette.png" once transmit all 0.5 transmit 1, 1 } }, 0, 1.6)
Panel(pigment { image_map { png "palette.png" once transmit 1, 1 transmit all 0.5 } }, 2.6, 1.6)
Panel(pigment { image_map { png "palette.png" once filter 1, 1 transmit 2, 0.6 interpolate 2 } }, -2.6, 0)
Panel(pigment { image_map { png "palette.png" filter all 0.3 filter 3, 0.9 transmit 0, 0.8 } }, 0, 0)

// Bottom row: an image read under an old #version.
#version 3.6;
Panel(pigment { image_map { png "palette.png" once transmit 0, 1 } }, 2.6, 0)
#version 3.7;

// A lit board below, with the image's shadow on it through the clear entries.
box { <-4, -3, 0.5>, <4, -1.05, 0.6> pigment { rgb 1 } finish { ambient 0.1 diffuse 0.8 } }
light_source { <-30, 10, -60> color rgb 1.2 }
polygon { 5, <0, 0>, <1, 0>, <1, 1>, <0, 1>, <0, 0>
  pigment { image_map { png "palette.png" once transmit 0, 1 filter 2, 0.7 } }
  finish { ambient 0.2 diffuse 0.6 }
  translate <-0.5, -0.5, 0> scale <3.2, 1.6, 1> translate <-0.8, -2.1, -1> }
