// JPEG input through the codec module (jpeg_codec.cpp → libsolidray_jpeg.so), loaded the
// first time a JPEG file is read (codec_module.hpp): a render without JPEG images does not
// map libjpeg at start-up.

#include <mutex>
#include <stdexcept>
#include <string>

#include "image/codec_module.hpp"
#include "image/image.hpp"
#include "image/jpeg_module.hpp"

namespace solidray {

Image read_jpeg(const std::filesystem::path& path) {
  static detail::JpegReadFn read = nullptr;
  static std::string load_error;
  static std::once_flag once;
  std::call_once(once, [] {
    static constexpr const char* entries[] = {"solidray_jpeg_read", nullptr};
    void* found[1] = {};
    try {
      detail::open_codec_module(
          {"SOLIDRAY_JPEG_MODULE", SOLIDRAY_JPEG_MODULE_NAME, SOLIDRAY_JPEG_MODULE_PATH, "JPEG"}, entries, found);
      read = reinterpret_cast<detail::JpegReadFn>(found[0]);
    } catch (const std::runtime_error& e) {
      load_error = e.what();
    }
  });
  if (!read) throw std::runtime_error(load_error);
  Image image;
  std::string error;
  if (!read(path.c_str(), &image, &error)) throw std::runtime_error(error);
  return image;
}

}  // namespace solidray
