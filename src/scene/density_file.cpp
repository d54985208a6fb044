// DF3 files and the density_file pattern: see density_file.hpp.

#include "scene/density_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace solidray {

DensityGrid parse_df3(const std::vector<std::uint8_t>& bytes) {
  if (bytes.size() < 6) throw std::runtime_error("the file is shorter than a DF3 header (6 bytes)");
  DensityGrid grid;
  grid.nx = (bytes[0] << 8) | bytes[1];
  grid.ny = (bytes[2] << 8) | bytes[3];
  grid.nz = (bytes[4] << 8) | bytes[5];
  if (grid.nx == 0 || grid.ny == 0 || grid.nz == 0)
    throw std::runtime_error(fmt::format("the DF3 header gives a size of 0 ({} × {} × {})", grid.nx, grid.ny, grid.nz));
  const std::size_t voxels = static_cast<std::size_t>(grid.nx) * grid.ny * grid.nz;
  const std::size_t data = bytes.size() - 6;
  if (data == voxels)
    grid.bytes = 1;
  else if (data == 2 * voxels)
    grid.bytes = 2;
  else if (data == 4 * voxels)
    grid.bytes = 4;
  else
    throw std::runtime_error(fmt::format("{} × {} × {} samples need {}, {} or {} bytes after the header (8, 16 or "
                                         "32 bits each), the file has {}: truncated or not a DF3 file",
                                         grid.nx, grid.ny, grid.nz, voxels, 2 * voxels, 4 * voxels, data));
  grid.data.assign(bytes.begin() + 6, bytes.end());
  return grid;
}

DensityGrid read_df3(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open the file");
  // Refuse files over 1 GiB (a 645³ grid of 32-bit samples) rather than exhaust memory.
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > (std::uintmax_t{1} << 30)) throw std::runtime_error("the file is over 1 GiB");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error("the file cannot be read");
  return parse_df3(bytes);
}

namespace {

// i mod n in [0, n).
int wrap_index(long long i, int n) {
  const long long m = i % n;
  return static_cast<int>(m < 0 ? m + n : m);
}

// Catmull–Rom weights for the samples at −1, 0, 1, 2 around a point at t ∈ [0, 1) past
// sample 0: the cubic through samples 0 and 1 whose slopes there are the central
// differences (s₁ − s₋₁)/2 and (s₂ − s₀)/2.
void catmull_rom(double t, double w[4]) {
  const double t2 = t * t, t3 = t2 * t;
  w[0] = 0.5 * (-t + 2 * t2 - t3);
  w[1] = 0.5 * (2 - 5 * t2 + 3 * t3);
  w[2] = 0.5 * (t + 4 * t2 - 3 * t3);
  w[3] = 0.5 * (-t2 + t3);
}

}  // namespace

double density_file_value(const DensityGrid& g, int interpolate, const Vec3& p) {
  if (!(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1 && p.z >= 0 && p.z < 1)) return 0;
  const double gx = p.x * g.nx, gy = p.y * g.ny, gz = p.z * g.nz;
  if (interpolate <= 0) {
    // The cell holding p (the clamp guards x·nx rounding up to nx just below x = 1).
    const int i = std::min(static_cast<int>(gx), g.nx - 1);
    const int j = std::min(static_cast<int>(gy), g.ny - 1);
    const int k = std::min(static_cast<int>(gz), g.nz - 1);
    return g.sample(i, j, k);
  }
  const double fx = std::floor(gx), fy = std::floor(gy), fz = std::floor(gz);
  const double tx = gx - fx, ty = gy - fy, tz = gz - fz;
  const auto ix = static_cast<long long>(fx), iy = static_cast<long long>(fy), iz = static_cast<long long>(fz);
  if (interpolate == 1) {
    // Trilinear between the eight samples at the corners around p.
    double sum = 0;
    for (int c = 0; c < 8; ++c) {
      const int dx = c & 1, dy = (c >> 1) & 1, dz = c >> 2;
      const double w = (dx ? tx : 1 - tx) * (dy ? ty : 1 - ty) * (dz ? tz : 1 - tz);
      sum += w * g.sample(wrap_index(ix + dx, g.nx), wrap_index(iy + dy, g.ny), wrap_index(iz + dz, g.nz));
    }
    return sum;
  }
  // Tricubic: the tensor product of the Catmull–Rom weights over the 4 × 4 × 4 samples.
  double wx[4], wy[4], wz[4];
  catmull_rom(tx, wx);
  catmull_rom(ty, wy);
  catmull_rom(tz, wz);
  // The samples at i − 1 … i + 2 along each axis, wrapped round the grid, as POV-Ray does:
  // its index arithmetic is unsigned 64-bit, so sample −1 (in the first cell) is
  // (2⁶⁴ − 1) mod n — sample 0 when n is 3 or 5, 1 of 7, 15 of 50, n − 1 when n is a power of
  // two (measured with grids of 3 to 12 and 50 samples; the others wrap as integers do).
  auto cubic_index = [](long long i, int n) {
    return static_cast<int>(static_cast<std::uint64_t>(i) % static_cast<std::uint64_t>(n));
  };
  int xs[4], ys[4], zs[4];
  for (int a = 0; a < 4; ++a) {
    xs[a] = cubic_index(ix + a - 1, g.nx);
    ys[a] = cubic_index(iy + a - 1, g.ny);
    zs[a] = cubic_index(iz + a - 1, g.nz);
  }
  double sum = 0;
  for (int c = 0; c < 4; ++c) {
    double plane = 0;
    for (int b = 0; b < 4; ++b) {
      double line = 0;
      for (int a = 0; a < 4; ++a) line += wx[a] * g.sample(xs[a], ys[b], zs[c]);
      plane += wy[b] * line;
    }
    sum += wz[c] * plane;
  }
  // Where the spline undershoots 0 POV-Ray gives 0; above 1 it keeps the value (which then
  // wraps like any pattern value: measured).
  return std::max(sum, 0.0);
}

}  // namespace solidray
