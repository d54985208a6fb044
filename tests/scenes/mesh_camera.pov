// reference: povray 160x120
// mesh_camera distribution 0: a perspective camera made of one face per pixel, face (i, j)
// facing along the ray a camera at <0, 1.2, -4> would cast through pixel (i, j), its
// centroid just in front of the eye. A second copy of the mesh, shifted a little, makes
// every pixel the mean of two rays; the faces stop 12 rows short of the image, so POV-Ray's
// row quirk (the top two image rows show the first row of faces) leaves 11 black rows at
// the bottom. `location` moves each ray's start back along its face's normal.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare W = image_width;
#declare H = image_height;
#declare Eye = <0, 1.2, -4>;
#declare Cam = mesh {
  #for (j, 0, H - 13)
    #for (i, 0, W - 1)
      #local D = vnormalize(<(i + 0.5) / W - 0.5, (0.5 - (j + 0.5) / H) * H / W, 0.8>);
      #local R = vnormalize(vcross(y, D));
      #local U = vcross(D, R);
      #local P = Eye + 0.05 * D;
      // −(b − a) × (c − a) = R × U = D: POV-Ray's outside, the ray's direction.
      triangle { P, P + 0.001 * U, P + 0.001 * R }
    #end
  #end
}
camera {
  mesh_camera { 2 0 mesh { Cam } mesh { Cam translate <0.004, 0.003, 0> } }
  location <0, 0, -0.02>
}
light_source { <-6, 9, -7> rgb 1 }
light_source { <5, 4, -3> rgb 0.3 shadowless }
plane { y, 0 pigment { checker rgb <0.9, 0.85, 0.7> rgb <0.3, 0.35, 0.5> } }
plane { z, 7 pigment { gradient y color_map { [0 rgb <0.7, 0.75, 0.8>] [1 rgb <0.3, 0.4, 0.7>] } scale 4 } }
sphere { <-0.9, 0.8, 0.5>, 0.8 pigment { rgb <0.9, 0.25, 0.2> } finish { phong 0.8 phong_size 40 } }
box { <0.4, 0, -0.2>, <1.6, 1.1, 0.9> rotate 20 * y pigment { gradient y color_map { [0 rgb <0.2, 0.6, 0.3>] [1 rgb <0.9, 0.9, 0.3>] } } }
cylinder { <2.2, 0, 2>, <2.2, 2.2, 2>, 0.35 pigment { rgb <0.3, 0.4, 0.9> } finish { specular 0.6 } }
