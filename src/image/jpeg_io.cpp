// JPEG input and output through the codec module (jpeg_codec.cpp → libsolidray_jpeg.so),
// loaded the first time a JPEG file is read or written (codec_module.hpp): a render without
// JPEG images does not map libjpeg at start-up.

#include <stdexcept>
#include <string>

#include "image/codec_module.hpp"
#include "image/image.hpp"
#include "image/image_codecs.hpp"
#include "image/jpeg_module.hpp"

namespace solidray {
namespace {

struct JpegModule {
  detail::JpegReadFn read;
  detail::JpegEncodeFn encode;
};

JpegModule jpeg_module() {
  static const detail::LazyCodecModule<2> module(
      {"SOLIDRAY_JPEG_MODULE", SOLIDRAY_JPEG_MODULE_NAME, SOLIDRAY_JPEG_MODULE_PATH, "JPEG"},
      {"solidray_jpeg_read", "solidray_jpeg_encode"});
  const auto& entries = module.entries();
  return {reinterpret_cast<detail::JpegReadFn>(entries[0]), reinterpret_cast<detail::JpegEncodeFn>(entries[1])};
}

}  // namespace

Image read_jpeg(const std::filesystem::path& path) {
  const JpegModule module = jpeg_module();
  Image image;
  std::string error;
  if (!module.read(path.c_str(), &image, &error)) throw std::runtime_error(error);
  return image;
}

void load_jpeg_codec() { jpeg_module(); }

namespace detail {

std::vector<std::uint8_t> encode_jpeg(const Image& image, int quality) {
  validate_image(image);
  if (image.bits != 8) throw std::invalid_argument("JPEG files hold 8 bits per channel");
  if (quality < 1 || quality > 100) throw std::invalid_argument("JPEG quality must be from 1 to 100");
  const JpegModule module = jpeg_module();
  std::vector<std::uint8_t> bytes;
  std::string error;
  if (!module.encode(&image, quality, &bytes, &error)) throw std::runtime_error("JPEG encoding failed: " + error);
  return bytes;
}

}  // namespace detail
}  // namespace solidray
