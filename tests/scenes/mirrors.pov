// reference: povray 240x180
// Mirrors: plain, coloured, variable (falloff), Fresnel and metallic reflection, two facing
// mirrors limited by max_trace_level, over a checker floor that reflects a little.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }

camera {
  location <0, 3, -8>
  look_at <0, 1, 0>
  right x * image_width / image_height
  angle 55
}

light_source { <-6, 10, -8> color rgb 1 }
light_source { <8, 6, -3> color rgb <0.3, 0.3, 0.4> }
background { color rgb <0.15, 0.2, 0.35> }

plane {
  y, 0
  pigment { checker color rgb <0.9, 0.9, 0.85> color rgb <0.2, 0.25, 0.3> }
  finish { diffuse 0.7 reflection 0.15 }
}
// A perfect mirror ball.
sphere {
  <-2.2, 1, 0>, 1
  pigment { color rgb 0 }
  finish { ambient 0 diffuse 0 reflection 1 phong 0.8 phong_size 80 }
}
// A gold metallic ball: coloured reflection and metallic highlights.
sphere {
  <0, 1, 0.5>, 1
  pigment { color rgb <0.9, 0.7, 0.2> }
  finish { ambient 0.05 diffuse 0.3 metallic specular 0.7 roughness 0.02
           reflection { 0.2, 0.9 metallic 1 } }
}
// Variable reflection: weak face-on, strong at grazing angles.
sphere {
  <2.2, 1, 0>, 1
  pigment { color rgb <0.7, 0.1, 0.1> }
  finish { diffuse 0.6 phong 0.5 reflection { 0.05, 0.8 falloff 2 } }
}
// Fresnel reflection needs an ior.
sphere {
  <1.1, 0.45, -2>, 0.45
  pigment { color rgb <0.1, 0.3, 0.1> }
  finish { diffuse 0.6 reflection { 0, 1 fresnel on } }
  interior { ior 1.5 }
}
// Two facing mirrors behind the balls.
box { <-4, 0, 3>, <4, 3, 3.2> pigment { color rgb <0.6, 0.7, 0.8> } finish { diffuse 0.2 reflection 0.8 } }
box { <-4, 0, -12>, <4, 3, -11.8> pigment { color rgb <0.6, 0.7, 0.8> } finish { diffuse 0.2 reflection { 0.8 exponent 0.8 } } }
