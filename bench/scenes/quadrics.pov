// Benchmark: 36 quadrics (hyperboloids, cones, paraboloids, cylinders) each clipped by a box,
// on a plane, two lights. The issue's "quadrics clipped by boxes" scene.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 10, -20> look_at <0, 0.5, 3> right x * image_width / image_height angle 50 }
light_source { <-20, 30, -20> color rgb <1, 0.95, 0.9> }
light_source { <20, 15, -15> color rgb <0.35, 0.4, 0.5> }
background { color rgb <0.3, 0.4, 0.6> }
#for (I, 0, 35)
  #local K = mod(I, 4);
  quadric {
    #switch (K)
      #case (0) <1, -1, 1>, <0, 0, 0>, <0, 0, 0>, -0.15 #break      // hyperboloid of one sheet
      #case (1) <1, -0.4, 1>, <0, 0, 0>, <0, 0, 0>, 0 #break        // cone
      #case (2) <1, 0, 1>, <0, 0, 0>, <0, -1, 0>, 0 #break          // paraboloid
      #else     <1, 0, 1>, <0, 0, 0>, <0, 0, 0>, -0.36 #break       // cylinder
    #end
    clipped_by { box { <-0.8, 0, -0.8>, <0.8, 1.8, 0.8> } }
    rotate <40 * mod(I * 0.37, 1) - 20, 180 * mod(I * 0.61, 1), 0>
    translate <-10 + 4 * mod(I, 6), 0.1, -2 + 3.5 * div(I, 6)>
    pigment { color rgb <mod(I * 0.41, 1), mod(I * 0.73, 1), mod(I * 0.29, 1)> }
    finish { phong 0.5 specular 0.2 }
  }
#end
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.3 scale 2 } }
