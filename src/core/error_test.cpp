#include "core/error.hpp"

#include <gtest/gtest.h>

namespace solidray {
namespace {

TEST(Diagnostic, FileLineColumnSourceLineAndCaret) {
  auto file = std::make_shared<SourceFile>(SourceFile{"scene.pov", "camera {}\nsphere { <0,0,0> 1\n"});
  const std::string text = format_diagnostic({file, 2, 18}, "error", "expected ','");
  EXPECT_EQ(text,
            "scene.pov:2:18: error: expected ','\n"
            "  sphere { <0,0,0> 1\n"
            "                   ^\n");
}

TEST(Diagnostic, NotesFollowTheMessage) {
  auto inc = std::make_shared<SourceFile>(SourceFile{"a.inc", "#declare X = ;\n"});
  auto top = std::make_shared<SourceFile>(SourceFile{"top.pov", "#include \"a.inc\"\n"});
  std::vector<DiagnosticNote> notes;
  notes.push_back({SourceLoc{top, 1, 1}, "included from here"});
  const InputError e(SourceLoc{inc, 1, 14}, "expected an expression", notes);
  const std::string text = format_error(e);
  EXPECT_NE(text.find("a.inc:1:14: error: expected an expression\n"), std::string::npos);
  EXPECT_NE(text.find("top.pov:1:1: note: included from here\n"), std::string::npos);
}

TEST(Diagnostic, WithoutLocation) {
  EXPECT_EQ(format_error(InputError("cannot open scene file 'x.pov'")), "solidray: error: cannot open scene file 'x.pov'\n");
}

TEST(SourceFile, LineTextHandlesCrLfAndMissingLines) {
  SourceFile f{"f", "one\r\ntwo\nthree"};
  EXPECT_EQ(f.line_text(1), "one");
  EXPECT_EQ(f.line_text(3), "three");
  EXPECT_EQ(f.line_text(9), "");
}

}  // namespace
}  // namespace solidray
