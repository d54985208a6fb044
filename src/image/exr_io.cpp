// OpenEXR output and input through the codec module (exr_codec.cpp → libsolidray_exr.so),
// which is loaded the first time an EXR file is written or read (codec_module.hpp says where
// it is looked for). A program that writes only PNG never maps OpenEXR, Iex, IlmThread and
// Imath: their ~3,700 symbol relocations (3.6 M instructions and ~47 page faults, measured on
// the loader alone) are paid by EXR runs only.

#include <fmt/format.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "image/codec_module.hpp"
#include "image/exr_module.hpp"
#include "image/float_image.hpp"
#include "image/image_codecs.hpp"

namespace solidray {
namespace {

struct ExrModule {
  detail::ExrEncodeFn encode;
  detail::ExrReadFn read;
};

ExrModule exr_module() {
  static const detail::LazyCodecModule<2> module(
      {"SOLIDRAY_EXR_MODULE", SOLIDRAY_EXR_MODULE_NAME, SOLIDRAY_EXR_MODULE_PATH, "OpenEXR"},
      {"solidray_exr_encode", "solidray_exr_read"});
  const auto& entries = module.entries();
  return {reinterpret_cast<detail::ExrEncodeFn>(entries[0]), reinterpret_cast<detail::ExrReadFn>(entries[1])};
}

void validate(const FloatImage& image) {
  if (image.width <= 0 || image.height <= 0)
    throw std::invalid_argument(fmt::format("image size {}x{} is empty", image.width, image.height));
  if (image.channels.empty()) throw std::invalid_argument("image has no channels");
  if (image.samples.size() != std::size_t(image.width) * image.height * image.channels.size())
    throw std::invalid_argument("image sample count does not match its size");
}

}  // namespace

namespace detail {

std::vector<std::uint8_t> encode_exr(const FloatImage& image) {
  validate(image);
  const ExrModule module = exr_module();
  std::vector<std::uint8_t> bytes;
  std::string error;
  if (!module.encode(&image, &bytes, &error)) throw std::runtime_error("OpenEXR encoding failed: " + error);
  return bytes;
}

}  // namespace detail

void load_exr_codec() { exr_module(); }

void write_exr(const FloatImage& image, const std::filesystem::path& path) {
  detail::write_file_atomically(detail::encode_exr(image), path);
}

FloatImage read_exr(const std::filesystem::path& path) {
  const ExrModule module = exr_module();
  FloatImage image;
  std::string error;
  if (!module.read(path.c_str(), &image, &error))
    throw std::runtime_error(fmt::format("cannot read '{}': {}", path.string(), error));
  return image;
}

}  // namespace solidray
