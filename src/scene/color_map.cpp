#include "scene/color_map.hpp"

#include <algorithm>

namespace solidray {

ColorFT mix(const ColorFT& a, const ColorFT& b, double t) {
  const double s = 1.0 - t;
  return {a.rgb * s + b.rgb * t, a.filter * s + b.filter * t, a.transmit * s + b.transmit * t};
}

ColorFT ColorMap::at(double v) const {
  if (entries.empty()) return {};
  if (!(v > entries.front().value)) return entries.front().color;  // also NaN
  if (v >= entries.back().value) return entries.back().color;
  // The first entry above v; its predecessor is at or below v (the front is below v).
  const auto upper =
      std::upper_bound(entries.begin(), entries.end(), v, [](double x, const ColorMapEntry& e) { return x < e.value; });
  const ColorMapEntry& hi = *upper;
  const ColorMapEntry& lo = *(upper - 1);
  const double width = hi.value - lo.value;
  // width > 0 here: lo.value <= v < hi.value.
  return mix(lo.color, hi.color, (v - lo.value) / width);
}

bool ColorMap::can_transmit() const {
  return std::any_of(entries.begin(), entries.end(),
                     [](const ColorMapEntry& e) { return e.color.filter > 0 || e.color.transmit > 0; });
}

}  // namespace solidray
