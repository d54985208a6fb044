// reference: povray 240x180
// A disc's inside is the half-space behind it, so a subtracted disc cuts along its whole
// plane, not only within its radius; its surface shows only where the annulus lies in the
// solid. Left: a sphere minus a small disc (the lower half is gone, the disc caps the middle
// of the cut). Middle: a box minus a tilted annulus. Right: a sphere minus a union of a disc
// and a far-away sphere. (solidray once culled these discs by their small boxes.)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, -2.2, -6> look_at <0, 0.1, 0> angle 50 }
light_source { <-5, 10, -8> color rgb 1 }
light_source { <4, -6, -6> color rgb 0.4 }
background { color rgb <0.2, 0.3, 0.5> }

difference {
  sphere { 0, 1 }
  disc { 0, y, 0.35 }
  pigment { color rgb <1, 0.6, 0.2> }
  translate -2.2 * x
}
difference {
  box { -0.8, 0.8 }
  disc { 0, <0.3, 1, -0.2>, 0.6, 0.25 }
  pigment { color rgb <0.3, 0.8, 0.4> }
  rotate <10, 25, 0>
}
difference {
  sphere { 0, 1 }
  union {
    disc { <0, 0.2, 0>, <1, 1, 0>, 0.5 }
    sphere { <4, 4, 4>, 0.1 }
  }
  pigment { color rgb <0.5, 0.6, 1> }
  translate 2.2 * x
}
