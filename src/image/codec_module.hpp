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

}  // namespace solidray::detail
