// reference: povray 160x120
// material_map: an image's pixels choose whole textures (each with its own finish and
// normal). material_map.png's palette indices 0 … 9 over four textures (4, equal to the
// count, picks the last; 5 … 9 their remainder modulo 4), material_map_rgb.png's red
// samples as the numbers of an image without a palette, a `once` map (the first texture
// outside the image; transformations after the block move its image and textures: POV-Ray
// rejects them inside it) and a map wrapped round a sphere (map_type 1). Written by
// make_material_map_png.py.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -10> look_at <0, 0, 0> right x * image_width / image_height angle 40 }
light_source { <-5, 8, -10> color rgb 1 }
#declare T0 = texture { pigment { rgb <1, 0.2, 0.1> } finish { ambient 0.2 diffuse 0.7 phong 0.8 } }
#declare T1 = texture { pigment { rgb <0.2, 0.9, 0.3> } finish { ambient 0.2 diffuse 0.5 } }
#declare T2 = texture { pigment { rgb <0.2, 0.3, 1> } finish { ambient 0.1 diffuse 0.8 } normal { gradient x 20 scale 20 translate -10 * x } }
#declare T3 = texture { pigment { checker rgb 1 rgb 0.3 scale 0.05 } finish { ambient 0.3 diffuse 0.6 } }
box { <0, 0, 0>, <1, 1, 0.1> texture { material_map { png "material_map.png" texture { T0 } texture { T1 } texture { T2 } texture { T3 } } }
  scale <3, 1.6, 1> translate <-3.4, 0.3, 0> }
box { <0, 0, 0>, <1, 1, 0.1> texture { material_map { png "material_map_rgb.png" texture { T0 } texture { T1 } texture { T2 } texture { T3 } } }
  scale <3, 1.6, 1> translate <0.4, 0.3, 0> }
box { <0, 0, 0>, <1, 1, 0.1> texture { material_map { png "material_map.png" once texture { T3 } texture { T1 } texture { T2 } }
  scale 0.6 translate <0.2, 0.2, 0> } scale <3, 1.6, 1> translate <-3.4, -2.1, 0> }
sphere { 0, 1 texture { material_map { png "material_map.png" map_type 1 texture { T0 } texture { T1 } texture { T2 } } rotate y * 30 }
  translate <1.9, -1.3, 0> }
