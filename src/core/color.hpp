#pragma once

#include <algorithm>

namespace solidray {

// Linear RGB radiance/reflectance. Colours stay linear floats (doubles) inside the
// renderer; gamma encoding happens once, when the film becomes an image.
struct Color {
  double r = 0, g = 0, b = 0;

  constexpr Color() = default;
  constexpr Color(double r_, double g_, double b_) : r(r_), g(g_), b(b_) {}
  constexpr explicit Color(double s) : r(s), g(s), b(s) {}

  constexpr Color& operator+=(const Color& o) { r += o.r; g += o.g; b += o.b; return *this; }
  constexpr Color& operator*=(const Color& o) { r *= o.r; g *= o.g; b *= o.b; return *this; }
  constexpr Color& operator*=(double s) { r *= s; g *= s; b *= s; return *this; }
  constexpr bool operator==(const Color&) const = default;
};

constexpr Color operator+(Color a, const Color& b) { return a += b; }
constexpr Color operator-(const Color& a, const Color& b) { return {a.r - b.r, a.g - b.g, a.b - b.b}; }
constexpr Color operator*(Color a, const Color& b) { return a *= b; }
constexpr Color operator*(Color a, double s) { return a *= s; }
constexpr Color operator*(double s, Color a) { return a *= s; }
constexpr double max_component(const Color& c) { return std::max({c.r, c.g, c.b}); }
// POV-Ray's greyscale weights (used for adc_bailout decisions).
constexpr double greyscale(const Color& c) { return 0.297 * c.r + 0.589 * c.g + 0.114 * c.b; }
constexpr Color clamped(const Color& c, double lo = 0.0, double hi = 1.0) {
  return {std::clamp(c.r, lo, hi), std::clamp(c.g, lo, hi), std::clamp(c.b, lo, hi)};
}

// A POV-Ray colour: rgb plus filter (light passes tinted by rgb) and transmit (passes untinted).
struct ColorFT {
  Color rgb;
  double filter = 0, transmit = 0;
  constexpr bool operator==(const ColorFT&) const = default;
};

}  // namespace solidray
