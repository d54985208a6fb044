#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "geometry/shape.hpp"

namespace solidray {

// The samples of a height field, in its object space (POV-Ray's unit square), shared by every
// object made from the same declared height field.
//
// Sample (i, j), i < width along x and j < depth along z, lies at x = i/(width − 1),
// z = j/(depth − 1), y = value/65536 for a 16-bit value (POV-Ray's scale: white, 65535, is
// 65535/65536 high). j = 0 is the image's LAST (bottom) row, so the image is seen from above
// as it is drawn, with its top at z = 1 (fitted to POV-Ray 3.7's trace()).
//
// Each grid cell (i, j) holds two flat triangles split along the diagonal from (i+1, j) to
// (i, j+1): with u = X − i, v = Z − j in grid units, "lower" is u + v ≤ 1 over the corners
// (i, j), (i+1, j), (i, j+1) and "upper" the rest over (i+1, j), (i+1, j+1), (i, j+1).
//
// `smooth` vertex normals are POV-Ray's: in grid space (x and z in sample steps, y in 16-bit
// units) the normalised sum of the unit normals of the up to four quadrants spanned by a
// vertex's axis neighbours, stored as 16-bit integers (32767·n, truncated — which is what
// makes POV-Ray's smooth normals of a steep unscaled field coarse), then carried to object
// space and normalised. A hit's normal is the bilinear blend of its cell's four corner
// normals in object space (fitted to POV-Ray's trace() normals to 3·10⁻⁹).
struct HeightFieldData {
  int width = 0;  // samples along x (at least 2)
  int depth = 0;  // samples along z (at least 2)
  std::vector<double> heights;  // object-space y, width·depth, index j·width + i
  std::vector<float> normals;   // smooth only: object-space unit normals, 3 per sample
  bool smooth = false;
  double water_level = 0;  // object-space y; the surface below it is removed

  // Blocks of kBlock × kBlock cells with the lowest and highest top (max(surface, water))
  // over their corners: a ray that passes above a block's highest or below its lowest point
  // cannot cross the surface there, so the walk skips the whole block (POV-Ray's one-level
  // `hierarchy`, always on here).
  static constexpr int kBlock = 8;
  int blocks_x = 0, blocks_z = 0;
  std::vector<double> block_low, block_high;
  double lowest_top = 0, highest_top = 0;  // over the whole field
  double lowest_height = 0, highest_height = 0;

  double at(int i, int j) const { return heights[static_cast<std::size_t>(j) * width + i]; }

  // From 16-bit samples (row j = z index, j = 0 at z = 0). Throws InputError for fewer than
  // 2 × 2 samples or more than 2^30 cells.
  static std::shared_ptr<const HeightFieldData> from_samples(int width, int depth, const std::vector<std::uint16_t>& samples,
                                                             bool smooth, double water_level);
};

// height_field { … }: the surface of HeightFieldData placed by world_from_object.
//
// It is intersected by walking the grid cells that the ray's x-z shadow crosses, in order
// along the ray, with the two triangles of each cell — exact (the crossing of a linear
// function in each triangle, in double) and as fast as a mesh BVH for the rays that matter
// (a camera ray crosses O(√N) cells, and whole 8 × 8 blocks above or below the ray are
// skipped), without the memory of a 0.5-million-triangle mesh and with a cheap exact inside
// test. The walk is watertight: the ray's height above the surface is computed once at each
// point where it passes from one triangle to the next and handed on, so a sign change is
// never lost between two triangles.
//
// As in POV-Ray the height field is a solid for CSG: a point is inside when it lies over the
// unit square (x, z ∈ [0, 1]) below max(surface, water_level) — with no floor: the column
// reaches down for ever. Only the surface above the water is a surface: the column's walls
// and the water plane bound the solid without being hit (span ends with part −1), exactly
// as POV-Ray draws a height field, open at its sides and under water.
// Hit::part is 2·(cell index) + (0 lower, 1 upper triangle).
class HeightField final : public TransformedShape {
 public:
  HeightField(std::shared_ptr<const HeightFieldData> data, const Transform& world_from_object = {},
              bool inverted = false);

  Bounds3 bounds() const override;
  Bounds3 solid_bounds() const override { return Bounds3::infinite(); }
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;

  const HeightFieldData& data() const { return *data_; }
  // The object-space height of the surface at (x, z) in the unit square.
  double surface_height(double x, double z) const;

 protected:
  Vec3 object_normal(const Vec3& p, std::int32_t part) const override;
  bool object_inside(const Vec3& p) const override;
  void object_spans(const Ray& object_ray, SpanList& out) const override;

 private:
  std::shared_ptr<const HeightFieldData> data_;
  Bounds3 object_bounds_;
};

}  // namespace solidray
