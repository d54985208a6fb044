// reference: povray 320x240
// Meshes: a smooth mesh2 surface made with loops (vertex and normal vectors), declared once
// and used twice (one buffer, two Embree instances); a closed mesh2 cube with inside_vector
// as a solid in a difference with a sphere; a mesh { } with flat and smooth triangles.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6.5> look_at <0, 0.4, 0> }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.35 }
plane { y, -0.01 pigment { checker color rgb 0.85 color rgb 0.55 scale 0.75 } }
#declare N = 24;
#declare Wave = mesh2 {
  vertex_vectors { (N + 1) * (N + 1),
    #for (J, 0, N) #for (I, 0, N)
      #declare X = I / N * 2 - 1; #declare Z = J / N * 2 - 1;
      <X, 0.25 * cos(3 * X) * cos(3 * Z) + 0.3, Z>,
    #end #end
  }
  normal_vectors { (N + 1) * (N + 1),
    #for (J, 0, N) #for (I, 0, N)
      #declare X = I / N * 2 - 1; #declare Z = J / N * 2 - 1;
      <0.75 * sin(3 * X) * cos(3 * Z), 1, 0.75 * cos(3 * X) * sin(3 * Z)>,
    #end #end
  }
  face_indices { N * N * 2,
    #for (J, 0, N - 1) #for (I, 0, N - 1)
      #declare A = J * (N + 1) + I;
      <A, A + 1, A + N + 2>, <A, A + N + 2, A + N + 1>,
    #end #end
  }
}
object { Wave translate <-1.8, 0, 0.6> pigment { color rgb <0.2, 0.5, 1> } finish { phong 0.7 } }
object { Wave scale 0.6 rotate y * 30 translate <0.2, 0.9, 1.8> pigment { color rgb <1, 0.6, 0.2> } }
#declare Cube = mesh2 {
  vertex_vectors { 8, <0,0,0>, <1,0,0>, <1,1,0>, <0,1,0>, <0,0,1>, <1,0,1>, <1,1,1>, <0,1,1> }
  face_indices { 12,
    <0,2,1>, <0,3,2>, <4,5,6>, <4,6,7>, <0,1,5>, <0,5,4>,
    <3,6,2>, <3,7,6>, <0,4,7>, <0,7,3>, <1,2,6>, <1,6,5>
  }
  inside_vector <0.3, 0.7, 0.2>
}
difference {
  object { Cube translate -0.5 scale 1.3 }
  sphere { <-0.3, 0.45, -0.5>, 0.6 }
  rotate y * 20 translate <1.6, 0.65, -0.2>
  pigment { color rgb <0.9, 0.3, 0.3> } finish { phong 0.4 }
}
mesh {
  triangle { <-0.6, 0, -0.6>, <0.6, 0, -0.6>, <0, 1, 0> }
  smooth_triangle { <0.6, 0, -0.6>, <1, 0.2, -1>, <0.6, 0, 0.6>, <1, 0.2, 1>, <0, 1, 0>, <0, 1, 0> }
  triangle { <0.6, 0, 0.6>, <-0.6, 0, 0.6>, <0, 1, 0> }
  triangle { <-0.6, 0, 0.6>, <-0.6, 0, -0.6>, <0, 1, 0> }
  rotate y * 35 translate <-0.3, 0, -1.6>
  pigment { color rgb <0.3, 0.9, 0.3> } finish { phong 0.4 }
}
