// reference: povray 240x180
// Height fields from TIFF files (make_tiff_images.py's), read as POV-Ray 3.7 reads them
// through libtiff's 8-bit RGBA: grey (WhiteIsZero, LZW) 257 · v, palette 256 · index, 8-bit
// and 16-bit RGB 256 · red + green of the 8-bit colour. POV-Ray's trace() of such fields
// agrees with solidray's to 9 digits (summed over 99 points, for grey 8- and 16-bit, RGB
// and palette files).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -5.5> look_at <0, 0, -0.3> angle 45 }
light_source { <-3, 8, -6>, rgb 1 }
light_source { <5, 6, 2>, rgb 0.4 }
#declare F = finish { ambient 0.15 diffuse 0.8 }
height_field { tiff "tiff_grey.tif" smooth translate <-1.05, 0, 0.05> pigment { rgb <1, 0.8, 0.6> } finish { F } }
height_field { tiff "tiff_palette.tif" translate <0.05, 0, 0.05> pigment { rgb <0.6, 0.8, 1> } finish { F } }
height_field { tiff "tiff_lzw.tif" translate <-1.05, 0, -1.05> pigment { rgb <0.7, 1, 0.7> } finish { F } }
height_field { "tiff_packbits.tif" water_level 0.2 translate <0.05, 0, -1.05> pigment { rgb 0.9 } finish { F } }
plane { y, 0 pigment { rgb 0.3 } }
