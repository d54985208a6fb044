#pragma once

// The block patterns of the x–z plane that POV-Ray 3.7 added beside checker and hexagon:
// square (four entries) and triangular (six). Both are columns along y. The entry orders were
// measured from POV-Ray's renders of a plane seen from above with one pure colour per entry,
// and solidray's renders of the same scenes match them pixel for pixel
// (tests/scenes/block_patterns.pov).

#include "core/vec3.hpp"

namespace solidray {

// square: unit squares; with i = ⌊x⌋ mod 2 and k = ⌊z⌋ mod 2 the entry goes round the 2 × 2
// block: (i, k) = (0, 0) → 0, (0, 1) → 1, (1, 1) → 2, (1, 0) → 3.
int square_index(const Vec3& p);

// triangular: equilateral triangles of side 1, edges along x and at ±60°, vertices at the
// integers of the x axis. Strip s = ⌊z/h⌋ (h = √3/2) holds triangles alternately pointing
// up and down, whose centres lie at x = c/2 (c an integer, shifted by ½ in odd strips so
// the vertices of one strip's top are those of the next's bottom); the entry is a table of
// c mod 6 and s mod 2, which gives each of the six triangles around a vertex its own entry.
int triangular_index(const Vec3& p);

}  // namespace solidray
