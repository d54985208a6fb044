// Julia fractals: quaternion sqr and cube (objects/fractal1.pov's parameters), a slice of
// a 4-D set other than w = 0, a hypercomplex one (objects/fractal4.pov's), turned, scaled
// and shadowing a floor; one with a coarse precision that steps over thin parts.
// reference: povray 320x240
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -9> look_at <0, 0.2, 0> angle 50 }
light_source { <-5, 9, -7> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.35 }
background { color rgb <0.6, 0.7, 0.9> }
plane { y, -1.6 pigment { checker color rgb 0.85 color rgb 0.35 } }
#declare Gold = texture { pigment { rgb <0.9, 0.65, 0.3> } finish { phong 0.6 phong_size 40 } }
julia_fractal { <-0.083, 0.0, -0.83, -0.025> quaternion sqr max_iteration 8 precision 15
  texture { Gold } rotate <0, 20, 10> translate <-2.6, 1.4, 0> }
julia_fractal { <-0.083, 0.0, -0.83, -0.025> max_iteration 8 precision 15 quaternion cube
  texture { Gold } scale 1.3 translate <0, 1.2, 0.5> }
julia_fractal { <-0.03, 0.5, -0.2, -0.5> quaternion sqr max_iteration 7 slice <0, 0.3, 0, 1>, 0.2
  texture { Gold } rotate y * 90 translate <2.6, 1.3, 0> }
julia_fractal { <-.745, 0, .113, .05> max_iteration 9 precision 20 hypercomplex
  pigment { rgb <0.9, 0.5, 0.6> } finish { phong 0.8 phong_size 20 }
  scale <0.5, 1, 0.5> rotate <135, -30, 0> translate <-1.4, -0.6, -1.5> }
julia_fractal { <-0.083, 0.0, -0.83, -0.025> quaternion sqr max_iteration 8 precision 3
  pigment { rgb <0.4, 0.8, 0.5> } scale 0.8 translate <1.6, -0.5, -2> }
