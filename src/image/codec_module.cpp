// The search and loading of codec modules (codec_module.hpp).

#include "image/codec_module.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace solidray::detail {
namespace {

std::vector<std::filesystem::path> module_candidates(const CodecModuleSpec& spec) {
  std::vector<std::filesystem::path> out;
  if (const char* env = std::getenv(spec.env_var); env && *env) out.emplace_back(env);
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) out.push_back(exe.parent_path() / spec.file_name);
  out.emplace_back(spec.build_path);
  return out;
}

}  // namespace

void open_codec_module(const CodecModuleSpec& spec, const char* const* entries, void** out) {
  std::string tried;
  for (const auto& path : module_candidates(spec)) {
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = dlerror();
      tried += fmt::format("\n  {}: {}", path.string(), why ? why : "not loadable");
      continue;
    }
    bool complete = true;
    for (int i = 0; entries[i]; ++i) {
      out[i] = dlsym(handle, entries[i]);
      complete = complete && out[i];
    }
    if (complete) return;
    for (int i = 0; entries[i]; ++i) out[i] = nullptr;
    tried += fmt::format("\n  {}: not the solidray {} module", path.string(), spec.library);
  }
  throw std::runtime_error(
      fmt::format("the {} module {} could not be loaded; tried:{}", spec.library, spec.file_name, tried));
}

}  // namespace solidray::detail
