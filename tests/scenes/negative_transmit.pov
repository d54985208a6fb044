// reference: povray 160x120
// A negative transmit subtracts what lies behind (textures/pigments/transmitfx.pov's last
// disc, "rgb 0.5 transmit -1": the surface scatters rgb·(1 − t) = 1 and the background
// behind it is taken away, an inverted picture), beside transmit 2 (adds) and a
// plain transmit 0.5, over a checker plane seen from above.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 6, 0> look_at 0 right 8 * x up 6 * z }
light_source { <0, 300, 100>, color 1.5 }
plane { y, -3 pigment { checker color <0.1, 0.4, 0.9>, color <0.1, 0.6, 0.9> scale 0.5 } }
sphere { <0, -2.5, 0>, 0.6 pigment { color <0.9, 0.6, 0.1> } finish { phong 1 } }
#macro Disc(X, Z, T)
  disc { <X, 0, Z>, y, 1.4 pigment { color rgb 0.5 transmit T } finish { ambient 1 diffuse 0 } no_shadow }
#end
Disc(-2, 1.3, -1)
Disc(2, 1.3, 0.5)
Disc(-2, -1.5, 2)
Disc(2, -1.5, -0.4)
