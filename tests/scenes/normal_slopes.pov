// reference: povray 240x180
// The numerical slope of value-pattern normals (src/scene/normal.cpp): slope_map and
// accuracy. Top row: onion normals under POV-Ray's textures/normals/slopemap.pov maps — the
// triangle wave the hard way (a sharp switch of two entries at 0.5), the sine wave the hard
// way, a reverse ramp. Middle row: a mandel normal with a slope_map and accuracy 0.0005 (as
// textures/patterns/fractals1.pov), and leopard at accuracy 0.005 and 0.3 (the coarse step
// damps and moves the bumps). Bottom: a floor with a sine-wave gradient at accuracy 0.25,
// where POV-Ray's tetrahedron of samples moves the waves' light by δ/(3√2).
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -20> look_at <0, 0, 0> angle 30 }
light_source { <200, 200, -100> color rgb 1 }
light_source { <-100, 50, -200> color rgb 0.3 }

#declare Thing = box { <-1, -1, 0>, <1, 1, 1> scale 0.85 };
#declare Shiny = finish { phong 0.8 phong_size 200 };

object { Thing pigment { rgb 1 } finish { Shiny }
  normal { onion 0.8 slope_map { [0 <0, 1>] [0.5 <1, 1>] [0.5 <1, -1>] [1 <0, -1>] } scale 0.4 }
  translate <-3, 2.4, 0> }
object { Thing pigment { rgb 1 } finish { Shiny }
  normal { onion 0.8 slope_map { [0 <0.5, 1>] [0.25 <1.0, 0>] [0.5 <0.5, -1>] [0.75 <0.0, 0>] [1 <0.5, 1>] }
           scale 0.4 }
  translate <0, 2.4, 0> }
object { Thing pigment { rgb 1 } finish { Shiny }
  normal { onion 0.8 slope_map { [0 <1, -1>] [1 <0, -1>] } scale 0.4 }
  translate <3, 2.4, 0> }

object { Thing pigment { rgb <1, 0.9, 0.7> } finish { Shiny }
  normal { mandel 50 2 slope_map { [0 <1, 0>] [1 <0, -1>] } accuracy 0.0005 scale 0.7 translate <0.3, 0, 0> }
  translate <-3, 0, 0> }
object { Thing pigment { rgb 1 } finish { Shiny }
  normal { leopard 1.5 accuracy 0.005 scale 0.12 }
  translate <0, 0, 0> }
object { Thing pigment { rgb 1 } finish { Shiny }
  normal { leopard 1.5 accuracy 0.3 scale 0.12 }
  translate <3, 0, 0> }

plane { y, -1.6 pigment { rgb <0.7, 0.8, 1> } finish { Shiny }
  normal { gradient x 1.5 sine_wave accuracy 0.25 scale 0.6 } }
