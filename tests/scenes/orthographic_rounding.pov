// reference: povray 72x54
// An orthographic camera whose pixel centres fall exactly on the pixel boundaries of an
// image map (image_map_edges.png, 4×4, scaled to texels of 1/16 — the render's own pixel
// size — so that every render pixel centre lies on a texel corner): which texel each pixel
// shows depends only on how the camera's arithmetic rounds the ray's start. At 72×54 the
// step 2/W − 1 of the view rounds below a boundary where POV-Ray 3.7's (p − W/2)·(R/W) is
// exact; solidray now computes it POV-Ray's way (camera.cpp).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera {
  orthographic
  location <0.03125, 0.03125, -1>
  direction z
  right 4.5 * x
  up 3.375 * y
}
plane { z, 0
  pigment { image_map { png "image_map_edges.png" } scale 0.25 }
  finish { ambient 1 diffuse 0 }
}
