#include "render/radiosity_pretrace.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <xmmintrin.h>
#include <pmmintrin.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <mutex>

#include "render/shading.hpp"

namespace solidray {

RadiosityRender::RadiosityRender(const Scene& scene, int width, int height, RayCounters& counters,
                                 const std::atomic<bool>* cancel, const PhotonLighting* photons)
    : cache_(scene.radiosity->error_bound) {
  const RadiositySettings& settings = *scene.radiosity;
  for (int depth = 0; depth < settings.recursion_limit; ++depth)
    directions_.push_back(cosine_directions(bounce_count(settings.count, depth)));
  final_ = RadiosityPass{&settings, &cache_, directions_, settings.error_bound, false, scene.camera.eye};
  RadiosityPass pretrace = final_;
  pretrace.pretrace = true;
  pretrace.error_bound = settings.error_bound * settings.low_error_factor;

  // Block sizes pretrace_start, /2, /4, … down to pretrace_end (fractions of the image's
  // larger side), no finer than a pixel and at most 16 passes.
  const double side = std::max(width, height);
  tbb::enumerable_thread_specific<RayCounters> thread_counters;
  std::exception_ptr failure;
  std::mutex failure_mutex;
  for (double block = settings.pretrace_start; passes_ < 16 && block >= settings.pretrace_end * (1 - 1e-9); block /= 2) {
    if (cancel && cancel->load(std::memory_order_relaxed)) break;
    const double step = std::max(1.0, block * side);
    const int nx = std::max(1, int(std::ceil(width / step))), ny = std::max(1, int(std::ceil(height / step)));
    // Each grid point's new samples in its own list, added to the cache in grid order after
    // its batch. The batches are fixed runs of grid points, 1, 2, 4, … up to 64 long: the
    // first points fill the cache for the rest (most of all the deeper bounces, whose
    // samples lie anywhere in the scene), and the boundaries do not depend on the threads.
    const int points = nx * ny;
    std::vector<IrradianceCache> found;
    for (int begin = 0, batch = 1; begin < points; begin += batch, batch = std::min(2 * batch, 64)) {
      if (cancel && cancel->load(std::memory_order_relaxed)) break;
      const int end = std::min(begin + batch, points);
      found.assign(std::size_t(end - begin), IrradianceCache(settings.error_bound));
      tbb::parallel_for(begin, end, [&](int i) {
        _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);  // as the tiles: Embree asks for it
        _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
        try {  // no exception may escape a TBB task
          const double x = std::min((i % nx + 0.5) * step, width - 0.5);
          const double y = std::min((i / nx + 0.5) * step, height - 0.5);
          if (const std::optional<Ray> ray = scene.camera.ray_through(x, y, width, height))
            trace(scene, *ray, thread_counters.local(), nullptr,
                  IndirectLighting{&pretrace, &found[std::size_t(i - begin)], photons});
        } catch (...) {
          std::lock_guard lock(failure_mutex);
          if (!failure) failure = std::current_exception();
        }
      });
      if (failure) std::rethrow_exception(failure);
      for (const IrradianceCache& samples : found) cache_.add(samples.samples());
    }
    ++passes_;
    if (step <= 1.0) break;
  }
  for (const RayCounters& c : thread_counters) counters += c;
}

}  // namespace solidray
