// pigment_pattern: a checker's grey choosing between two pigments of a pigment_map, its own
// transformations moving the checker alone, the outer ones moving everything; a colour map
// over a gradient's grey; a texture_map chosen by it.
// reference: povray 160x120
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -5> look_at 0 right 4 * x up 3 * y }
light_source { <-5, 5, -10> color rgb 1 }
plane { z, 0
  pigment {
    pigment_pattern { checker color rgb 1, color rgb 0 scale 1.2 }
    pigment_map {
      [0, checker rgb <1, 0, 0>, rgb <0, 1, 0> scale 0.25]
      [1, gradient x color_map { [0 rgb <0, 0, 1>] [1 rgb <1, 1, 0>] } scale 0.5]
    }
    rotate z * 20
  }
  finish { ambient 0.3 diffuse 0.7 }
}
box { <-1.9, -1.4, -0.5>, <-0.6, -0.4, -0.1>
  pigment { pigment_pattern { gradient x color_map { [0 rgb <0.2, 0.6, 0.1>] [1 rgb <1, 0.4, 0.9>] } scale 0.6 }
            color_map { [0 rgb <0.1, 0.1, 0.5>] [0.5 rgb 1] [1 rgb <0.6, 0, 0>] } }
  finish { ambient 0.6 diffuse 0.4 }
}
box { <0.6, -1.4, -0.5>, <1.9, -0.4, -0.1>
  texture { pigment_pattern { onion color_map { [0 rgb 0] [1 rgb 1] } scale 0.5 }
            texture_map { [0.3 pigment { rgb <1, 0.6, 0> } finish { ambient 0.6 }]
                          [0.7 pigment { rgb <0, 0.4, 1> } finish { ambient 0.2 phong 0.8 }] }
            translate <1.2, -0.9, 0> }
}
