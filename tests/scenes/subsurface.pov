// reference: povray 160x120
// Subsurface light transport's diffusion term: a translucent sphere and a thin translucent
// slab lit from one side (the slab's face in view lit through it, the sphere's dark side lit
// from within), coloured translucency, over an ordinary floor they shadow.
#version 3.7;
global_settings { assumed_gamma 1 mm_per_unit 10 subsurface { samples 50, 50 } }
camera { location <0, 1, -5> look_at <0, 0.3, 0> angle 40 }
light_source { <6, 4, 2> rgb 1 }
plane { y, -1 pigment { rgb 0.5 } }
sphere { <-0.9, 0, 0>, 0.8 pigment { rgb <0.9, 0.6, 0.3> } finish { ambient 0 diffuse 0.7 subsurface { translucency <1.5, 0.8, 0.3> } }
         interior { ior 1.4 } }
box { <0.3, -1, -0.6>, <0.5, 0.8, 0.6> pigment { rgb <0.9, 0.6, 0.3> }
      finish { ambient 0 diffuse 0.7 subsurface { translucency <1.5, 0.8, 0.3> } } interior { ior 1.4 } }
