#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/source_loc.hpp"

namespace solidray {

enum class TokenKind : std::uint8_t {
  identifier,  // keywords and user identifiers alike; the parser tells them apart
  number,
  string,     // `text` holds the decoded characters, without quotes
  symbol,     // punctuation: `text` is one of { } < > ( ) [ ] , ; : ? ! = + - * / . & | <= >= !=
  directive,  // `#name`: `text` holds the name without '#'
  end_of_file,
};

// One token. The file it comes from is held once by its TokenizedFile, not by each token,
// so a token is cheap to copy; `loc()` on the file rebuilds the full SourceLoc.
struct Token {
  TokenKind kind = TokenKind::end_of_file;
  std::string text;
  double number = 0;
  std::uint32_t line = 0;
  std::uint32_t column = 0;

  bool is_symbol(std::string_view s) const { return kind == TokenKind::symbol && text == s; }
  bool is_word(std::string_view w) const { return kind == TokenKind::identifier && text == w; }
  bool is_directive(std::string_view d) const { return kind == TokenKind::directive && text == d; }
};

// A file lexed once. Loops, macros and repeated includes point back into `tokens` by index;
// the vector always ends with an end_of_file token.
struct TokenizedFile {
  std::shared_ptr<const SourceFile> file;
  std::vector<Token> tokens;

  SourceLoc loc(const Token& t) const { return SourceLoc{file, t.line, t.column}; }
};

// How a token reads in a message: 'sphere', '{', "a string", end of file.
std::string describe(const Token& t);

}  // namespace solidray
