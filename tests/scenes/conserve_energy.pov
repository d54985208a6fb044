// reference: povray 240x180
// conserve_energy: the reflected share dims what the surface diffuses and what it lets
// through. Left to right: a red ball with reflection 0.5; a glass ball with Fresnel
// reflection; a blue ball with a coloured, angle-dependent reflection; in front, the same
// red ball without conserve_energy for comparison, and a half-transparent ball.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }

camera {
  location <0, 2.5, -7>
  look_at <0, 0.9, 0>
  right x * image_width / image_height
  angle 55
}

light_source { <-5, 9, -7> color rgb 1 }
light_source { <6, 4, -4> color rgb 0.3 }
background { color rgb <0.3, 0.4, 0.6> }

plane {
  y, 0
  pigment { checker color rgb <0.9, 0.85, 0.8> color rgb <0.15, 0.2, 0.25> }
  finish { diffuse 0.8 }
}
sphere {
  <-2.3, 1, 0>, 1
  pigment { color rgb <0.9, 0.15, 0.1> }
  finish { ambient 0.2 diffuse 0.7 reflection 0.5 conserve_energy phong 0.5 }
}
sphere {
  <0, 1, 0.5>, 1
  pigment { color rgbf <0.95, 1, 0.95, 0.9> }
  finish { ambient 0 diffuse 0.1 specular 0.6 roughness 0.002 reflection { 0.1, 1.0 fresnel on } conserve_energy }
  interior { ior 1.5 }
}
sphere {
  <2.3, 1, 0>, 1
  pigment { color rgb <0.2, 0.3, 0.9> }
  finish { diffuse 0.8 reflection { rgb <0.1, 0.3, 0.1>, rgb <0.9, 0.6, 0.2> falloff 2 } conserve_energy }
}
sphere {
  <-0.9, 0.45, -2.2>, 0.45
  pigment { color rgb <0.9, 0.15, 0.1> }
  finish { ambient 0.2 diffuse 0.7 reflection 0.5 phong 0.5 }
}
// Half transparent, diffuse and reflective: the transmitted half is dimmed by the
// reflection, the diffuse part is not.
sphere {
  <1.2, 0.5, -2.2>, 0.5
  pigment { color rgbt <0.2, 0.9, 0.3, 0.5> }
  finish { ambient 0.2 diffuse 0.9 reflection { 0.2, 0.8 } conserve_energy }
}
