// Benchmark: glass and mirror spheres over a checkered plane and between two mirrors, two
// lights; reflection and refraction to POV-Ray's default max_trace_level (5).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -14> look_at <0, 1, 0> right x * image_width / image_height angle 55 }
light_source { <-20, 30, -20> color rgb <1, 0.95, 0.9> }
light_source { <20, 15, -15> color rgb <0.35, 0.4, 0.5> }
background { color rgb <0.3, 0.4, 0.6> }
#for (I, 0, 24)
  sphere {
    <-6 + 3 * mod(I, 5), 0.8, -3 + 3 * div(I, 5)>, 0.8
    #if (mod(I, 2) = 0)
      pigment { color rgbf <0.95, 0.97, 1, 0.9> }
      finish { specular 0.6 roughness 0.01 reflection 0.08 }
      interior { ior 1.5 }
    #else
      pigment { color rgb <mod(I * 0.41, 1), mod(I * 0.73, 1), mod(I * 0.29, 1)> }
      finish { specular 0.4 reflection 0.6 }
    #end
  }
#end
// Two facing mirrors behind and to the side.
box { <-10, 0, 11>, <10, 6, 11.2> pigment { color rgb 0.1 } finish { reflection 0.85 } }
box { <-10.2, 0, -10>, <-10, 6, 11> pigment { color rgb 0.1 } finish { reflection 0.85 } }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.3 scale 2 } }
