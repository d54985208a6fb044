#include "scene/lexer.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace solidray {
namespace {

std::shared_ptr<const TokenizedFile> lex(const std::string& text) {
  auto file = std::make_shared<SourceFile>();
  file->path = "test.pov";
  file->text = text;
  return tokenize(file);
}

InputError lex_error(const std::string& text) {
  try {
    lex(text);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for: " << text;
  return InputError("none");
}

TEST(Lexer, KindsTextAndPositions) {
  const auto f = lex("sphere {\n  <0, .5, 1e-3>, 2\n}");
  const auto& t = f->tokens;
  ASSERT_EQ(t.size(), 13u);
  EXPECT_EQ(t[0].kind, TokenKind::identifier);
  EXPECT_EQ(t[0].text, "sphere");
  EXPECT_EQ(t[0].line, 1u);
  EXPECT_EQ(t[0].column, 1u);
  EXPECT_TRUE(t[1].is_symbol("{"));
  EXPECT_EQ(t[1].column, 8u);
  EXPECT_TRUE(t[2].is_symbol("<"));
  EXPECT_EQ(t[2].line, 2u);
  EXPECT_EQ(t[2].column, 3u);
  EXPECT_EQ(t[3].kind, TokenKind::number);
  EXPECT_EQ(t[3].number, 0);
  EXPECT_EQ(t[5].number, 0.5);
  EXPECT_EQ(t[5].column, 7u);
  EXPECT_DOUBLE_EQ(t[7].number, 1e-3);
  EXPECT_EQ(t[7].text, "1e-3");
  EXPECT_TRUE(t[11].is_symbol("}"));
  EXPECT_EQ(t[11].line, 3u);
  EXPECT_EQ(t.back().kind, TokenKind::end_of_file);
}

TEST(Lexer, NumbersAndDotAccess) {
  const auto f = lex("1 1.5 .25 3e2 2E+1 V.x 2.");
  const auto& t = f->tokens;
  EXPECT_EQ(t[0].number, 1);
  EXPECT_EQ(t[1].number, 1.5);
  EXPECT_EQ(t[2].number, 0.25);
  EXPECT_EQ(t[3].number, 300);
  EXPECT_EQ(t[4].number, 20);
  EXPECT_EQ(t[5].text, "V");
  EXPECT_TRUE(t[6].is_symbol("."));
  EXPECT_TRUE(t[7].is_word("x"));
  EXPECT_EQ(t[8].number, 2);
}

TEST(Lexer, TwoCharacterOperators) {
  const auto f = lex("a<=b>=c!=d<e>f=g!h");
  std::vector<std::string> symbols;
  for (const auto& t : f->tokens)
    if (t.kind == TokenKind::symbol) symbols.push_back(t.text);
  EXPECT_EQ(symbols, (std::vector<std::string>{"<=", ">=", "!=", "<", ">", "=", "!"}));
}

TEST(Lexer, CommentsNest) {
  const auto f = lex("a // line comment\n/* outer /* inner */ still comment */ b");
  ASSERT_EQ(f->tokens.size(), 3u);
  EXPECT_EQ(f->tokens[0].text, "a");
  EXPECT_EQ(f->tokens[1].text, "b");
  EXPECT_EQ(f->tokens[1].line, 2u);
  EXPECT_EQ(f->tokens[1].column, 39u);
}

TEST(Lexer, StringsWithEscapes) {
  const auto f = lex(R"("a\"b\\c\nd" "C:\dir")");
  EXPECT_EQ(f->tokens[0].kind, TokenKind::string);
  EXPECT_EQ(f->tokens[0].text, "a\"b\\c\nd");
  EXPECT_EQ(f->tokens[1].text, "C:\\dir");
  EXPECT_EQ(describe(f->tokens[1]), "\"C:\\dir\"");
}

TEST(Lexer, Directives) {
  const auto f = lex("#declare X = 1;\n  # if (X) #end");
  EXPECT_EQ(f->tokens[0].kind, TokenKind::directive);
  EXPECT_EQ(f->tokens[0].text, "declare");
  EXPECT_EQ(describe(f->tokens[0]), "'#declare'");
  EXPECT_TRUE(f->tokens[5].is_directive("if"));
  EXPECT_EQ(f->tokens[5].line, 2u);
  EXPECT_EQ(f->tokens[5].column, 3u);
  EXPECT_TRUE(f->tokens[9].is_directive("end"));
}

TEST(Lexer, UnterminatedCommentIsAnErrorAtItsStart) {
  const InputError e = lex_error("a\n  /* open /* nested */ never closed");
  EXPECT_EQ(e.loc().line, 2u);
  EXPECT_EQ(e.loc().column, 3u);
  EXPECT_NE(std::string(e.what()).find("unterminated comment"), std::string::npos);
}

TEST(Lexer, UnterminatedStringIsAnError) {
  const InputError e = lex_error("#include \"colors.inc\n");
  EXPECT_EQ(e.loc().line, 1u);
  EXPECT_EQ(e.loc().column, 10u);
  EXPECT_NE(std::string(e.what()).find("unterminated string"), std::string::npos);
}

TEST(Lexer, StrayCharacterIsAnError) {
  const InputError e = lex_error("sphere { $ }");
  EXPECT_EQ(e.loc().column, 10u);
  EXPECT_EQ(std::string(e.what()), "unexpected character '$'");
  EXPECT_EQ(format_error(e), "test.pov:1:10: error: unexpected character '$'\n  sphere { $ }\n           ^\n");
}

TEST(Lexer, HashWithoutNameIsAnError) {
  const InputError e = lex_error("# 1");
  EXPECT_EQ(e.loc().column, 1u);
}

TEST(Lexer, ByteOrderMarkIsSkipped) {
  const auto f = lex("\xEF\xBB\xBFsphere");
  EXPECT_EQ(f->tokens[0].text, "sphere");
  EXPECT_EQ(f->tokens[0].column, 1u);
}

}  // namespace
}  // namespace solidray
