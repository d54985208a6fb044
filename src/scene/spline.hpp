#pragma once

#include <array>
#include <vector>

namespace solidray {

// POV-Ray's `spline { … }`: values (vectors of up to 5 components) at parameters t,
// evaluated between them as a linear, quadratic, cubic or natural spline. Each kind's
// formula below was fitted to POV-Ray 3.7's own values (printed with #debug, unit impulses
// at non-uniform t) and reproduces them to the printed digits (spline_test.cpp).
class Spline {
 public:
  enum class Kind { linear, quadratic, cubic, natural };
  static constexpr int max_components = 5;
  using Point = std::array<double, max_components>;

  Kind kind = Kind::linear;

  // Adds a point; a parameter already present keeps its first value (as in POV-Ray).
  void add(double t, const Point& value, int components);
  bool empty() const { return ts_.empty(); }
  std::size_t size() const { return ts_.size(); }
  int components() const { return components_; }

  // The value at t for the given kind. Outside the points' range the value is the nearest
  // end's: the first or last point (cubic: the second or second-to-last, since its first and
  // last points only shape the ends).
  //  - linear: straight lines between neighbouring points.
  //  - quadratic: between t_i and t_{i+1} the parabola through points i−1, i, i+1 (the first
  //    piece through points 0, 1, 2).
  //  - cubic: Hermite pieces whose tangent at each point is the mean of the slopes of the
  //    two chords beside it (Catmull–Rom for evenly spaced t).
  //  - natural: the natural cubic spline through all points (zero second derivative at the
  //    ends).
  // Requires !empty().
  Point at(double t, Kind as) const;
  Point at(double t) const { return at(t, kind); }

 private:
  Point natural_at(double t) const;

  std::vector<double> ts_;     // ascending
  std::vector<Point> values_;  // values_[i] at ts_[i]
  int components_ = 2;
};

}  // namespace solidray
