// Benchmark: the golf ball (a sphere minus 300 dimples) on its tee, on a checkered floor.
// The ball is constructive solid geometry: a sphere minus 300 dimple spheres, spread
// evenly over it by a Fibonacci spiral. The tee is built the way the ray casting notes
// build a finite cylinder: an infinite cylinder (a quadric) cut by two planes, topped by a
// cone for the cup and sharpened by another.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <2.0, 3.2, -9.0>
  look_at  <0.0, 1.2, 0.0>
  right x * image_width / image_height
  angle 34
}

light_source { <-6, 10, -8> color rgb <1.0, 0.96, 0.9> }
light_source { <8, 4, -6> color rgb <0.25, 0.3, 0.4> shadowless }
background { color rgb <0.55, 0.7, 0.95> }

#declare Ball_Radius = 0.85;
#declare Tee_Height = 0.9;
#declare Dimples = 300;
#declare Golden_Angle = pi * (3 - sqrt(5));

#declare Golf_Ball = difference {
  sphere { 0, Ball_Radius }
  #for (I, 0, Dimples - 1)
    #local Y = 1 - 2 * (I + 0.5) / Dimples;
    #local R = sqrt(1 - Y * Y);
    #local Phi = I * Golden_Angle;
    sphere { <R * cos(Phi), Y, R * sin(Phi)> * (Ball_Radius * 1.06), Ball_Radius * 0.13 }
  #end
  pigment { color rgb <0.97, 0.97, 0.95> }
  finish { ambient 0.12 diffuse 0.75 phong 0.5 phong_size 60 specular 0.2 roughness 0.02 }
}

object { Golf_Ball rotate <20, 30, 0> translate <0, Tee_Height + Ball_Radius - 0.04, 0> }

#declare Tee_Texture = texture {
  pigment { color rgb <0.85, 0.2, 0.15> }
  finish { ambient 0.1 diffuse 0.7 phong 0.4 phong_size 30 }
};
union {
  // The stem: the infinite cylinder x² + z² = 0.09² between the planes y = 0.25 and y = 0.75.
  intersection {
    quadric { <1, 0, 1>, <0, 0, 0>, <0, 0, 0>, -0.09 * 0.09 }
    plane { y, 0.75 }
    plane { -y, -0.25 }
  }
  cone { <0, 0.75, 0>, 0.09, <0, Tee_Height, 0>, 0.24 }  // the cup
  cone { <0, 0.25, 0>, 0.09, <0, 0.0, 0>, 0.01 }          // the point, in the ground
  texture { Tee_Texture }
}

// A checkered floor.
plane {
  y, 0
  pigment { checker color rgb <0.15, 0.42, 0.18> color rgb <0.92, 0.92, 0.88> scale 0.75 }
  finish { ambient 0.1 diffuse 0.8 }
}
