#pragma once
// Helpers shared by the parser's tests: a scene text parsed as the file "test.pov" (so
// diagnostics read "test.pov:LINE:COLUMN: …"), the InputError a bad text must raise, a
// substring check for messages, and a temporary folder for tests that read or write files.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "scene/parser.hpp"

namespace solidray {

inline SceneDescription parse(const std::string& text, const ParseOptions& options = {}) {
  return parse_scene_text("test.pov", text, options);
}

// The error parsing `text` raises; a test failure (and an empty error) when it parses.
inline InputError parse_error(const std::string& text, const ParseOptions& options = {}) {
  try {
    parse(text, options);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return InputError("none");
}

inline bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

// How many of the scene's warnings mention `text`.
inline std::size_t warnings_with(const SceneDescription& d, const std::string& text) {
  std::size_t n = 0;
  for (const std::string& w : d.warnings) n += contains(w, text);
  return n;
}

// A fresh folder under the system's temporary folder, named after the test, removed with
// everything in it at the end of the test: tests write files only there.
class TempDir {
 public:
  TempDir() {
    path_ = std::filesystem::temp_directory_path() /
            ("solidray_parser_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const std::filesystem::path p = path_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace solidray
