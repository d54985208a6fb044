// reference: povray 240x180
// Dispersion (interior { dispersion D dispersion_samples N }): white light refracted into
// bands of the spectrum, each at its own ior and tinted with its colour. A prism splits the
// light of white stripes into spectra (7 bands, and 3 at its right end, a separate prism);
// a ball of strong dispersion over a checker floor (colour fringes at its rim, total
// internal reflection inside it, Fresnel reflection at the nominal iors); a tinted fading slab with filter and
// transmit, with a dispersive ball inside it (bands refract at the inner ball's iors for
// their own band, not split again); and a ball of glass.inc's I_Glass_Dispersion2.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
#include "glass.inc"
camera { location <0, 1.6, -7> look_at <0, 1.1, 0> right x * image_width / image_height angle 50 }
light_source { <-5, 12, -8> color rgb 1 }
background { color rgb <0.02, 0.02, 0.05> }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.15 scale 0.5 } finish { ambient 0.1 diffuse 0.8 } }
// White stripes on a dark wall far behind.
plane { -z, -6
  pigment { gradient x color_map { [0 rgb 0.05] [0.45 rgb 0.05] [0.45 rgb 1] [0.55 rgb 1] [0.55 rgb 0.05] } scale 1.2 }
  finish { ambient 1 diffuse 0 } }
#declare Clear = texture { pigment { rgbf <1, 1, 1, 1> } finish { ambient 0 diffuse 0 phong 0.5 phong_size 60 } }
// A triangular prism lying along x, its apex up.
prism { linear_sweep -0.4, 2.2, 4, <0, -0.5>, <0, 0.5>, <0.866, 0>, <0, -0.5>
  rotate 90 * z translate <0, 1.8, -1.5>
  texture { Clear } interior { ior 1.5 dispersion 1.25 } }
prism { linear_sweep -2.2, -0.5, 4, <0, -0.5>, <0, 0.5>, <0.866, 0>, <0, -0.5>
  rotate 90 * z translate <0, 1.8, -1.5>
  texture { Clear } interior { ior 1.5 dispersion 1.25 dispersion_samples 3 } }
sphere { <-1.9, 0.7, -0.5>, 0.7 texture { Clear finish { reflection { 0.05, 1 fresnel } conserve_energy } } interior { ior 1.6 dispersion 1.3 dispersion_samples 12 } }
box { <0.6, 0.02, -1>, <2.6, 1.2, 0>
  pigment { rgbft <1, 0.9, 0.7, 0.6, 0.3> } finish { ambient 0.05 diffuse 0.1 }
  interior { ior 1.3 dispersion 1.1 fade_distance 2 fade_power 2 fade_color <0.6, 0.8, 1> } }
sphere { <1.6, 0.6, -0.5>, 0.4 texture { Clear } interior { ior 1.8 dispersion 1.2 } }
sphere { <-0.3, 0.45, -2.2>, 0.45 texture { T_Glass1 } interior { I_Glass_Dispersion2 } }
