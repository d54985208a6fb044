// reference: povray 320x240
// tiling 2 … 24 (POV-Ray's periodic tilings of the x–z plane): twelve of them on flat boxes
// seen from above through one colour map, each scaled, turned and moved.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 12, -4> look_at <0, 0, -0.4> right x * image_width / image_height angle 52 }
light_source { <-4, 12, -6> color rgb 1 }
#declare Map = color_map { [0 rgb <0.1, 0.1, 0.4>] [0.5 rgb <0.9, 0.5, 0.1>] [1 rgb 1] }
#declare Tilings = array[12] { 2, 3, 5, 7, 9, 12, 13, 16, 19, 21, 22, 24 }
#for (I, 0, 11)
  box { <-1.3, -0.1, -1.3>, <1.3, 0, 1.3>
    pigment { tiling Tilings[I] color_map { Map } scale 0.3 rotate y * 10 * I translate <0.1 * I, 0, 0> }
    finish { ambient 0.35 diffuse 0.65 }
    translate <(mod(I, 4) - 1.5) * 2.8, 0, (1 - div(I, 4)) * 2.8> }
#end
