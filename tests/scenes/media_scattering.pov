// reference: povray 240x180
// Scattering media lit by a spotlight: a hollow box filled with isotropic scattering media
// (extinction 1: it also dims) shows the spotlight's cone as a beam, with the shadow of a
// sphere in it; a second box holds Henyey-Greenstein media (eccentricity 0.6) lit from
// behind by a point light, brighter towards the light, and a light with media_interaction
// off that lights the floor only. Default sampling (method 3), samples 10 in the beam.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2, -9> look_at <0, 1.2, 0> angle 50 }
background { rgb 0.02 }
light_source { <-1.5, 6, 0> rgb 1.5 spotlight point_at <-1.5, 0, 0> radius 10 falloff 16 tightness 1 }
light_source { <0, 8, -8> rgb 0.4 media_interaction off }
light_source { <2.2, 1.5, 6> rgb 1 }
plane { y, 0 hollow pigment { rgb 0.7 } }
sphere { <-1.4, 3.2, 0>, 0.35 pigment { rgb <1, 0.3, 0.2> } }
box { <-3.5, 0.01, -1.5>, <0.4, 5.5, 1.5> pigment { rgbt 1 } hollow
  interior { media { scattering { 1, 0.35 } samples 10 } } }
box { <1, 0.01, -1>, <3.4, 3, 1> pigment { rgbt 1 } hollow
  interior { media { scattering { 5, <0.04, 0.06, 0.1> eccentricity 0.6 } } } }
