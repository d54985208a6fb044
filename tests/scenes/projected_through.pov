// reference: povray 240x180
// projected_through: each light reaches only the points whose shadow ray crosses its object
// on the way to it — a point light through a ring and a declared star-shaped window, an area
// light through a box (soft edges), a spotlight through a union of two discs. Blockers
// between a point and the window still shadow it; blockers between the window and the light
// and inside the window do not. The windows themselves are never drawn.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 9, -7>
  look_at <0, 0, 0.5>
  right x * image_width / image_height
  angle 55
}

plane { y, 0 pigment { rgb 1 } finish { ambient 0 diffuse 0.9 } }

#declare Window = prism { linear_sweep 0, 0.05, 11,
  <1, 0>, <0.31, 0.22>, <0.31, 0.95>, <-0.12, 0.36>, <-0.81, 0.59>, <-0.38, 0>,
  <-0.81, -0.59>, <-0.12, -0.36>, <0.31, -0.95>, <0.31, -0.22>, <1, 0>
  translate <-1.6, 4, 1> }
light_source { <-1.6, 8, 1> rgb <1, 0.8, 0.5> projected_through { Window } }
// Below the window (shadows), above it (does not).
sphere { <-1.6, 1.5, 1>, 0.3 pigment { rgb <0.2, 0.4, 1> } }
sphere { <-1.6, 6, 1.05>, 0.4 pigment { rgb 1 } no_image }

light_source { <1.8, 7, 1.5> rgb <0.5, 0.8, 1> area_light x * 1.5, z * 1.5, 5, 5 adaptive 1
  projected_through { box { <-0.6, 3, -0.4>, <0.6, 3.6, 0.4> rotate y * 30 translate <1.8, 0, 1.5> } } }
// A ball inside the window's box casts no shadow for that light.
sphere { <1.8, 3.3, 1.5>, 0.2 pigment { rgb 1 } no_image }

light_source { <0, 8, -2.5> rgb 0.8 spotlight point_at <0, 0, -2.5> radius 12 falloff 18
  projected_through { union { torus { 0.5, 0.08 translate <-0.7, 4, -2.5> }
                              cylinder { <0.7, 4, -2.5>, <0.7, 4.02, -2.5>, 0.45 } } } }

light_source { <0, 20, -10> rgb 0.15 shadowless }
