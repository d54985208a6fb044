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

  // All pixels black.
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
  const Color& at(int x, int y) const { return pixels[static_cast<std::size_t>(y - y0) * width + x]; }
};

// The film's rows [y0, y1).
inline FilmRows rows_of(const Film& film, int y0, int y1) {
  return {film.width, y0, y1, film.pixels.data() + static_cast<std::size_t>(y0) * film.width};
}

// Clamps each colour to [0, 1], encodes it (gamma) and quantises it to `bits` (8 or 16),
// rounding to nearest as POV-Ray does.
Image encode_film(const Film& film, const OutputEncoding& encoding, int bits = 8);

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
// no light can have, become 0; so do NaNs.
FloatImage linear_film(const Film& film, const OutputEncoding& encoding);

}  // namespace solidray
