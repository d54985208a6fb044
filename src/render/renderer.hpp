#pragma once

#include <atomic>
#include <cstdint>

#include "render/film.hpp"
#include "render/ray_counters.hpp"
#include "scene/scene.hpp"

namespace solidray {

struct RenderOptions {
  int width = 800;
  int height = 600;
  // Optional: advanced by the number of pixels finished (for a progress display), and a
  // flag that stops the render early when set (Ctrl-C). Both may be null.
  std::atomic<std::int64_t>* pixels_done = nullptr;
  const std::atomic<bool>* cancel = nullptr;
};

struct RenderResult {
  Film film;
  RayCounters rays;
  bool cancelled = false;
};

// Renders the scene in square tiles on the oneTBB thread pool (its size is set by the
// caller, e.g. with tbb::global_control). Every pixel depends only on the scene and its
// position, so the film is the same for any thread count or schedule.
// Throws std::runtime_error if tracing failed (the film is then not usable).
RenderResult render(const Scene& scene, const RenderOptions& options);

}  // namespace solidray
