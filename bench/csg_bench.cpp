// CSG with many children: a golf ball (the unit sphere minus N dimple spheres) at N = 100,
// 1,000 and 10,000. The per-ray cost must grow much more slowly than N: the node's BVH over
// its cutters leaves only the few dimples near the ray to evaluate.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>

#include "geometry/csg.hpp"
#include "geometry/sphere.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// Dimples of radius 1.2/√N on a Fibonacci lattice, sunk half a radius deep: they cover
// about the same share of the ball at every N and never overlap.
std::unique_ptr<Csg> golf_ball(int n) {
  const double r = 1.2 / std::sqrt(static_cast<double>(n));
  const double golden = std::numbers::pi * (3 - std::sqrt(5.0));
  std::vector<std::unique_ptr<Shape>> children;
  children.push_back(std::make_unique<Sphere>(Vec3(0), 1));
  for (int i = 0; i < n; ++i) {
    const double y = 1 - (i + 0.5) * 2.0 / n, s = std::sqrt(1 - y * y);
    const Vec3 p(s * std::cos(golden * i), y, s * std::sin(golden * i));
    children.push_back(std::make_unique<Sphere>(p * (1 + 0.5 * r), r));
  }
  return std::make_unique<Csg>(CsgOperation::difference, std::move(children));
}

// Camera-like rays from z = -4 through random points of the ball's silhouette square.
std::vector<Ray> camera_rays(int count) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.1, 1.1);
  std::vector<Ray> rays;
  for (int i = 0; i < count; ++i) rays.push_back({{0, 0, -4}, normalize(Vec3(u(rng), u(rng), 4))});
  return rays;
}

void BM_GolfBallClosestHit(benchmark::State& state) {
  const auto ball = golf_ball(static_cast<int>(state.range(0)));
  const auto rays = camera_rays(4096);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(ball->intersect(rays[i++ & 4095], 0, inf));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_GolfBallClosestHit)->Arg(100)->Arg(1000)->Arg(10000);

void BM_GolfBallSpans(benchmark::State& state) {
  const auto ball = golf_ball(static_cast<int>(state.range(0)));
  const auto rays = camera_rays(4096);
  SpanList spans;
  std::size_t i = 0;
  for (auto _ : state) {
    spans.clear();
    ball->spans(rays[i++ & 4095], spans);
    benchmark::DoNotOptimize(spans.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_GolfBallSpans)->Arg(100)->Arg(1000)->Arg(10000);

// Shadow rays start on the surface and leave the ball: the answer is usually known after
// the first base span.
void BM_GolfBallFromSurface(benchmark::State& state) {
  const auto ball = golf_ball(static_cast<int>(state.range(0)));
  const auto rays = camera_rays(4096);
  std::vector<Ray> shadow_rays;
  for (const Ray& r : rays)
    if (auto hit = ball->intersect(r, 0, inf)) shadow_rays.push_back({r.at(hit->t), normalize(Vec3(1, 2, -1))});
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(ball->intersect(shadow_rays[i++ % shadow_rays.size()], 1e-6, inf));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_GolfBallFromSurface)->Arg(100)->Arg(1000)->Arg(10000);

}  // namespace
}  // namespace solidray
