#include "render/renderer.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <xmmintrin.h>
#include <pmmintrin.h>

#include <algorithm>
#include <exception>
#include <mutex>

#include "render/shading.hpp"

namespace solidray {

namespace {
constexpr int tile_size = 16;
}  // namespace

RenderResult render(const Scene& scene, const RenderOptions& options) {
  RenderResult result{Film(options.width, options.height), {}, false};
  const int tiles_x = (options.width + tile_size - 1) / tile_size;
  const int tiles_y = (options.height + tile_size - 1) / tile_size;
  tbb::enumerable_thread_specific<RayCounters> counters;
  std::exception_ptr failure;
  std::mutex failure_mutex;
  std::atomic<bool> stop{false};

  tbb::parallel_for(0, tiles_x * tiles_y, [&](int tile) {
    if (stop.load(std::memory_order_relaxed)) return;
    if (options.cancel && options.cancel->load(std::memory_order_relaxed)) {
      stop = true;
      return;
    }
    // Embree asks for flush-to-zero and denormals-are-zero on every tracing thread.
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
    RayCounters& local = counters.local();
    const int x0 = (tile % tiles_x) * tile_size, y0 = (tile / tiles_x) * tile_size;
    const int x1 = std::min(x0 + tile_size, options.width), y1 = std::min(y0 + tile_size, options.height);
    try {  // no exception may escape a TBB task
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
          const Ray ray = scene.camera.ray_through(x + 0.5, y + 0.5, options.width, options.height);
          result.film.at(x, y) = trace(scene, ray, local);
        }
    } catch (...) {
      std::lock_guard lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      stop = true;
    }
    if (options.pixels_done) *options.pixels_done += std::int64_t(x1 - x0) * (y1 - y0);
  });

  if (failure) std::rethrow_exception(failure);
  for (const RayCounters& c : counters) result.rays += c;
  result.cancelled = stop.load() && !failure;
  return result;
}

}  // namespace solidray
