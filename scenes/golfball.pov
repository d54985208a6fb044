// solidray's demo: a golf ball on a tee on a checkered floor.
// Until CSG lands the ball is a plain sphere and the tee a stack of spheres; the scene
// grows with the renderer (dimples by `difference`, a cylinder-and-cone tee).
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

#declare Ball_Radius = 1.0;
#declare Tee_Height = 0.9;

// The ball rests on the tee's cup.
sphere {
  <0, Tee_Height + Ball_Radius, 0>, Ball_Radius
  pigment { color rgb <0.97, 0.97, 0.95> }
  finish { ambient 0.12 diffuse 0.75 phong 0.6 phong_size 60 specular 0.2 roughness 0.02 }
}

// The tee: spheres shrinking towards the floor, a cup at the top.
#declare Tee_Texture = texture {
  pigment { color rgb <0.85, 0.2, 0.15> }
  finish { ambient 0.1 diffuse 0.7 phong 0.4 phong_size 30 }
};
sphere { <0, Tee_Height - 0.05, 0>, 0.28 texture { Tee_Texture } }
#declare I = 0;
#while (I < 12)
  sphere { <0, Tee_Height - 0.2 - I * 0.06, 0>, 0.16 - I * 0.008 texture { Tee_Texture } }
  #declare I = I + 1;
#end

// A checkered floor.
plane {
  y, 0
  pigment { checker color rgb <0.15, 0.42, 0.18> color rgb <0.92, 0.92, 0.88> scale 0.75 }
  finish { ambient 0.1 diffuse 0.8 }
}
