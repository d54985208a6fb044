// reference: povray 320x240
// union (inner surfaces kept: seen through the clipped opening), merge (inner surfaces
// removed), intersection (a lens), a nested difference, inverse, and clipped_by on a CSG.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 7.5, -8> look_at <0, 0.4, 0.3> right x * image_width / image_height angle 52 }
light_source { <-6, 9, -7> color rgb 1 }
light_source { <6, 5, -8> color rgb 0.3 shadowless }
background { color rgb <0.2, 0.25, 0.35> }

#declare Pair = union {
  sphere { <-0.35, 0, 0>, 0.7 pigment { color rgb <1, 0.5, 0.3> } }
  sphere { <0.35, 0, 0>, 0.7 pigment { color rgb <0.3, 0.6, 1> } }
}
// Left back: a union cut open from above shows the spheres' inner surfaces.
object { Pair clipped_by { plane { y, 0.2 } } translate <-2.6, 0.7, 1.5> }
// Middle back: the same as a merge shows no inner surfaces.
merge {
  sphere { <-0.35, 0, 0>, 0.7 pigment { color rgb <1, 0.5, 0.3> } }
  sphere { <0.35, 0, 0>, 0.7 pigment { color rgb <0.3, 0.6, 1> } }
  clipped_by { plane { y, 0.2 } }
  translate <0, 0.7, 1.5>
}
// Right back: a lens.
intersection {
  sphere { <-0.5, 0, 0>, 1 }
  sphere { <0.5, 0, 0>, 1 }
  pigment { color rgb <0.9, 0.85, 0.3> }
  finish { phong 0.6 }
  rotate y * 60
  translate <2.6, 0.9, 1.5>
}
// Left front: a box minus (a sphere minus a smaller sphere): a ball sits in the hollow.
difference {
  box { <-0.8, 0, -0.8>, <0.8, 1.4, 0.8> pigment { color rgb 0.75 } }
  difference {
    sphere { <0, 1.4, 0>, 0.75 }
    sphere { <0, 1.4, 0>, 0.45 }
    pigment { color rgb <0.9, 0.3, 0.3> }
  }
  rotate y * 25
  translate <-1.6, 0, -1.2>
}
// Right front: a sphere intersected with an inverted box: the box's corner is bitten out.
intersection {
  sphere { <0, 0.9, 0>, 0.9 }
  box { <0, 0.9, -2>, <2, 2, 0> inverse rotate y * 90 }
  pigment { color rgb <0.4, 0.85, 0.45> }
  finish { specular 0.4 roughness 0.05 }
  rotate y * -30
  translate <1.6, 0, -1.2>
}
plane { y, 0 pigment { checker color rgb 0.85 color rgb 0.35 } }
