// solidray-embree-floor: the ceiling solidray's traversal can reach on this machine.
//
// Usage: solidray-embree-floor SCENE.pov [-W 800] [-H 600] [--threads 2] [--runs 5]
//
// For the scene's camera rays and one shadow ray per (non-shadowless) light at every hit,
// it times the bare queries through the scene's Embree scene — closest hit, then occlusion —
// with no shading, no textures and no image, and then the full render of the same scene at
// the same size, alternating them. Camera rays go through Embree in the renderer's 4 × 2
// packets. It also records every query one render makes of the Embree scene (reflected and
// transmitted rays, and the crossing-by-crossing shadow queries through transparent objects,
// included) and replays them with no shading: "the render's queries" is the floor for
// exactly the render's rays, and render/queries what shading and the renderer add to it.
// It prints the medians and both ratios.

#include <fmt/format.h>
#include <tbb/enumerable_thread_specific.h>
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

#include "core/error.hpp"
#include "render/renderer.hpp"
#include "render/shadow_ray.hpp"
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
          camera[n++] = scene.camera.ray_through(x + 0.5, y + 0.5, width, height).value();
      local += n;
      scene.accel->closest_hits(std::span<const Ray>(camera.data(), n), 0.0, std::span(hits.data(), n));
      // The shadow rays of the packet's hits, one packet per light (as the renderer traces them).
      std::array<Vec3, EmbreeScene::packet_size> points, normals, froms;
      for (std::size_t i = 0; i < n; ++i) {
        if (!hits[i]) continue;
        const Ray& ray = camera[i];
        points[i] = ray.at(hits[i]->t);
        normals[i] = surface_normal(ray, *hits[i]);
        if (dot(normals[i], ray.direction) > 0) normals[i] = -normals[i];
        froms[i] = points[i] + normals[i] * (1e-9 * std::max(1.0, max_component(abs(points[i]))));
      }
      for (const auto& light : scene.lights) {
        if (light.shadowless) continue;
        std::array<Ray, EmbreeScene::packet_size> shadow;
        std::array<double, EmbreeScene::packet_size> t_min{}, t_max{};
        std::uint32_t lanes = 0;
        for (std::size_t i = 0; i < n; ++i) {
          if (!hits[i] || dot(normals[i], light.position - points[i]) <= 0) continue;
          shadow[i] = Ray{froms[i], light.position - froms[i]};
          const ShadowInterval span = shadow_interval(length(shadow[i].direction));
          if (span.empty()) continue;
          t_min[i] = span.t_min;
          t_max[i] = span.t_max;
          lanes |= 1u << i;
          ++local;
        }
        const Shape* no_hint = nullptr;
        if (lanes) scene.accel->occluded_lanes(std::span<const Ray>(shadow.data(), n), lanes, t_min, t_max, no_hint);
      }
    }
    rays += local;
  });
  return rays.load();
}

// Keeps each thread's queries in the order that thread made them.
class PerThreadLog final : public QueryRecorder {
 public:
  void record(const RecordedQuery& query) override { logs_.local().push_back(query); }
  std::vector<std::vector<RecordedQuery>> take() {
    std::vector<std::vector<RecordedQuery>> all;
    for (auto& log : logs_) all.push_back(std::move(log));
    logs_.clear();
    return all;
  }

 private:
  tbb::enumerable_thread_specific<std::vector<RecordedQuery>> logs_;
};

// Makes the recorded queries again, each thread's log as one task, packet lanes as their
// packets; returns the number of queries.
std::uint64_t replay(const Scene& scene, const std::vector<std::vector<RecordedQuery>>& logs) {
  std::atomic<std::uint64_t> count{0};
  tbb::parallel_for(std::size_t(0), logs.size(), [&](std::size_t k) {
    const auto& log = logs[k];
    std::array<Ray, EmbreeScene::packet_size> rays;
    std::array<std::optional<Hit>, EmbreeScene::packet_size> hits;
    for (std::size_t i = 0; i < log.size();) {
      const RecordedQuery& q = log[i];
      if (q.kind == RecordedQuery::Kind::packet_lane) {
        std::size_t n = 0;
        do rays[n++] = log[i++].ray;
        while (i < log.size() && n < rays.size() && log[i].kind == RecordedQuery::Kind::packet_lane && log[i].lane != 0);
        scene.accel->closest_hits(std::span<const Ray>(rays.data(), n), q.t_min, std::span(hits.data(), n));
        continue;
      }
      if (q.kind == RecordedQuery::Kind::occluded_lane) {
        std::uint32_t lanes = 0;
        std::array<double, EmbreeScene::packet_size> t_min{}, t_max{};
        do {
          const RecordedQuery& lane = log[i++];
          rays[lane.lane] = lane.ray;
          t_min[lane.lane] = lane.t_min;
          t_max[lane.lane] = lane.t_max;
          lanes |= 1u << lane.lane;
        } while (i < log.size() && log[i].kind == RecordedQuery::Kind::occluded_lane && !log[i].first_of_packet);
        const Shape* no_hint = nullptr;
        scene.accel->occluded_lanes(rays, lanes, t_min, t_max, no_hint);
        continue;
      }
      if (q.kind == RecordedQuery::Kind::occluded)
        scene.accel->occluded(q.ray, q.t_min, q.t_max);
      else
        scene.accel->closest_hit(q.ray, q.t_min, q.t_max,
                                 q.kind == RecordedQuery::Kind::closest ? EmbreeScene::HitFilter::all
                                                                        : EmbreeScene::HitFilter::transmitting_shadow_casters);
      ++i;
    }
    count += log.size();
  });
  return count.load();
}

// Parses and builds the scene, then times the floor, the replayed queries and the render.
int measure(const std::string& scene_path, int width, int height, int threads, int runs);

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
  try {
    return measure(scene_path, width, height, threads, runs);
  } catch (const InputError& e) {  // a scene that does not parse: the renderer's diagnostic
    fmt::print(stderr, "{}", format_error(e));
  } catch (const std::exception& e) {
    fmt::print(stderr, "solidray-embree-floor: error: {}\n", e.what());
  }
  return 1;
}

namespace {

int measure(const std::string& scene_path, int width, int height, int threads, int runs) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  ParseOptions options;
  options.image_width = width;
  options.image_height = height;
  Scene scene = build_scene(parse_scene_file(scene_path, options));
  RenderOptions render_options;
  render_options.width = width;
  render_options.height = height;
  // The render's own queries, recorded once (not timed).
  PerThreadLog log;
  scene.accel->record_queries(&log);
  render(scene, render_options);
  scene.accel->record_queries(nullptr);
  const auto recorded = log.take();

  std::vector<double> floor_s, replay_s, render_s;
  std::uint64_t floor_rays = 0, queries = 0, render_rays = 0;
  auto seconds_since = [](auto start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  for (int run = 0; run < runs; ++run) {
    auto start = std::chrono::steady_clock::now();
    floor_rays = trace_floor(scene, width, height);
    floor_s.push_back(seconds_since(start));
    start = std::chrono::steady_clock::now();
    queries = replay(scene, recorded);
    replay_s.push_back(seconds_since(start));
    start = std::chrono::steady_clock::now();
    render_rays = render(scene, render_options).rays.total();
    render_s.push_back(seconds_since(start));
  }
  const double f = median(floor_s), q = median(replay_s), r = median(render_s);
  fmt::print("{}: floor {:.3f}s ({} rays, {:.2f} Mrays/s); the render's {} queries {:.3f}s; render {:.3f}s ({} rays), "
             "render/floor {:.2f}, render/queries {:.2f}\n",
             scene_path, f, floor_rays, floor_rays / f / 1e6, queries, q, r, render_rays, r / f, r / q);
  return 0;
}

}  // namespace
