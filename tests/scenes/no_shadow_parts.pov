// reference: povray 240x180
// no_shadow on parts of CSG objects, as POV-Ray 3.7 renders it: a union's no_shadow part
// casts no shadow while the rest of the union does (red, and the magenta ball in a union
// inside a union), and a no_shadow difference inside a union neither (yellow); the parts of
// a merge (orange), an intersection (the green lens) and a difference (the cut box), and of
// a union inside a difference (the cut pink ball), cast the whole object's shadow whatever
// they say.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 7, -8> look_at <0, 0, -0.5> angle 62 }
light_source { <1, 12, -2> rgb 1 }
plane { y, 0 pigment { rgb 1 } }
union {
  sphere { <-3.2, 1, 1.5>, 0.6 pigment { rgb <1, 0, 0> } no_shadow }
  sphere { <-1.8, 1, 1.5>, 0.6 pigment { rgb <0, 0, 1> } }
  union { sphere { <-3.2, 1, -1>, 0.5 pigment { rgb <1, 0, 1> } no_shadow } }
  difference {
    sphere { <-1.8, 1, -1>, 0.6 }
    box { <-2.5, 1.2, -2>, <-1, 2, 0> }
    pigment { rgb <1, 1, 0> }
    no_shadow
  }
}
merge {
  sphere { <0, 1, 1.5>, 0.6 pigment { rgb <1, 0.5, 0> } no_shadow }
  sphere { <0.9, 1, 1.5>, 0.6 pigment { rgb <0, 1, 1> } }
}
intersection {
  sphere { <2.8, 1, 1.2>, 0.9 pigment { rgb <0, 1, 0> } no_shadow }
  sphere { <2.8, 1, 2.0>, 0.9 pigment { rgb <0, 1, 0> } }
}
difference {
  box { <-0.5, 0.5, -2.5>, <0.5, 1.5, -1.5> pigment { rgb <0, 0.6, 0> } no_shadow }
  sphere { <0, 1.5, -2>, 0.4 }
}
difference {
  union {
    sphere { <2, 1, -1.2>, 0.6 pigment { rgb <1, 0.6, 0.7> } no_shadow }
    sphere { <3.4, 1, -1.2>, 0.6 pigment { rgb <0.5, 0.5, 1> } }
  }
  box { <1, 1.2, -2.2>, <4.5, 3, 0> }
}
