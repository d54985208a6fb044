// reference: povray 160x120
// Shadow rays that end on a surface: a small Cornell-like room of triangles and boxes whose
// lights sit exactly in its surfaces' planes — a point light, a spotlight and a 3×3 area
// light (no jitter) in the ceiling's plane, a point light in the left wall's plane — and a
// ball resting on the floor, a cube standing on it and a filtering pane, which must shadow as
// in POV-Ray: what a shadow ray meets within 0.001 of the lit point or of the light is
// ignored (solidray's shadows without that rule came out speckled: 13.9 dB). No light sits
// on an object that shadows anything from it: there POV-Ray's own answers depend on the
// order it renders the pixels in (see docs/scene-language.md, light_source).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6.5> look_at <0, 2, 0> angle 50 }
#declare Wall = finish { ambient 0 diffuse 0.8 }
light_source { <1.2, 4, 0.5>, rgb <1, 0.85, 0.6> * 0.8 fade_distance 3 fade_power 2 }
light_source { <-1.2, 4, 1.5>, rgb <0.6, 0.8, 1> * 0.7 spotlight point_at <-1.2, 0, 1> radius 30 falloff 60 tightness 1 }
light_source { <0, 4, -0.5>, rgb 0.35 area_light 1.2*x, 1.2*z, 3, 3 }
light_source { <-2, 1.5, -1>, rgb <1, 0.4, 0.3> * 0.3 }
union {
  triangle { <-2, 0, -3>, <2, 0, -3>, <2, 0, 3> }  // floor
  triangle { <-2, 0, -3>, <2, 0, 3>, <-2, 0, 3> }
  triangle { <-2, 4, -3>, <2, 4, 3>, <2, 4, -3> }  // ceiling
  triangle { <-2, 4, -3>, <-2, 4, 3>, <2, 4, 3> }
  triangle { <-2, 0, 3>, <2, 0, 3>, <2, 4, 3> }  // back
  triangle { <-2, 0, 3>, <2, 4, 3>, <-2, 4, 3> }
  texture { pigment { rgb 0.9 } finish { Wall } }
}
box { <-2.1, 0, -3>, <-2, 4, 3> pigment { rgb <0.8, 0.2, 0.15> } finish { Wall } }  // left wall: x = -2
box { <2, 0, -3>, <2.1, 4, 3> pigment { rgb <0.2, 0.7, 0.2> } finish { Wall } }  // right wall
sphere { <0.9, 0.6, 0.8>, 0.6 pigment { rgb <0.9, 0.9, 0.3> } finish { ambient 0 diffuse 0.8 phong 0.4 } }
box { <-1.3, 0, -0.2>, <-0.5, 0.8, 0.6> rotate 20*y pigment { rgb 0.85 } finish { Wall } }
box { <0.2, 0, -1.6>, <1.4, 1.2, -1.55> pigment { rgbf <0.4, 0.6, 1, 0.8> } finish { ambient 0 diffuse 0.1 } }
