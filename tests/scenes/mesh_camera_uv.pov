// reference: povray 160x120
// mesh_camera distribution 3, baking: the image is the uv map of a ball's mesh2 (longitude
// across, latitude up, ±80°), each pixel's ray starting just outside the ball's surface at
// that uv point and looking back at it (direction -z reverses the rays, location z = 0.01
// starts them along the outward normal), so the picture is the ball's lit texture unrolled.
// `smooth` sends the rays along the interpolated vertex normals. The same mesh is in the
// scene, textured, with a second ball casting a shadow on it. 23 × 11 faces, so that no
// pixel's ray meets the ball exactly on an edge between two faces: POV-Ray's mesh misses
// some of those hits (the ray then shows the far side of the ball), solidray's does not.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare NU = 23;
#declare NV = 11;
#macro BallPoint(I, J)
  #local Lon = 2 * pi * I / NU;
  #local Lat = radians(-80 + 160 * J / NV);
  <cos(Lat) * cos(Lon), sin(Lat), cos(Lat) * sin(Lon)>
#end
#declare Ball = mesh2 {
  vertex_vectors { (NU + 1) * (NV + 1), #for (J, 0, NV) #for (I, 0, NU) BallPoint(I, J), #end #end }
  normal_vectors { (NU + 1) * (NV + 1), #for (J, 0, NV) #for (I, 0, NU) BallPoint(I, J), #end #end }
  uv_vectors { (NU + 1) * (NV + 1), #for (J, 0, NV) #for (I, 0, NU) <I / NU, J / NV>, #end #end }
  // Corners (i, j), (i + 1, j), (i + 1, j + 1): POV-Ray's outside −(b − a) × (c − a) points
  // out of the ball.
  face_indices { 2 * NU * NV,
    #for (J, 0, NV - 1) #for (I, 0, NU - 1)
      #local A = J * (NU + 1) + I;
      <A, A + 1, A + NU + 2>, <A, A + NU + 2, A + NU + 1>,
    #end #end
  }
}
camera {
  mesh_camera { 1 3 mesh { Ball } smooth }
  location <0, 0, 0.01>
  direction <0, 0, -1>
}
light_source { <-4, 5, -6> rgb 1 }
light_source { <6, -2, 3> rgb 0.35 }
object { Ball
  pigment { gradient y color_map { [0 rgb <0.2, 0.3, 0.9>] [0.5 rgb <0.95, 0.95, 0.9>] [1 rgb <0.9, 0.3, 0.2>] } scale 2 translate -y }
  finish { phong 0.6 phong_size 20 }
}
sphere { <-1.6, 2.2, -2.4>, 0.5 pigment { rgb 0.5 } }
