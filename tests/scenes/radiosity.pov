// reference: povray 160x120
// Radiosity in a closed white room lit by one point light: the walls, ceiling and the
// shadowed corners are lit only by light bounced off the other walls (two bounces), the
// red sphere tints the floor and the wall beside it, and the ambient 0.3 of the walls plays
// no part (POV-Ray 3.7: radiosity replaces the ambient term). A mirror sphere shows the
// gathered light seen after a reflection.
#version 3.7;
global_settings {
  assumed_gamma 1
  radiosity { count 150 error_bound 0.4 nearest_count 5 recursion_limit 2 pretrace_start 0.08 pretrace_end 0.02 }
}
camera { location <0, 1.5, -3.5> look_at <0, 1.2, 0> angle 70 }
box { <-2, 0, -4>, <2, 3, 2> pigment { rgb 0.8 } finish { ambient 0.3 diffuse 0.8 } }
sphere { <0.8, 0.5, 0.3>, 0.5 pigment { rgb <1, 0.15, 0.1> } finish { ambient 0 diffuse 0.8 } }
sphere { <-0.9, 0.6, 0.8>, 0.6 pigment { rgb 0.2 } finish { ambient 0 diffuse 0.2 reflection 0.7 } }
light_source { <0, 2.8, -1.5>, rgb 1 }
