// Blobs: merged spheres, a cylinder component, a carving negative component, scaled and
// turned components, threshold, sturm, and a blob in CSG.
// reference: povray 320x240
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.5, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 4, -4> color rgb 0.35 }
background { color rgb <0.6, 0.7, 0.9> }
plane { y, -1 pigment { checker color rgb 0.85 color rgb 0.4 } }
blob {
  threshold 0.6
  sphere { <-0.45, 0, 0>, 1, 1 }
  sphere { <0.45, 0, 0>, 1, 1 }
  sphere { <0, 0.7, 0>, 0.8, strength 1.5 }
  pigment { color rgb <0.9, 0.35, 0.25> }
  finish { phong 0.6 }
  translate <-2.3, 0, 0.5>
}
blob {
  threshold 0.3
  cylinder { <-0.8, -0.6, 0>, <0.8, 0.9, 0.3>, 0.45, 1 }
  sphere { <0, 0, 0>, 0.9, 1 scale <1, 0.5, 1> rotate z * 30 }
  sphere { <0.3, 0.4, -0.5>, 0.6, -0.8 }
  sturm
  pigment { color rgb <0.3, 0.75, 0.4> }
  finish { phong 0.5 }
  translate <0, 0.2, 0>
}
difference {
  blob {
    threshold 0.4
    component 1, 1, <0, 0, 0>
    component 1, 1, <0, 0.8, 0>
  }
  box { <-1, 0.2, -1.2>, <1, 2, -0.1> }
  pigment { color rgb <0.4, 0.5, 0.95> }
  rotate y * -30
  translate <2.3, -0.2, 0.5>
}
