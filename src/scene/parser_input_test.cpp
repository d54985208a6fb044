// The input layer over the on-demand lexer (parser_input.cpp): loops and macro calls go back
// to saved byte offsets and lex their source again; positions in diagnostics are computed
// from offsets when an error is made.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "scene/parser.hpp"
#include "scene/parser_test_support.hpp"

namespace solidray {
namespace {

// A string, through the message of #error.
std::string eval_string(const std::string& prelude, const std::string& expr) {
  return parse_error(prelude + "\n#error " + expr).what();
}

double radius(const SceneDescription& s, std::size_t i) { return std::get<SphereDesc>(s.objects.at(i).primitive).radius; }

TEST(ParserInput, WhileLoopsReReadTheirBodyWithStringsCommentsAndNestedLoops) {
  // The body holds a string with escapes (decoded once, read three times), comments, a
  // nested #for and a #switch: every pass must read the same tokens.
  const std::string prelude = R"(
    #declare S = "";
    #declare I = 0;
    #while (I < 3) /* a block comment */
      #declare S = concat(S, "<\"", str(I, 0, 0), "\">") // a line comment
      #for (J, 1, 2)
        #switch (J)
          #case (1) #declare S = concat(S, "a") #break
          #else #declare S = concat(S, "b")
        #end
      #end
      #declare I = I + 1;
    #end)";
  EXPECT_EQ(eval_string(prelude, "S"), "<\"0\">ab<\"1\">ab<\"2\">ab");
}

TEST(ParserInput, MacroBodiesAreReReadAtEveryCall) {
  const auto scene = parse(R"(
    #macro Grow(R, N)
      #local K = 0;
      #while (K < N) #local R = R * 2; #local K = K + 1; #end
      sphere { 0, R }
    #end
    #for (I, 0, 3) Grow(1, I) #end
    Grow(0.5, 1))");
  ASSERT_EQ(scene.objects.size(), 5u);
  EXPECT_EQ(radius(scene, 0), 1);
  EXPECT_EQ(radius(scene, 1), 2);
  EXPECT_EQ(radius(scene, 2), 4);
  EXPECT_EQ(radius(scene, 3), 8);
  EXPECT_EQ(radius(scene, 4), 1);
}

TEST(ParserInput, AnErrorInALoopsLastPassPointsIntoTheLoopBody) {
  const InputError e = parse_error("#declare I = 0;\n#while (I < 3)\n  #declare I = I + 1;\n  #if (I = 3) sphere { 0, \"r\" } #end\n#end");
  EXPECT_EQ(e.loc().line, 4u);
  EXPECT_EQ(e.loc().column, 27u);
}

TEST(ParserInput, ErrorsInMacroBodiesNameTheCall) {
  const InputError e = parse_error("#macro M()\n  sphere { 0, $ }\n#end\nM()");
  // The stray character is found while #macro skips the body (as POV-Ray reads it).
  EXPECT_EQ(e.loc().line, 2u);
  EXPECT_EQ(e.loc().column, 15u);
  const InputError call = parse_error("#macro M()\n  sphere { 0, \"r\" }\n#end\n\nM()");
  EXPECT_EQ(call.loc().line, 2u);
  ASSERT_EQ(call.notes().size(), 1u);
  EXPECT_EQ(call.notes()[0].loc.line, 5u);
  EXPECT_EQ(call.notes()[0].loc.column, 1u);
}

// Line and column come from the offset when the error is made: check them at the end of a
// large file, after long runs of lines the parser read without needing any position.
TEST(ParserInput, ErrorPositionsAtTheEndOfALargeFile) {
  // 60,001 vertices; the second face's last index is `last`.
  auto mesh = [](int last) {
    std::string text = "mesh2 {\n  vertex_vectors { 60001\n";
    for (int i = 0; i <= 60000; ++i) text += fmt::format("    ,<{}, {}, -1>\n", i, i % 2);
    return text + fmt::format("  }}\n  face_indices {{ 2, <0, 1, 2>,\n  <0, 1, {}> }}\n}}\n", last);
  };
  const InputError e = parse_error(mesh(60001));
  EXPECT_EQ(e.loc().line, 60006u);
  EXPECT_EQ(e.loc().column, 3u);
  EXPECT_EQ(format_error(e),
            "test.pov:60006:3: error: a mesh2 face index 60001 is out of range (0 to 60000)\n"
            "    <0, 1, 60001> }\n"
            "    ^\n");
  // And a lexing error on the last line of the same file, made valid.
  const InputError stray = parse_error(mesh(3) + "sphere { 0, 1 } @");
  EXPECT_EQ(stray.loc().line, 60008u);
  EXPECT_EQ(stray.loc().column, 17u);
}

TEST(ParserInput, LexingErrorsInIncludeFilesNameTheInclude) {
  const auto dir = std::filesystem::temp_directory_path() / "solidray_parser_input_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "bad.inc") << "#declare A = 1;\n#declare B = \"never closed;\n";
  std::ofstream(dir / "main.pov") << "// main\n#include \"bad.inc\"\n";
  try {
    parse_scene_file(dir / "main.pov", {});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 2u);
    EXPECT_EQ(e.loc().column, 14u);
    EXPECT_NE(std::string(e.what()).find("unterminated string"), std::string::npos);
    ASSERT_EQ(e.notes().size(), 1u);
    EXPECT_EQ(e.notes()[0].text, "included from here");
    EXPECT_EQ(e.notes()[0].loc.line, 2u);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace solidray
