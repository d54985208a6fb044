#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "core/source_loc.hpp"

namespace solidray {

// A note under a diagnostic: "included from scene.pov:3" or "in macro Foo called at ...".
struct DiagnosticNote {
  SourceLoc loc;
  std::string text;
};

// An error in the user's input (scene file, command line, missing file). It carries a
// location where it has one; what() is the bare message.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
  InputError(SourceLoc loc, const std::string& message, std::vector<DiagnosticNote> notes = {})
      : std::runtime_error(message), loc_(std::move(loc)), notes_(std::move(notes)) {}

  const SourceLoc& loc() const { return loc_; }
  const std::vector<DiagnosticNote>& notes() const { return notes_; }

 private:
  SourceLoc loc_;
  std::vector<DiagnosticNote> notes_;
};

// Formats a diagnostic the way compilers do, which editors can jump to:
//   scene.pov:12:7: error: expected '}'
//     sphere { <0,0,0> 1
//           ^
// followed by one line per note. `severity` is "error" or "warning".
std::string format_diagnostic(const SourceLoc& loc, std::string_view severity, std::string_view message,
                              const std::vector<DiagnosticNote>& notes = {});

std::string format_error(const InputError& e);

}  // namespace solidray
