// reference: povray 200x150
// Glass, chrome and gold from the standard include files (T_Glass3 + I_Glass, M_Glass,
// T_Chrome_3C, T_Gold_5A): declared textures, interiors and materials.
#version 3.7;
#include "colors.inc"
#include "glass.inc"
#include "metals.inc"
#include "textures.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.8, 0> right x * image_width / image_height }
light_source { <-5, 10, -6> color rgb 1 }
plane { y, 0 pigment { checker color White color Gray30 } }
sphere { <-1.2,1,0>, 0.8 texture { T_Glass3 } interior { I_Glass } }
sphere { <1.2,1,0>, 0.8 material { M_Glass } }
sphere { <0,0.5,1>, 0.5 texture { T_Chrome_3C } }
sphere { <0,0.3,-1>, 0.3 texture { T_Gold_5A } }
