// reference: povray 160x120
// radiosity { media on }: gathering rays see media, so the glowing ball lights the floor and
// the wall behind it (POV-Ray 3.7: emitting media light other objects only then).
#version 3.7;
global_settings { assumed_gamma 1 radiosity { count 200 error_bound 0.3 nearest_count 10 recursion_limit 1 media on } }
#default { finish { ambient 0 diffuse 1 } }
camera { location <0, 2, -6> look_at <0, 1, 0> angle 50 }
light_source { <3, 6, -4> rgb 0.3 }
plane { y, 0 pigment { rgb 1 } }
box { <-3, 0, 1>, <3, 3, 1.2> pigment { rgb 1 } }
sphere { <0, 1, 0>, 0.8 pigment { rgbt 1 } finish { ambient 0 diffuse 0 } interior { media { emission <2, 0.5, 0.2> } } hollow no_shadow }
