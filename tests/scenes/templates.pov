// reference: povray 240x180
// Two of POV-Ray's meshmaker.inc templates that solidray could not parse: on the left
// 35_p_lathe_1's p_Lathe, a Parametric surface whose functions call a spline inside their
// body, function(x, y) { __S(u).x * sin(v) / 2 } (u and v are the parameters x and y there);
// on the right 40_mesh_by_4_splines' Coons patch, whose loops `#while (J <= 1)` step by
// 1/50 and must run 51 times, as POV-Ray's <= takes floats within 1e-10 as equal.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "meshmaker.inc"

camera { location <0, 2.5, -7> look_at <0, 0.4, 0> angle 42 }
light_source { <-30, 50, -40> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }

#macro p_Lathe(Spline)
  #local __S = function { spline { Spline } }
  Parametric(
    function(x, y) { (__S(u).x * sin(v) / 2) },
    function(x, y) { u },
    function(x, y) { (__S(u).x * cos(v) / 2) },
    <0, 0>, <1, 2 * pi>,
    20, 20, ""
  )
#end

#declare Spline_1 = spline {
  cubic_spline
  -1, <1, 0, 0>, 0, <1, 0, 0>, 0.3, <1.2, 0, 0>, 0.7, <0.5, 0, 0>, 1.0, <1, 0, 0>, 2, <1, 0, 0>
}
object { p_Lathe(Spline_1)
  texture { pigment { color rgb <1, 0.8, 0.6> } finish { specular 0.5 } }
  scale 1.7 translate <-1.6, 0, 0> }

#declare Point1 = vrotate(<1.2, 0, 0>, <0, 0, -90>) + <1, 0, 0>;
#declare Point2 = vrotate(<0.0, -1, 0>, <0, 0, 180>) + <-1, 0, 0>;
#declare Spline_A = spline { quadratic_spline
  -1.0, <-1.0, 0.0, -2>, 0.0, <-1.0, 0.0, -1>, 0.5, Point1, 1.00, <1.0, 0.0, -1>, 2.0, <2.0, 0.0, -1> }
#declare Spline_B = spline { quadratic_spline
  -1.0, <1, 0, -2>, 0.000001, <1, 0, -1>, 0.5, <1, 0.5, 0>, 1.0, <1, 0, 1>, 2.0, <1, 0, 2> }
#declare Spline_C = spline { quadratic_spline
  -1.0, <2, 0, 1>, 0.000001, <1, 0, 1>, 0.5, <0, -0.5, 1>, 1.00, <-1, 0, 1>, 2.0, <-2, 0, 1> }
#declare Spline_D = spline { quadratic_spline
  -1.0, <-1, 0, 2>, 0.000001, <-1, 0, 1>, 0.5, Point2, 1.0, <-1, 0, -1>, 2.0, <-1, 0, -2> }
object { Coons(Spline_A, Spline_B, Spline_C, Spline_D, 50, 50, "")
  texture { pigment { checker rgb <0.2, 0.3, 0.8> rgb 1 scale 0.2 } finish { phong 0.4 } }
  rotate <0, -30, 0> translate <1.6, 0.3, 0> }
