// CSG with many children: a golf ball (the unit sphere minus N dimple spheres) at N = 100,
// 1,000 and 10,000. The per-ray cost must grow much more slowly than N: the node's BVH over
// its cutters leaves only the few dimples near the ray to evaluate.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/span_algebra.hpp"
#include "geometry/box.hpp"
#include "geometry/clipped.hpp"
#include "geometry/csg.hpp"
#include "geometry/plane.hpp"
#include "geometry/quadric.hpp"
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

// bench/scenes/quadrics.pov's shape: a hyperboloid clipped by a box, turned and moved as
// the scene's are. The clip region is a one-child intersection.
std::unique_ptr<Clipped> clipped_hyperboloid() {
  const Transform placed = Transform::rotate_degrees({-12, 70, 0}).then(Transform::translate({0, 0.1, 0}));
  std::vector<std::unique_ptr<Shape>> clips;
  clips.push_back(std::make_unique<Box>(Vec3(-0.8, 0, -0.8), Vec3(0.8, 1.8, 0.8), placed));
  return std::make_unique<Clipped>(std::make_unique<Quadric>(Vec3(1, -1, 1), Vec3(0), Vec3(0), -0.15, placed),
                                   std::move(clips));
}

// Rays from (0, 6, −12) towards random points of the clipped shape's box: about half hit.
std::vector<Ray> rays_at(const Bounds3& box, int count) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Ray> rays;
  const Vec3 eye{0, 6, -12};
  for (int i = 0; i < count; ++i) {
    const Vec3 target{box.lo.x + u(rng) * (box.hi.x - box.lo.x), box.lo.y + u(rng) * (box.hi.y - box.lo.y),
                      box.lo.z + u(rng) * (box.hi.z - box.lo.z)};
    rays.push_back({eye, normalize(target - eye)});
  }
  return rays;
}

void BM_ClippedQuadric(benchmark::State& state) {
  const auto shape = clipped_hyperboloid();
  const auto rays = rays_at(shape->bounds(), 4096);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(shape->intersect(rays[i++ & 4095], 0, inf));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ClippedQuadric);

// The golf tee's stem: an infinite cylinder (quadric) between two half-spaces.
void BM_CylinderBetweenPlanes(benchmark::State& state) {
  std::vector<std::unique_ptr<Shape>> parts;
  parts.push_back(std::make_unique<Quadric>(Vec3(1, 0, 1), Vec3(0), Vec3(0), -0.09 * 0.09));
  parts.push_back(std::make_unique<Plane>(Vec3(0, 1, 0), 0.75));
  parts.push_back(std::make_unique<Plane>(Vec3(0, -1, 0), -0.25));
  const Csg stem(CsgOperation::intersection, std::move(parts));
  const auto rays = rays_at(stem.bounds(), 4096);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(stem.intersect(rays[i++ & 4095], 0, inf));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CylinderBetweenPlanes);

// Three nested scratch-list leases, as a difference's nearest-hit query takes.
void BM_ScratchLeases(benchmark::State& state) {
  for (auto _ : state) {
    ScratchSpans a, b, c;
    benchmark::DoNotOptimize(&*a);
    benchmark::DoNotOptimize(&*b);
    benchmark::DoNotOptimize(&*c);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ScratchLeases);

}  // namespace
}  // namespace solidray
