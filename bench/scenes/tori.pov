// Benchmark: 50 tori and three quadrics clipped by boxes, on a plane, two lights.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 9, -16> look_at <0, 0.5, 1> right x * image_width / image_height angle 50 }
light_source { <-20, 30, -20> color rgb <1, 0.95, 0.9> }
light_source { <20, 15, -15> color rgb <0.35, 0.4, 0.5> }
background { color rgb <0.3, 0.4, 0.6> }
#for (I, 0, 49)
  torus {
    0.6, 0.2
    rotate <90 * mod(I * 0.37, 1), 180 * mod(I * 0.61, 1), 0>
    translate <-9 + 2 * mod(I, 10), 0.8 + 0.3 * mod(I * 0.53, 1), -2 + 2.2 * div(I, 10)>
    pigment { color rgb <mod(I * 0.41, 1), mod(I * 0.73, 1), mod(I * 0.29, 1)> }
    finish { phong 0.5 specular 0.2 }
  }
#end
// A hyperboloid, a cone and a hyperbolic paraboloid, each cut to a box.
quadric { <1, -1, 1>, <0, 0, 0>, <0, 0, 0>, -0.3 clipped_by { box { <-1.5, 0, -1.5>, <1.5, 3, 1.5> } }
  translate <-5, 0, 10> pigment { color rgb <0.9, 0.4, 0.3> } }
quadric { <1, -0.3, 1>, <0, 0, 0>, <0, 0, 0>, 0 clipped_by { box { <-1.5, 0, -1.5>, <1.5, 3, 1.5> } }
  translate <0, 0, 10> pigment { color rgb <0.3, 0.8, 0.4> } }
quadric { <1, 0, -1>, <0, 0, 0>, <0, -1, 0>, 0 clipped_by { box { <-1.5, -1.5, -1.5>, <1.5, 1.5, 1.5> } }
  translate <5, 1.5, 10> pigment { color rgb <0.3, 0.5, 0.9> } }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.3 scale 2 } }
