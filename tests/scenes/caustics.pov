// reference: povray 240x180
// Faked caustics (interior { caustics C }): the shadows of glass objects brightened where
// the light meets their surfaces head on — a ball with caustics 1 (four times the light at
// the spot's centre: two crossings), a tighter spot (caustics 2), a ball whose gradient
// normal moves the spot (the normal faces the shadow ray's start before it is tilted; no
// refraction, whose tilted rays would differ from POV-Ray's in the camera's view), a
// tinted ball that filters and transmits, and a box (flat faces: the whole shadow is
// brightened where the light falls straight through).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -7> look_at <0, 0.6, 0> right x * image_width / image_height angle 50 }
light_source { <2, 30, -4> color rgb 0.45 }
light_source { <-20, 12, -20> color rgb 0.25 shadowless }
plane { y, 0 pigment { color rgb 0.8 } finish { ambient 0.05 diffuse 0.9 } }
#declare Glass = material {
  texture { pigment { color rgbf <1, 1, 1, 0.95> } finish { ambient 0 diffuse 0 phong 0.6 } }
  interior { ior 1.5 caustics 1 }
}
sphere { <-2.2, 1.4, 0.6>, 0.8 material { Glass } }
sphere { <0, 1.4, 1.2>, 0.8 material { Glass } interior { ior 1.5 caustics 2 } }
sphere { <2.2, 1.4, 0.6>, 0.8 material { Glass } normal { gradient x 2 scale 0.8 } interior { ior 1 caustics 1 } }
sphere { <-1, 1.2, -1.6>, 0.6 pigment { color rgbft <1, 0.6, 0.3, 0.5, 0.3> } finish { ambient 0 diffuse 0.1 }
         interior { ior 1.3 caustics 0.5 } }
box { <0.8, 0.8, -2.4>, <2, 1.1, -1.2> material { Glass } rotate 10 * y }
