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

// The dot product of one of Perlin's 12 edge gradients (chosen by the hash) with (x, y, z).
constexpr double grad(int hash, double x, double y, double z) {
  const int h = hash & 15;
  const double u = h < 8 ? x : y;
  const double v = h < 4 ? y : (h == 12 || h == 14 ? x : z);
  return ((h & 1) ? -u : u) + ((h & 2) ? -v : v);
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

double gradient_noise(const Vec3& p) {
  if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))) return 0;
  // Points far from the origin lose precision in floor/fraction; the lattice wraps anyway.
  const double fx = std::floor(p.x), fy = std::floor(p.y), fz = std::floor(p.z);
  const int xi = lattice(fx), yi = lattice(fy), zi = lattice(fz);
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
