// The fractal patterns and spiral1: mandel with POV-Ray's default colouring and with
// exterior and interior types, julia, both magnets, a higher exponent, spiral1 with its
// default triangle wave. Seen straight on by an orthographic camera.
// reference: povray 320x240
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at 0 right 8 * x up 6 * y }
light_source { <-20, 30, -40> color rgb 1 }
#declare Map = color_map { [0 rgb <0.05, 0.05, 0.3>] [0.3 rgb <0.2, 0.6, 1>] [0.7 rgb <1, 0.9, 0.3>] [1 rgb <0.6, 0, 0>] };
#declare Flat = finish { ambient 1 diffuse 0 };
box { <-4, 0, 0>, <-1.34, 3, 1> pigment { mandel 40 color_map { Map } translate <0.6, 0, 0> scale 1.1 translate <-2.4, 1.5, 0> } finish { Flat } }
box { <-1.33, 0, 0>, <1.33, 3, 1> pigment { mandel 30 exterior 6, 0.3 interior 1, 1.5 color_map { Map } scale 1.2 translate <0.5, 1.5, 0> } finish { Flat } }
box { <1.34, 0, 0>, <4, 3, 1> pigment { julia <0.353, 0.288>, 40 interior 2, 1 color_map { Map } scale 1.1 translate <2.67, 1.5, 0> } finish { Flat } }
box { <-4, -3, 0>, <-1.34, 0, 1> pigment { magnet 1 mandel 30 color_map { Map } scale 0.6 translate <-2, -1.5, 0> } finish { Flat } }
box { <-1.33, -3, 0>, <1.33, 0, 1> pigment { magnet 2 mandel 30 exterior 4, 0.5 color_map { Map } scale 0.7 translate <-0.6, -1.5, 0> } finish { Flat } }
box { <1.34, -3, 0>, <4, -1.5, 1> pigment { spiral1 5 color_map { Map } scale 0.5 translate <2.67, -2.25, 0> } finish { Flat } }
box { <1.34, -1.49, 0>, <4, 0, 1> pigment { mandel 25 exponent 4 color_map { Map } translate <2.67, -0.75, 0> } finish { Flat } }
