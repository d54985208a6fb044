#pragma once
// POV-Ray 3.7's fractal patterns — mandel, julia and magnet — evaluated in the pattern's x-y
// plane: the values of every exterior and interior colouring type, fitted to POV-Ray's
// pattern functions (fractal_pattern_test.cpp has its numbers).

#include <cstdint>

#include "core/vec3.hpp"

namespace solidray {

struct FractalParams {
  enum class Set { mandel, julia };
  Set set = Set::mandel;
  int magnet = 0;                  // 0: z ← zᵖ + c; 1 or 2: the magnet formulas
  int exponent = 2;                // p, 2 … 33 (mandel and julia)
  std::uint32_t iterations = 1;    // N
  double cx = 0, cy = 0;           // julia's constant c
  int exterior = 1, interior = 0;  // the colouring types, 0 … 6
  double exterior_factor = 1, interior_factor = 1;
};

// The pattern's value at p (before frequency, phase and wave): the orbit starts at z = c =
// (p.x, p.y) for mandel (z = 0 for a magnet mandel), at z = (p.x, p.y) with c = (cx, cy) for
// julia. A point escapes at the first of the N steps after which |z|² > 4 (magnet: |z|² >
// 10⁴, or |z − 1|² < 10⁻⁴, the attractor at 1); n is the number of steps before that one.
// Escaped points take the exterior type, the others the interior type:
//   0: 1·factor;  1: exterior n/N (not scaled), interior min |z| over the orbit·factor;
//   2: Re z·factor;  3: Im z·factor;  4: (Re z)²·factor;  5: (Im z)²·factor;
//   6: |z|·factor (z the orbit's last point).
double fractal_value(const FractalParams& f, const Vec3& p);

}  // namespace solidray
