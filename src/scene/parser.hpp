#pragma once

#include <cstdint>
#include <filesystem>
#include <utility>
#include <string>
#include <vector>

#include "scene/scene_description.hpp"

namespace solidray {

struct ParseOptions {
  // Searched in this order for #include after the including file's own folder: each -L/+L
  // folder, then the standard POV-Ray include folder.
  std::vector<std::filesystem::path> library_paths;
  std::filesystem::path standard_include_dir = "/usr/share/povray-3.7/include";
  // Values of the built-in identifiers image_width, image_height, clock and the other
  // animation values (POV-Ray's, for one frame of an animation or a still: app/animation.hpp).
  int image_width = 800;
  int image_height = 600;
  double clock = 0.0;
  double clock_delta = 0.0;
  bool clock_on = false;
  int frame_number = 0, initial_frame = 0, final_frame = 0;
  double initial_clock = 0.0, final_clock = 0.0;
  // #while and #for iterations allowed in all (a runaway loop stops with an error naming it),
  // and as many calls of user-defined functions.
  std::uint64_t max_iterations = 100'000'000;
  // File access: a scene reads files (#include, file_exists) only inside its own folder, the
  // library paths, the standard include folder and these extra folders (--allow-path).
  std::vector<std::filesystem::path> allowed_paths;
  // Identifiers declared before the scene is read, as POV-Ray's Declare=Name=Value does.
  std::vector<std::pair<std::string, double>> declared;
};

// Reads, evaluates and describes a scene. Throws InputError (with a source location and
// include/macro notes) on the first error; warnings are collected in the result.
SceneDescription parse_scene_file(const std::filesystem::path& path, const ParseOptions& options);

// The same for text held in memory; `name` is the file name shown in diagnostics and the
// folder of relative #include paths is the current directory.
SceneDescription parse_scene_text(const std::string& name, const std::string& text, const ParseOptions& options);

}  // namespace solidray
