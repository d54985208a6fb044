#include "scene/material_map.hpp"

#include <algorithm>
#include <cmath>

namespace solidray {

int material_index_of(int number, int count) {
  if (count <= 0) return 0;
  if (number > count) number %= count;
  return std::clamp(number, 0, count - 1);
}

int material_map_index(const ImageMap& map, const Vec3& p, int count) {
  const ImageMapPixels* pixels = map.pixels.get();
  double u = 0, v = 0;
  if (!pixels || pixels->width == 0 || !image_map_uv(map.mapping, p, u, v)) return 0;
  if (map.once && (u < 0 || u > 1 || v < 0 || v > 1)) return 0;
  const int w = pixels->width, h = pixels->height;
  // The pixel holding (u, v), wrapped round a repeating image; u = 1 exactly (a `once`
  // image's right edge) belongs to the last pixel.
  auto cell = [&](double x, int n) {
    const long long f = static_cast<long long>(std::floor(x * n));
    return map.once ? static_cast<int>(std::clamp<long long>(f, 0, n - 1)) : static_cast<int>(((f % n) + n) % n);
  };
  const int i = cell(u, w), j = cell(v, h);
  const int number = pixels->has_palette() ? pixels->index_at(i, j)
                                           : static_cast<int>(std::lround(std::clamp(pixels->at(i, j).r, 0.0, 1.0) * 255));
  return material_index_of(number, count);
}

}  // namespace solidray
