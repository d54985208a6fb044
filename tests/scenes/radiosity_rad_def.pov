// reference: povray 160x120
// Radiosity through the standard include file: rad_def.inc's Rad_Settings macro called in
// the radiosity block (Radiosity_Fast: count 80, error_bound 0.4, nearest_count 5,
// recursion_limit 1, low_error_factor 0.9, minimum_reuse 0.025, adc_bailout 0.005), in a
// sunlit outdoor scene whose gathering rays see a sky_sphere.
#version 3.7;
#include "rad_def.inc"
global_settings { assumed_gamma 1 radiosity { Rad_Settings(Radiosity_Fast, off, off) } }
camera { location <2, 3, -6> look_at <0, 0.8, 0> angle 50 }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.8, 0.85, 1>] [1 rgb <0.2, 0.35, 0.8>] } } }
light_source { <-30, 50, -20>, rgb <1, 0.95, 0.85> }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.5 } finish { ambient 0 diffuse 0.7 } }
box { <-1.5, 0, -0.5>, <-0.5, 2, 0.5> pigment { rgb <0.9, 0.4, 0.2> } finish { ambient 0 diffuse 0.8 } }
sphere { <0.9, 0.7, -0.2>, 0.7 pigment { rgb 0.9 } finish { ambient 0 diffuse 0.8 } }
