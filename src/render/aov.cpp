#include "render/aov.hpp"

#include <tbb/parallel_for.h>
#include <xmmintrin.h>
#include <pmmintrin.h>

#include <exception>
#include <limits>
#include <mutex>

#include "render/sky.hpp"

namespace solidray {

namespace {

struct FirstHit {
  Color albedo;
  Vec3 normal;  // 0 for a miss
  double distance = std::numeric_limits<double>::infinity();
};

FirstHit first_hit(const Scene& scene, const Ray& ray) {
  FirstHit result;
  const auto hit = scene.accel->closest_hit(ray, 0.0, std::numeric_limits<double>::infinity());
  if (!hit) {
    result.albedo = sky_colour(scene, ray.direction);
    return result;
  }
  const Vec3 p = ray.at(hit->t);
  result.albedo = scene.materials[hit->shape->attributes.material].pigment.at(p).rgb;
  Vec3 n = surface_normal(ray, *hit);
  if (dot(n, ray.direction) > 0) n = -n;
  result.normal = n;
  result.distance = hit->t * length(ray.direction);
  return result;
}

}  // namespace

AovImages render_aovs(const Scene& scene, const RenderOptions& options, const AovRequest& request) {
  AovImages images;
  const int w = options.width, h = options.height;
  if (request.albedo) images.albedo.emplace(w, h, std::vector<std::string>{"R", "G", "B"});
  if (request.normal) images.normal.emplace(w, h, std::vector<std::string>{"R", "G", "B"});
  if (request.depth) images.depth.emplace(w, h, std::vector<std::string>{"Z"});
  if (!request.albedo && !request.normal && !request.depth) return images;
  const int n = options.antialiasing.enabled ? options.antialiasing.depth : std::max(1, options.samples);
  std::exception_ptr failure;
  std::mutex failure_mutex;

  tbb::parallel_for(0, h, [&](int y) {
    if (options.cancel && options.cancel->load(std::memory_order_relaxed)) return;
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);  // as the renderer does for Embree
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
    try {  // no exception may escape a TBB task
      for (int x = 0; x < w; ++x) {
        const FirstHit centre = first_hit(scene, scene.camera.ray_through(x + 0.5, y + 0.5, w, h));
        Color albedo = centre.albedo;
        Vec3 normal = centre.normal;
        if (n > 1 && (request.albedo || request.normal)) {
          albedo = Color(0.0);
          normal = Vec3{0, 0, 0};
          for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
              const FirstHit s = first_hit(scene, scene.camera.ray_through(x + (i + 0.5) / n, y + (j + 0.5) / n, w, h));
              albedo += s.albedo;
              normal = normal + s.normal;
            }
          albedo *= 1.0 / (n * n);
          normal = normal * (1.0 / (n * n));
        }
        if (images.albedo) {
          images.albedo->at(x, y, 0) = float(albedo.r);
          images.albedo->at(x, y, 1) = float(albedo.g);
          images.albedo->at(x, y, 2) = float(albedo.b);
        }
        if (images.normal) {
          images.normal->at(x, y, 0) = float(normal.x);
          images.normal->at(x, y, 1) = float(normal.y);
          images.normal->at(x, y, 2) = float(normal.z);
        }
        if (images.depth) images.depth->at(x, y, 0) = float(centre.distance);
      }
    } catch (...) {
      std::lock_guard lock(failure_mutex);
      if (!failure) failure = std::current_exception();
    }
  });
  if (failure) std::rethrow_exception(failure);
  return images;
}

}  // namespace solidray
