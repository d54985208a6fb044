// solidray-embree-floor: the ceiling solidray's traversal can reach on this machine.
//
// Usage: solidray-embree-floor SCENE.pov [-W 800] [-H 600] [--threads 2] [--runs 5]
//
// For the scene's camera rays and one shadow ray per (non-shadowless) light at every hit,
// it times the bare queries through the scene's Embree scene — closest hit, then occlusion —
// with no shading, no textures and no image, and then the full render of the same scene at
// the same size, alternating the two. It prints the medians, the ratio render / floor, and
// the ratio of the times per ray. (Reflection and refraction rays are not part of the floor:
// the floor is the primary and shadow rays every renderer of the scene must trace; for
// scenes with mirrors or glass the per-ray ratio is the comparable one.) Camera rays go
// through Embree in the renderer's 4 × 2 packets.

#include <fmt/format.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <optional>
#include <span>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

#include "render/renderer.hpp"
#include "scene/parser.hpp"

using namespace solidray;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Traces the camera rays — in the renderer's packets of 4 × 2 pixels, EmbreeScene::closest_hits —
// and the shadow rays at their hits; returns the number of rays.
std::uint64_t trace_floor(const Scene& scene, int width, int height) {
  constexpr int packet_width = 4, packet_height = 2;
  std::atomic<std::uint64_t> rays{0};
  tbb::parallel_for(0, (height + packet_height - 1) / packet_height, [&](int row) {
    std::uint64_t local = 0;
    std::array<Ray, EmbreeScene::packet_size> camera;
    std::array<std::optional<Hit>, EmbreeScene::packet_size> hits;
    const int y0 = row * packet_height, y1 = std::min(y0 + packet_height, height);
    for (int x0 = 0; x0 < width; x0 += packet_width) {
      std::size_t n = 0;
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < std::min(x0 + packet_width, width); ++x)
          camera[n++] = scene.camera.ray_through(x + 0.5, y + 0.5, width, height);
      local += n;
      scene.accel->closest_hits(std::span<const Ray>(camera.data(), n), 0.0, std::span(hits.data(), n));
      for (std::size_t i = 0; i < n; ++i) {
        if (!hits[i]) continue;
        const Ray& ray = camera[i];
        const Vec3 p = ray.at(hits[i]->t);
        Vec3 normal = surface_normal(ray, *hits[i]);
        if (dot(normal, ray.direction) > 0) normal = -normal;
        const Vec3 from = p + normal * (1e-9 * std::max(1.0, max_component(abs(p))));
        for (const auto& light : scene.lights) {
          if (light.shadowless || dot(normal, light.position - p) <= 0) continue;
          ++local;
          scene.accel->occluded({from, light.position - from}, 0.0, 1.0);
        }
      }
    }
    rays += local;
  });
  return rays.load();
}

}  // namespace

int main(int argc, char** argv) {
  std::string scene_path;
  int width = 800, height = 600, threads = 2, runs = 5;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&] { return i + 1 < argc ? std::atoi(argv[++i]) : 0; };
    if (a == "-W") width = value();
    else if (a == "-H") height = value();
    else if (a == "--threads") threads = value();
    else if (a == "--runs") runs = value();
    else scene_path = a;
  }
  if (scene_path.empty() || width <= 0 || height <= 0 || threads <= 0 || runs <= 0) {
    fmt::print(stderr, "usage: solidray-embree-floor SCENE.pov [-W 800] [-H 600] [--threads 2] [--runs 5]\n");
    return 64;
  }
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  ParseOptions options;
  options.image_width = width;
  options.image_height = height;
  const Scene scene = build_scene(parse_scene_file(scene_path, options));
  std::vector<double> floor_s, render_s;
  std::uint64_t floor_rays = 0, render_rays = 0;
  for (int run = 0; run < runs; ++run) {
    auto start = std::chrono::steady_clock::now();
    floor_rays = trace_floor(scene, width, height);
    floor_s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    start = std::chrono::steady_clock::now();
    RenderOptions render_options;
    render_options.width = width;
    render_options.height = height;
    render_rays = render(scene, render_options).rays.total();
    render_s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  const double f = median(floor_s), r = median(render_s);
  // Scenes with mirrors and glass trace more rays than the floor (reflected and transmitted
  // ones); the time per ray compares like with like there.
  const double per_ray = (r / double(render_rays)) / (f / double(floor_rays));
  fmt::print("{}: floor {:.3f}s ({} rays, {:.2f} Mrays/s), render {:.3f}s ({} rays), render/floor {:.2f}, per ray {:.2f}\n",
             scene_path, f, floor_rays, floor_rays / f / 1e6, r, render_rays, r / f, per_ray);
  return 0;
}
