// reference: povray 240x180
// bounded_by where POV-Ray 3.7 keeps it (CSG, poly): a ray that misses the bound misses the
// object, one that meets it sees the whole object, inside and outside the bound. Where it
// drops it (any other primitive), a bound that would cut the object changes nothing.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 0.6, 0> right x * image_width / image_height angle 50 }
light_source { <-5, 9, -6> color rgb 1 }
light_source { <6, 4, -8> color rgb 0.35 }
background { color rgb <0.15, 0.2, 0.3> }
plane { y, -0.5 pigment { checker rgb 0.85 rgb 0.55 } }
// A mirror behind: its rays start elsewhere, so they see the bounded objects cut otherwise.
plane { -z, -3.5 pigment { rgb 0.05 } finish { reflection 0.6 } }

// Left: the half-space y < 0.6 as a poly, bounded by a ball: a disc in the picture (the
// ball's outline), and its shadow is the shadow rays' own outline.
poly { 2, <0, 0, 0, 0, 0, 0, 1, 0, 0, -0.6> pigment { rgb <1, 0.55, 0.2> }
       bounded_by { sphere { <0, 0.6, 0>, 0.7 } } translate <-2.6, 0, -0.5> }
// Middle: a union of two balls, bounded by a box that holds their lower halves only.
union {
  sphere { <-0.4, 0.6, 0>, 0.7 }
  sphere { <0.4, 0.6, 0>, 0.7 }
  pigment { rgb <0.3, 0.6, 1> }
  bounded_by { box { <-2, -1, -2>, <2, 0.6, 2> } }
  rotate 20 * y
}
// Right front: a ball bounded by a much smaller box: POV-Ray drops the bound, but culls the
// rays that miss the box (the scene has more than one object): the box's outline. no_shadow:
// its shadow in POV-Ray depends on the order of the pixels (the light buffer tries the last
// blocker without its box).
sphere { <2.4, 0.3, -1.2>, 0.75 pigment { rgb <0.4, 0.9, 0.4> } bounded_by { box { <2.2, 0, -1.4>, <2.6, 0.5, -1> } } no_shadow }
// Right back: a difference bounded by a ball beside it, and a quartic torus (x² + y² + z²
// + 0.75)² − 4(x² + z²) = 0 (radii 1 and 0.5) inside a union whose bound cuts it.
difference {
  box { <-0.6, -0.5, -0.6>, <0.6, 0.7, 0.6> }
  cylinder { <0, 0, -1>, <0, 0, 1>, 0.35 }
  pigment { rgb <0.9, 0.3, 0.5> }
  bounded_by { sphere { <0.6, 0.7, -0.6>, 0.9 } }
  translate <2.4, 0, 1.6>
}
union {
  quartic { <1, 0, 0, 0, 2, 0, 0, 2, 0, -2.5, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
             1, 0, 0, 2, 0, 1.5, 0, 0, 0, 0, 1, 0, -2.5, 0, 0.5625>
            bounded_by { sphere { <0.6, 0, 0>, 0.9 } } }
  sphere { <-1, 0, 0>, 0.3 }
  pigment { rgb <1, 0.9, 0.3> }
  bounded_by { box { <-2, -1, -2>, <2, 1, 0.4> } }
  translate <0, 0.5, 2.2>
}
