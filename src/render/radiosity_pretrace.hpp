#pragma once

#include <atomic>
#include <vector>

#include "core/vec3.hpp"
#include "render/radiosity.hpp"
#include "render/ray_counters.hpp"
#include "scene/scene.hpp"

namespace solidray {

struct PhotonLighting;

// A render's radiosity: the irradiance cache its pretrace passes fill (radiosity.hpp
// describes the passes and why their result does not depend on the thread count), and the
// final pass that reads it. For a scene with radiosity only.
class RadiosityRender {
 public:
  // Runs the pretrace passes for an image of width × height on the oneTBB pool, counting
  // their rays into `counters`; stops early (an incomplete cache) once `cancel` is set.
  RadiosityRender(const Scene& scene, int width, int height, RayCounters& counters,
                  const std::atomic<bool>* cancel = nullptr, const PhotonLighting* photons = nullptr);
  RadiosityRender(const RadiosityRender&) = delete;
  RadiosityRender& operator=(const RadiosityRender&) = delete;

  const RadiosityPass& final_pass() const { return final_; }
  const IrradianceCache& cache() const { return cache_; }
  int passes() const { return passes_; }

 private:
  std::vector<std::vector<Vec3>> directions_;  // per bounce
  IrradianceCache cache_;
  RadiosityPass final_;
  int passes_ = 0;
};

}  // namespace solidray
