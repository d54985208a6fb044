// reference: povray 160x120
// Media photons (photons { media M, F }: render/photon_shooting.hpp): a spotlight's beam
// focused by a glass ball shows in a box of scattering fog behind it (the ball, a refracting
// target, shadows the fog from the light's direct rays: only photons light the cone), and a
// second spotlight's beam reflected by a mirror crosses a second box of fog with a
// Henyey-Greenstein phase and some extinction. The fog boxes let photons in (refraction on).
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 10 photons { spacing 0.01 media 100 } }
camera { location <3.5, 0.5, -11> look_at <3.5, 0.5, 0> angle 50 }
light_source { <-10, 0, 0> rgb 1 spotlight point_at <0, 0, 0> radius 5 falloff 5 tightness 0 }
sphere { <0, 0, 0>, 1.2 pigment { rgbf 1 } finish { ambient 0 diffuse 0 } interior { ior 1.5 }
  photons { target refraction on collect off } }
box { <1.3, -1, -1>, <7.5, 1, 1> hollow pigment { rgbt 1 } photons { refraction on }
  interior { media { scattering { 1, rgb 0.15 extinction 0 } method 3 intervals 1 samples 4 } } }
light_source { <-4, 12, 0> rgb <1, 0.8, 0.5> spotlight point_at <-4, 2.5, 0> radius 3 falloff 3 tightness 0 }
box { <-0.8, -0.01, -0.8>, <0.8, 0, 0.8> rotate z*-45 translate <-4, 2.5, 0> pigment { rgb 0 }
  finish { ambient 0 diffuse 0 reflection 1 } photons { target reflection on } }
box { <1.3, 1.6, -0.7>, <7.5, 3.4, 0.7> hollow pigment { rgbt 1 } photons { refraction on }
  interior { media { scattering { 5, rgb 0.25 eccentricity 0.4 extinction 0.5 } method 3 intervals 1 samples 4 } } }
