// reference: povray 320x240
// texture_map and list patterns of textures: each entry keeps its own finish and normal, and
// POV-Ray lights the two entries around the pattern value one by one and blends the results.
//  - left ball: gradient y from a matte red to a shiny, mirroring blue (phong, reflection);
//  - middle ball: a declared onion texture_map of three textures (one with a ripples
//    normal), moved off-centre and with its object, sine_wave and frequency on the pattern;
//  - right ball: radial texture_map whose entries are declared textures, one itself mapped;
//  - floor: checker of two textures, one a mirror, one matte with a brick pigment.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 2.2, -6>
  look_at <0, 0.9, 0>
  right x * image_width / image_height
  angle 60
}

light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 5, -4> color rgb 0.5 }
background { color rgb <0.3, 0.4, 0.6> }

#declare T_Matte = texture { pigment { color rgb <0.9, 0.8, 0.2> } finish { diffuse 0.9 ambient 0.05 } }
#declare T_Shiny = texture { pigment { color rgb <0.1, 0.6, 0.3> } finish { specular 0.8 roughness 0.01 reflection 0.3 } }
#declare T_Stripes = texture {
  gradient x
  texture_map { [0.5 T_Matte] [0.5 T_Shiny] }
  scale 0.3
}
#declare T_Onion = texture {
  onion
  sine_wave
  frequency 2
  texture_map {
    [0.0 pigment { color rgb <1, 0.5, 0.1> } finish { ambient 0.2 diffuse 0.5 }]
    [0.5 pigment { color rgb <0.2, 0.2, 0.9> } normal { ripples 0.6 scale 0.2 } finish { phong 0.9 phong_size 60 }]
    [1.0 T_Matte]
  }
}

sphere {
  <-2.2, 1, 0>, 1
  texture {
    gradient y
    texture_map {
      [0.0 pigment { color rgb <0.8, 0.1, 0.1> } finish { diffuse 0.8 }]
      [1.0 pigment { color rgb <0.1, 0.2, 0.9> } finish { phong 1 phong_size 80 reflection 0.4 }]
    }
    scale 2
    translate -y
  }
}

sphere { 0, 1 texture { T_Onion translate <0.5, 0.4, -0.7> } scale 1.1 translate <0, 1.1, 0.5> }

sphere {
  <2.2, 1, 0>, 1
  texture {
    radial
    frequency 4
    texture_map { [0.25 T_Stripes] [0.5 T_Shiny] [0.75 T_Matte] }
    rotate x * 90
    translate <2.2, 1, 0>
  }
}

plane {
  y, 0
  texture {
    checker
    texture { pigment { color rgb 0.8 } finish { reflection 0.6 diffuse 0.2 } }
    texture { pigment { brick color rgb 0.3 color rgb <0.7, 0.3, 0.2> scale 0.05 } }
  }
}
