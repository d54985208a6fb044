#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/color.hpp"
#include "core/vec3.hpp"

namespace solidray {

struct Image;
struct FloatImage;

// The pixels of an image map decoded to linear RGB, row 0 at the BOTTOM: pixel (i, j) covers
// u ∈ [i/W, (i+1)/W), v ∈ [j/H, (j+1)/H) of the image's unit square, so the file's first
// (top) row lies at v ≈ 1, as in POV-Ray. Built once per file and shared by every pigment that
// maps it (the parser caches them by resolved path).
struct ImageMapPixels {
  int width = 0;
  int height = 0;
  std::vector<Color> rgb;      // width·height
  // A palette image's index of each pixel (width·height, same order), what `filter N, F` and
  // `transmit N, T` refer to; empty for other images.
  std::vector<std::uint8_t> palette_index;
  // 1 − alpha of each pixel (same order) for a file with alpha that is not opaque everywhere:
  // what POV-Ray 3.7 adds to an image_map's transmit (measured: a pixel of alpha a over
  // blue gives a·colour + (1 − a)·blue, with `transmit all T` the transmit is T + 1 − a, and
  // `filter all F` keeps its F). Empty for opaque images.
  std::vector<float> clearness;
  const Color& at(int i, int j) const { return rgb[static_cast<std::size_t>(j) * width + i]; }
  std::uint8_t index_at(int i, int j) const { return palette_index[static_cast<std::size_t>(j) * width + i]; }
  float clearness_at(int i, int j) const { return clearness[static_cast<std::size_t>(j) * width + i]; }
  bool has_palette() const { return !palette_index.empty(); }
  bool has_alpha() const { return !clearness.empty(); }
};

// The file's samples decoded to linear light: `gamma` 0 means the sRGB curve, else the power
// law v^gamma (POV-Ray 3.7's `gamma G` and a PNG's gAMA chunk, as the encoding exponent).
// `indices`, for a palette image, is the same file read as its palette indices
// (read_png(path, true)): they are kept beside the colours. The file's alpha becomes
// `clearness`; with `premultiplied` the colours are taken as multiplied by alpha already and
// divided by it (in linear light; a clear pixel keeps its colour). A `working_gamma` G other
// than 1 (the scene's assumed_gamma) re-encodes the linear colours as c^(1/G), the values
// that stand for them in the scene's working space, as POV-Ray 3.7 does (measured: with
// assumed_gamma 2.2 an image_map of sRGB 124 renders as 124).
ImageMapPixels decode_image_map(const Image& image, double gamma, const Image* indices = nullptr,
                                bool premultiplied = false, double working_gamma = 1.0);
// The same for linear floating-point pictures (HDR, OpenEXR: channels R, G, B and maybe A):
// the values are used as they are, above 1 included.
ImageMapPixels decode_image_map(const FloatImage& image, bool premultiplied = false, double working_gamma = 1.0);

// The filter and transmit of one palette entry.
struct PaletteFilterTransmit {
  float filter = 0, transmit = 0;
};

// How a point of pattern space finds its (u, v) in the image (POV-Ray's map_type):
//  - planar (0): u = x, v = y: the image spans the unit square of the x–y plane, projected
//    along z;
//  - spherical (1): u the longitude around y, 0 on +x, growing towards +z (u = θ/2π with
//    θ = atan2(z, x) in [0, 2π)); v = ½ + asin(y/|p|)/π, the latitude from the south pole
//    (0) to the north pole (1);
//  - cylindrical (2): u as for spherical, v = y: the image wraps once round the y axis
//    between y = 0 and 1;
//  - torus (5): u as for spherical, v the angle round the tube of a torus of major radius 1
//    about y, v = ½ + atan2(y, √(x² + z²) − 1)/2π in [0, 1): ½ on the outer equator, ¾ on
//    top, 0 on the inner equator (measured with POV-Ray 3.7's eval_pigment, which takes no
//    major_radius in an image_map).
enum class ImageMapping { planar = 0, spherical = 1, cylindrical = 2, torus = 5 };

// (u, v) of a point of pattern space; false where the mapping has none (the centre of a
// spherical map) or the point is unusable (non-finite, far beyond the image).
bool image_map_uv(ImageMapping mapping, const Vec3& p, double& u, double& v);

// `image_map { png "file" [map_type M] [once] [interpolate I] [filter all F] [transmit all T]
//              [filter N, F] [transmit N, T] }`.
struct ImageMap {
  std::shared_ptr<const ImageMapPixels> pixels;
  ImageMapping mapping = ImageMapping::planar;
  // Without `once` the image repeats over u and v (every integer unit); with it, points
  // outside the unit square are clear: white with transmit 1, as in POV-Ray, so what lies
  // behind shows through.
  bool once = false;
  // interpolate 2 (bilinear) and 4 (POV-Ray's normalised distance, drawn here as bilinear):
  // linear mixing of the four pixels around the point, whose colours sit at their centres
  // ((i + ½)/W, (j + ½)/H). Neighbours wrap round the edges of a repeating image and are
  // clamped at the edges of a `once` image (both measured from POV-Ray 3.7's renders).
  // Without it, the pixel containing the point.
  bool interpolate = false;
  // The filter and transmit of every pixel: `filter all` and `transmit all`, the last given.
  double filter_all = 0;
  double transmit_all = 0;
  // A palette image with `filter N, F` or `transmit N, T`: each palette entry's own (256
  // entries, indexed by ImageMapPixels::palette_index), which then replace filter_all and
  // transmit_all. The items apply in their order, `all` setting every entry: POV-Ray 3.7's
  // `transmit all 0.5 transmit 5, 1` makes entry 5 clear and the rest half clear, while
  // `transmit 5, 1 transmit all 0.5` makes all of them half clear. Null otherwise (shared:
  // pigments are copied often while a scene is read).
  std::shared_ptr<const std::vector<PaletteFilterTransmit>> palette;
  // image_pattern's `use_alpha`: the value is the image's 1 − alpha (0 where it has no alpha)
  // instead of its brightness, as POV-Ray 3.7 gives it (measured: alpha 255, 128, 64, 0 give
  // 0, 0.498, 0.749, 1).
  bool use_alpha = false;

  // The colour at a point of pattern space. No allocation: a lookup and at most 4 pixels.
  ColorFT at(const Vec3& p) const;
  // image_pattern's value: the brightness of the colour there (POV-Ray's greyscale weights
  // 0.297, 0.589, 0.114); 0 outside a `once` image. image_pattern decodes its file with
  // gamma 1 unless told otherwise, so this is the brightness of the file's values.
  double brightness(const Vec3& p) const;
  bool can_transmit() const;

 private:
  // The linear colour, filter and transmit at p; false where there is none (outside a
  // `once` image).
  bool lookup(const Vec3& p, ColorFT& texel) const;
  template <bool kPalette, bool kAlpha>
  bool lookup_as(const Vec3& p, ColorFT& texel) const;
};

}  // namespace solidray
