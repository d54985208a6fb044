// solidray-embree-floor: the ceiling solidray's traversal can reach on this machine.
//
// Usage: solidray-embree-floor SCENE.pov [-W 800] [-H 600] [--threads 2] [--runs 5]
//
// For the scene's camera rays and one shadow ray per (non-shadowless) light at every hit,
// it times the bare queries through the scene's Embree scene — closest hit, then occlusion —
// with no shading, no textures and no image, and then the full render of the same scene at
// the same size, alternating the two. It prints the medians and the ratio render / floor.
// (Reflection and refraction rays are not part of the floor: the floor is the primary and
// shadow rays every renderer of the scene must trace.)

#include <fmt/format.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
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

// Traces the camera rays and the shadow rays at their hits; returns the number of rays.
std::uint64_t trace_floor(const Scene& scene, int width, int height) {
  std::atomic<std::uint64_t> rays{0};
  tbb::parallel_for(0, height, [&](int y) {
    std::uint64_t local = 0;
    for (int x = 0; x < width; ++x) {
      const Ray ray = scene.camera.ray_through(x + 0.5, y + 0.5, width, height);
      ++local;
      const auto hit = scene.accel->closest_hit(ray, 0.0, std::numeric_limits<double>::infinity());
      if (!hit) continue;
      const Vec3 p = ray.at(hit->t);
      Vec3 n = surface_normal(ray, *hit);
      if (dot(n, ray.direction) > 0) n = -n;
      const Vec3 from = p + n * (1e-9 * std::max(1.0, max_component(abs(p))));
      for (const auto& light : scene.lights) {
        if (light.shadowless || dot(n, light.position - p) <= 0) continue;
        ++local;
        scene.accel->occluded({from, light.position - from}, 0.0, 1.0);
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
  fmt::print("{}: floor {:.3f}s ({} rays, {:.2f} Mrays/s), render {:.3f}s ({} rays), render/floor {:.2f}\n",
             scene_path, f, floor_rays, floor_rays / f / 1e6, r, render_rays, r / f);
  return 0;
}
