// Quadratic and cubic spline prisms and lathes: POV-Ray's documented frame (an outer and an
// inner sub-prism, each with its control points), a cubic_spline star in a difference, a
// conic quadratic one, and quadratic_spline lathes (with sturm, so that POV-Ray's reference
// finds every root: its default solver misses parts of a quadratic lathe's wall).
// reference: povray 320x240
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -8> look_at <0, 0.2, 0> angle 50 }
light_source { <-5, 9, -6> color rgb 1 }
light_source { <6, 4, -5> color rgb 0.35 }
background { color rgb <0.6, 0.7, 0.9> }
plane { y, -1 pigment { checker color rgb 0.85 color rgb 0.4 } }
prism { quadratic_spline -1, -0.4, 12,
  <1, -1>, <0, 0>, <6, 0>, <6, 8>, <0, 8>, <0, 0>,
  <2, 0>, <1, 1>, <5, 1>, <5, 7>, <1, 7>, <1, 1>
  pigment { color rgb <0.9, 0.4, 0.25> } finish { phong 0.4 } scale 0.25 translate <-3.4, 0, -0.6>
}
difference {
  prism { cubic_spline -1, 0.3, 14,
    <1, -1>, <0, 0>, <6, 0>, <6, 8>, <0, 8>, <0, 0>, <-1, 1>,
    <2, 0>, <1, 1>, <5, 1>, <5, 7>, <1, 7>, <1, 1>, <0, 2>
    scale 0.25 translate <-0.8, 0, -1.6>
  }
  sphere { <-0.05, 0.3, -0.6>, 0.6 }
  pigment { color rgb <0.3, 0.7, 0.4> } finish { phong 0.5 }
}
prism { quadratic_spline conic_sweep 0, 1, 6,
  <-1, 0>, <0, -1>, <1, 0>, <0, 1>, <-1, 0>, <0, -1>
  rotate x * 180 translate y * 1 scale <0.9, 1.6, 0.9> translate <1.5, -1, -1.2>
  pigment { color rgb <0.95, 0.85, 0.3> }
}
lathe { quadratic_spline 6, <0, -0.2>, <0, 0>, <0.7, 0.3>, <0.4, 1>, <0.6, 1.6>, <0.2, 2.2> sturm
  pigment { color rgb <0.4, 0.5, 0.95> } finish { phong 0.5 } translate <3.2, -1, 0.8>
}
lathe { quadratic_spline 5, <1, 0>, <1.5, 1>, <1, 2>, <1.8, 3.2>, <1.2, 4> sturm
  pigment { color rgb <0.8, 0.5, 0.9> } finish { phong 0.3 } scale 0.4 translate <0.6, -1.4, 1.8>
}
