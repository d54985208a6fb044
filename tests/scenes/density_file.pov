// density_file: a DF3 grid (made by make_density_df3.py) as a pigment with each of the three
// interpolations, seen in slices, POV-Ray's spiral.df3 tricubic, and as emitting media in a
// hollow box (the galaxy.pov example's use).
// reference: povray 320x240
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at 0 right 8 * x up 6 * y }
#declare Flat = finish { ambient 1 diffuse 0 };
#declare Map = color_map { [0 rgb <0.05, 0.05, 0.3>] [0.3 rgb <0.2, 0.6, 1>] [0.7 rgb <1, 0.9, 0.3>] [1 rgb <0.6, 0, 0>] };
// A slice z = Z of the grid, x and y from -0.04 to 1.04 over the box.
#macro Slice(F, I, Z, X, Y)
box { <X, Y, 0>, <X + 2.6, Y + 2.9, 1> pigment { density_file df3 F interpolate I color_map { Map }
  translate <0.04, 0.04, -Z> scale <2.4, 2.7, 1> translate <X, Y, 0> } finish { Flat } }
#end
Slice("density_file.df3", 0, 0.5, -4, 0)
Slice("density_file.df3", 1, 0.5, -1.3, 0)
Slice("density_file.df3", 2, 0.5, 1.4, 0)
Slice("density_file.df3", 2, 0.07, -4, -3)
Slice("spiral.df3", 2, 0.5, -1.3, -3)
box { <0, 0, 0>, <1, 1, 1> hollow pigment { rgbt 1 }
  interior { media { emission <1, 0.6, 0.2> * 1.2 density { density_file df3 "density_file.df3" interpolate 1 } } }
  scale <2, 2.2, 1.2> rotate <10, 20, 0> translate <1.65, -2.75, 0> }
