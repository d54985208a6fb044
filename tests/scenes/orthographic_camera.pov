// reference: povray 240x180
// orthographic camera: parallel rays, the view 8 by 6 units (the lengths of right and up)
// wherever the objects are. Equal spheres at different depths look the same size, and the
// sides of the boxes that face away from the view direction stay hidden.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  orthographic
  location <3, 4, -6>
  look_at <0, 0.5, 0>
  right 8 * x
  up 6 * y
}

light_source { <-5, 10, -8> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.4 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.3 } finish { diffuse 0.8 ambient 0.1 } }
sphere { <-2, 1, 0>, 1 pigment { color rgb <0.9, 0.2, 0.2> } finish { specular 0.6 roughness 0.02 } }
sphere { <2, 1, 4>, 1 pigment { color rgb <0.2, 0.8, 0.3> } finish { specular 0.6 roughness 0.02 } }
sphere { <0.5, 1, -3>, 1 pigment { color rgb <0.2, 0.3, 0.9> } finish { specular 0.6 roughness 0.02 } }
box { <-0.5, 0, -0.5>, <0.5, 2, 0.5> rotate 30 * y translate <1, 0, 1> pigment { color rgb <0.9, 0.8, 0.2> } }
