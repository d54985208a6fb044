// reference: povray 200x150
// Layered textures whose layers have finishes of their own (stones.inc's T_Stone layers a
// filtering granite with `phong 1` over an opaque one; woods.inc-style floors put
// `reflection` on the top layer only). Each layer is lit with its own finish, weighted by
// what the layers above let through; a lower layer's reflection adds in full where the
// layers above let some light through (POV-Ray 3.7's rules, measured).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.5, -7> look_at <0, 0.4, 0> angle 48 }
light_source { <-5, 9, -6> color rgb 1 }
light_source { <6, 5, -4> color rgb 0.4 }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.5, 0.55, 0.6>] [1 rgb <0.2, 0.3, 0.7>] } } }
// A floor: an opaque checker below, a filtering onion with reflection 0.3 on top.
plane { y, -1
  texture { pigment { checker color rgb <0.6, 0.45, 0.3> color rgb <0.35, 0.2, 0.15> scale 0.8 } }
  texture { pigment { onion color_map { [0 rgbf <1, 0.9, 0.8, 0.3>] [1 rgbf <0.5, 0.4, 0.3, 0.9>] } scale 1.7 }
            finish { reflection 0.3 } }
}
// A stone: the highlight belongs to the filtering top layer.
sphere { <-1.8, 0.1, 0>, 1.1
  texture { pigment { leopard color_map { [0 rgb <0.7, 0.3, 0.3>] [1 rgb <0.2, 0.4, 0.3>] } scale 0.15 } }
  texture { pigment { gradient <1, 1, 0> color_map { [0 rgbf <1, 1, 1, 0.2>] [0.5 rgbf <1, 1, 1, 1>] [1 rgbf <1, 1, 1, 0.2>] } scale 0.7 }
            finish { phong 1 phong_size 90 } }
}
// The highlight and the mirror belong to the opaque bottom layer, seen through a red filter
// of varying strength; the top layer's ambient differs from the bottom's.
sphere { <1.3, 0.1, 0.4>, 1.1
  texture { pigment { rgb <0.3, 0.5, 0.9> } finish { phong 0.8 phong_size 30 reflection 0.35 } }
  texture { pigment { gradient y color_map { [0 rgbf <1, 0.3, 0.2, 0>] [1 rgbf <1, 0.3, 0.2, 1>] } scale 2.2 translate -1.1*y }
            finish { ambient 0.3 diffuse 0.5 } }
}
