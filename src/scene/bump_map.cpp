#include "scene/bump_map.hpp"

#include <algorithm>
#include <cmath>

namespace solidray {

namespace {

// i mod n in [0, n).
int wrap_index(long long i, int n) { return static_cast<int>(((i % n) + n) % n); }

double height(const ImageMapPixels& pixels, bool use_index, long long i, long long j) {
  const int x = wrap_index(i, pixels.width), y = wrap_index(j, pixels.height);
  if (use_index && pixels.has_palette()) return pixels.index_at(x, y);
  return greyscale(pixels.at(x, y));
}

// The height at (x, y) in pixel units (y up), bilinear between the centres (i + ½, j + ½):
// the place is first taken modulo the image's size; then a repeating image's pixels wrap
// round the edges, and a `once` image's are clamped there. Measured from POV-Ray 3.7 with a
// white top row and a half-grey bottom row: half a pixel from the bottom edge of a once
// image the pixel below reads the interpolated top rows, not the edge's mix.
double interpolated_height(const ImageMapPixels& pixels, bool use_index, bool once, double x, double y) {
  const int w = pixels.width, h = pixels.height;
  x -= w * std::floor(x / w);
  y -= h * std::floor(y / h);
  const double cx = x - 0.5, cy = y - 0.5;
  const double fx = std::floor(cx), fy = std::floor(cy);
  const double tx = cx - fx, ty = cy - fy;
  long long i0 = static_cast<long long>(fx), j0 = static_cast<long long>(fy), i1 = i0 + 1, j1 = j0 + 1;
  if (once) {
    i0 = std::clamp<long long>(i0, 0, w - 1);
    i1 = std::clamp<long long>(i1, 0, w - 1);
    j0 = std::clamp<long long>(j0, 0, h - 1);
    j1 = std::clamp<long long>(j1, 0, h - 1);
  }
  return (height(pixels, use_index, i0, j0) * (1 - tx) + height(pixels, use_index, i1, j0) * tx) * (1 - ty) +
         (height(pixels, use_index, i0, j1) * (1 - tx) + height(pixels, use_index, i1, j1) * tx) * ty;
}

}  // namespace

void bump_map_pixel_tilt(const ImageMapPixels& pixels, bool use_index, long long i, long long j, double& a, double& b) {
  const double right = height(pixels, use_index, i + 1, j - 1);
  const double left = height(pixels, use_index, i - 1, j - 1);
  a = 0.5 * (right - left);
  b = 0.5 * (right + left) - height(pixels, use_index, i, j);
}

Vec3 bump_map_normal(const ImageMap& map, bool use_index, double bump_size, const Vec3& n, const Vec3& p) {
  double u = 0, v = 0;
  if (!map.pixels || map.pixels->width == 0 || !image_map_uv(map.mapping, p, u, v)) return n;
  if (map.once && (u < 0 || u > 1 || v < 0 || v > 1)) return n;
  const ImageMapPixels& pixels = *map.pixels;
  const int w = pixels.width, h = pixels.height;
  const double x = u * w, y = v * h;
  double a = 0, b = 0;
  if (!map.interpolate) {
    // The pixel whose cell holds the point, a boundary going to the pixel right of (above)
    // it; the indices wrap, so u = 1 and v = 1 of a `once` image read the first column and
    // the bottom row, as for image_map (image_map.cpp).
    const long long i = static_cast<long long>(std::floor(x)), j = static_cast<long long>(std::floor(y));
    bump_map_pixel_tilt(pixels, use_index, i, j, a, b);
  } else {
    // The heights themselves are interpolated at the three places the stencil reads: the
    // point and one pixel down to either side.
    const double right = interpolated_height(pixels, use_index, map.once, x + 1, y - 1);
    const double left = interpolated_height(pixels, use_index, map.once, x - 1, y - 1);
    a = 0.5 * (right - left);
    b = 0.5 * (right + left) - interpolated_height(pixels, use_index, map.once, x, y);
  }
  // The frame across the normal: U along ŷ × n (ẑ × n when n is parallel to y).
  Vec3 along = cross(Vec3(0, 1, 0), n);
  if (dot(along, along) < 1e-20) along = cross(Vec3(0, 0, 1), n);
  const Vec3 unit_u = normalize(along);
  const Vec3 unit_v = cross(n, unit_u);
  return n + (unit_u * a + unit_v * b) * bump_size;
}

}  // namespace solidray
