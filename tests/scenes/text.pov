// Text: timrom with kerning ("AVA"), cyrvetic with an offset between characters, crystal
// rotated, the built-in font 0 (povlogo), a thick text cut into a box (difference) and a
// box cut by text (intersection), one seen from behind.
// reference: povray 320x240
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -6.5> look_at <0, 0.6, 0> angle 58 }
light_source { <-5, 9, -8> color rgb 1 }
light_source { <6, 4, -5> color rgb 0.35 }
background { color rgb <0.6, 0.7, 0.9> }
plane { y, -1 pigment { checker color rgb 0.85 color rgb 0.4 } }
text { ttf "timrom.ttf" "AVA Text!" 0.3, 0
  pigment { color rgb <0.9, 0.4, 0.25> } finish { phong 0.5 } scale 0.85 translate <-3.3, 1.7, 0>
}
text { ttf "cyrvetic" "spaced", 0.5, <0.08, 0.05>
  pigment { color rgb <0.3, 0.7, 0.4> } finish { phong 0.4 } scale 0.6 translate <0.7, 1.7, 0>
}
text { ttf "crystal.ttf" "POV 3.7" 1, 0
  pigment { color rgb <0.4, 0.5, 0.95> } finish { phong 0.5 } scale 0.8 rotate <0, -25, 0> translate <-3.2, 0.3, 0>
}
text { internal 0 "P" 0.2, 0
  pigment { color rgb <0.95, 0.85, 0.3> } scale 0.9 rotate <0, 0, 10> translate <-0.1, 0.2, 0>
}
text { ttf "timrom.ttf" "back" 0.4, 0
  pigment { color rgb <0.7, 0.7, 0.2> } rotate <0, 180, 0> translate <3.3, 0.3, 0.5>
}
difference {
  box { <-0.1, -0.2, 0>, <1.7, 0.8, 0.5> }
  text { ttf "timrom.ttf" "Cut" 1, 0 translate <0.05, 0, -0.2> }
  pigment { color rgb <0.8, 0.5, 0.9> } translate <0.4, -0.8, -1.5>
}
intersection {
  text { ttf "timrom.ttf" "Box" 0.6, 0 scale 1.3 }
  box { <0, 0.2, -1>, <3, 0.6, 1> }
  pigment { color rgb <0.4, 0.8, 0.8> } finish { phong 0.3 } translate <-2.4, -0.9, -1.5>
}
