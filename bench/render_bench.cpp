// Cost of shading one hit and of rendering a small frame.
#include <benchmark/benchmark.h>

#include "render/renderer.hpp"
#include "render/shading.hpp"
#include "bench_scenes.hpp"

namespace solidray {
namespace {

using bench::spheres_on_a_plane;

void BM_ShadeOneHit(benchmark::State& state) {
  const Scene scene = build_scene(spheres_on_a_plane(100));
  const Ray ray = scene.camera.ray_through(400, 300, 800, 600).value();
  const auto hit = scene.accel->closest_hit(ray, 0, 1e30);
  RayCounters counters;
  for (auto _ : state) benchmark::DoNotOptimize(shade_hit(scene, ray, *hit, counters));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ShadeOneHit);

void BM_RenderFrame(benchmark::State& state) {
  const Scene scene = build_scene(spheres_on_a_plane(100));
  const RenderOptions options{200, 150};
  for (auto _ : state) benchmark::DoNotOptimize(render(scene, options).rays.total());
  state.SetItemsProcessed(state.iterations() * options.width * options.height);
}
BENCHMARK(BM_RenderFrame)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace solidray

namespace solidray {
namespace {

// Encoding an 800×600 film to 8-bit sRGB (before the PNG encoder runs).
void BM_EncodeFilm(benchmark::State& state) {
  Film film(800, 600);
  for (std::size_t i = 0; i < film.pixels.size(); ++i) film.pixels[i] = Color((i % 997) / 996.0, (i % 13) / 12.0, 0.3);
  const OutputEncoding encoding{true, 1.0};
  for (auto _ : state) benchmark::DoNotOptimize(encode_film(film, encoding).samples.data());
  state.SetItemsProcessed(state.iterations() * film.pixels.size());
}
BENCHMARK(BM_EncodeFilm)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace solidray
