// reference: povray 240x180
// Iridescence (finish { irid { A thickness T } }): thin-film colours that change with the
// angles of the light and the eye to the surface — balls of three thicknesses under a warm
// key light and a cool second light (each light's contribution is tinted by its own angle),
// one with phong highlights (tinted as well), one with a leopard normal (the perturbed normal
// sets the angles), an amount above 1 (darkens where the factor is negative), a plane seen
// at grazing angles, and irid_wavelength set away from the default.
#version 3.7;
global_settings { assumed_gamma 1.0 irid_wavelength rgb <0.65, 0.5, 0.42> }
camera { location <0, 4, -8> look_at <0, 0.8, 0> right x * image_width / image_height angle 45 }
light_source { <-6, 10, -8> color rgb <0.6, 0.55, 0.5> }
light_source { <8, 5, -3> color rgb <0.2, 0.25, 0.35> }
plane { y, 0 pigment { color rgb 0.6 } finish { ambient 0.05 diffuse 0.7 irid { 0.3 thickness 0.4 } } }
sphere { <-2.4, 1, 0>, 1 pigment { color rgb 0.9 }
         finish { ambient 0.05 diffuse 0.8 irid { 0.25 thickness 0.2 } } }
sphere { <0, 1, 0.5>, 1 pigment { color rgb <0.3, 0.5, 0.9> }
         finish { ambient 0.05 diffuse 0.7 phong 0.8 phong_size 30 irid { 0.5 thickness 0.9 } } }
sphere { <2.4, 1, 0>, 1 pigment { color rgb 0.9 } normal { leopard 0.6 scale 0.25 }
         finish { ambient 0.05 diffuse 0.8 specular 0.5 irid { 0.4 thickness 0.6 } } }
sphere { <-1, 0.5, -2>, 0.5 pigment { color rgb <1, 0.8, 0.6> }
         finish { ambient 0 diffuse 1 irid { 1.4 thickness 0.35 } } }
