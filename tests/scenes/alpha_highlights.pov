// reference: povray 96x96 +UA +A0.05 +R3 -J
// Alpha output: highlights on glass make it opaque by their greyscale, a rule of the pixel
// after antialiasing's mean (a highlight whose samples average past 1 is opaque). A ball of
// transmit 0.5 (alpha 0.75) and a sharp phong highlight of a light of 3.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -5> look_at 0 angle 30 }
light_source { <-5, 5, -10> rgb 3 }
sphere { 0, 1 pigment { rgb 1 transmit 0.5 } finish { ambient 0 diffuse 0 phong 1 phong_size 300 } }
sphere { <0.4, -0.5, -1>, 0.2 pigment { rgb <0.2, 0.5, 1> filter 0.8 } finish { ambient 0 diffuse 0.3 specular 0.9 roughness 0.01 } }
