#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace solidray {

// The text of one source file, kept alive for as long as any location points into it.
struct SourceFile {
  std::string path;  // as it will be printed in diagnostics
  std::string text;

  // Line `line` (1-based) without its newline, for the excerpt under a diagnostic.
  std::string_view line_text(std::uint32_t line) const;
};

// A position in a source file: 1-based line and column (column counts bytes).
// `file` is null for locations that do not come from a file (the command line).
struct SourceLoc {
  std::shared_ptr<const SourceFile> file;
  std::uint32_t line = 0;
  std::uint32_t column = 0;

  bool valid() const { return file != nullptr && line > 0; }
};

}  // namespace solidray
