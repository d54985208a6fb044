// reference: povray 160x120
// Photon targets that overlap as seen from the light (render/photon_shooting.cpp): a photon
// aimed at a target goes on only where the first surface it meets is part of that target.
// Left: two glass targets one behind the other from the light; the lower one's photons all
// meet the upper one first and are dropped, so the shared directions carry one photon each
// (solidray shot them twice before: the caustic 1.7 times POV-Ray's). Right: a glass target
// under a clear ball that is no target: none of its photons meet it first, so it keeps its
// shadow without photons (none) and has no caustic, as in POV-Ray 3.7. Middle: a glass ball
// behind a mirror, both targets: the mirror's reflection alone.
#version 3.7;
global_settings { assumed_gamma 1 photons { spacing 0.015 } }
camera { location <0, 6, -8> look_at <0, 0.8, 0> angle 42 }
light_source { <0, 12, -1> rgb 0.9 }
#declare Glass = material { texture { pigment { rgbf 1 } finish { ambient 0 diffuse 0 } } interior { ior 1.5 } }
// Left: the stack (the lower ball on the line from the light through the upper one).
sphere { <-2, 4, 0>, 0.5 material { Glass } photons { target refraction on reflection off collect off } }
sphere { <-2.5, 2, 0.25>, 0.5 material { Glass } photons { target refraction on reflection off collect off } }
// Right: a clear ball that is no target over a target.
sphere { <2, 4, 0>, 0.5 material { Glass } photons { refraction on reflection off collect off } }
sphere { <2.5, 2, 0.25>, 0.5 material { Glass } photons { target refraction on reflection off collect off } }
// Middle: a mirror plate over a glass ball, both targets.
box { <-0.7, 3.5, -0.7>, <0.7, 3.55, 0.7> rotate z*20 pigment { rgb 1 } finish { ambient 0 diffuse 0 reflection 0.9 }
  photons { target reflection on collect off } }
sphere { <0, 1.2, 0.1>, 0.5 material { Glass } photons { target refraction on reflection off collect off } }
plane { y, 0 pigment { rgb 0.8 } finish { ambient 0.02 diffuse 0.8 } }
plane { z, 3 pigment { rgb 0.7 } finish { ambient 0.02 diffuse 0.8 } }
