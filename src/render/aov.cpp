#include "render/aov.hpp"

#include <tbb/parallel_for.h>
#include <xmmintrin.h>
#include <pmmintrin.h>

#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <vector>

#include "render/sky.hpp"

namespace solidray {

namespace {

struct FirstHit {
  Color albedo;
  Vec3 normal;  // 0 for a miss
  double distance = std::numeric_limits<double>::infinity();
};

// A pixel the projection casts no ray through has no surface: black, no normal, no depth.
FirstHit first_hit(const Scene& scene, const std::optional<Ray>& camera_ray) {
  FirstHit result;
  if (!camera_ray) return result;
  const Ray& ray = *camera_ray;
  const auto hit = scene.accel->closest_hit(ray, 0.0, std::numeric_limits<double>::infinity(),
                                           EmbreeScene::HitFilter::all, EmbreeScene::camera_rays);
  if (!hit) {
    result.albedo = sky_colour(scene, ray.direction);
    return result;
  }
  const Vec3 p = ray.at(hit->t);
  const Pigment& pigment = scene.materials[hit->shape->attributes.material].pigment;
  result.albedo = pigment.at(pigment.uv_mapping ? hit->shape->uv_point(ray, *hit) : p).rgb;
  Vec3 n = surface_normal(ray, *hit);
  if (dot(n, ray.direction) > 0) n = -n;
  result.normal = n;
  result.distance = hit->t * length(ray.direction);
  return result;
}

// Whether two neighbouring centre samples differ enough that the pixels between them are an
// edge: another surface, a turn of the normal, a step in colour, or a jump in distance.
bool differ(const FirstHit& a, const FirstHit& b) {
  const bool a_hit = a.distance < std::numeric_limits<double>::infinity();
  const bool b_hit = b.distance < std::numeric_limits<double>::infinity();
  if (a_hit != b_hit) return true;
  const Color dc = a.albedo - b.albedo;
  if (std::abs(dc.r) + std::abs(dc.g) + std::abs(dc.b) > 0.05) return true;
  if (!a_hit) return false;
  if (dot(a.normal, b.normal) < 0.995) return true;
  return std::abs(a.distance - b.distance) > 0.01 * std::min(a.distance, b.distance);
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
  auto rows = [&](auto&& body) {
    tbb::parallel_for(0, h, [&](int y) {
      if (options.cancel && options.cancel->load(std::memory_order_relaxed)) return;
      _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);  // as the renderer does for Embree
      _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
      try {  // no exception may escape a TBB task
        body(y);
      } catch (...) {
        std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    });
    if (failure) std::rethrow_exception(failure);
  };

  // Pass 1: the centre of every pixel. Pass 2: pixels whose centre differs from a
  // neighbour's (an edge) are replaced by the mean of the n × n grid; elsewhere the centre
  // already is the mean, up to what the grid could not resolve either.
  std::vector<FirstHit> centre(std::size_t(w) * h);
  rows([&](int y) {
    for (int x = 0; x < w; ++x)
      centre[std::size_t(y) * w + x] = first_hit(scene, scene.camera.ray_through(x + 0.5, y + 0.5, w, h));
  });
  rows([&](int y) {
    for (int x = 0; x < w; ++x) {
      const FirstHit& c = centre[std::size_t(y) * w + x];
      Color albedo = c.albedo;
      Vec3 normal = c.normal;
      const bool edge = n > 1 && (request.albedo || request.normal) &&
                        ((x > 0 && differ(c, centre[std::size_t(y) * w + x - 1])) ||
                         (x + 1 < w && differ(c, centre[std::size_t(y) * w + x + 1])) ||
                         (y > 0 && differ(c, centre[std::size_t(y - 1) * w + x])) ||
                         (y + 1 < h && differ(c, centre[std::size_t(y + 1) * w + x])));
      if (edge) {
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
      if (images.depth) images.depth->at(x, y, 0) = float(c.distance);
    }
  });
  return images;
}

}  // namespace solidray
