#pragma once

// `slope_map { [v0 <h0, s0>] [v1 <h1, s1>] … }` in a normal: the pattern's value v becomes a
// height before the normal is tilted by its slope.

#include <vector>

namespace solidray {

// One entry: at the value v the height is h and its slope s (per unit of the interval's
// parameter, see slope_map_height).
struct SlopeMapEntry {
  double value = 0;
  double height = 0;
  double slope = 0;
  bool operator==(const SlopeMapEntry&) const = default;
};

// Sorted by value (equal values allowed: a sharp switch).
using SlopeMap = std::vector<SlopeMapEntry>;

// The height at the value v, as measured from POV-Ray 3.7's perturbed normals (gradient x
// under maps of one and two intervals, read back through slope pigments to 10⁻⁴): between
// the entries a and b around v, with t = (v − a.value)/(b.value − a.value), the cubic
// Hermite curve
//   h(t) = a.h·(2t³ − 3t² + 1) + a.s·(t³ − 2t² + t) + b.h·(3t² − 2t³) + b.s·(t³ − t²),
// whose slopes a.s and b.s are per unit of t — not of v: `[0 <0, 1>] [0.5 <1, 1>]` is the
// straight line of slope 2 in v. Below the first value the first height, at or above the
// last the last (flat: no tilt there).
double slope_map_height(const SlopeMap& map, double v);

}  // namespace solidray
