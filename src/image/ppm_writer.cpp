#include <string>

#include "image/image_codecs.hpp"

namespace solidray::detail {

// Binary PPM (P6, netpbm): "P6\n<width> <height>\n<maxval>\n" followed by the raw samples,
// one byte each for maxval 255, two bytes most significant first for maxval 65535. A grey
// image is a PGM file (P5) of its R samples.
std::vector<std::uint8_t> encode_ppm(const Image& image) {
  validate_image(image);
  const std::string header = std::string(image.grey ? "P5\n" : "P6\n") + std::to_string(image.width) + " " +
                             std::to_string(image.height) + "\n" + std::to_string(image.max_value()) + "\n";
  const std::size_t bytes_per_sample = image.bits == 16 ? 2 : 1;
  std::vector<std::uint8_t> bytes;
  bytes.reserve(header.size() + image.samples.size() * bytes_per_sample);
  bytes.insert(bytes.end(), header.begin(), header.end());
  const std::size_t step = image.grey ? 3 : 1;
  for (std::size_t i = 0; i < image.samples.size(); i += step) {
    const std::uint16_t sample = image.samples[i];
    if (bytes_per_sample == 2) bytes.push_back(std::uint8_t(sample >> 8));
    bytes.push_back(std::uint8_t(sample & 0xff));
  }
  return bytes;
}

}  // namespace solidray::detail
