// functions.inc's other closed forms, as POV-Ray 3.7 evaluates them (measured at random
// points to 1e-9).

#include <algorithm>
#include <cmath>
#include <limits>

#include "scene/internal_functions_families.hpp"

namespace solidray::internal_functions {

// f_poly4(x, y, z, c0, c1, c2, c3, c4): the surface of revolution about y whose radius is the
// quartic c0 + c1·y + c2·y² + c3·y³ + c4·y⁴: √(x² + z²) − that.
double poly4(const double* a) {
  const double y = a[1];
  return std::sqrt(a[0] * a[0] + a[2] * a[2]) - (a[3] + y * (a[4] + y * (a[5] + y * (a[6] + y * a[7]))));
}

// f_superellipsoid(x, y, z, e, n): 1 − ((|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n))^(n/2), the
// superellipsoid object's surface (e east-west, n north-south) with a field that grows like
// the distance from the centre.
double superellipsoid(const double* a) {
  const double e = a[3], n = a[4];
  const double xy = std::pow(std::abs(a[0]), 2 / e) + std::pow(std::abs(a[1]), 2 / e);
  return 1 - std::pow(std::pow(xy, e / n) + std::pow(std::abs(a[2]), 2 / n), n / 2);
}

}  // namespace solidray::internal_functions

namespace solidray::internal_functions {

namespace {

// The offset of (x, y) from the nearest centre of POV-Ray's hexagonal lattice in the x-y
// plane: centres (√3·i, 3j) and (√3·(i + ½), 3j + 1.5), √3 apart. Each set is a rectangular
// grid, where rounding finds the nearest point; the nearer of the two is the lattice's.
Point2 hex_offset(double x, double y) {
  const double w = std::sqrt(3.0), h = 3;
  const double ax = x - w * std::round(x / w), ay = y - h * std::round(y / h);
  const double bx = x - w * (std::round(x / w - 0.5) + 0.5), by = y - h * (std::round(y / h - 0.5) + 0.5);
  if (ax * ax + ay * ay <= bx * bx + by * by) return {ax, ay};
  return {bx, by};
}

}  // namespace

// f_hex_x(x, y, z, -): hexagonal prisms along z, √3 apart: the hexagonal norm of the offset
// from the nearest centre, max(|u|, |u/2 + v·√3/2|, |u/2 − v·√3/2|) (the cells' walls are
// 0.866 = cos 30° from their centres).
double hex_x(const double* a) {
  const auto [u, v] = hex_offset(a[0], a[1]);
  const double s = std::sqrt(3.0) / 2;
  return std::max({std::abs(u), std::abs(u / 2 + v * s), std::abs(u / 2 - v * s)});
}

// f_hex_y(x, y, z, -): the same lattice's offsets measured across the directions turned by
// 90°: min(|v|, |v/2 + u·√3/2|, |v/2 − u·√3/2|), zero on three lines through each centre.
double hex_y(const double* a) {
  const auto [u, v] = hex_offset(a[0], a[1]);
  const double s = std::sqrt(3.0) / 2;
  return std::min({std::abs(v), std::abs(v / 2 + u * s), std::abs(v / 2 - u * s)});
}

// f_spikes_2d(x, y, z, h, p, q, k): the height field y = h·cos(p·x)·cos(q·z)·e^(−k(x² + z²)),
// as y minus that.
double spikes_2d(const double* a) {
  const double x = a[0], z = a[2];
  return a[1] - a[3] * std::cos(a[4] * x) * std::cos(a[5] * z) * std::exp(-a[6] * (x * x + z * z));
}

}  // namespace solidray::internal_functions

namespace solidray::internal_functions {

// f_mesh1(x, y, z, dx, dz, t, A, ty): a woven mesh of threads in the x-z plane, those along x
// at z = k·dz and those along z at x = j·dx, each going up and down by A·cos(π·x/dx + kπ)
// (resp. −A·cos(π·z/dz + jπ)), so that the two sets pass over and under each other where
// they cross. The value is the distance from the nearest thread of each set, with the
// across offset scaled by t and the vertical one by ty, whichever is less (0 on the
// threads' axes; an isosurface's threshold gives them their thickness).
double mesh1(const double* a) {
  const double x = a[0], y = a[1], z = a[2], dx = a[3], dz = a[4], t = a[5], A = a[6], ty = a[7];
  const double k = std::round(z / dz), j = std::round(x / dx);
  const double along_x = std::hypot(t * (z - k * dz), ty * (y - A * std::cos(M_PI * (x / dx + k))));
  const double along_z = std::hypot(t * (x - j * dx), ty * (y + A * std::cos(M_PI * (z / dz + j))));
  return std::min(along_x, along_z);
}

}  // namespace solidray::internal_functions

namespace solidray::internal_functions {

// f_polytubes(x, y, z, n, c0, c1, c2, c3, c4): vertical tubes whose distance from the y axis
// is the quartic ρ(y) = c0 + c1·y + … + c4·y⁴ (f_poly4's), at the azimuths j·2π/n from +z
// (atan2(x, z)) for j = 0 … ⌊n⌋ − 1: tube j passes through (ρ·sin φⱼ, y, ρ·cos φⱼ). The value
// is the horizontal distance from the nearest tube's centre line. For a fractional n the
// tubes are still 2π/n apart and only ⌊n⌋ of them are there, as in POV-Ray 3.7 (measured).
double polytubes(const double* a) {
  const double x = a[0], y = a[1], z = a[2], n = a[3];
  const double rho = a[4] + y * (a[5] + y * (a[6] + y * (a[7] + y * a[8])));
  const double sector = 2 * M_PI / n;
  double nearest = std::numeric_limits<double>::infinity();
  // At most 10⁴ tubes are looked at (functions.inc's scenes use a handful).
  const int count = static_cast<int>(std::clamp(std::floor(n), 0.0, 1e4));
  for (int j = 0; j < count; ++j) {
    const double dx = x - rho * std::sin(j * sector), dz = z - rho * std::cos(j * sector);
    nearest = std::min(nearest, dx * dx + dz * dz);
  }
  return std::sqrt(nearest);
}

}  // namespace solidray::internal_functions

namespace solidray::internal_functions {

// f_quantum(x, y, z, -): 1.2 − 1.6·(3y² − r²)²·e^(−c·r), c ≈ 4/3: a level set of the
// probability density of a hydrogen-like 3d_z² orbital (r⁴(3cos²θ − 1)² times a decaying
// exponential, θ from the y axis): a ring around the waist and two lobes along ±y. The
// constants are POV-Ray 3.7's, measured (c is 1.33333332, not 4/3: the values differ by
// 10⁻⁸ with 4/3); its parameter does nothing, as functions.inc says.
double quantum(const double* a) {
  const double x = a[0], y = a[1], z = a[2], r2 = x * x + y * y + z * z;
  const double lobes = 3 * y * y - r2;
  return 1.2 - 1.6 * lobes * lobes * std::exp(-1.33333332 * std::sqrt(r2));
}

}  // namespace solidray::internal_functions

namespace solidray::internal_functions {

// f_comma(x, y, z, s): a comma lying in the x-z plane: a ball of radius s/2 centred at
// (s/2, 0, 0), and a tail curling from it over +z to (−s, 0, 0): a tube about the circle of
// radius 3s/4 centred at (−s/4, 0, 0) (it meets the ball's centre at azimuth φ = 0), whose
// radius s/2·cos(φ/2) shrinks to nothing at the tail's tip, with φ = atan2(z, x) seen from
// the origin. The tail is cut off by the plane z = 0 (max with −z), and the value is the
// lesser of the ball's and the tail's (approximate) distances. On the y axis POV-Ray 3.7
// takes x as 10⁻⁴ (measured: its values there are those of x = 10⁻⁴), and so does this.
double comma(const double* a) {
  double x = a[0];
  const double y = a[1], z = a[2], s = a[3];
  if (x == 0 && z == 0) x = 1e-4;
  const double ball = std::sqrt((x - s / 2) * (x - s / 2) + y * y + z * z) - s / 2;
  const double across = std::hypot(x + s / 4, z) - 0.75 * s;
  const double radius = s / 2 * std::cos(std::atan2(z, x) / 2);
  const double tail = std::max(std::hypot(across, y) - radius, -z);
  return std::min(ball, tail);
}

}  // namespace solidray::internal_functions
