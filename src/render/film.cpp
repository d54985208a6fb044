#include "render/film.hpp"

#include <algorithm>
#include <cmath>

namespace solidray {

Image encode_film(const Film& film, const OutputEncoding& encoding, int bits) {
  Image image;
  image.width = film.width;
  image.height = film.height;
  image.bits = bits;
  image.samples.resize(film.pixels.size() * 3);
  const double scale = image.max_value();
  std::size_t k = 0;
  for (const Color& c : film.pixels)
    for (double v : {c.r, c.g, c.b}) {
      const double encoded = encoding.encode(std::clamp(v, 0.0, 1.0));
      image.samples[k++] = static_cast<std::uint16_t>(std::lround(std::clamp(encoded, 0.0, 1.0) * scale));
    }
  return image;
}

}  // namespace solidray
