// Normal perturbation (`normal { … }`).

#include <algorithm>
#include <cmath>
#include <numbers>

#include "scene/material.hpp"
#include "scene/bump_map.hpp"
#include "scene/cube_patterns.hpp"
#include "scene/facets_normal.hpp"
#include "scene/noise_patterns.hpp"
#include "scene/wave_sources.hpp"

namespace solidray {

void Normal::transform(const Transform& t) {
  Pattern::transform(t);
  for (Normal& entry : map_normals) entry.transform(t);
}

Vec3 Normal::perturb(const Vec3& n, const Vec3& world_point) const {
  if (!active()) return n;
  if (mapped() && is_list()) {
    // checker normal {A} normal {B}: the selected entry alone.
    const std::size_t i = static_cast<std::size_t>(index(world_point));
    return map_normals[std::min(i, map_normals.size() - 1)].perturb(n, world_point);
  }
  if (kind == PatternKind::average) {
    // average normal_map { [w N] … }: every entry perturbs the normal on its own and the
    // results are weighted, Σ wᵢ·Nᵢ(n) / Σ wᵢ, then normalised (compared with POV-Ray's
    // renders).
    Vec3 sum(0, 0, 0);
    for (std::size_t i = 0; i < map_normals.size(); ++i) sum += map_normals[i].perturb(n, world_point) * map_values[i];
    const double len = length(sum);
    return len > 1e-12 && std::isfinite(len) ? sum * (1 / len) : n;
  }
  if (mapped()) {
    // The entries around the pattern value (the same search as a colour map's).
    const double v = value(world_point, n);
    if (!(v > map_values.front())) return map_normals.front().perturb(n, world_point);  // also NaN
    if (v >= map_values.back()) return map_normals.back().perturb(n, world_point);
    const auto upper = std::upper_bound(map_values.begin(), map_values.end(), v);
    const std::size_t hi = static_cast<std::size_t>(upper - map_values.begin());
    const std::size_t lo = hi - 1;
    const double t = (v - map_values[lo]) / (map_values[hi] - map_values[lo]);
    const Vec3 mixed = map_normals[lo].perturb(n, world_point) * (1 - t) + map_normals[hi].perturb(n, world_point) * t;
    const double len = length(mixed);
    // Two opposite tilts can cancel: the geometric normal is then the only sensible answer.
    return len > 1e-12 && std::isfinite(len) ? mixed * (1 / len) : n;
  }
  if (kind == PatternKind::image_map) {
    // bump_map: the image's own slopes, in its frame across the normal (bump_map.hpp).
    const Vec3 in_pattern = normalize(world_from_pattern.inverse().normal(n));
    const Vec3 tilted = bump_map_normal(image_map, bump_use_index, amount, in_pattern, pattern_point(world_point));
    const Vec3 out = world_from_pattern.normal(tilted);
    const double len = length(out);
    return len > 1e-12 && std::isfinite(len) ? out * (1 / len) : n;
  }
  if (kind == PatternKind::facets) {
    // Not a slope: the normal (in pattern space) snaps to a facet's; the amount is unused.
    const Vec3 in_pattern = normalize(world_from_pattern.inverse().normal(n));
    Vec3 faceted;
    if (facets_coords > 0) {
      // The cell's vector across the surface only: the tilt atan(C·|v|) stays below 90°,
      // as POV-Ray's does (43° median for C = 3).
      const Vec3 v = facets_cell_tilt(pattern_point(world_point));
      faceted = in_pattern + (v - in_pattern * dot(v, in_pattern)) * facets_coords;
    } else {
      faceted = facets_by_size(in_pattern, facets_size);
    }
    const Vec3 out = world_from_pattern.normal(faceted);
    const double len = length(out);
    return len > 1e-12 && std::isfinite(len) ? out * (1 / len) : n;
  }
  Vec3 slope;  // in pattern space
  if (kind == PatternKind::ripples || kind == PatternKind::waves) {
    // POV-Ray's own formulas (wave_sources.hpp), with the pattern's frequency and phase.
    const Vec3 p = pattern_point(world_point);
    slope = kind == PatternKind::ripples ? ripples_slope(p, frequency, phase, wave_count)
                                         : waves_slope(p, frequency, phase, wave_count);
  } else if (kind == PatternKind::quilted) {
    // POV-Ray's own quilted normal: the normal leans along the offset from the cube's centre,
    // n + amount·(2/√3)·d·B(|d|). Measured from POV-Ray 3.7's perturbed normals (read back
    // through slope pigments on a plane, to 10⁻⁴ for amounts 0.3 … 3 and pattern scales
    // 0.5 … 2); solidray's renders of those planes are byte-identical.
    constexpr double two_over_root3 = 1.1547005383792515;
    slope = quilted_tilt(pattern_point(world_point), control0, control1) * two_over_root3;
  } else {
    // The gradient of the value from four samples around the point, δ pattern units away
    // along the unit vectors tᵢ to the corners of a regular tetrahedron: Σ tᵢ·v(p + δ tᵢ)
    // ≈ (4/3)·δ·∇v. POV-Ray's own tetrahedron, one corner on +y and one in the x–y plane
    // on the +x side, measured from its normals: with a sine_wave gradient along x (y) the
    // tilt is the derivative at a point moved by δ·Σtₓ³/(2Σtₓ²) = δ/(3√2) (δ/3), and its
    // amplitude is |Σ tₓ·e^{2πiδtₓ}|/((4/3)·2πδ), both to 10⁻⁴ for δ = 0.02 … 0.2. δ is
    // the normal's `accuracy` (default 0.02) for the value patterns; bumps, dents and
    // wrinkles (POV-Ray's own formulas there) keep 0.02.
    static constexpr Vec3 corners[4] = {{0.9428090415820634, -1.0 / 3, 0},
                                        {-0.4714045207910317, -1.0 / 3, 0.816496580927726},
                                        {-0.4714045207910317, -1.0 / 3, -0.816496580927726},
                                        {0, 1, 0}};
    const bool own_formula = kind == PatternKind::bumps || kind == PatternKind::dents || kind == PatternKind::wrinkles;
    const double delta = own_formula ? 0.02 : accuracy;
    const Vec3 centre = world_from_pattern.inverse_point(world_point);
    Vec3 sum{0, 0, 0};
    for (const Vec3& t : corners) {
      const Vec3 sample = world_from_pattern.point(centre + t * delta);
      // A list pattern with a bump amount (`hexagon 1.6`) is differentiated on its entry
      // number itself, 0, 1, 2 …, not wrapped by the frequency (POV-Ray's edges between
      // entries 1 and 2 tilt as much as those between 0 and 1: measured).
      const double v = is_list() ? raw_pattern_value(*this, pattern_point(sample)) : value(sample, n);
      // slope_map: the value's height (and the map's slopes) is what is differentiated.
      sum = sum + t * (slope_map.empty() || own_formula ? v : slope_map_height(slope_map, v));
    }
    // A bump of height v pushes the normal down its slope: n − k·∇v. k for the noise normals
    // was chosen so that they tilt about as much as POV-Ray's own formulas do (compared in
    // tests/scenes/normals.pov); other patterns take POV-Ray's generic factor 2/15, measured
    // from its perturbed normals read back through slope pigments (gradient x and
    // <1, 1, 0> at amounts 0.1 to 4 give it to 5 digits, whatever the accuracy; onion,
    // leopard and radial agree within the sampling's own error). The whole gradient counts,
    // also its part along n: a slope straight up the normal shortens it without turning it,
    // and with this factor even `onion 3.6` (the textures/patterns examples) leaves it
    // pointing outwards.
    double k = 2.0 / 15;
    if (kind == PatternKind::bumps) k = 0.7;
    if (kind == PatternKind::dents) k = 0.35;
    if (kind == PatternKind::wrinkles) k = 0.5;
    slope = sum * (-k * 3 / (4 * delta));
  }
  // As POV-Ray does: the unit normal is taken into pattern space (normals go by the inverse
  // transpose, here of pattern_from_world) and normalised there, tilted, and brought back, so
  // the strength of the bumps does not depend on the pattern's scale.
  const Vec3 in_pattern = normalize(world_from_pattern.inverse().normal(n));
  const Vec3 tilted = in_pattern + slope * amount;
  const Vec3 out = world_from_pattern.normal(tilted);
  const double len = length(out);
  return len > 1e-12 && std::isfinite(len) ? out * (1 / len) : n;
}

}  // namespace solidray
