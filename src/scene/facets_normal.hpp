#pragma once

#include "core/vec3.hpp"

namespace solidray {

// normal { facets [size S | coords C] }: POV-Ray's faceting normal (a normal only). Both
// forms draw on random numbers from POV-Ray's own tables; solidray's come from its hash, so
// the facets lie elsewhere than POV-Ray's, with the sizes and tilts measured from POV-Ray 3.7
// (its perturbed normals read back through slope pigments on spheres and planes).

// size S (the default, S = 0.1): the unit normal `n` snaps to the nearest point of a lattice
// of spacing S in the space of normals, each lattice point moved by up to ±S/2 along each
// axis, and is normalised. The facets depend on the normal alone (not on the point, the
// amount or the pattern's scale): flat surfaces stay flat. POV-Ray's tilts for S = 0.1:
// median 2.3°, 90 % below 3.8°, largest 6.2°, all proportional to S.
Vec3 facets_by_size(const Vec3& n, double size);

// coords C: the cells of a crackle pattern at ten times the pattern's frequency (cells of
// about 0.07 units, some 14 borders per unit along a line, as POV-Ray's), each cell's normal
// n leaning by C·(v − n(v·n)), v a pseudo-random vector of the cell (components triangular
// in −0.63 … 0.63): the tilt is atan(C·|v across n|). Returns v for the point `p` (pattern
// space). POV-Ray's tilts for C = 1: median 17°, 90 % below 30°, largest 41°; for C = 3
// 43°, 60°, 69°.
Vec3 facets_cell_tilt(const Vec3& p);

}  // namespace solidray
