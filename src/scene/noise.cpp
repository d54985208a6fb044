#include "scene/noise.hpp"

#include <array>
#include <cmath>
#include <cstdint>

#include "core/mix64.hpp"

namespace solidray {

namespace {

// A permutation of 0…255 by a Fisher–Yates shuffle driven by the hash, doubled so that
// perm[perm[i] + j] never needs a wrap.
constexpr std::array<std::uint8_t, 512> make_permutation() {
  std::array<std::uint8_t, 256> p{};
  for (int i = 0; i < 256; ++i) p[i] = static_cast<std::uint8_t>(i);
  std::uint64_t state = 0x5d1e2a7b3c4f6081ULL;
  for (int i = 255; i > 0; --i) {
    state = mix64(state);
    const int j = static_cast<int>(state % static_cast<std::uint64_t>(i + 1));
    const std::uint8_t t = p[i];
    p[i] = p[j];
    p[j] = t;
  }
  std::array<std::uint8_t, 512> doubled{};
  for (int i = 0; i < 512; ++i) doubled[i] = p[i & 255];
  return doubled;
}

constexpr std::array<std::uint8_t, 512> perm = make_permutation();

constexpr double fade(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }
constexpr double lerp(double t, double a, double b) { return a + t * (b - a); }

// Perlin's 12 edge gradients (and four repeated, to index by 4 bits), as his improved noise
// picks them from a hash h: ±u ± v with u = x for h < 8 else y, v = y for h < 4, x for
// h = 12 or 14, else z; the signs from bits 0 and 1.
struct Gradient {
  double x, y, z;
};
constexpr std::array<Gradient, 16> gradients = [] {
  std::array<Gradient, 16> g{};
  for (int h = 0; h < 16; ++h) {
    double c[3] = {0, 0, 0};
    const int u = h < 8 ? 0 : 1;
    const int v = h < 4 ? 1 : (h == 12 || h == 14 ? 0 : 2);
    c[u] += (h & 1) ? -1 : 1;
    c[v] += (h & 2) ? -1 : 1;
    g[h] = {c[0], c[1], c[2]};
  }
  return g;
}();

// The dot product of the gradient the hash picks with (x, y, z): a table lookup and three
// products by ±1 or 0, exact, so the same value as adding ±u ± v — without the branches on
// the hash, which no predictor could guess (they were most of the noise's cost).
inline double grad(int hash, double x, double y, double z) {
  const Gradient& g = gradients[hash & 15];
  return g.x * x + g.y * y + g.z * z;
}

// The lattice repeats every 256 units; a lattice index is taken modulo 256 with a floor that
// is exact for negative coordinates.
int lattice(double floor_x) {
  const double wrapped = floor_x - 256.0 * std::floor(floor_x / 256.0);  // in [0, 256), exact for integers
  return static_cast<int>(wrapped) & 255;
}

// The gain from the signed noise to noise()'s spread around 0.5, calibrated against POV-Ray's
// renders of `spotted` (tests/scenes/noise_patterns.pov): the same standard deviation of the
// rendered values (POV-Ray's default noise_generator 2).
constexpr double noise_gain = 0.457;

}  // namespace

// floor(x) and its lattice index for |x| < 2⁶², by an integer conversion (std::floor is a
// library call on baseline x86-64): the same values as floor and lattice() there.
inline void floor_and_lattice(double x, double& fx, int& xi) {
  if (std::abs(x) < 0x1p62) {
    long long i = static_cast<long long>(x);  // truncates towards 0
    if (x < static_cast<double>(i)) --i;
    fx = static_cast<double>(i);
    xi = static_cast<int>(i & 255);  // two's complement: i mod 256, also for i < 0
  } else {
    fx = std::floor(x);
    xi = lattice(fx);
  }
}

double gradient_noise(const Vec3& p) {
  if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))) return 0;
  // Points far from the origin lose precision in floor/fraction; the lattice wraps anyway.
  double fx, fy, fz;
  int xi, yi, zi;
  floor_and_lattice(p.x, fx, xi);
  floor_and_lattice(p.y, fy, yi);
  floor_and_lattice(p.z, fz, zi);
  const double x = p.x - fx, y = p.y - fy, z = p.z - fz;
  const double u = fade(x), v = fade(y), w = fade(z);
  const int a = perm[xi] + yi, aa = perm[a] + zi, ab = perm[a + 1] + zi;
  const int b = perm[xi + 1] + yi, ba = perm[b] + zi, bb = perm[b + 1] + zi;
  return lerp(w,
              lerp(v, lerp(u, grad(perm[aa], x, y, z), grad(perm[ba], x - 1, y, z)),
                   lerp(u, grad(perm[ab], x, y - 1, z), grad(perm[bb], x - 1, y - 1, z))),
              lerp(v, lerp(u, grad(perm[aa + 1], x, y, z - 1), grad(perm[ba + 1], x - 1, y, z - 1)),
                   lerp(u, grad(perm[ab + 1], x, y - 1, z - 1), grad(perm[bb + 1], x - 1, y - 1, z - 1))));
}

double noise(const Vec3& p) {
  const double n = 0.5 + noise_gain * gradient_noise(p);
  return n < 0 ? 0 : (n > 1 ? 1 : n);
}

Vec3 vector_noise(const Vec3& p) {
  // Offsets far apart compared with the feature size decorrelate the three components.
  return {gradient_noise(p), gradient_noise(p + Vec3(31.416, -47.853, 12.679)),
          gradient_noise(p + Vec3(-93.989, 27.354, 51.733))};
}

double turbulence(const Vec3& p, const TurbulenceParams& params) {
  double sum = 0, weight = 1;
  Vec3 q = p;
  for (int k = 0; k < params.octaves; ++k) {
    sum += weight * std::abs(gradient_noise(q));
    weight *= params.omega;
    q = q * params.lambda;
  }
  return sum;
}

Vec3 vector_turbulence(const Vec3& p, const TurbulenceParams& params) {
  Vec3 sum{0, 0, 0};
  double weight = 1;
  Vec3 q = p;
  for (int k = 0; k < params.octaves; ++k) {
    sum = sum + vector_noise(q) * weight;
    weight *= params.omega;
    q = q * params.lambda;
  }
  return sum;
}

Vec3 cell_point(long long i, long long j, long long k, unsigned salt) {
  std::uint64_t h = mix64(static_cast<std::uint64_t>(i) * 0x8da6b343ULL ^ mix64(static_cast<std::uint64_t>(j) * 0xd8163841ULL ^
                                                                                 mix64(static_cast<std::uint64_t>(k) + salt)));
  constexpr double to_unit = 1.0 / 2097152.0;  // 21 bits per coordinate
  const double x = static_cast<double>(h & 0x1fffff) * to_unit;
  const double y = static_cast<double>((h >> 21) & 0x1fffff) * to_unit;
  const double z = static_cast<double>((h >> 42) & 0x1fffff) * to_unit;
  return {x, y, z};
}

}  // namespace solidray
