#pragma once

// POV-Ray 3.7's tiling pattern: periodic tilings of the x–z plane by convex polygons (y does
// not matter). Every tiling is a lattice (two periods a, b) and the tiles of one period cell;
// each tile has a kind k of the tiling's N kinds. A point's value is
//
//   (k + 1 − min(1, d / w)) / N
//
// with d the distance from the point to the nearest edge of the tile that holds it and w the
// tiling's bevel width, the smallest inradius among its tiles: k/N over each tile's inner
// part (for the smallest tiles only its centre), rising linearly to (k + 1)/N on its edges.
// POV-Ray's documentation gives the k/N … (k + 1)/N ranges; the tile shapes, their
// positions, kinds and the bevel width were measured from POV-Ray's 16-bit renders of a grey
// colour map on a plane seen from above, which these formulas match to the 16-bit level
// away from the edges (tests in tiling_test.cpp; tests/scenes/tilings.pov).
//
// Tilings 25–27 (Penrose tilings, which have no period) are not drawn: tiling_supported()
// says which numbers are.

#include "core/vec3.hpp"

namespace solidray {

// Whether tiling number n (1 … 27) is drawn by tiling_value.
bool tiling_supported(int n);

// The value of tiling n at p, in [0, 1]; 0.5 for tilings that are not drawn.
double tiling_value(int n, const Vec3& p);

// POV-Ray 3.7's pavement pattern: the plane paved with polyforms of `tiles` cells, each a
// triangle, square or hexagon of side 1 (`sides` 3, 4, 6), bevelled as the tilings are (one
// kind: 0 inside, 1 on the edges). Drawn so far, with sharp corners: single cells of each
// kind, and two triangles (rhombs) or two squares (dominoes); pavement_value gives 0.5 for
// the others.
bool pavement_supported(int sides, int tiles);
double pavement_value(int sides, int tiles, const Vec3& p);

// For the tests: how many tiles of tiling n, each moved by any period within a wide range,
// hold the point (x, z) with more than `margin` to spare from their edges: 1 everywhere
// except within `margin` of an edge, where it is 0, if the tiles cover the plane once.
int tiling_tiles_holding(int n, double x, double z, double margin);

}  // namespace solidray
