// reference: povray 160x120
// Dispersed photons: a glass ball of strong dispersion focuses a point light's photons into a
// caustic with coloured fringes (every photon through a dispersive surface is split into its
// 7 bands, as POV-Ray's are: it stores 7 times the photons), seen beside the ball, itself
// dispersive to camera rays.
#version 3.7;
global_settings { assumed_gamma 1 photons { count 60000 } }
camera { location <0, 7, -4> look_at <0, 0, 0.5> angle 50 }
light_source { <6, 7, 1> rgb 1 }
sphere { <0, 1.2, 0>, 0.9
  pigment { rgbf <1, 1, 1, 1> } finish { ambient 0 diffuse 0 } interior { ior 1.5 dispersion 1.3 }
  photons { target refraction on reflection off collect off } }
plane { y, 0 pigment { rgb 0.8 } finish { ambient 0.02 diffuse 0.8 } }
