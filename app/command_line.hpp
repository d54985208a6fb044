#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "animation.hpp"

namespace solidray {

// Exit statuses, as POV-Ray users know them, plus the sysexits value for a usage error.
enum ExitStatus : int {
  exit_success = 0,
  exit_error = 1,        // a scene, input/output or render error
  exit_interrupted = 2,  // Ctrl-C
  exit_usage = 64,       // a bad command line
};

struct CommandLine {
  std::optional<std::filesystem::path> scene;   // absent: the bundled demo
  std::optional<std::filesystem::path> output;  // absent: SCENE.png beside the scene
  int width = 800;
  int height = 600;
  int threads = 0;  // 0: all cores
  std::vector<std::filesystem::path> library_paths;
  std::optional<double> antialias_threshold;  // set: antialiasing method 1 is on
  int antialias_depth = 3;
  double jitter = 1.0;
  int samples = 1;
  // png, ppm, tga, tga-rle, bmp, jpeg, hdr or exr; absent: from the output's extension.
  std::optional<std::string> format;
  int bit_depth = 8;                  // 8 or 16 for PNG and PPM (the others: 8, or floats)
  int jpeg_quality = 85;              // --jpeg-quality, POV-Ray's Compression (2–100)
  double file_gamma = 0.0;            // 0: sRGB (POV-Ray's File_Gamma default); else power-law γ
  bool alpha = false;                 // --alpha, +UA, Output_Alpha=on: an alpha channel
  bool grayscale = false;             // --grayscale, +FNg, +FPg, Grayscale_Output=on: one grey channel
  // --aov: extra images of the first hit beside the output (albedo, normal, depth).
  bool aov_albedo = false, aov_normal = false, aov_depth = false;
  bool quiet = false;
  bool parse_only = false;     // parse and build, print statistics and warnings, render nothing
  bool no_warnings = false;    // -w
  bool warnings_are_errors = false;  // --werror
  std::uint64_t max_iterations = 100'000'000;
  std::vector<std::filesystem::path> allowed_paths;
  std::vector<std::pair<std::string, double>> declared;  // --declare / Declare=Name=Value
  AnimationRequest animation;  // frames and clock (+KFI +KFF +KI +KF +KC +SF +EF +K)
  bool help = false;
  bool version = false;
  std::vector<std::string> warnings;  // POV-Ray switches accepted but not acted on
};

// Thrown for a command line that cannot be used; the message says why.
struct UsageError {
  std::string message;
};

// Parses solidray's options and POV-Ray's spellings of the same (+W320 +H240 +Oout.png
// +L/dir +WT2 +Iscene.pov, +KFI1 +KFF30, +UA, -D, -A). Throws UsageError.
CommandLine parse_command_line(const std::vector<std::string>& args);

std::string help_text();

}  // namespace solidray
