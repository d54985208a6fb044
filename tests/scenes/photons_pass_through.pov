// reference: povray 160x120
// Photons keep the interiors of the pass_through objects they pass in their list, as POV-Ray
// 3.7's do: two upright glass slabs (photon targets) under a light straight above, inside a
// clear sphere of ior 1.3 (it holds the floor they light too) whose photons { pass_through }
// lets the photons reach them. The photons enter the slabs from ior 1.3, so their caustics
// are bent less than in air; and leaving the right one, with Fresnel reflection and
// conserve_energy, they lose nothing to the reflection (fresnel_ior_ratio: the slab is the
// innermost of two interiors), so its caustic is brighter than the slab alone would cast.
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 10 photons { count 200000 autostop 0 jitter 0 } }
camera { orthographic location <0, 20, 0> look_at 0 right x * 12 up z * 9 }
light_source { <0, 100, 0> color rgb 0.4 photons { refraction on reflection off } }
plane { y, 0 pigment { rgb 1 } finish { ambient 0 diffuse 1 } }

#declare Slab = box { <-1.5, -0.1, -1.5>, <1.5, 0.1, 1.5> rotate z * 80 translate y * 2.2 }
object { Slab translate -x * 3
  pigment { rgbf 1 } finish { ambient 0 diffuse 0 }
  interior { ior 1.5 } photons { target refraction on reflection off } }
object { Slab translate x * 3
  pigment { rgbf 1 } finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel } conserve_energy }
  interior { ior 1.5 } photons { target refraction on reflection off } }
sphere { <0, 2.2, 0>, 9 pigment { rgbf 1 } finish { ambient 0 diffuse 0 } interior { ior 1.3 } photons { pass_through } }
