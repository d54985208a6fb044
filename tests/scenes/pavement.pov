// reference: povray 320x240
// pavement: single triangles, squares and hexagons, rhombs and dominoes (the polyforms drawn
// so far), on flat boxes through one colour map, scaled and turned.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 10, -3.5> look_at <0, 0, -0.3> right x * image_width / image_height angle 50 }
light_source { <-4, 12, -6> color rgb 1 }
#declare Map = color_map { [0 rgb <0.8, 0.75, 0.6>] [0.6 rgb <0.5, 0.3, 0.2>] [1 rgb 0.1] }
#declare Sides = array[6] { 3, 4, 6, 3, 4, 4 }
#declare Tiles = array[6] { 1, 1, 1, 2, 2, 1 }
#for (I, 0, 5)
  box { <-1.8, -0.1, -1.8>, <1.8, 0, 1.8>
    pigment { pavement number_of_sides Sides[I] number_of_tiles Tiles[I] pattern 1
      color_map { Map } scale 0.4 rotate y * 15 * I translate <0.2 * I, 0, 0> }
    finish { ambient 0.35 diffuse 0.65 }
    translate <(mod(I, 3) - 1) * 3.8, 0, (0.5 - div(I, 3)) * 3.8> }
#end
