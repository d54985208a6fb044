// reference: povray 240x180
// light_group: a group's lights light only its own objects; `global_lights on` lets the
// scene's other lights in too (off by default). Left: a group lit red only. Right, nested in
// it: a group with its own blue light and global_lights on, which takes the outer group's red
// light but not the scene's (the outer group has global_lights off). Far right: a top-level
// group with global_lights on, lit by its yellow light and the scene's. Front: an ordinary
// union holding a green light, which is global. Every object casts shadows of every light.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2, -6> look_at <0.5, 0.5, 0> angle 55 }
light_source { <-3, 6, -8>, rgb 0.5 }
background { rgb 0.1 }
#declare Inner = light_group {
  light_source { <3, 3, -4>, rgb <0, 0, 1> }
  sphere { <1, 0.8, 0>, 0.8 pigment { rgb 1 } }
  global_lights on
}
light_group {
  light_source { <-3, 3, -4>, rgb <1, 0, 0> }
  sphere { <-1, 0.8, 0>, 0.8 pigment { rgb 1 } }
  object { Inner }
  translate y * 0.3
}
light_group {
  light_source { <5, 4, -3>, rgb <1, 0.8, 0> }
  box { <2.4, 0, -0.5>, <3.2, 1.2, 0.3> pigment { rgb 1 } }
  global_lights on
}
union { sphere { <0, 0.4, -1.5>, 0.4 } light_source { <0, 5, -3>, rgb <0, 0.6, 0> } pigment { rgb 1 } }
plane { y, 0 pigment { rgb 0.8 } }
