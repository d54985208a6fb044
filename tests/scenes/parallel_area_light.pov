// reference: povray 240x180
// A slanted parallel and a cylinder area light: every penumbra is centred on the line from
// its caster along the light's axis, however far the caster is from the light's position.
// Each lightlet is a parallel light along its own line from point_at (lightlet_way in
// src/render/shading.cpp): 63.8 dB against POV-Ray; 26.6 dB when the lightlets were points
// around the light's position, the penumbras of balls off the axis sliding away from it.
// No jitter or circular, so POV-Ray's lightlets are solidray's.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 14, -9> look_at <0, 0, 0.5> angle 60 }

// Slanted, so that the shadows fall beside their balls.
light_source { <0, 10, 0>, rgb 0.8 parallel point_at <-3, 0, 2>
  area_light 6*x, 6*z, 7, 7 adaptive 1 }
light_source { <4, 12, 4>, rgb 0.4 cylinder point_at <4, 0, 4> radius 3 falloff 5
  area_light 4*x, 4*z, 5, 5 }

plane { y, 0 pigment { rgb 1 } finish { ambient 0.1 diffuse 0.9 } }
#for (I, 0, 4)
  sphere { <-6 + 3 * I, 1.2, mod(I, 2) * 3 - 1>, 0.6 pigment { rgb <1, 0.3, 0.2> } }
#end
box { <3, 0, 3>, <4, 2.5, 4> pigment { rgb <0.3, 0.5, 1> } }
