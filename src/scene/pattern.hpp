#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/function_program.hpp"
#include "core/transform.hpp"
#include "core/vec3.hpp"
#include "scene/density_file.hpp"
#include "scene/fractal_pattern.hpp"
#include "scene/image_map.hpp"
#include "scene/noise.hpp"
#include "scene/slope_pattern.hpp"
#include "scene/warp.hpp"

namespace solidray {

class Shape;
struct Pigment;

// The patterns of POV-Ray's pigments (and later normals): a function of the point in pattern
// space. Most give a value in [0, 1] that a colour or pigment map turns into a colour; the
// list patterns (checker, hexagon, brick, square, triangular) pick one of 2–6 entries instead.
enum class PatternKind {
  solid,  // no pattern: a single colour
  // list patterns
  checker,
  hexagon,
  brick,
  square,      // block_patterns.hpp: four entries
  triangular,  // block_patterns.hpp: six entries
  object,  // object { OBJECT A B }: entry 1 inside the object, 0 outside
  // textures only: material_map { png "file" texture {…} … }, an image's pixels choosing
  // among material_count textures (material_map.hpp)
  material_map,
  // value patterns without noise
  gradient,
  radial,
  onion,
  leopard,
  spherical,
  cylindrical,
  planar,
  boxed,
  // a user function of the point (its value wraps as other values do)
  function,
  // spiral1 N: N arms winding around z, z + r + N·(angle from −y)/2π (triangle wave)
  spiral1,
  // spiral2 N: spiral1's sum z + r + N·θ/2π folded by a triangle wave, plus the same fold of r
  spiral2,
  // tiling N: POV-Ray's tilings of the x–z plane by polygons, bevelled from k/N at a tile's
  // centre to (k + 1)/N on its edges (tiling.hpp); tilings 25–27 are not drawn (0.5)
  tiling,
  // pavement: the plane paved with polyforms of triangles, squares or hexagons (tiling.hpp);
  // only single cells are drawn (other numbers of tiles: 0.5)
  pavement,
  // density_file df3 "file": the voxels of a DF3 file in the unit cube (density_file.hpp)
  density_file,
  // mandel, julia, magnet: the fractal of the x-y plane (fractal_pattern.hpp)
  fractal,
  // pigment_pattern { pigment }: the pigment's grey (0.297 r + 0.589 g + 0.114 b)
  pigment_pattern,
  quilted,  // cube_patterns.hpp
  cells,    // cube_patterns.hpp
  slope,    // slope_pattern.hpp: needs the surface normal
  facets,   // normals only (facets_normal.hpp)
  // value patterns built on noise
  bozo,
  spotted,
  marble,
  wood,
  agate,
  granite,
  wrinkles,
  ripples,
  waves,
  crackle,
  bumps,  // noise, as a normal's bumps (also a pigment, like bozo)
  // the brightness of an image (image_map.hpp)
  image_pattern,
  dents,  // noise cubed: sharp dents
  // pigments only: the pigments of a layered texture's layers, composited (material.hpp)
  layered,
  // `average pigment_map { [w P] … }`, `normal_map` and `texture_map`: the weighted mean of
  // the entries (for textures, of the entries lit one by one)
  average,
  // pigments only: the colours of an image file (image_map.hpp)
  image_map,
};

// How the pattern's value v ∈ [0, 1) is shaped before the map: ramp v, sine ½(1 + sin 2πv),
// triangle 2v then 2(1 − v), scallop |sin πv|, cubic 3v² − 2v³, poly vᵉ.
enum class WaveType { ramp, sine, triangle, scallop, cubic, poly };

struct Pattern {
  using Kind = PatternKind;
  Kind kind = Kind::solid;
  // Maps pattern space to world space: the pattern's own transforms, then those of what
  // holds it (texture, object).
  Transform world_from_pattern;

  // Pattern parameters (only the kind's own are used).
  Vec3 gradient_axis{1, 0, 0};  // unit
  Vec3 brick_size{8, 3, 4.5};
  double mortar = 0.5;
  double agate_turb = 1.0;
  ImageMap image_map;  // image_map pigments and image_pattern
  std::shared_ptr<const FunctionProgram> function;  // the function pattern's, of x, y, z
  int spiral_arms = 0;                               // spiral1, spiral2 (truncated as in POV-Ray)
  int tiling_type = 1;                               // tiling: 1 … 27
  int pavement_sides = 3, pavement_tiles = 1;        // pavement: number_of_sides, number_of_tiles
  int wave_count = 10;                               // ripples, waves: number_of_waves when parsed
  std::shared_ptr<const DensityGrid> density_grid;   // density_file
  int density_interpolate = 0;                       // density_file: 0 nearest, 1 trilinear, 2 tricubic
  FractalParams fractal;                             // mandel, julia, magnet
  // pigment_pattern's pigment, evaluated at the point in this pattern's space (so the
  // pattern's transformations move it, and transformations written inside it move it alone)
  std::shared_ptr<const Pigment> sub_pigment;
  int material_count = 0;             // material_map: how many textures
  double control0 = 1, control1 = 1;  // quilted
  CrackleParams crackle;              // crackle's form, metric, offset and solid
  double facets_size = 0.1, facets_coords = 0;  // facets: the coords form when coords > 0
  // slope's parameters (held apart: a pattern is copied often while scenes are built, and few
  // are slopes); set whenever kind is slope.
  std::shared_ptr<const SlopeParams> slope;
  // The object pattern's solid, in pattern space (its own transformations inside it).
  std::shared_ptr<const Shape> object;

  // Classic turbulence: the last displacement before the pattern is evaluated (marble, wood
  // and agate use it inside their own formulas instead).
  Turbulence turbulence;
  std::vector<PatternWarp> warps;  // in the order written

  // `uv_mapping`: the pattern is evaluated at the surface's (u, v, 0) (Shape::uv_point)
  // instead of the hit point; world_from_pattern then holds only the pattern's and its
  // texture's own transformations (the object's do not move a uv-mapped pattern: uv lives
  // on the surface). The caller picks the point; nested pigments take the same point.
  bool uv_mapping = false;

  double frequency = 1.0;
  double phase = 0.0;
  WaveType wave = WaveType::ramp;
  double wave_exponent = 1.0;  // poly_wave

  bool is_list() const {
    return kind == Kind::checker || kind == Kind::hexagon || kind == Kind::brick || kind == Kind::object ||
           kind == Kind::square || kind == Kind::triangular || kind == Kind::material_map;
  }
  // How many entries a list pattern selects among (0 for the others).
  int list_size() const;

  // The world point taken into pattern space, through the warps and classic turbulence.
  // Inline for the common pattern that has neither (a checker floor, met by most rays).
  Vec3 pattern_point(const Vec3& world_point) const {
    const Vec3 p = world_from_pattern.inverse_point(world_point);
    if (warps.empty() && !turbulence.active()) return p;
    return displaced(p);
  }
  // pattern_point() past the transform: the warps, then classic turbulence.
  Vec3 displaced(Vec3 p) const;
  // The shaped value in [0, 1] (frequency, phase and wave applied) of a value pattern.
  // `normal`: the unit shading normal at the point, for slope (zero where none is known).
  double value(const Vec3& world_point, const Vec3& normal = Vec3(0, 0, 0)) const;
  // The entry a list pattern selects: 0 … list_size() − 1.
  int index(const Vec3& world_point) const;

  // Moves the pattern as a whole (a transformation written after it).
  void transform(const Transform& t) { world_from_pattern = world_from_pattern.then(t); }
};

// The raw pattern functions at a point of pattern space, before frequency and wave: exposed
// for tests. The list patterns give their entry index.
double raw_pattern_value(const Pattern& pattern, const Vec3& p);

// Beyond 10¹⁵ units a double has no fractional digits left (and cell indices would overflow
// the integers they are cast to); turbulence with huge lambda can also produce infinities.
// Such points get the pattern's value 0 instead of undefined behaviour or NaN.
inline bool usable_pattern_point(const Vec3& p) {
  constexpr double limit = 1e15;
  return std::abs(p.x) < limit && std::abs(p.y) < limit && std::abs(p.z) < limit;
}

// Inline: a checkered floor's pigment asks it for most pixels (Pigment::at).
inline int checker_index(const Vec3& p) {
  // The small bias keeps points exactly on a cell boundary (a floor at y = 0) on one side
  // consistently, as POV-Ray does with its 1e-10 epsilon.
  constexpr double eps = 1e-10;
  const double x = p.x + eps, y = p.y + eps, z = p.z + eps;
  // The entry is wrap(⌊x⌋ + ⌊y⌋ + ⌊z⌋, 2) ≥ 1: the parity of the sum of the floors. Below
  // 2⁵⁰ in magnitude every step of that in doubles is exact (integers, their sum, its half),
  // so the parity of the same floors taken as integers is the same answer, without the
  // rounding sequences floor() needs on SSE2.
  constexpr double exact = 0x1p50;
  if (std::abs(x) < exact && std::abs(y) < exact && std::abs(z) < exact) [[likely]] {
    auto floor_int = [](double v) {
      const auto i = static_cast<std::int64_t>(v);  // toward zero
      return i - (v < static_cast<double>(i) ? 1 : 0);
    };
    return static_cast<int>((floor_int(x) + floor_int(y) + floor_int(z)) & 1);
  }
  const double sum = std::floor(x) + std::floor(y) + std::floor(z);
  return sum - 2.0 * std::floor(sum / 2.0) >= 1 ? 1 : 0;  // wrap(sum, 2) ≥ 1
}
int hexagon_index(const Vec3& p);
int brick_index(const Vec3& p, const Vec3& brick_size, double mortar);

// frequency, phase and the wave shape applied to a raw value.
double shape_value(double raw, double frequency, double phase, WaveType wave, double exponent);

}  // namespace solidray
