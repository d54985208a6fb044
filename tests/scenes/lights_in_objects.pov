// reference: povray 200x150
// Light sources inside objects move with every transformation applied to the object
// afterwards, and each copy of a declared object that reaches the scene adds its own lights
// (POV-Ray's lights attached to CSG): a declared lamp — a post with a spotlight under its
// head — placed twice, rotated and moved; a union of nothing but two spotlights, rotated and
// scaled as one (as interior/media/media2.pov's); a nested union whose inner union holds a
// scaled area light with a looks_like bulb; a difference holding a parallel light (the light
// takes no part in the solid); and a declared union with a light that is never used (no light).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 7, -11> look_at <0, 0.5, 0> angle 55 }
light_source { <0, 20, -5>, rgb 0.15 shadowless }
plane { y, 0 pigment { checker rgb 0.85 rgb 0.55 } finish { ambient 0.05 diffuse 0.8 } }
#declare Lamp = union {
  cylinder { 0, 2.1*y, 0.06 }
  sphere { <0, 2.6, 0>, 0.2 }
  light_source { <0, 2.3, 0>, rgb <1, 0.9, 0.6> * 1.5 spotlight point_at <1.2, 0, 0> radius 22 falloff 30 tightness 2 }
  pigment { rgb 0.3 }
}
object { Lamp translate <-3, 0, 1> }
object { Lamp rotate 150*y translate <3, 0, 2> }
union {
  light_source { <0, 3, 0>, rgb <0.3, 0.5, 1> spotlight point_at <1.5, 0, 0> radius 10 falloff 14 }
  light_source { <0, 3, 0>, rgb <1, 0.3, 0.3> spotlight point_at <-1.5, 0, 0> radius 10 falloff 14 }
  rotate 60*y scale <1, 1, 1.5> translate <2, 0, -3.5>
}
union {
  union {
    box { <-0.4, 0, -0.4>, <0.4, 0.6, 0.4> pigment { rgb <0.9, 0.8, 0.2> } }
    light_source { <0, 1.6, 0>, rgb 0.5 area_light 0.6*x, 0.6*z, 3, 3 looks_like { sphere { 0, 0.1 pigment { rgb 1 } finish { ambient 1 } } } }
    scale 1.5
  }
  rotate 30*y translate <0.5, 0, 3>
}
difference {
  sphere { <-1.2, 0.7, -0.3>, 0.7 }
  sphere { <-1.2, 1.2, -0.8>, 0.5 }
  light_source { <1, 3, -3>, rgb <0.2, 0.3, 0.2> parallel point_at <0, 0, 0> }
  pigment { rgb <0.3, 0.8, 0.5> }
  rotate -40*y
}
#declare Unused = union { sphere { 0, 1 } light_source { <0, 5, 0>, rgb 10 } }
