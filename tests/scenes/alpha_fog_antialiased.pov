// reference: povray 160x120 +UA +A0.3 +R3 -J
// Alpha output with antialiasing and fog, in a #version 3.6 scene (whose background, a
// colour here, POV-Ray leaves all clear): edges against the clear background are refined
// (the alpha's difference counts towards the threshold) and averaged; a fog with transmit
// 0.4 makes the background partly opaque and fogs a glass ball's view of it.
#version 3.6;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 1.5, -7>
  look_at <0, 0.5, 0>
  right x * image_width / image_height
  angle 45
}

light_source { <-5, 10, -6> color rgb 1 }
background { color rgb <0.1, 0.6, 0.1> }
fog { distance 12 color rgbt <0.8, 0.8, 0.9, 0.4> }

sphere { <-1.6, 0.6, 0>, 1.0 pigment { color rgb 0 } finish { ambient 0 diffuse 0.2 phong 0.4 } }
sphere {
  <1.2, 0.7, 0.5>, 1.1
  pigment { color rgbf <0.7, 0.9, 1, 0.8> }
  finish { ambient 0 diffuse 0.1 phong 0.6 }
  interior { ior 1.33 }
}
