// reference: povray 160x120
// Photon targets that are no_image (seen from above, lit from above): photons pass them by,
// as POV-Ray 3.7's do (it shoots photons at them but stores none), so they add no caustic;
// and they shadow as they would without photons — a clear ball (rgbf 1) not at all, a
// tinted one through its filter, a mirror fully — not with the black shadow of a refracting
// target that photons do meet.
#version 3.7;
global_settings { assumed_gamma 1.0 photons { spacing 0.01 } }

camera { location <0, 8, -0.01> look_at <0, 0, 0> angle 50 }
light_source { <0.5, 10, 1> color rgb 0.8 photons { refraction on reflection on } }
plane { y, 0 pigment { checker rgb 0.6 rgb 0.4 scale 0.5 } finish { ambient 0 diffuse 1 } }

sphere { <-1.5, 1.2, 0>, 0.8
  pigment { rgbf 1 } finish { ambient 0 diffuse 0 } interior { ior 1.5 }
  photons { target refraction on }
  no_image }
sphere { <1.5, 1.2, 0>, 0.8
  pigment { rgbf <1, 0.6, 0.3, 0.8> } finish { ambient 0 diffuse 0 } interior { ior 1.5 }
  photons { target refraction on reflection on }
  no_image }
box { <-0.5, -0.02, -0.5>, <0.5, 0, 0.5> rotate 60 * z translate <0, 2, -1.5>
  pigment { rgb 1 } finish { ambient 0 diffuse 0 reflection 1 }
  photons { target reflection on }
  no_image }
