// square and triangular (colours, pigment entries, textures) and spiral2 (triangle, ramp and
// sine waves, negative arms), flat-lit on boxes seen straight on, and a lit sphere with a
// spiral2 colour map.
// reference: povray 320x240
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at 0 right 8 * x up 6 * y }
light_source { <-20, 30, -40> color rgb 1 }
#declare Flat = finish { ambient 1 diffuse 0 };
#declare Map = color_map { [0 rgb <0.05, 0.05, 0.3>] [0.3 rgb <0.2, 0.6, 1>] [0.7 rgb <1, 0.9, 0.3>] [1 rgb <0.6, 0, 0>] };
// The patterns lie in x-z: turned to face the camera.
box { <-4, 0, 0>, <-1.34, 3, 1> pigment { square rgb <0.9, 0.2, 0.1>, rgb <0.1, 0.6, 0.2>, rgb <0.2, 0.3, 0.9>, rgb 0.9 scale 0.45 rotate <-90, 0, 15> } finish { Flat } }
box { <-1.33, 0, 0>, <1.33, 3, 1> pigment { square scale 0.6 rotate -90 * x translate 0.2 } finish { Flat } }
box { <1.34, 0, 0>, <4, 3, 1> pigment { triangular scale 0.5 rotate <-90, 0, -10> } finish { Flat } }
box { <-4, -3, 0>, <-1.34, 0, 1> pigment { triangular
    pigment { gradient x color_map { Map } scale 0.3 }, pigment { rgb <1, 0.5, 0> }, pigment { rgb 0.2 },
    pigment { checker rgb 1, rgb 0 scale 0.1 }, pigment { rgb <0.3, 0, 0.5> }, pigment { rgb <0, 0.7, 0.6> }
    scale 0.8 rotate -90 * x translate <-2.5, -1.5, 0> } finish { Flat } }
box { <-1.33, -3, 0>, <1.33, -1.5, 1> pigment { spiral2 4 color_map { Map } scale 0.8 translate <0, -2.25, 0> } finish { Flat } }
box { <-1.33, -1.49, 0>, <1.33, 0, 1> pigment { spiral2 -3 sine_wave frequency 2 color_map { Map } translate <0, -0.75, 0.2> } finish { Flat } }
box { <1.34, -3, 0>, <4, 0, 1>
  texture { square texture { pigment { rgb <1, 0.8, 0.3> } finish { Flat } } texture { pigment { spiral2 5 ramp_wave color_map { Map } translate <2.67, -1.5, 0> } finish { Flat } }
                   texture { pigment { rgb <0.2, 0.2, 0.6> } finish { Flat } } texture { pigment { rgb <0.5, 0.9, 0.5> } finish { Flat } }
            scale 1.3 rotate -90 * x translate <1.34, 0, 0> } }
