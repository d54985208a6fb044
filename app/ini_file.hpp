#pragma once
// POV-Ray's INI files on the command line (`solidray scene.ini`, as `povray scene.ini`): each
// `Key=Value` line becomes the command-line option that means the same, `+W320`-style lines
// are switches, and `;` starts a comment. Only the lines before the first `[Section]` are
// read (POV-Ray's rule when no section is named). Relative file names are taken from the
// INI file's folder. Keys solidray has no use for (Display, Verbose, …) are ignored, unknown
// ones warned about.

#include <filesystem>
#include <string>
#include <vector>

namespace solidray {

// Whether a command-line argument names an INI file (by its extension, .ini in any case).
bool is_ini_argument(const std::string& arg);

// The arguments an INI file stands for, in its order. Throws UsageError when it cannot be
// read; warnings (ignored and unknown keys) are appended to `warnings`.
std::vector<std::string> ini_arguments(const std::filesystem::path& file, std::vector<std::string>& warnings);

}  // namespace solidray
