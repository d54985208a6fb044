#pragma once

// Codec modules: shared libraries built beside solidray (libsolidray_exr.so,
// libsolidray_jpeg.so) that wrap a third-party codec and are loaded with dlopen the first time
// a file of their kind is read or written. A render that writes PNG then never maps OpenEXR
// or libjpeg, nor pays their symbol relocations at every start (docs/performance.md).
//
// Where a module is looked for, first found wins:
//   1. the environment variable `env_var`, when set (a test, or an installation elsewhere);
//   2. beside the running executable (/proc/self/exe's folder), for a copied or installed program;
//   3. where the build put it (`build_path`, an absolute path compiled in).

#include <array>
#include <cstddef>
#include <mutex>
#include <stdexcept>
#include <string>

namespace solidray::detail {

struct CodecModuleSpec {
  const char* env_var;     // e.g. "SOLIDRAY_EXR_MODULE"
  const char* file_name;   // e.g. "libsolidray_exr.so"
  const char* build_path;  // the module's path in the build tree
  const char* library;     // what it wraps, for messages: "OpenEXR"
};

// dlopens the first candidate that loads and exports every name in `entries` (a null-ended
// list) and stores their addresses in `out` (same order). The handle is never closed. Throws
// std::runtime_error naming each candidate tried and why it failed. Not thread-safe: callers
// load once (std::call_once) and keep the result.
void open_codec_module(const CodecModuleSpec& spec, const char* const* entries, void** out);

// A module loaded on first use and kept for the process (its libraries may keep global state,
// as OpenEXR's thread pool does): a function-local static of each codec's I/O file.
template <std::size_t N>
class LazyCodecModule {
 public:
  LazyCodecModule(CodecModuleSpec spec, std::array<const char*, N> entries) : spec_(spec), entries_(entries) {}

  // The entry points' addresses, in the order given; loads the module on the first call.
  // Throws std::runtime_error, with the same message every time, when it cannot be loaded.
  const std::array<void*, N>& entries() const {
    std::call_once(once_, [this] {
      std::array<const char*, N + 1> names{};
      for (std::size_t i = 0; i < N; ++i) names[i] = entries_[i];
      try {
        open_codec_module(spec_, names.data(), found_.data());
      } catch (const std::runtime_error& e) {
        error_ = e.what();
      }
    });
    if (!error_.empty()) throw std::runtime_error(error_);
    return found_;
  }

 private:
  CodecModuleSpec spec_;
  std::array<const char*, N> entries_;
  mutable std::once_flag once_;
  mutable std::array<void*, N> found_{};
  mutable std::string error_;
};

}  // namespace solidray::detail
