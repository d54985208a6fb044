// solidray-mesh-build: the mesh layer's share of issue 7's one-million-triangle target,
// without the scene-language parser. Builds a 708×707-quad terrain (1,000,000 triangles,
// vertex normals) as MeshData (finish(): validation), two Mesh objects sharing it, and the
// EmbreeScene (one native triangle scene, two instances); prints the times and the peak RSS
// (VmHWM), then builds the mesh's own BVH (only CSG, clipping and inverse need it) and
// checks a thousand rays against it.
// Usage: solidray-mesh-build [TRIANGLES]

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>

#include "accel/embree_scene.hpp"
#include "geometry/mesh.hpp"

using namespace solidray;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

double peak_rss_mb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t want = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1000000;
  const int nx = static_cast<int>(std::ceil(std::sqrt(want / 2.0))), nz = nx;
  auto t0 = std::chrono::steady_clock::now();
  auto data = std::make_shared<MeshData>();
  data->vertices.reserve(3 * static_cast<std::size_t>((nx + 1) * (nz + 1)) + 1);
  for (int j = 0; j <= nz; ++j)
    for (int i = 0; i <= nx; ++i) {
      const double x = 2.0 * i / nx - 1, z = 2.0 * j / nz - 1;
      data->add_vertex({x, 0.1 * std::sin(9 * x) * std::cos(7 * z), z});
      data->normals.insert(data->normals.end(), {static_cast<float>(-0.9 * std::cos(9 * x) * std::cos(7 * z)), 1.0f,
                                                 static_cast<float>(0.7 * std::sin(9 * x) * std::sin(7 * z))});
    }
  data->indices.reserve(3 * want);
  for (int j = 0; j < nz && data->triangle_count() < want; ++j)
    for (int i = 0; i < nx && data->triangle_count() < want; ++i) {
      const auto a = static_cast<std::uint32_t>(j * (nx + 1) + i), b = a + 1, c = a + nx + 1, d = c + 1;
      data->indices.insert(data->indices.end(), {a, b, d});
      if (data->triangle_count() < want) data->indices.insert(data->indices.end(), {a, d, c});
    }
  data->normal_indices = data->indices;
  const double fill = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  data->finish();
  const double finish = seconds_since(t0);
  const Mesh a(data), b(data, Transform::scale(Vec3(0.3)).then(Transform::translate({0.6, 0.4, 0.2})));
  t0 = std::chrono::steady_clock::now();
  const EmbreeScene scene({&a, &b});
  const double embree = seconds_since(t0);
  const double rss_native = peak_rss_mb();
  t0 = std::chrono::steady_clock::now();
  (void)a.intersect(Ray{{0, 2, 0}, {0, -1, 0}}, 0, 1e9);  // builds the mesh's own BVH (CSG, clipping)
  const double own_bvh = seconds_since(t0);
  int agree = 0, rays = 0;
  for (int i = 0; i < 1000; ++i, ++rays) {
    const Ray ray{{-1 + 0.002 * i, 2, -0.9 + 0.0017 * i}, {0.01, -1, 0.02}};
    const auto h1 = scene.closest_hit(ray, 0, 1e9);
    std::optional<Hit> h2 = a.intersect(ray, 0, 1e9);
    if (auto hb = b.intersect(ray, 0, h2 ? h2->t : 1e9)) h2 = hb;
    agree += h1.has_value() == h2.has_value() && (!h1 || h1->t == h2->t);
  }
  fmt::print("triangles {}  vertices {}\n", data->triangle_count(), data->vertex_count());
  fmt::print("fill {:.3f}s  finish {:.3f}s  Embree build {:.3f}s  peak RSS {:.1f} MB\n", fill, finish, embree,
             rss_native);
  fmt::print("own BVH on first use (CSG, clipping, inverse) {:.3f}s  peak RSS then {:.1f} MB\n", own_bvh,
             peak_rss_mb());
  fmt::print("Embree vs own BVH: {} of {} rays agree exactly\n", agree, rays);
  return agree == rays ? 0 : 1;
}
