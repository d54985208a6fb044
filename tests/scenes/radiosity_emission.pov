// reference: povray 160x120
// Radiosity with no light source: a sphere with `emission 1` (and no diffuse) is the only
// light, gathered by a floor and a box (its shadowed side dark, its top bright), with
// brightness 2, a blue sky that the gathering rays see, gray_threshold 0.3 (the sky's tint
// partly greyed), and `normal on`: the bumps of the box's normal tilt its gathering. The
// glowing sphere's `ambient 1` shows nothing (radiosity replaces the ambient term). The
// small sphere on the left glows as brightly but is `no_radiosity`: it lights nothing.
#version 3.7;
global_settings {
  assumed_gamma 1
  radiosity { count 200 error_bound 0.35 nearest_count 6 recursion_limit 1 brightness 2 gray_threshold 0.3 normal on
              pretrace_start 0.08 pretrace_end 0.02 }
}
camera { location <0, 2.5, -5> look_at <0, 0.5, 0> angle 60 }
background { rgb <0.05, 0.08, 0.2> }
plane { y, 0 pigment { rgb 0.7 } finish { ambient 0 diffuse 0.7 } }
sphere { <0, 1.2, 0.5>, 0.5 pigment { rgb <1, 0.8, 0.5> } finish { ambient 1 emission 1 diffuse 0 } }
box { <0.7, 0, -0.6>, <1.7, 0.8, 0.4> rotate y * 20 pigment { rgb <0.4, 0.8, 0.4> } finish { ambient 0 diffuse 0.8 }
      normal { bumps 0.6 scale 0.15 } }
sphere { <-1.6, 0.4, -0.3>, 0.4 pigment { rgb 1 } finish { ambient 0 emission 1.5 diffuse 0 } no_radiosity }
