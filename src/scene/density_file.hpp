#pragma once

// density_file df3 "file" [interpolate 0|1|2]: POV-Ray's voxel pattern. A DF3 file holds a
// header of three 16-bit big-endian sizes nx, ny, nz and then nx·ny·nz unsigned big-endian
// samples, x fastest, then y, then z; the samples are 8, 16 or 32 bits wide, whichever makes
// the file exactly that long (any other length is an error, as in POV-Ray). A sample's value
// is its integer over the largest (255, 65535 or 2³² − 1).

#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "core/vec3.hpp"

namespace solidray {

struct DensityGrid {
  int nx = 0, ny = 0, nz = 0;
  int bytes = 1;                    // 1, 2 or 4 per sample
  std::vector<std::uint8_t> data;   // the samples as stored (big-endian)

  // Sample (i, j, k), 0 ≤ i < nx …, as a value in [0, 1].
  double sample(int i, int j, int k) const {
    const std::size_t at = (static_cast<std::size_t>(k) * ny + j) * static_cast<std::size_t>(nx) + i;
    const std::uint8_t* s = data.data() + at * bytes;
    switch (bytes) {
      case 1:
        return s[0] / 255.0;
      case 2:
        return ((s[0] << 8) | s[1]) / 65535.0;
      default:
        return ((std::uint32_t{s[0]} << 24) | (std::uint32_t{s[1]} << 16) | (std::uint32_t{s[2]} << 8) | s[3]) /
               4294967295.0;
    }
  }
};

// Reads a DF3 file; throws std::runtime_error with a message saying what is wrong (missing,
// too short for its header, a size of 0, a length that fits no sample width).
DensityGrid read_df3(const std::filesystem::path& path);
// The same from the file's bytes (for tests).
DensityGrid parse_df3(const std::vector<std::uint8_t>& bytes);

// The pattern's value at p: the grid fills the unit cube [0, 1)³ and the value is 0 outside
// it. Measured from POV-Ray 3.7's pattern functions:
//  - interpolate 0: the sample of the cell holding p, (⌊x·nx⌋, ⌊y·ny⌋, ⌊z·nz⌋);
//  - interpolate 1: trilinear between the samples, sample i standing at x = i/nx (a cell's
//    corner, not its centre), the grid wrapping round (above the last sample in x the value
//    runs towards sample 0 again);
//  - interpolate 2: tricubic, the Catmull–Rom spline through the four samples around p along
//    each axis (the same corner positions and wrapping, but for POV-Ray's unsigned index of
//    the sample before the first: see density_file.cpp), so it passes through the samples;
//    where it undershoots 0 the value is 0, above 1 it stays (and wraps as values do).
double density_file_value(const DensityGrid& grid, int interpolate, const Vec3& p);

}  // namespace solidray
