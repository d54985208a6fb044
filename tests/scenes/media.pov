// reference: povray 240x180
// Interior media: a hollow sphere of emitting media whose density is a spherical pattern
// through a colour map (a glowing ball, white in the middle, red at the rim), a hollow box
// of absorbing media in front of a checker wall (it darkens the wall by exp(−σ·d), tinted:
// absorption takes more red than blue), and a translated, scaled sphere with two media
// (emission and absorption) whose effects add, one with a density_map. Default sampling
// (method 3, intervals 1, samples 10), and samples 6 on the second ball.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1, -8> look_at <0, 0.5, 0> angle 45 }
light_source { <-5, 8, -6> rgb 1 }
plane { -z, -4 hollow pigment { checker rgb 0.9 rgb 0.3 scale 0.5 } finish { ambient 0.3 diffuse 0.7 } }
plane { y, -1.2 hollow pigment { rgb <0.5, 0.6, 0.5> } }

#declare Glow = media {
  emission 1.5
  density { spherical color_map { [0 rgb 0] [0.4 rgb <0.6, 0.1, 0>] [0.8 rgb <1, 0.8, 0.2>] [1 rgb 1] } }
}
sphere { 0, 1 pigment { rgbt 1 } hollow interior { media { Glow } } translate <-1.6, 0.3, 0> }

box { <-0.8, -1, -0.8>, <0.8, 1, 0.8> pigment { rgbt 1 } hollow
  interior { media { absorption <1.2, 0.6, 0.2> } } rotate y * 30 translate <1.5, 0, 1> }

sphere { 0, 1 pigment { rgbt 1 } hollow
  interior {
    media { emission <0.2, 0.4, 1> samples 6 density { spherical density_map { [0 rgb 0] [0.5 rgb 0.5] [1 spherical scale 0.5] } } }
    media { absorption 0.8 }
  }
  scale <0.6, 0.9, 0.6> translate <0.2, 1.4, -1>
}
