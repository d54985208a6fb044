// Polygons: a concave star of 2-D points (z = 0), a frame (two sub-polygons, the even-odd
// rule), two overlapping squares that cancel where they overlap, a tilted polygon of 3-D
// points left unclosed (closed by itself), and polygons standing in a union.
// reference: povray 320x240
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.6, 0> angle 52 }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 4, -4> color rgb 0.35 }
background { color rgb <0.6, 0.7, 0.9> }
plane { y, -1 pigment { checker color rgb 0.85 color rgb 0.4 } }
#declare Star = polygon { 11,
  #for (I, 0, 9)
    #local R = (mod(I, 2) = 0 ? 1 : 0.42);
    <R * sin(radians(36 * I)), R * cos(radians(36 * I))>,
  #end
  <0, 1>
}
object { Star pigment { color rgb <0.95, 0.8, 0.2> } finish { phong 0.5 } translate <-2.4, 0.4, 0> }
polygon { 10, <0, 0>, <1.4, 0>, <1.4, 1.6>, <0, 1.6>, <0, 0>,
  <0.4, 0.4>, <1, 0.4>, <1, 1.2>, <0.4, 1.2>, <0.4, 0.4>
  pigment { color rgb <0.9, 0.4, 0.25> } rotate y * -20 translate <-0.9, -0.6, -0.5>
}
polygon { 10, <0, 0>, <1, 0>, <1, 1>, <0, 1>, <0, 0>, <0.5, 0.5>, <1.5, 0.5>, <1.5, 1.5>, <0.5, 1.5>, <0.5, 0.5>
  pigment { color rgb <0.3, 0.7, 0.4> } rotate x * 20 translate <1, -0.2, 0.4>
}
polygon { 5, <0, 0, 0>, <1.2, 0, 0.6>, <1.2, 1, 1.4>, <0.4, 1.3, 1.24>, <-0.2, 0.6, 0.38>
  pigment { color rgb <0.4, 0.5, 0.95> } translate <1.6, -0.9, -1.8>
}
union {
  polygon { 4, <-1, 0>, <1, 0>, <0, 1.7>, <-1, 0> }
  polygon { 4, <-1, 0>, <1, 0>, <0, 1.7>, <-1, 0> rotate y * 90 }
  pigment { color rgb <0.8, 0.5, 0.9> } scale 0.6 translate <-0.6, -1, -2>
}
