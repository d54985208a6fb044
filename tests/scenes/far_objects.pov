// reference: povray 160x120
// POV-Ray 3.7 ignores the crossings of most primitives farther than 1e7 from the ray's start
// (docs/scene-language.md, "How far rays reach"), for camera and shadow rays alike:
//   - the red sphere (nearest point 1.18e7 away) and the yellow triangle (1.1e7) are not
//     drawn, the green sphere (7e6) is, and so is the blue box at 1.5e7 (boxes have no limit);
//   - the coin-shaped cylinder (radius 2e5, length 0.1, 2e6 away) is not drawn: a cylinder's
//     limit is 1e7 in its unit space, 1e7 lengths along its axis (1e6 here); the disc
//     beside it is drawn;
//   - the huge sphere 1.5e7 above the floor casts no shadow, the box above the floor's left
//     half (1.2e7 up) does.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location 0 direction z right 4/3 * x up y angle 60 look_at z }
background { rgb <0.1, 0.2, 0.4> }
light_source { <0, 3e7, 0>, rgb 1 }
#declare Glow = finish { ambient 1 diffuse 0 };
sphere { <-4e6, 2e6, 1.2e7>, 1e6 pigment { rgb <1, 0, 0> } finish { Glow } }
sphere { <-2.5e6, 1e6, 6.5e6>, 1e6 pigment { rgb <0, 1, 0> } finish { Glow } }
box { <3e6, 1.5e6, 1.5e7>, <5e6, 3.5e6, 1.6e7> pigment { rgb <0.3, 0.5, 1> } finish { Glow } }
triangle { <1e6, 4e5, 1.1e7>, <3e6, 4e5, 1.1e7>, <2e6, 2.4e6, 1.1e7> pigment { rgb <1, 1, 0> } finish { Glow } }
cylinder { 0, 0.1 * z, 2e5 translate <3e5, 8e5, 2e6> pigment { rgb <1, 0.5, 0> } finish { Glow } }
disc { <-3e5, 8e5, 2e6>, -z, 2e5 pigment { rgb <1, 0, 1> } finish { Glow } }
plane { y, -1 pigment { checker rgb 1, rgb 0.7 scale 2 } finish { ambient 0.1 diffuse 0.9 } }
sphere { <0, 2e7, 0>, 5e6 pigment { rgb 0 } }
box { <-1e7, 1.2e7, -1e7>, <0, 1.25e7, 1e7> pigment { rgb 0 } }
