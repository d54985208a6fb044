// The noise every noise pattern (bozo, granite, wrinkles, turbulence warps, media densities)
// is built from: ns per lattice-noise value at points spread over many lattice cells.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "scene/noise.hpp"

namespace solidray {
namespace {

std::vector<Vec3> spread_points() {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-50, 50);
  std::vector<Vec3> points(4096);
  for (Vec3& p : points) p = Vec3(u(rng), u(rng), u(rng));
  return points;
}

void BM_GradientNoise(benchmark::State& state) {
  const std::vector<Vec3> points = spread_points();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(gradient_noise(points[i++ & 4095]));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_GradientNoise);

void BM_Turbulence(benchmark::State& state) {
  const std::vector<Vec3> points = spread_points();
  const TurbulenceParams params;  // six octaves
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(vector_turbulence(points[i++ & 4095], params));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Turbulence);

}  // namespace
}  // namespace solidray
