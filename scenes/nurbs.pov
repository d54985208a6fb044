// solidray's nurbs_patch extension (POV-Ray has no NURBS; this scene is solidray's only).
// A vase and a rolling sheet, both intersected exactly (no tessellation):
// - The vase is a surface of revolution: in u the rational quadratic circle (nine points, the
//   corners of a square weighted √2/2, double knots at the quarters) — an exact circle, not an
//   approximation; in v a cubic B-spline profile over clamped uniform knots.
// - The sheet is a free-form rational bicubic surface over 8 × 8 points whose heights are a sum
//   of bumps; the weights pull it towards a few control points.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0.0, 4.2, -9.5>
  look_at  <0.0, 1.1, 0.0>
  right x * image_width / image_height
  angle 38
}

light_source { <-6, 11, -7> color rgb <1.0, 0.95, 0.88> }
light_source { <7, 5, -9> color rgb <0.25, 0.3, 0.4> shadowless }
background { color rgb <0.55, 0.68, 0.9> }

plane { y, 0
  pigment { checker color rgb <0.82, 0.8, 0.75> color rgb <0.35, 0.36, 0.4> scale 1.5 }
  finish { ambient 0.1 diffuse 0.8 reflection 0.08 }
}

// The vase's profile (radius, height) from the foot to the lip.
#declare Profile = array[7] { <0.55, 0>, <1.15, 0.25>, <1.25, 1.1>, <0.55, 1.75>, <0.42, 2.3>, <0.75, 2.75>, <0.8, 2.9> }
#declare S = sqrt(2) / 2;
// The unit circle as nine weighted points: <x, z, weight>.
#declare Circle = array[9] { <1, 0, 1>, <1, 1, S>, <0, 1, 1>, <-1, 1, S>, <-1, 0, 1>,
                             <-1, -1, S>, <0, -1, 1>, <1, -1, S>, <1, 0, 1> }

nurbs_patch {
  degree <2, 3>
  size <9, 7>
  u_knots { 0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1 }
  // v_knots left out: clamped uniform, so the vase starts and ends at the first and last profile point.
  points {
    #for (J, 0, 6)
      #for (I, 0, 8)
        <Profile[J].x * Circle[I].x, Profile[J].y, Profile[J].x * Circle[I].y, Circle[I].z>,
      #end
    #end
  }
  pigment { color rgb <0.75, 0.18, 0.12> }
  finish { ambient 0.1 diffuse 0.7 phong 0.8 phong_size 80 reflection 0.12 }
  translate <-1.6, 0, 0.6>
}

// The sheet: heights from two bumps and a ripple, over [−2, 2]², lifted above the floor.
#declare N = 8;
nurbs_patch {
  degree 3
  size <N, N>
  u_knots { 0, 0, 0, 0, 0.2, 0.4, 0.6, 0.8, 1, 1, 1, 1 }
  v_knots { 0, 0, 0, 0, 0.25, 0.4, 0.6, 0.75, 1, 1, 1, 1 }
  points {
    #for (J, 0, N - 1)
      #for (I, 0, N - 1)
        #local X = 4 * I / (N - 1) - 2;
        #local Z = 4 * J / (N - 1) - 2;
        #local H = 1.4 * exp(-((X - 0.6) * (X - 0.6) + (Z + 0.3) * (Z + 0.3)))
                 - 0.8 * exp(-((X + 0.9) * (X + 0.9) + (Z - 0.8) * (Z - 0.8)) * 1.5) + 0.15 * sin(2.5 * X);
        <X, H, Z, 1 + 1.5 * mod(I + 2 * J, 3)>,
      #end
    #end
  }
  pigment { color rgb <0.2, 0.5, 0.8> }
  finish { ambient 0.12 diffuse 0.7 specular 0.5 roughness 0.01 }
  scale 0.9
  rotate <0, -25, 0>
  translate <1.9, 1.0, 1.2>
}
