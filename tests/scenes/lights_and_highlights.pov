// reference: povray 320x240
// Spheres on a plane, two coloured lights (one shadowless), phong and specular finishes:
// the core renderer's acceptance scene, compared with POV-Ray 3.7's render.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 2.5, -7>
  look_at <0, 0.8, 0>
  right x * image_width / image_height
  angle 50
}

light_source { <-8, 12, -10> color rgb <1.0, 0.85, 0.7> }
light_source { <10, 6, -4> color rgb <0.3, 0.35, 0.6> shadowless }
background { color rgb <0.1, 0.12, 0.2> }

sphere {
  <-1.6, 1, 0>, 1
  pigment { color rgb <0.9, 0.2, 0.15> }
  finish { ambient 0.1 diffuse 0.7 phong 0.9 phong_size 40 }
}
sphere {
  <0.9, 0.7, -0.6>, 0.7
  pigment { color rgb <0.2, 0.6, 0.9> }
  finish { ambient 0.15 diffuse 0.6 specular 0.6 roughness 0.02 }
}
sphere {
  <2.2, 1.4, 1.5>, 1.4
  pigment { color rgb <0.85, 0.8, 0.3> }
  finish { diffuse 0.8 brilliance 1.5 phong 0.3 phong_size 10 specular 0.3 roughness 0.1 }
}
sphere {
  <-0.2, 0.35, -2>, 0.35
  pigment { color rgb 1 }
  finish { ambient 0.2 diffuse 0.6 phong 1 phong_size 200 }
  scale <1, 1, 1> translate <0, 0, 0>
}
plane {
  y, 0
  pigment { color rgb <0.6, 0.6, 0.55> }
  finish { ambient 0.1 diffuse 0.7 }
}
