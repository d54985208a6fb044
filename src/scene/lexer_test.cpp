#include "scene/lexer.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace solidray {
namespace {

// A file lexed whole, with the line and column of each token.
struct Lexed {
  std::shared_ptr<const TokenSource> source;
  std::vector<Token> tokens;
  std::uint32_t line(std::size_t i) const { return source->loc(tokens.at(i)).line; }
  std::uint32_t column(std::size_t i) const { return source->loc(tokens.at(i)).column; }
};

std::shared_ptr<const TokenSource> source_of(const std::string& text) {
  auto file = std::make_shared<SourceFile>();
  file->path = "test.pov";
  file->text = text;
  return std::make_shared<const TokenSource>(file);
}

std::shared_ptr<const Lexed> lex(const std::string& text) {
  auto out = std::make_shared<Lexed>();
  out->source = source_of(text);
  out->tokens = tokenize(*out->source);
  return out;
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
  EXPECT_EQ(f->line(0), 1u);
  EXPECT_EQ(f->column(0), 1u);
  EXPECT_TRUE(t[1].is_symbol("{"));
  EXPECT_EQ(f->column(1), 8u);
  EXPECT_TRUE(t[2].is_symbol("<"));
  EXPECT_EQ(f->line(2), 2u);
  EXPECT_EQ(f->column(2), 3u);
  EXPECT_EQ(t[3].kind, TokenKind::number);
  EXPECT_EQ(t[3].number, 0);
  EXPECT_EQ(t[5].number, 0.5);
  EXPECT_EQ(f->column(5), 7u);
  EXPECT_DOUBLE_EQ(t[7].number, 1e-3);
  EXPECT_EQ(t[7].text, "1e-3");
  EXPECT_TRUE(t[11].is_symbol("}"));
  EXPECT_EQ(f->line(11), 3u);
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

// is_symbol and is_word compare the kind, the length and each character.
TEST(Lexer, SymbolAndWordTestsCompareKindLengthAndEveryCharacter) {
  const auto f = lex("<= < sphere spheres \"<\" #if");
  const auto& t = f->tokens;
  EXPECT_TRUE(t[0].is_symbol("<="));
  EXPECT_FALSE(t[0].is_symbol("<"));
  EXPECT_FALSE(t[0].is_symbol(">="));
  EXPECT_FALSE(t[0].is_symbol("<=="));
  EXPECT_TRUE(t[1].is_symbol("<"));
  EXPECT_FALSE(t[1].is_symbol("<="));
  EXPECT_FALSE(t[1].is_symbol(""));
  EXPECT_FALSE(t[1].is_word("<"));
  EXPECT_TRUE(t[2].is_word("sphere"));
  EXPECT_FALSE(t[2].is_word("spherf"));
  EXPECT_FALSE(t[2].is_word("spheres"));
  EXPECT_FALSE(t[2].is_symbol("sphere"));
  EXPECT_TRUE(t[3].is_word("spheres"));
  EXPECT_FALSE(t[3].is_word("sphere"));
  EXPECT_EQ(t[4].kind, TokenKind::string);
  EXPECT_FALSE(t[4].is_symbol("<"));  // a string "<" is not the symbol
  EXPECT_TRUE(t[5].is_directive("if"));
  EXPECT_FALSE(t[5].is_word("if"));
}

// The symbol table and the reserved-word set find an identifier by the hash the lexer gave
// it: every identifier token carries hash_name(text), a `#keyword` read as the keyword too,
// and a token read again from the cache keeps it; other kinds carry 0. Likewise whether the
// identifier is a reserved word.
TEST(Lexer, IdentifiersCarryTheHashOfTheirName) {
  const auto lexed = lex("#declare Radius_2 = sphere; #sphere { 1 \"s\" }");
  int identifiers = 0;
  for (const Token& t : lexed->tokens) {
    if (t.kind == TokenKind::identifier) {
      ++identifiers;
      EXPECT_EQ(t.name_hash, hash_name(t.text)) << t.text;
      EXPECT_EQ(lexed->source->lex(t.offset).name_hash, t.name_hash) << t.text;  // from the cache
      EXPECT_EQ(t.reserved, t.text == "sphere") << t.text;
    } else {
      EXPECT_EQ(t.name_hash, 0u) << t.text;
    }
  }
  EXPECT_EQ(identifiers, 3);  // Radius_2, sphere and the keyword after '#'
  EXPECT_NE(hash_name("Radius_2"), hash_name("Radius_3"));
}

TEST(Lexer, CommentsNest) {
  const auto f = lex("a // line comment\n/* outer /* inner */ still comment */ b");
  ASSERT_EQ(f->tokens.size(), 3u);
  EXPECT_EQ(f->tokens[0].text, "a");
  EXPECT_EQ(f->tokens[1].text, "b");
  EXPECT_EQ(f->line(1), 2u);
  EXPECT_EQ(f->column(1), 39u);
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
  EXPECT_EQ(f->line(5), 2u);
  EXPECT_EQ(f->column(5), 3u);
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

// As in POV-Ray: the name may follow '#' on a later line or after a comment, and a '#'
// with no name after it is skipped (examples/language/image_size.pov: `look_at <0,2,0>#`).
TEST(Lexer, HashWithoutNameIsSkipped) {
  const auto f = lex("# 1 #\n}\n#\n// a comment\ndeclare #");
  ASSERT_EQ(f->tokens.size(), 4u);  // 1, }, #declare and the end of the file
  EXPECT_EQ(f->tokens[0].number, 1);
  EXPECT_TRUE(f->tokens[1].is_symbol("}"));
  EXPECT_TRUE(f->tokens[2].is_directive("declare"));
  EXPECT_EQ(f->line(2), 3u);
  EXPECT_EQ(f->tokens[3].kind, TokenKind::end_of_file);
}

TEST(Lexer, ByteOrderMarkIsSkipped) {
  const auto f = lex("\xEF\xBB\xBFsphere");
  EXPECT_EQ(f->tokens[0].text, "sphere");
  EXPECT_EQ(f->column(0), 1u);
}

// The parser saves positions (Token::offset, Token::end) and lexes from them again: loops
// and macro calls re-read their source that way.
TEST(Lexer, ASavedPositionGivesTheSameTokenAgain) {
  const auto source = source_of("#while (I < 3) /* c */ \"a\\tb\" <1, 2.5e1> // x\n #end");
  const std::vector<Token> first = tokenize(*source);
  for (std::size_t i = 0; i < first.size(); ++i) {
    const Token again = source->lex(first[i].offset);
    EXPECT_EQ(again.kind, first[i].kind) << i;
    EXPECT_EQ(again.text, first[i].text) << i;
    EXPECT_EQ(again.end, first[i].end) << i;
    EXPECT_EQ(again.number, first[i].number) << i;
    // From the end of the previous token (white space and comments before it) too.
    if (i > 0) {
      EXPECT_EQ(source->lex(first[i - 1].end).offset, first[i].offset) << i;
    }
  }
  // A decoded string is decoded once: reading it again views the same characters.
  const Token s = first[6];
  ASSERT_EQ(s.kind, TokenKind::string);
  EXPECT_EQ(s.text, "a\tb");
  EXPECT_EQ(source->lex(s.offset).text.data(), s.text.data());
  // A string without escapes views the file's own text.
  const auto plain = source_of("\"plain\"");
  const Token p = plain->lex(0);
  EXPECT_EQ(p.text, "plain");
  EXPECT_EQ(p.text.data(), plain->file()->text.data() + 1);
}

TEST(Lexer, EndOfFileStaysAtTheEnd) {
  const auto source = source_of("a /* trailing */ \n");
  const Token a = source->lex(source->begin());
  const Token eof = source->lex(a.end);
  EXPECT_EQ(eof.kind, TokenKind::end_of_file);
  EXPECT_EQ(eof.offset, source->file()->text.size());
  EXPECT_EQ(source->lex(eof.end).kind, TokenKind::end_of_file);
  EXPECT_EQ(source->loc(eof).line, 2u);
  EXPECT_EQ(source->loc(eof).column, 1u);
}

// Lines and columns come from the table of line starts, not from counting as the lexer
// goes: check them at the end of a large file and on every kind of line ending.
TEST(Lexer, PositionsAtTheEndOfALargeFile) {
  std::string text;
  for (int i = 0; i < 200000; ++i) text += ",<1.5,2,3>\n";
  text += "\t  $";
  const InputError e = lex_error(text);
  EXPECT_EQ(e.loc().line, 200001u);
  EXPECT_EQ(e.loc().column, 4u);
  EXPECT_EQ(format_error(e), "test.pov:200001:4: error: unexpected character '$'\n  \t  $\n  \t  ^\n");
  const auto source = source_of(text);
  const Token last_comma = source->lex(static_cast<TextPos>(text.size() - 16));
  EXPECT_TRUE(last_comma.is_symbol(","));
  EXPECT_EQ(source->loc(last_comma).line, 200000u);
  EXPECT_EQ(source->loc(last_comma).column, 1u);
  EXPECT_EQ(source->loc(source->lex(last_comma.end)).column, 2u);
}

TEST(Lexer, ByteOrderMarkColumnsCountAfterIt) {
  const auto f = lex("\xEF\xBB\xBF a\nb");
  EXPECT_EQ(f->source->begin(), 3u);
  EXPECT_EQ(f->source->loc(0).line, 1u);  // inside the mark itself
  EXPECT_EQ(f->source->loc(0).column, 1u);
  EXPECT_EQ(f->column(0), 2u);
  EXPECT_EQ(f->line(1), 2u);
  EXPECT_EQ(f->column(1), 1u);
}

}  // namespace
}  // namespace solidray
