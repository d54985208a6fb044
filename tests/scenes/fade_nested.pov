// reference: povray 160x120
// Glass whose light dies inside it, as POV-Ray 3.7 renders it. Left: a glass box with an
// exponential fade, Fresnel reflection and conserve_energy inside a clear sphere (ior 1):
// leaving the innermost of nested interiors, POV-Ray's Fresnel takes that interior's ior on
// both sides, so the box reflects nothing back inside, and what its faces reflect totally
// inside comes out faded over the whole path. Right: a tinted faded glass box on its own,
// without reflection: its total internal reflections are faded the same way.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0, 1.2, -8> look_at <0, 0.4, 0> angle 42 }
light_source { <-5, 8, -6> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
plane { y, -1.3 pigment { checker color rgb 0.9 color rgb 0.1 } finish { ambient 0.2 diffuse 0.6 } }

box { -0.9, 0.9 rotate <30, 40, 0> translate <-1.7, 0.5, 0>
  pigment { rgbf 1 } finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel } conserve_energy }
  interior { ior 1.5 fade_distance 1.5 fade_power 1001 } }
sphere { <-1.7, 0.5, 0>, 1.75 pigment { rgbf 1 } finish { ambient 0 diffuse 0 } interior { ior 1 } }

box { -0.9, 0.9 rotate <-20, 35, 10> translate <1.7, 0.5, 0>
  pigment { rgbf <1, 0.8, 0.6, 1> } finish { ambient 0 diffuse 0 }
  interior { ior 1.5 fade_distance 1 fade_power 2 fade_color <0.2, 0.5, 1> } }
