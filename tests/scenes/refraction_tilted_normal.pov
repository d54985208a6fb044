// reference: povray 200x150
// Refraction under normals tilted far from the surface's (POV-Ray 3.7's rules, measured):
// a ray refracts by the tilted normal turned to face it, so where the tilt faces away from
// the eye the refracted ray bends back out of the surface and runs on above it as a ray
// inside the slab; and a refracted ray that heads out of the surface leaves from it there,
// not from just inside. Four glass strips, tilted away from the eye and towards it, with
// iors above and below 1; the sky encodes a ray's direction as its colour.
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 5 }
camera { location <0, 1, -8> look_at <0, 0, 0> angle 50 }
sky_sphere { pigment { average pigment_map {
  [1 gradient x color_map { [0 rgb 0] [1 rgb <3, 0, 0>] } translate -x * 0.5 scale 2.0001]
  [1 gradient y color_map { [0 rgb 0] [1 rgb <0, 3, 0>] } translate -y * 0.5 scale 2.0001]
  [1 gradient z color_map { [0 rgb 0] [1 rgb <0, 0, 3>] } translate -z * 0.5 scale 2.0001] } } }
#macro Strip(X0, X1, Tilt, Ior)
  box { <X0, -0.2, -4>, <X1, 0, 8>
    pigment { rgbf <1, 1, 1, 1> }
    normal { gradient z Tilt scale 1000 translate -500 * z }
    finish { ambient 0 diffuse 0 }
    interior { ior Ior }
  }
#end
Strip(-4.2, -2.2, -1.5, 1.33)
Strip(-2.1, -0.1, -5, 0.7)
Strip(0, 2, 8, 1.33)
Strip(2.1, 4.1, -2.5, 1.33)
