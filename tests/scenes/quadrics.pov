// reference: povray 320x240
// General quadrics (issue 3): quadric { <A,B,C>, <D,E,F>, <G,H,I>, J } is
// A x² + B y² + C z² + D xy + E xz + F yz + G x + H y + I z + J = 0.
// An ellipsoid, a hyperboloid of one sheet, a hyperbolic paraboloid (saddle), an elliptic
// cone, a cylinder along z and a paraboloid — the unbounded ones clipped by boxes, one
// used as a CSG operand — on a checker floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4.5, -8> look_at <0, 0.6, 0> }
light_source { <-6, 10, -8> color rgb 1 }
light_source { <6, 6, -4> color rgb 0.4 shadowless }
plane { y, -0.01 pigment { checker color rgb 0.9, color rgb 0.5 } }
// Ellipsoid x²/1 + y²/0.36 + z²/0.49 = 1.
quadric { <1, 2.7778, 2.0408>, <0, 0, 0>, <0, 0, 0>, -1
  translate <-2.6, 0.6, 1.2> pigment { color rgb <1, 0.3, 0.2> } finish { phong 0.6 } }
// Hyperboloid of one sheet x² − y² + z² = 0.16, clipped to a slab.
quadric { <1, -1, 1>, <0, 0, 0>, <0, 0, 0>, -0.16
  clipped_by { box { <-2, -0.8, -2>, <2, 0.8, 2> } }
  translate <0, 0.8, 1.4> pigment { color rgb <0.2, 0.6, 1> } finish { phong 0.4 } }
// Hyperbolic paraboloid y = x² − z² (a saddle), clipped by a box.
quadric { <1, 0, -1>, <0, 0, 0>, <0, -1, 0>, 0
  clipped_by { box { <-0.9, -1, -0.9>, <0.9, 1, 0.9> } }
  translate <2.6, 1, 1.2> pigment { color rgb <0.3, 0.9, 0.3> } finish { phong 0.4 } }
// Elliptic cone x² + z² = (y/1.5)², the upper nappe cut by an intersection.
intersection {
  quadric { <1, -0.4444, 1>, <0, 0, 0>, <0, 0, 0>, 0 }
  box { <-1, 0, -1>, <1, 1.4, 1> }
  translate <-1.6, 0, -1.4> pigment { color rgb <1, 0.85, 0.2> } finish { phong 0.5 }
}
// Cylinder x² + y² = 0.25 along z, minus a sphere.
difference {
  intersection {
    quadric { <1, 1, 0>, <0, 0, 0>, <0, 0, 0>, -0.25 }
    box { <-1, -1, -0.8>, <1, 1, 0.8> }
  }
  sphere { <0, 0.5, -0.8>, 0.45 }
  rotate y * 25 translate <0.5, 0.5, -1.6> pigment { color rgb <0.8, 0.4, 1> } finish { phong 0.5 }
}
// Paraboloid y = x² + z², open, clipped.
quadric { <1, 0, 1>, <0, 0, 0>, <0, -1, 0>, 0
  clipped_by { plane { y, 0.8 } }
  translate <2.4, 0, -1.4> pigment { color rgb <0.2, 0.9, 0.9> } finish { phong 0.5 } }
