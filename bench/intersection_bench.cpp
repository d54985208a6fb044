// Cost of single intersection tests, per ray (hit and miss), and of the root solver.
#include <benchmark/benchmark.h>

#include <random>

#include "accel/embree_scene.hpp"
#include "core/roots.hpp"
#include "geometry/plane.hpp"
#include "geometry/sphere.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

std::vector<Ray> rays_towards(const Vec3& target, double spread, int n) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-spread, spread);
  std::vector<Ray> rays;
  for (int i = 0; i < n; ++i) rays.push_back({{0, 0, -10}, normalize(target + Vec3(u(rng), u(rng), 0) - Vec3(0, 0, -10))});
  return rays;
}

void BM_SphereHit(benchmark::State& state) {
  const Sphere s({0, 0, 0}, 1, Transform::rotate_degrees({10, 20, 30}));
  const auto rays = rays_towards({0, 0, 0}, 0.5, 1024);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(s.intersect(rays[i++ & 1023], 0, inf));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SphereHit);

void BM_SphereMiss(benchmark::State& state) {
  const Sphere s({0, 0, 0}, 1);
  const auto rays = rays_towards({5, 5, 0}, 0.5, 1024);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(s.intersect(rays[i++ & 1023], 0, inf));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SphereMiss);

void BM_PlaneHit(benchmark::State& state) {
  const Plane p({0, 1, 0}, -1);
  const auto rays = rays_towards({0, -3, 0}, 0.5, 1024);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(p.intersect(rays[i++ & 1023], 0, inf));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PlaneHit);

void BM_SolveQuadratic(benchmark::State& state) {
  double roots[2];
  double b = -3;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solve_quadratic(1, b, 2, roots));
    b -= 1e-9;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SolveQuadratic);

// Embree closest-hit and occlusion queries through user geometry over N random spheres.
struct SphereField {
  std::vector<std::unique_ptr<Sphere>> spheres;
  std::unique_ptr<EmbreeScene> scene;
  explicit SphereField(int n) {
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> u(-10, 10);
    std::vector<const Shape*> shapes;
    for (int i = 0; i < n; ++i) {
      spheres.push_back(std::make_unique<Sphere>(Vec3(u(rng), u(rng), u(rng)), 0.3));
      shapes.push_back(spheres.back().get());
    }
    scene = std::make_unique<EmbreeScene>(shapes);
  }
};

void BM_EmbreeClosestHit(benchmark::State& state) {
  const SphereField field(static_cast<int>(state.range(0)));
  const auto rays = rays_towards({0, 0, 0}, 10, 4096);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(field.scene->closest_hit(rays[i++ & 4095], 0, inf));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EmbreeClosestHit)->Arg(1)->Arg(1000)->Arg(100000);

void BM_EmbreeOccluded(benchmark::State& state) {
  const SphereField field(static_cast<int>(state.range(0)));
  const auto rays = rays_towards({0, 0, 0}, 10, 4096);
  std::size_t i = 0;
  for (auto _ : state) {
    const Ray& r = rays[i++ & 4095];
    benchmark::DoNotOptimize(field.scene->occluded({r.origin, r.direction * 20.0}, 0, 1));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EmbreeOccluded)->Arg(1000);

}  // namespace
}  // namespace solidray
