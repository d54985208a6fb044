#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace solidray {

// The whole content of a file, read in one piece into a string of its size (no stream
// buffer growing and copying: a 46 MB mesh file costs 46 MB); nullopt when it cannot be read.
std::optional<std::string> read_whole_file(const std::filesystem::path& path);

}  // namespace solidray
