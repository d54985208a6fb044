#pragma once

#include <vector>

#include "core/color.hpp"

namespace solidray {

// A `color_map { [v0 C0] [v1 C1] … }`: colours at pattern values, sorted by value.
//
// Between two neighbouring entries the colour is interpolated linearly in all five channels
// (rgb, filter, transmit); at or below the first entry's value it is the first colour, at or
// above the last entry's the last one. Two entries at the same value make a hard step there.
struct ColorMapEntry {
  double value = 0;
  ColorFT color;
  bool operator==(const ColorMapEntry&) const = default;
};

struct ColorMap {
  std::vector<ColorMapEntry> entries;

  bool empty() const { return entries.empty(); }
  // The colour at pattern value v. Never allocates; an empty map gives black.
  ColorFT at(double v) const;
  bool can_transmit() const;
  bool operator==(const ColorMap&) const = default;
};

// Linear interpolation of all five channels: a at t = 0, b at t = 1.
ColorFT mix(const ColorFT& a, const ColorFT& b, double t);

}  // namespace solidray
