#pragma once
// Helpers shared by the parser's tests: a scene text parsed as the file "test.pov" (so
// diagnostics read "test.pov:LINE:COLUMN: …"), the InputError a bad text must raise, and a
// substring check for messages.

#include <gtest/gtest.h>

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

}  // namespace solidray
