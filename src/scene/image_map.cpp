// image_map pigments: decoding a file's samples to linear light, the three mappings from
// pattern space to the image's unit square and the pixel lookup. The conventions (image
// orientation, pixel centres, wrapping and clamping, what lies outside a `once` image) follow
// POV-Ray 3.7, checked against its renders (tests/scenes/image_map.pov).

#include "scene/image_map.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "image/float_image.hpp"
#include "image/image.hpp"

namespace solidray {

namespace {

// The sRGB transfer curve, encoded value → linear.
double srgb_to_linear(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

// The longitude around y as a fraction of a turn in [0, 1): 0 on +x, ¼ on +z.
double longitude(const Vec3& p) {
  if (p.x == 0 && p.z == 0) return 0;
  const double a = std::atan2(p.z, p.x) / (2 * std::numbers::pi);
  return a < 0 ? a + 1 : a;
}

// i mod n in [0, n).
int wrap_index(long long i, int n) { return static_cast<int>(((i % n) + n) % n); }

}  // namespace

namespace {

// Keeps the clearness (1 − alpha) of a picture that is not opaque everywhere, and undoes a
// premultiplied alpha. `alpha_of(i, row)` is the file's alpha in [0, 1] of pixel i of a file
// row (the top one first).
template <typename AlphaOf>
void decode_alpha(ImageMapPixels& out, bool premultiplied, AlphaOf&& alpha_of) {
  bool clear_somewhere = false;
  out.clearness.resize(out.rgb.size());
  for (int row = 0; row < out.height; ++row) {
    const int j = out.height - 1 - row;
    for (int i = 0; i < out.width; ++i) {
      const double a = std::clamp(alpha_of(i, row), 0.0, 1.0);
      const std::size_t k = static_cast<std::size_t>(j) * out.width + i;
      out.clearness[k] = static_cast<float>(1 - a);
      clear_somewhere = clear_somewhere || a < 1;
      if (premultiplied && a > 0) out.rgb[k] *= 1 / a;
    }
  }
  if (!clear_somewhere) out.clearness.clear();
}

// Linear light → the scene's working space (POV-Ray 3.7's assumed_gamma G): c^(1/G).
void to_working_space(ImageMapPixels& out, double working_gamma) {
  if (working_gamma == 1.0) return;
  const double e = 1 / working_gamma;
  auto encode = [e](double c) { return c > 0 ? std::pow(c, e) : c; };
  for (Color& c : out.rgb) c = Color(encode(c.r), encode(c.g), encode(c.b));
}

}  // namespace

ImageMapPixels decode_image_map(const FloatImage& image, bool premultiplied, double working_gamma) {
  ImageMapPixels out;
  out.width = image.width;
  out.height = image.height;
  out.rgb.resize(static_cast<std::size_t>(image.width) * image.height);
  for (int row = 0; row < image.height; ++row) {
    const int j = image.height - 1 - row;
    for (int i = 0; i < image.width; ++i)
      out.rgb[static_cast<std::size_t>(j) * image.width + i] =
          Color(image.at(i, row, 0), image.at(i, row, 1), image.at(i, row, 2));
  }
  if (image.channels.size() > 3) decode_alpha(out, premultiplied, [&](int i, int row) { return double(image.at(i, row, 3)); });
  to_working_space(out, working_gamma);
  return out;
}

ImageMapPixels decode_image_map(const Image& image, double gamma, const Image* indices, bool premultiplied,
                                double working_gamma) {
  ImageMapPixels out;
  out.width = image.width;
  out.height = image.height;
  // A table per sample value: at most 65536 entries, far fewer than the pixels of most maps.
  const std::size_t levels = static_cast<std::size_t>(image.max_value()) + 1;
  std::vector<double> linear(levels);
  for (std::size_t s = 0; s < levels; ++s) {
    const double v = static_cast<double>(s) / image.max_value();
    linear[s] = gamma == 0 ? srgb_to_linear(v) : std::pow(v, gamma);
  }
  out.rgb.resize(static_cast<std::size_t>(image.width) * image.height);
  for (int row = 0; row < image.height; ++row) {
    const int j = image.height - 1 - row;  // the file's top row is v ≈ 1
    for (int i = 0; i < image.width; ++i)
      out.rgb[static_cast<std::size_t>(j) * image.width + i] =
          Color(linear[image.at(i, row, 0)], linear[image.at(i, row, 1)], linear[image.at(i, row, 2)]);
  }
  if (indices && indices->palette && indices->width == image.width && indices->height == image.height) {
    out.palette_index.resize(out.rgb.size());
    for (int row = 0; row < image.height; ++row) {
      const int j = image.height - 1 - row;
      for (int i = 0; i < image.width; ++i)
        out.palette_index[static_cast<std::size_t>(j) * image.width + i] =
            static_cast<std::uint8_t>(std::min<int>(indices->at(i, row, 0), 255));
    }
  }
  if (image.has_alpha() && image.alpha.size() == out.rgb.size()) {
    const double scale = 1.0 / image.max_value();
    decode_alpha(out, premultiplied,
                 [&](int i, int row) { return image.alpha[static_cast<std::size_t>(row) * image.width + i] * scale; });
  }
  to_working_space(out, working_gamma);
  return out;
}

bool image_map_uv(ImageMapping mapping, const Vec3& p, double& u, double& v) {
  // Beyond this the repeat is meaningless (no fractional digits) and integer pixel indices
  // would overflow; infinities and NaN (from huge turbulence) fail the test too.
  constexpr double limit = 1e15;
  if (!(std::abs(p.x) < limit && std::abs(p.y) < limit && std::abs(p.z) < limit)) return false;
  switch (mapping) {
    case ImageMapping::planar:
      u = p.x;
      v = p.y;
      return true;
    case ImageMapping::spherical: {
      const double r = length(p);
      if (r == 0) return false;
      u = longitude(p);
      v = 0.5 + std::asin(std::clamp(p.y / r, -1.0, 1.0)) / std::numbers::pi;
      return true;
    }
    case ImageMapping::cylindrical:
      u = longitude(p);
      v = p.y;
      return true;
    case ImageMapping::torus: {
      u = longitude(p);
      v = 0.5 + std::atan2(p.y, std::hypot(p.x, p.z) - 1) / (2 * std::numbers::pi);
      if (v >= 1) v -= 1;  // the inner equator, atan2 = π: the bottom row, as in POV-Ray
      return true;
    }
  }
  return false;
}

// The lookup for a map whose pixels all share filter_all and transmit_all (kPalette false:
// only colours are read and mixed) or whose palette entries have their own (true); with
// kAlpha each pixel's clearness (1 − alpha) is added to its transmit.
template <bool kPalette, bool kAlpha>
bool ImageMap::lookup_as(const Vec3& p, ColorFT& out) const {
  double u = 0, v = 0;
  if (!pixels || pixels->width == 0 || !image_map_uv(mapping, p, u, v)) return false;
  if (once && (u < 0 || u > 1 || v < 0 || v > 1)) return false;
  const int w = pixels->width, h = pixels->height;
  auto texel = [&](int i, int j) -> ColorFT {
    ColorFT t;
    if constexpr (kPalette) {
      const PaletteFilterTransmit& ft = (*palette)[pixels->index_at(i, j)];
      t = {pixels->at(i, j), ft.filter, ft.transmit};
    } else {
      t = {pixels->at(i, j), filter_all, transmit_all};
    }
    if constexpr (kAlpha) t.transmit += pixels->clearness_at(i, j);
    return t;
  };
  // Image coordinates: x ∈ [0, W) across, y ∈ [0, H) up (before wrapping).
  const double x = u * w, y = v * h;
  if (!interpolate) {
    // The pixel whose cell [i, i + 1) × [j, j + 1) holds the point: a point on a boundary
    // between two pixels takes the one to its right (above). The place is taken modulo the
    // image's size also for a `once` image, so its far edges u = 1 and v = 1 (which `once`
    // still shows) read the first column and the bottom row, as POV-Ray 3.7 renders them
    // (measured with pixel centres exactly on the edges; tests/scenes/image_map_edges.pov).
    const int i = wrap_index(static_cast<long long>(std::floor(x)), w);
    const int j = wrap_index(static_cast<long long>(std::floor(y)), h);
    out = texel(i, j);
    return true;
  }
  // Bilinear between the centres around (x, y): the centre of pixel i is at i + ½. A
  // palette entry's filter and transmit mix with the colours (as in POV-Ray's renders).
  const double cx = x - 0.5, cy = y - 0.5;
  const double fx = std::floor(cx), fy = std::floor(cy);
  const double tx = cx - fx, ty = cy - fy;
  const long long i0 = static_cast<long long>(fx), j0 = static_cast<long long>(fy);
  auto column = [&](long long i) {
    return once ? static_cast<int>(std::clamp<long long>(i, 0, w - 1)) : wrap_index(i, w);
  };
  auto row = [&](long long j) {
    return once ? static_cast<int>(std::clamp<long long>(j, 0, h - 1)) : wrap_index(j, h);
  };
  const int a = column(i0), b = column(i0 + 1), c = row(j0), d = row(j0 + 1);
  auto mix = [&](auto ac, auto bc, auto ad, auto bd) {
    return (ac * (1 - tx) + bc * tx) * (1 - ty) + (ad * (1 - tx) + bd * tx) * ty;
  };
  if constexpr (!kPalette && !kAlpha) {
    out = {mix(pixels->at(a, c), pixels->at(b, c), pixels->at(a, d), pixels->at(b, d)), filter_all, transmit_all};
  } else {
    const ColorFT ac = texel(a, c), bc = texel(b, c), ad = texel(a, d), bd = texel(b, d);
    out.rgb = mix(ac.rgb, bc.rgb, ad.rgb, bd.rgb);
    out.filter = mix(ac.filter, bc.filter, ad.filter, bd.filter);
    out.transmit = mix(ac.transmit, bc.transmit, ad.transmit, bd.transmit);
  }
  return true;
}

bool ImageMap::lookup(const Vec3& p, ColorFT& out) const {
  if (pixels && pixels->has_alpha()) return palette ? lookup_as<true, true>(p, out) : lookup_as<false, true>(p, out);
  return palette ? lookup_as<true, false>(p, out) : lookup_as<false, false>(p, out);
}

ColorFT ImageMap::at(const Vec3& p) const {
  ColorFT texel;
  if (!lookup(p, texel)) return {Color(1.0), 0, 1};  // clear
  return texel;
}

double ImageMap::brightness(const Vec3& p) const {
  ColorFT texel;
  if (!lookup(p, texel)) return 0.0;
  if (use_alpha) return texel.transmit;  // image_pattern has no filter or transmit of its own
  return greyscale(texel.rgb);
}

bool ImageMap::can_transmit() const {
  if (once || filter_all > 0 || transmit_all > 0 || (pixels && pixels->has_alpha())) return true;
  return palette && std::any_of(palette->begin(), palette->end(), [](const PaletteFilterTransmit& e) {
           return e.filter > 0 || e.transmit > 0;
         });
}

}  // namespace solidray
