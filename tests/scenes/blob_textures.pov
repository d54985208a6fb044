// Textures of single blob components: two spheres with red and blue pigments whose colours
// blend by their shares of the field; a negative component with a green pigment (it counts by
// the magnitude of its share); a component without a texture (it brings the blob's yellow); a
// gradient pigment written before a component's translate (it moves with the component) and
// one after (it stays in blob space); a cylinder with a phong finish of its own; a textured
// blob moved as a whole.
// reference: povray 320x240
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -8> look_at <0, 0.3, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 4, -4> color rgb 0.35 }
background { color rgb <0.6, 0.7, 0.9> }
plane { y, -1.2 pigment { checker color rgb 0.85 color rgb 0.4 } }
#declare Flat = finish { ambient 1 diffuse 0 };
// Top left: the red and blue spheres and a negative green one, flat colours.
blob {
  threshold 0.5
  sphere { <-0.5, 0, 0>, 1, 1 pigment { rgb <1, 0, 0> } finish { Flat } }
  sphere { <0.5, 0, 0>, 1, 1 pigment { rgb <0, 0, 1> } finish { Flat } }
  sphere { <0, 0.7, -0.6>, 1, -0.7 pigment { rgb <0, 1, 0> } finish { Flat } }
  translate <-2.2, 1.8, 0>
}
// Top right: a component without a texture shows the blob's own (yellow), lit.
blob {
  threshold 0.5
  sphere { <-0.5, 0, 0>, 1, 1 pigment { rgb <1, 0, 0> } }
  sphere { <0.5, 0, 0>, 1, 1 texture { pigment { rgb <0, 0, 1> } finish { phong 0.8 } } }
  sphere { <0, -0.6, 0>, 0.9, 1 }
  pigment { rgb <1, 0.9, 0.1> }
  rotate y * 20
  translate <2.2, 1.8, 0>
}
// Bottom left: gradient pigments before and after the component's own transformations.
#declare G = pigment { gradient x color_map { [0 rgb <0.1, 0.1, 0.1>] [1 rgb <1, 1, 0.2>] } scale 1.3 };
blob {
  threshold 0.5
  sphere { 0, 1, 1 pigment { G } scale <1.2, 1, 1> translate <-0.6, 0, 0> }
  sphere { 0, 1, 1 translate <0.6, 0, 0> pigment { G rotate z * 90 } }
  translate <-2.2, -0.3, 0>
}
// Bottom right: a cylinder component with a finish of its own over two spheres; the blob
// moved and turned as a whole after its components' textures.
blob {
  threshold 0.4
  cylinder { <-1, 0, 0>, <1, 0, 0>, 0.6, 1 pigment { rgb <0.2, 0.8, 0.3> } finish { phong 1 phong_size 40 } }
  sphere { <-1, 0, 0>, 0.9, 1 pigment { rgb <0.9, 0.2, 0.7> } }
  sphere { <1, 0, 0>, 0.9, 1 pigment { rgb <0.2, 0.4, 1> } }
  sphere { <0, 0.3, 0>, 0.5, -1 pigment { rgb <1, 1, 1> } }
  rotate z * 25
  translate <2.2, -0.3, 0>
}
