// reference: povray 240x180
// A cylinder light: parallel rays along point_at − position, full inside `radius`, fading to
// nothing at `falloff` (both in units, from the axis), sharpened by `tightness`. A point
// light with a looks_like bulb: the bulb is drawn at the light (moved with it) and casts no
// shadow, not even from another light.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 6, -9>
  look_at <0, 0.5, 0>
  right x * clock_delta / image_height
  angle 50
}

light_source {
  <-2, 8, 0> color rgb <0, 0.9, 0.7>
  cylinder
  point_at <-1.5, 0, 0.5>
  radius 1.2
  falloff 2.2
  tightness 2
}
light_source {
  <0, 0, 0> color rgb <0.5, 0.6, 1>
  looks_like { sphere { 0, 0.3 pigment { color rgb <1, 1, 0.6> } finish { ambient 1 diffuse 0 } } }
  translate <2.5, 1.2, -0.5>
}
light_source { <6, 9, -8> color rgb 0.35 }

plane { y, 0 pigment { checker color rgb 0.8 color rgb 0.5 } finish { diffuse 0.8 } }
sphere { <-1.8, 0.7, 0.3>, 0.7 pigment { color rgb <0.9, 0.3, 0.2> } finish { phong 0.6 } }
box { <1.2, 0, 0.6>, <2.2, 1.6, 1.4> pigment { color rgb <0.3, 0.8, 0.4> } }
