#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/color.hpp"
#include "core/huge_pages.hpp"
#include "image/float_image.hpp"
#include "image/image.hpp"
#include "scene/scene.hpp"

namespace solidray {

// The rendered picture before encoding: linear colours, one per pixel, row 0 at the top.
struct Film {
  int width = 0;
  int height = 0;
  // Backed by transparent huge pages where the system has them (core/huge_pages.hpp): an
  // 800×600 film is 11.5 MB, and faulting it in 4 KB pages (~2,800 faults at 10–25 µs each
  // on the VMs measured) cost more than zeroing it.
  using Pixels = std::vector<Color, HugePageAllocator<Color>>;
  Pixels pixels;
  // With alpha output (RenderOptions::alpha) only, else empty: per pixel, the share of it
  // that is background — POV-Ray's transmittance of the pixel to the background, 1 where the
  // camera ray sees nothing, 1 − transmit… through transparent objects — averaged over the
  // pixel's samples like the colour. The colours are then premultiplied: the background
  // adds nothing to them (it is what a compositor puts behind). Alpha is 1 − share.
  std::vector<double> background_share;

  // All pixels black (and no background shares).
  Film(int w, int h);
  Color& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
  const Color& at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

// Rows [y0, y1) of a picture `width` pixels wide, one after the other from row y0's first
// pixel: a band of a Film, or a buffer that holds only these rows (what a render without a
// kept film hands over, renderer.hpp).
struct FilmRows {
  int width = 0;
  int y0 = 0, y1 = 0;
  const Color* pixels = nullptr;
  const double* background_share = nullptr;  // the rows' shares (Film::background_share), or null
  const Color& at(int x, int y) const { return pixels[static_cast<std::size_t>(y - y0) * width + x]; }
};

// The film's rows [y0, y1).
inline FilmRows rows_of(const Film& film, int y0, int y1) {
  return {film.width, y0, y1, film.pixels.data() + static_cast<std::size_t>(y0) * film.width,
          film.background_share.empty() ? nullptr
                                        : film.background_share.data() + static_cast<std::size_t>(y0) * film.width};
}

// Clamps each colour to [0, 1], encodes it (gamma) and quantises it to `bits` (8 or 16),
// rounding to nearest as POV-Ray does. A film with background shares gives an image with
// alpha, as POV-Ray's +UA PNG, TGA and BMP files hold it (measured): alpha = 1 − share, or
// the greyscale of the pixel's colour where that is more (highlights on glass, film.cpp),
// linear (never gamma-encoded), and straight colour — the premultiplied linear colour
// divided by the alpha before it is clamped and encoded; 0 where the alpha is 0. With
// `alpha` false (for a format that has none) the image has no alpha, and the colours stay
// premultiplied, over black, as POV-Ray writes PPM and JPEG files with +UA (measured).
Image encode_film(const Film& film, const OutputEncoding& encoding, int bits = 8, bool alpha = true);

// encode_film for some rows at a time (what a render hands to an encoder as rows finish),
// with its 8-bit table built once. encode_rows may run on several threads at once.
class FilmEncoder {
 public:
  FilmEncoder(const OutputEncoding& encoding, int bits);
  ~FilmEncoder();
  FilmEncoder(const FilmEncoder&) = delete;
  FilmEncoder& operator=(const FilmEncoder&) = delete;
  // The rows → (y1 − y0)·width·3 samples at `out`, exactly encode_film's for those rows.
  void encode_rows(const FilmRows& rows, std::uint16_t* out) const;

 private:
  struct Table;
  OutputEncoding encoding_;
  int bits_;
  std::unique_ptr<const Table> table_;
};

// The film as linear light for an HDR file (R, G, B floats, nothing clamped): the value v a
// scene works with stands for v^assumed_gamma, so that is what is written (v itself when the
// scene turns gamma handling off, as an old-version scene does). Negative values, which
// no light can have, become 0; so do NaNs. A film with background shares gets a fourth
// channel A (the same alpha as encode_film's) and keeps its colours premultiplied, as
// OpenEXR files are and as POV-Ray 3.7 writes them with +UA (measured); with `alpha` false
// (Radiance HDR, which has no alpha) it keeps only the premultiplied colours.
FloatImage linear_film(const Film& film, const OutputEncoding& encoding, bool alpha = true);

}  // namespace solidray
