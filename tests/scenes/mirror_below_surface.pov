// reference: povray 200x150
// Mirror rays that a tilted normal would send below the surface (POV-Ray 3.7's rule,
// measured): where the mirror of the eye ray about the tilted normal dips under the surface
// while the tilted normal still faces the eye, it is mirrored once more, about the surface;
// where the tilted normal faces away from the eye, the untilted mirror direction is taken.
// Three strips of water-like mirror, tilted away from the eye by growing amounts (the middle
// one has both cases: far rows dip, near rows face away), and one tilted towards it; the sky
// encodes a ray's direction as its colour. solidray traced such rays into the surface, where
// they bounced to max_trace_level and came back black.
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 5 }
camera { location <0, 1, -8> look_at <0, 0, 0> angle 50 }
sky_sphere { pigment { average pigment_map {
  [1 gradient x color_map { [0 rgb 0] [1 rgb <3, 0, 0>] } translate -x * 0.5 scale 2.0001]
  [1 gradient y color_map { [0 rgb 0] [1 rgb <0, 3, 0>] } translate -y * 0.5 scale 2.0001]
  [1 gradient z color_map { [0 rgb 0] [1 rgb <0, 0, 3>] } translate -z * 0.5 scale 2.0001] } } }
light_source { <0, 20, -20> rgb 1 }
#macro Strip(X0, X1, Tilt)
  box { <X0, -1, -4>, <X1, 0, 6>
    pigment { rgbf <1, 1, 1, 1> }
    normal { gradient z Tilt scale 1000 translate -500 * z }
    finish { ambient 0 diffuse 0 reflection 1 conserve_energy }
    interior { ior 1.33 }
  }
#end
Strip(-4.2, -2.2, -1.5)
Strip(-2.1, -0.1, -2)
Strip(0, 2, -3)
Strip(2.1, 4.1, 1)
