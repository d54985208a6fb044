// reference: povray 160x120
// Photon mapping (render/photon_shooting.hpp): a glass ball's refracted caustic on a checker
// floor, the full shadow photon targets cast, and a mirror's reflected light on the floor and
// the back wall; a second light shoots no photons (its light passes the ball filtered).
#version 3.7;
global_settings { assumed_gamma 1 photons { count 60000 } }
camera { location <0, 5, -7> look_at <0, 0.8, 0> angle 45 }
light_source { <3, 9, -2> rgb 0.7 }
light_source { <-4, 6, -6> rgb 0.3 photons { reflection off refraction off } }
sphere { <-0.8, 1, 0>, 0.8
  pigment { rgbf <0.9, 1, 0.9, 0.9> } finish { ambient 0 diffuse 0 reflection 0.05 } interior { ior 1.45 }
  photons { target refraction on reflection on collect off } }
box { <-0.05, 0, -0.8>, <0.05, 1.4, 0.8> rotate y*-35 translate <1.8, 0, 1>
  pigment { rgb 1 } finish { ambient 0 diffuse 0 reflection 0.9 }
  photons { target reflection on collect off } }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.5 } finish { ambient 0.05 diffuse 0.8 } }
plane { z, 3 pigment { rgb 0.7 } finish { ambient 0.05 diffuse 0.8 } }
