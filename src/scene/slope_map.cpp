#include "scene/slope_map.hpp"

#include <algorithm>

namespace solidray {

double slope_map_height(const SlopeMap& map, double v) {
  if (map.empty()) return v;
  if (!(v > map.front().value)) return map.front().height;  // also NaN
  if (v >= map.back().value) return map.back().height;
  // The first entry above v; the one before it is at or below v, and the two differ in
  // value (equal values leave no room between them).
  const auto upper =
      std::upper_bound(map.begin(), map.end(), v, [](double x, const SlopeMapEntry& e) { return x < e.value; });
  const SlopeMapEntry& b = *upper;
  const SlopeMapEntry& a = *(upper - 1);
  const double t = (v - a.value) / (b.value - a.value);
  const double t2 = t * t, t3 = t2 * t;
  return a.height * (2 * t3 - 3 * t2 + 1) + a.slope * (t3 - 2 * t2 + t) + b.height * (3 * t2 - 2 * t3) +
         b.slope * (t3 - t2);
}

}  // namespace solidray
