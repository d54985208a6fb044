#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/color.hpp"
#include "core/ray.hpp"
#include "core/vec3.hpp"

namespace solidray {

// POV-Ray 3.7's focal blur (`aperture A blur_samples [Min,] Max focal_point P confidence C
// variance V`), as measured from its renders (docs/scene-language.md has the figures):
// - The lens is a disc of radius |A|/4 in scene units around the ray's origin, across the
//   camera's right and up directions (its size does not depend on right, up, direction or
//   the image size); with Max = 4 it is the square of half-side |A|/4 (POV-Ray's 2×2
//   pattern: a square bokeh, the documentation's "square rather than circular pattern").
// - The focal plane is perpendicular to the view, at the distance |P − location| from the
//   eye (not through P: a focal point off the view axis focuses farther than its depth).
// - Each sample is a ray from a point of the lens to the point where the ray through a
//   point of the pixel, chosen anew for each sample (uniform over the pixel), meets the
//   focal plane: what lies on the plane is sharp, what lies at depth z off it is spread over
//   a disc of radius R·|1 − f/z| on the plane.
// - Samples are taken until the pixel's estimate is good enough: at least Min (default 4
//   when Max < 7, else 7; at most Max), then until every channel's sample variance s²
//   satisfies z_C²·s²/n ≤ V (the mean lies within √V of the true mean with probability C,
//   z_C the two-sided normal quantile), at most Max. Samples that all agree stop at Min, as
//   POV-Ray's do. (POV-Ray's own test gives other counts: docs/scene-language.md.)
// The sample positions are a Halton sequence (bases 2 and 3 on the lens, 5 and 7 in the
// pixel) shifted modulo 1 by a hash of the pixel and sub-sample (a Cranley–Patterson
// rotation): well spread, the same for any thread count, and not the same pattern in every
// pixel (which would show as structure).
// bokeh { pigment {…} }: the lens is the unit square of the pigment's x–y plane, its points
// drawn with a density proportional to the pigment's grey there (0.297 r + 0.589 g +
// 0.114 b). As measured from POV-Ray 3.7's renders of a small bright ball far out of focus:
// a white pigment gives the square lens of half-side |A|/4 (the disc's radius); a pigment
// white on x < ½ and black beyond lights half the square at twice the brightness (the
// samples move, their number does not); red against blue halves give 2.6 : 1 (0.297 :
// 0.114), white against 0.25 grey 4 : 1. The pigment's (x, y) is the lens point
// (2x − 1)·lens_u + (1 − 2y)·lens_v: its x runs along the camera's right, its y down.
// The pigment is tabulated on cells × cells cell centres; a sample (u, v) of the unit square
// goes through the inverse of the table's distribution (the row by v, then the column within
// it by u, linearly inside the cell), which keeps the Halton points' strata.
struct BokehLens {
  static constexpr int cells = 128;
  std::vector<double> row_cdf;     // cells + 1 values from 0 to 1, over y
  std::vector<double> column_cdf;  // per row, cells + 1 values from 0 to 1, over x

  // From the grey of cell (i, j) at weights[j·cells + i] (x = (i + ½)/cells, y likewise);
  // null when no weight is positive (nothing to draw from).
  static std::shared_ptr<const BokehLens> from_weights(const std::vector<double>& weights);
  // The pigment's point (x, y) in [0, 1]² for the unit-square sample (u, v).
  void sample(double u, double v, double& x, double& y) const;
};

struct FocalBlur {
  bool enabled = false;
  std::shared_ptr<const BokehLens> bokeh;  // null: the disc (or the square for Max = 4)
  Vec3 lens_u{1, 0, 0}, lens_v{0, 1, 0};  // the lens's half-axes: unit right and up × R
  double focal_distance = 1;              // from the ray's origin to the focal plane, along view
  int min_samples = 0, max_samples = 0;
  bool square_lens = false;    // Max = 4: the lens is the square ±lens_u ± lens_v
  double quantile_squared = 0;  // z_C²
  double variance = 1.0 / 128;  // V

  // The lens point for the unit-square sample (u, v): the bokeh's (BokehLens), else the
  // square lens's (2u − 1, 2v − 1),
  // the disc's by Shirley and Chiu's concentric map (which keeps the sample's strata), as a
  // multiple of lens_u and lens_v.
  void lens_point(double u, double v, double& a, double& b) const;

  // The ray from the lens point a·lens_u + b·lens_v (beside the pixel ray's origin) through
  // the point where `pixel_ray` meets the focal plane (`view` the camera's unit view).
  Ray through_lens(const Ray& pixel_ray, const Vec3& view, double a, double b) const {
    const double t = focal_distance / dot(pixel_ray.direction, view);
    const Vec3 focus = pixel_ray.origin + t * pixel_ray.direction;
    const Vec3 start = pixel_ray.origin + a * lens_u + b * lens_v;
    return Ray{start, normalize(focus - start)};
  }

  // Whether n ≥ 2 samples with these sums of colours and of their squares are enough
  // (n ≥ Min is the caller's test).
  bool converged(const Color& sum, const Color& sum_of_squares, int n) const;
};

// The two-sided quantile z of the standard normal distribution for the probability c in
// (0, 1): P(|X| ≤ z) = c.
double normal_quantile_two_sided(double c);

// The radical inverse of i in `base` (Halton's sequence: i = 1, 2, 3, … in base 2 gives ½, ¼,
// ¾, …), in [0, 1).
inline double radical_inverse(std::uint32_t i, std::uint32_t base) {
  const double inv = 1.0 / base;
  double f = inv, r = 0;
  while (i > 0) {
    r += f * (i % base);
    i /= base;
    f *= inv;
  }
  return r;
}

}  // namespace solidray
