// JPEG input and output through the codec module (jpeg_codec.cpp → libsolidray_jpeg.so),
// loaded the first time a JPEG file is read or written (codec_module.hpp): a render without
// JPEG images does not map libjpeg at start-up.

#include <mutex>
#include <stdexcept>
#include <string>

#include "image/codec_module.hpp"
#include "image/image.hpp"
#include "image/image_codecs.hpp"
#include "image/jpeg_module.hpp"

namespace solidray {
namespace {

struct JpegModule {
  detail::JpegReadFn read = nullptr;
  detail::JpegEncodeFn encode = nullptr;
  std::string error;  // why it could not be loaded (empty when loaded)
};

const JpegModule& jpeg_module() {
  static JpegModule module;
  static std::once_flag once;
  std::call_once(once, [] {
    static constexpr const char* entries[] = {"solidray_jpeg_read", "solidray_jpeg_encode", nullptr};
    void* found[2] = {};
    try {
      detail::open_codec_module(
          {"SOLIDRAY_JPEG_MODULE", SOLIDRAY_JPEG_MODULE_NAME, SOLIDRAY_JPEG_MODULE_PATH, "JPEG"}, entries, found);
      module.read = reinterpret_cast<detail::JpegReadFn>(found[0]);
      module.encode = reinterpret_cast<detail::JpegEncodeFn>(found[1]);
    } catch (const std::runtime_error& e) {
      module.error = e.what();
    }
  });
  if (!module.error.empty()) throw std::runtime_error(module.error);
  return module;
}

}  // namespace

Image read_jpeg(const std::filesystem::path& path) {
  const JpegModule& module = jpeg_module();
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
  const JpegModule& module = jpeg_module();
  std::vector<std::uint8_t> bytes;
  std::string error;
  if (!module.encode(&image, quality, &bytes, &error)) throw std::runtime_error("JPEG encoding failed: " + error);
  return bytes;
}

}  // namespace detail
}  // namespace solidray
