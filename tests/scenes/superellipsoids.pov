// reference: povray 320x240
// superellipsoid { <e, n> }: a rounded box, a sphere, a pillow (square cross-sections, round
// profile), a double pyramid, a pinched star, a turned and scaled one, and one in CSG.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -11> look_at <0, 0.2, 0> angle 48 }
light_source { <-8, 12, -10> color rgb 1 }
light_source { <9, 6, -4> color rgb 0.35 }
background { color rgb <0.25, 0.3, 0.4> }
plane { y, -1.2 pigment { checker color rgb 0.8 color rgb 0.5 } }

#declare Shiny = finish { phong 0.5 phong_size 40 }
superellipsoid { <0.2, 0.2> pigment { color rgb <0.9, 0.4, 0.2> } finish { Shiny } translate <-3.4, 0, 1.5> }
superellipsoid { <1, 1> pigment { color rgb <0.3, 0.7, 0.9> } finish { Shiny } translate <-1.1, 0, 1.5> }
superellipsoid { <0.15, 1> pigment { color rgb <0.9, 0.85, 0.3> } finish { Shiny } rotate 90 * x translate <1.2, 0, 1.5> }
superellipsoid { <2, 2> pigment { color rgb <0.5, 0.9, 0.4> } finish { Shiny } translate <3.5, 0, 1.5> }
superellipsoid { <3, 2.5> pigment { color rgb <0.9, 0.3, 0.6> } finish { Shiny } scale 1.1 translate <-2.4, 0, -1.6> }
superellipsoid { <0.5, 0.3> pigment { color rgb <0.6, 0.5, 0.9> } finish { Shiny }
  scale <1.3, 0.6, 0.8> rotate <20, 35, 10> translate <0.3, 0, -1.6> }
difference {
  superellipsoid { <0.3, 0.3> }
  sphere { <0, 0.6, -0.6>, 0.8 }
  pigment { color rgb <0.95, 0.95, 0.9> } finish { Shiny }
  rotate -25 * y translate <2.8, 0, -1.6>
}
