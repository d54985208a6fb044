// Sphere sweeps: a linear_spline tube with varying radius, a b_spline coil and a cubic_spline
// through four of its six spheres, each under two lights, and a cubic_spline sweep with a
// box cut out of it.
// reference: povray 320x240
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.5, -8> look_at <0, 0.4, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 4, -4> color rgb 0.4 }
background { color rgb <0.6, 0.7, 0.9> }
plane { y, -1 pigment { checker color rgb 0.85 color rgb 0.4 } }
sphere_sweep { linear_spline 4, <-3.2, -0.6, 0>, 0.35, <-2.6, 0.9, 0.3>, 0.15, <-1.8, 0.4, -0.2>, 0.3,
  <-2.2, 1.8, 0.4>, 0.1
  pigment { color rgb <0.85, 0.4, 0.25> } finish { phong 0.6 }
}
sphere_sweep { b_spline 8,
  <-0.6, -0.8, 0>, 0.2, <0.6, -0.4, 0.6>, 0.25, <0.6, 0, -0.6>, 0.3, <-0.6, 0.4, -0.6>, 0.25,
  <-0.6, 0.8, 0.6>, 0.2, <0.6, 1.2, 0.6>, 0.15, <0.6, 1.6, -0.6>, 0.12, <-0.6, 2, -0.6>, 0.1
  tolerance 1e-4
  pigment { color rgb <0.3, 0.7, 0.45> } finish { phong 0.5 }
}
sphere_sweep { cubic_spline 6, <1.4, -1.5, 0>, 0.1, <1.6, -0.6, 0>, 0.3, <2.4, 0.3, 0.5>, 0.15,
  <2.0, 1.2, -0.3>, 0.35, <3.0, 1.6, 0>, 0.2, <3.5, 3, 0>, 0.1
  pigment { color rgb <0.45, 0.5, 0.95> } finish { phong 0.6 }
}
difference {
  sphere_sweep { cubic_spline 5, <-1, 0, 0>, 0.3, <-0.8, 0, 0>, 0.3, <0, 0.3, 0>, 0.45, <0.8, 0, 0>, 0.3,
    <1, 0, 0>, 0.3 }
  box { <-0.2, 0, -1>, <1, 1, 0> }
  pigment { color rgb <0.9, 0.8, 0.3> }
  translate <0.3, -0.6, -2.2>
}
