#pragma once

#include <vector>

#include "core/color.hpp"
#include "image/float_image.hpp"
#include "image/image.hpp"
#include "scene/scene.hpp"

namespace solidray {

// The rendered picture before encoding: linear colours, one per pixel, row 0 at the top.
struct Film {
  int width = 0;
  int height = 0;
  std::vector<Color> pixels;

  Film(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h) {}
  Color& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
  const Color& at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

// Clamps each colour to [0, 1], encodes it (gamma) and quantises it to `bits` (8 or 16),
// rounding to nearest as POV-Ray does.
Image encode_film(const Film& film, const OutputEncoding& encoding, int bits = 8);

// The film as linear light for an HDR file (R, G, B floats, nothing clamped): the value v a
// scene works with stands for v^assumed_gamma, so that is what is written (v itself when the
// scene turns gamma handling off, as an old-version scene does). Negative values, which
// no light can have, become 0; so do NaNs.
FloatImage linear_film(const Film& film, const OutputEncoding& encoding);

}  // namespace solidray
