// reference: povray 240x120
// TIFF image maps (make_tiff_images.py writes the files; POV-Ray reads them with libtiff):
// 8-bit RGB with LZW and Predictor 2; 16-bit big-endian RGB with PackBits in two-row strips;
// 8-bit RGBA (the alpha lets the background through towards the right); WhiteIsZero grey
// with LZW; a PackBits palette image; the LZW one interpolated. Lit flat, so the tiles are
// the pigments themselves.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at 0 right x * 6.4 up y * 3.2 }
background { color rgb <0.2, 0.3, 0.5> }
#declare Flat = finish { ambient 1 diffuse 0 };
#declare Tile = box { <0, 0, 0>, <1, 1, 0.1> };
#macro Show(File, X, Y)
  object { Tile pigment { image_map { tiff File } } finish { Flat } scale <1.8, 1.2, 1> translate <X, Y, 0> }
#end
Show("tiff_lzw.tif", -3, 0.213)
Show("tiff_packbits.tif", -1, 0.213)
Show("tiff_alpha.tif", 1, 0.213)
Show("tiff_grey.tif", -3, -1.387)
Show("tiff_palette.tif", -1, -1.387)
object { Tile pigment { image_map { "tiff_lzw.tif" interpolate 2 } } finish { Flat } scale <1.8, 1.2, 1> translate <1, -1.387, 0> }
