// reference: povray 240x180
// Atmospheric media: scene-level scattering media (Mie haze, extinction 1) with a little
// absorption fill the space outside objects; a spotlight through it draws a cone that a
// sphere shadows, a light with media_interaction off adds no glow, and a hollow glass-less
// box (rgbt 1) lets the atmosphere in while a solid sphere keeps it out. Light from the
// media_attenuation light is dimmed on its way to the floor. samples 4, jitter 0.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1.5, -7> look_at <0, 1, 0> angle 55 }
background { rgb <0.1, 0.12, 0.2> }
media { scattering { 2, 0.03 } absorption 0.01 samples 4 }
light_source { <0, 6, 1> rgb 2 spotlight point_at <0, 0, 1> radius 12 falloff 18 }
light_source { <-6, 5, -6> rgb 0.5 media_interaction off }
light_source { <5, 3, -2> rgb 0.4 media_attenuation on }
plane { y, 0 hollow pigment { checker rgb 0.8 rgb 0.4 } }
plane { -z, -6 hollow pigment { rgb 0.5 } }
sphere { <0, 3.4, 1>, 0.4 pigment { rgb <0.2, 0.4, 1> } }
sphere { <-2.3, 1, 0>, 0.8 pigment { rgb <1, 0.6, 0.3> } }
box { <1.5, 0.001, -0.5>, <2.8, 2, 0.5> pigment { rgbt 1 } hollow }
