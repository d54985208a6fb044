// reference: povray 240x180
// The reference for tests/scenes/nurbs_quadrics.pov: the same scene with POV-Ray's own
// sphere, open cylinder and torus in place of its NURBS surfaces.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.2, -6.5> look_at <0, 0.7, 0> right x * image_width / image_height angle 50 }
light_source { <-5, 9, -6> color rgb 1 }
light_source { <6, 4, -7> color rgb 0.3 shadowless }
background { color rgb <0.5, 0.65, 0.9> }
plane { y, 0 pigment { checker color rgb 0.85 color rgb 0.3 } }
#declare Paint = finish { ambient 0.1 diffuse 0.7 phong 0.6 phong_size 50 }
sphere { <-2.2, 1, 0>, 1 pigment { color rgb <0.9, 0.3, 0.2> } finish { Paint } }
cylinder { <0, 0, 0.3>, <0, 1.5, 0.3>, 0.8 open pigment { color rgb <0.3, 0.8, 0.3> } finish { Paint } }
torus { 0.9, 0.35 pigment { color rgb <0.3, 0.4, 0.9> } finish { Paint } translate <2.2, 0.35, 0> }
