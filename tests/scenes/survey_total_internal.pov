// reference: povray 160x120
// Total internal reflection in glass boxes with a mirroring finish: at a total internal
// reflection POV-Ray traces only the refraction's mirror ray, not the finish's reflection
// too (both, doubling at each bounce, made the advanced/glasschess example time out).
// One box reflects 0.3 of the mirror ray, one by Fresnel (reflection { 0, 1 fresnel }).
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 15 }
camera { location <0, 1.5, -5> look_at <0, 0, 0> angle 50 }
light_source { <5, 10, -5> rgb 1 }
plane { y, -1 pigment { checker rgb 1 rgb <0.2, 0.3, 0.8> } }
box { -0.7, 0.7 rotate <30, 40, 10> translate -1.1 * x
  pigment { rgbf <0.98, 1, 0.9, 1> } finish { ambient 0 diffuse 0 reflection 0.3 } interior { ior 1.5 } }
box { -0.7, 0.7 rotate <-20, 35, 25> translate 1.1 * x
  pigment { rgbf <0.9, 0.98, 1, 1> } finish { ambient 0 diffuse 0 specular 1 roughness 0.001 reflection { 0, 1 fresnel } }
  interior { ior 1.5 } }
