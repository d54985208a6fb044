// reference: povray 160x120
// An interior's fade (fade_distance, fade_power) dims only the light a ray carries out of
// the faded object, over the ray's path inside — as POV-Ray 3.7 renders it: not what the
// surfaces met inside add themselves. Left: a faded ball (ior 1.01) round a glowing ball,
// which shows undimmed; a lit white ball inside another, its shadow ray faded on the way
// out. Right: a half-transmitting glowing ball, whose far side's own glow is not faded;
// a T_Glass1 ball (glass.inc) with I_Glass1's exponential fade, whose inner highlights and
// reflections are not faded, over a checker floor seen faded through it. Front: a ball with
// a fade_distance and no fade_power, which POV-Ray fades to half at every exit.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
#include "glass.inc"
camera { location <0, 1.5, -9> look_at <0, 0.9, 0> angle 40 }
light_source { <-5, 12, -8> color rgb 1 }
background { color rgb <0.05, 0.05, 0.1> }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.15 scale 0.5 } finish { ambient 0.1 diffuse 0.8 } }

#declare Faded = interior { ior 1.01 fade_distance 1 fade_power 2 }
sphere { <-2.4, 2.75, 0>, 0.9 pigment { rgbf 1 } finish { ambient 0 diffuse 0 } interior { Faded } }
sphere { <-2.4, 2.75, 0>, 0.35 pigment { rgb <1, 0.6, 0.2> } finish { ambient 1 diffuse 0 } }
sphere { <-2.4, 0.85, 0>, 0.8 pigment { rgbf 1 } finish { ambient 0 diffuse 0 } interior { Faded } }
sphere { <-2.4, 0.85, 0>, 0.3 pigment { rgb 1 } finish { ambient 0 diffuse 1 } }
sphere { <2.2, 2.4, 0>, 0.9 pigment { rgbt <0.4, 0.8, 1, 0.5> } finish { ambient 1 diffuse 0 } interior { Faded } }
sphere { <1, 0.8, 0>, 0.8 texture { T_Glass1 } interior { I_Glass1 } }
sphere { <-0.7, 0.45, -1.5>, 0.45 pigment { rgbf 1 } finish { ambient 0 diffuse 0 } interior { ior 1.2 fade_distance 1 } }
