#include "core/error.hpp"

#include <fmt/format.h>

namespace solidray {

std::string_view SourceFile::line_text(std::uint32_t line) const {
  std::size_t start = 0;
  for (std::uint32_t l = 1; l < line; ++l) {
    start = text.find('\n', start);
    if (start == std::string::npos) return {};
    ++start;
  }
  std::size_t end = text.find('\n', start);
  if (end == std::string::npos) end = text.size();
  std::string_view v(text.data() + start, end - start);
  if (!v.empty() && v.back() == '\r') v.remove_suffix(1);
  return v;
}

std::string format_diagnostic(const SourceLoc& loc, std::string_view severity, std::string_view message,
                              const std::vector<DiagnosticNote>& notes) {
  std::string out;
  if (loc.valid()) {
    out = fmt::format("{}:{}:{}: {}: {}\n", loc.file->path, loc.line, loc.column, severity, message);
    const std::string_view line = loc.file->line_text(loc.line);
    // Tabs in the excerpt are kept in the caret line so the caret lines up in a terminal.
    std::string caret;
    for (std::uint32_t i = 1; i < loc.column && i - 1 < line.size(); ++i) caret += line[i - 1] == '\t' ? '\t' : ' ';
    out += fmt::format("  {}\n  {}^\n", line, caret);
  } else {
    out = fmt::format("solidray: {}: {}\n", severity, message);
  }
  for (const auto& note : notes) {
    if (note.loc.valid())
      out += fmt::format("{}:{}:{}: note: {}\n", note.loc.file->path, note.loc.line, note.loc.column, note.text);
    else
      out += fmt::format("note: {}\n", note.text);
  }
  return out;
}

std::string format_error(const InputError& e) { return format_diagnostic(e.loc(), "error", e.what(), e.notes()); }

}  // namespace solidray
