// OpenEXR output and input through the codec module (exr_codec.cpp → libsolidray_exr.so),
// which is loaded the first time an EXR file is written or read. A program that writes only
// PNG never maps OpenEXR, Iex, IlmThread and Imath: their ~3,700 symbol relocations (3.6 M
// instructions and ~47 page faults, measured on the loader alone) are paid by EXR runs only.
//
// Where the module is looked for, first found wins:
//   1. $SOLIDRAY_EXR_MODULE, when set (a test, or an installation elsewhere);
//   2. beside the running executable (/proc/self/exe's folder), for a copied or installed program;
//   3. where the build put it (SOLIDRAY_EXR_MODULE_PATH, a build-time absolute path).

#include <dlfcn.h>
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "image/exr_module.hpp"
#include "image/float_image.hpp"
#include "image/image_codecs.hpp"

namespace solidray {
namespace {

struct ExrModule {
  detail::ExrEncodeFn encode = nullptr;
  detail::ExrReadFn read = nullptr;
  std::string error;  // why it could not be loaded (empty when loaded)
};

std::vector<std::filesystem::path> module_candidates() {
  std::vector<std::filesystem::path> out;
  if (const char* env = std::getenv("SOLIDRAY_EXR_MODULE"); env && *env) out.emplace_back(env);
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) out.push_back(exe.parent_path() / SOLIDRAY_EXR_MODULE_NAME);
  out.emplace_back(SOLIDRAY_EXR_MODULE_PATH);
  return out;
}

// Loaded once per process; the handle is never closed (the codec may be used again, and
// OpenEXR keeps global state such as its thread pool).
const ExrModule& exr_module() {
  static ExrModule module;
  static std::once_flag once;
  std::call_once(once, [] {
    std::string tried;
    for (const auto& path : module_candidates()) {
      void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!handle) {
        const char* why = dlerror();
        tried += fmt::format("\n  {}: {}", path.string(), why ? why : "not loadable");
        continue;
      }
      module.encode = reinterpret_cast<detail::ExrEncodeFn>(dlsym(handle, "solidray_exr_encode"));
      module.read = reinterpret_cast<detail::ExrReadFn>(dlsym(handle, "solidray_exr_read"));
      if (module.encode && module.read) return;
      tried += fmt::format("\n  {}: not the solidray OpenEXR module", path.string());
      module.encode = nullptr;
      module.read = nullptr;
    }
    module.error = "the OpenEXR module " SOLIDRAY_EXR_MODULE_NAME " could not be loaded; tried:" + tried;
  });
  if (!module.error.empty()) throw std::runtime_error(module.error);
  return module;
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
  const ExrModule& module = exr_module();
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
  const ExrModule& module = exr_module();
  FloatImage image;
  std::string error;
  if (!module.read(path.c_str(), &image, &error))
    throw std::runtime_error(fmt::format("cannot read '{}': {}", path.string(), error));
  return image;
}

}  // namespace solidray
