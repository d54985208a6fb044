// The surroundings of the camera-projection scenes (fisheye_camera.pov, …): coloured balls
// all around an eye at <0, 1, 0>, a checkered floor, a striped wall, a red ball overhead.
light_source { <5, 10, -4> color rgb 1 }
light_source { <-6, 6, 6> color rgb 0.4 }
background { color rgb <0.3, 0.4, 0.6> }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.3 } }
plane { -z, -9 pigment { gradient x color_map { [0 rgb <0.9, 0.8, 0.3>] [0.5 rgb <0.9, 0.8, 0.3>] [0.5 rgb 0.2] [1 rgb 0.2] } scale 3 } }
#declare I = 0;
#while (I < 12)
  sphere { <4 * sin(radians(30 * I)), 1 + 0.8 * sin(radians(75 * I)), 4 * cos(radians(30 * I))>, 0.6
    pigment { color rgb <0.5 + 0.5 * sin(I), 0.5 + 0.5 * cos(1.7 * I), 0.5 + 0.5 * sin(2.3 * I + 1)> }
    finish { phong 0.6 } }
  #declare I = I + 1;
#end
sphere { <0, 6, 0>, 1.5 pigment { color rgb <1, 0.3, 0.3> } }
