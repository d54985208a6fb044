// reference: povray 200x150
// Layered textures whose layers have normals of their own. POV-Ray 3.7 lights each layer's
// diffuse light, highlights and reflection with that layer's own normal, and a layer
// without a normal with the untilted one; the refracted ray bends by the top layer's
// normal; a `normal {…}` added to a declared layered texture goes to its top layer
// (measured with gradient normals on one, two and three layers).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.5, -7> look_at <0, 0.4, 0> angle 50 }
light_source { <-5, 9, -6> color rgb 1 }
light_source { <6, 5, -4> color rgb 0.4 }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.6, 0.55, 0.5>] [1 rgb <0.2, 0.3, 0.7>] } } }
// A floor: an opaque checker with reflection 0.15 and no normal, under a filtering top
// layer with a ripples normal and reflection 0.2 of its own: two mirror rays.
plane { y, -1
  texture { pigment { checker color rgb <0.6, 0.45, 0.3> color rgb <0.35, 0.2, 0.15> scale 0.8 }
            finish { reflection 0.15 } }
  texture { pigment { rgbf <1, 0.95, 0.9, 0.6> } finish { reflection 0.2 }
            normal { ripples 0.6 frequency 3 translate <0.5, 0, 2> } }
}
// The normal on the top layer only (a filtering top over an opaque bottom): the bottom is
// lit untilted, the top's highlight is waved.
sphere { <-2.2, 0.1, 0>, 1
  texture { pigment { rgb <0.7, 0.3, 0.3> } }
  texture { pigment { gradient y color_map { [0 rgbf <1, 1, 1, 0.2>] [1 rgbf <0.9, 1, 0.9, 0.9>] } scale 2 translate -y }
            finish { phong 0.9 phong_size 40 } normal { waves 0.8 frequency 4 } }
}
// The normal on the bottom layer only, its highlight and mirror seen through a transmitting
// top layer that has a highlight of its own at the untilted normal.
sphere { <0, 0.1, 0.6>, 1
  texture { pigment { rgb <0.3, 0.5, 0.9> } finish { phong 0.8 phong_size 30 reflection 0.3 }
            normal { gradient <1, 1, 0> 0.6 scale 0.3 } }
  texture { pigment { rgbt <1, 0.9, 0.5, 0.6> } finish { specular 0.6 roughness 0.02 } }
}
// Different normals on both layers and a middle layer with none.
sphere { <2.2, 0.1, 0>, 1
  texture { pigment { rgb <0.2, 0.6, 0.3> } finish { phong 0.5 } normal { radial 1.2 frequency 12 } }
  texture { pigment { rgbt <0.9, 0.9, 0.3, 0.5> } finish { diffuse 0.8 } }
  texture { pigment { onion color_map { [0 rgbf <1, 1, 1, 0.9>] [1 rgbt <0.3, 0.2, 0.6, 0.4>] } scale 0.4 }
            finish { phong 0.7 phong_size 60 } normal { waves 0.7 frequency 3 } }
}
// A declared layered texture: the normal added where it is used goes to its top layer.
#declare Marbled = texture { pigment { marble color_map { [0 rgb <0.9, 0.85, 0.8>] [1 rgb <0.4, 0.3, 0.3>] } scale 0.6 } }
                   texture { pigment { rgbf <0.5, 0.7, 1, 0.7> } finish { phong 0.6 } }
box { <-0.7, -1, -2.4>, <0.7, -0.4, -1.4> texture { Marbled normal { gradient x 0.5 scale 0.25 } } }
// Glass: the refracted ray bends by the top layer's normal.
sphere { <-1.1, -0.45, -2>, 0.5
  texture { pigment { rgbt <1, 1, 1, 0.9> } normal { ripples 1 frequency 6 } }
  texture { pigment { rgbf <1, 1, 1, 1> } finish { phong 0.5 } }
  interior { ior 1.5 }
}
