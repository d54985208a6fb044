#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace solidray {

enum class TokenKind : std::uint8_t {
  identifier,  // keywords and user identifiers alike; the parser tells them apart
  number,
  string,     // `text` holds the decoded characters, without quotes
  symbol,     // punctuation: `text` is one of { } < > ( ) [ ] , ; : ? ! = + - * / . & | <= >= !=
  directive,  // `#name`: `text` holds the name without '#'
  end_of_file,
};

// The hash of an identifier's name that the symbol table and the reserved-word set are keyed
// by (FNV-1a, 32 bits). The lexer computes it once per identifier token (Token::name_hash),
// and the token cache keeps it, so a name read again in a loop is not hashed again.
constexpr std::uint32_t hash_name(std::string_view name) {
  std::uint32_t h = 2166136261u;
  for (const char c : name) h = (h ^ static_cast<unsigned char>(c)) * 16777619u;
  return h;
}

// A byte offset into a file's text: where a token starts, or where lexing resumes (white
// space and comments before the next token included). The text of a file never changes
// while it is parsed, so a saved offset is a position that can be read from again — this is
// how #while/#for loops go back to their start and macro calls to their body.
using TextPos = std::uint32_t;

// A token's text: a view (see Token::text) that also converts to a std::string — a copy —
// where the parser keeps a name or builds a message ("pattern " + t->text).
class TokenText : public std::string_view {
 public:
  constexpr TokenText() = default;
  constexpr TokenText(std::string_view s) : std::string_view(s) {}
  operator std::string() const { return std::string(data(), size()); }
};
inline std::string operator+(std::string_view a, TokenText b) { return std::string(a).append(b); }
inline std::string operator+(const char* a, TokenText b) { return std::string(a).append(b); }
inline std::string operator+(const std::string& a, TokenText b) { return std::string(a).append(b); }
inline std::string operator+(TokenText a, std::string_view b) { return std::string(a).append(b); }
inline std::string operator+(TokenText a, const char* b) { return std::string(a).append(b); }
inline std::string operator+(TokenText a, const std::string& b) { return std::string(a).append(b); }

// One token, as the lexer (lexer.hpp) reads it on demand. It is small and cheap to copy; it
// holds no file and no line/column: `TokenSource::loc()` computes those from `offset` when a
// diagnostic needs them.
struct Token {
  TokenKind kind = TokenKind::end_of_file;
  // An identifier that is a reserved word (is_reserved_word, parser_keywords.hpp), set with
  // name_hash below: the parser asks it of most identifiers, several times each. (Beside
  // `kind`, in its padding: a Token is 40 bytes, copied for every token read.)
  bool reserved = false;
  TextPos offset = 0;  // its first byte (for end_of_file: the end of the text)
  TextPos end = 0;     // just past its last byte: the position to lex the next token from
  // An identifier's hash_name(text), set wherever an identifier token is made (the lexer, the
  // input layer's array-element tokens); 0 for other kinds.
  std::uint32_t name_hash = 0;
  // Views the file's text — or, for a string with escapes, the decoded copy its TokenSource
  // keeps. Valid for as long as the TokenSource lives (the parser keeps every file it reads
  // alive for the whole parse). Copy it into a std::string to keep it longer.
  TokenText text;
  double number = 0;

  // Asked many times of every token (`peek_operator()->is_symbol("+")` at each level of an
  // expression); with a literal argument these inline into a length test and a character or
  // two, where string_view's == called an out-of-line compare.
  bool is_symbol(std::string_view s) const { return kind == TokenKind::symbol && same_text(s); }
  bool is_word(std::string_view w) const { return kind == TokenKind::identifier && same_text(w); }
  bool is_directive(std::string_view d) const { return kind == TokenKind::directive && text == d; }

 private:
  bool same_text(std::string_view s) const {
    if (text.size() != s.size()) return false;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (text[i] != s[i]) return false;
    return true;
  }
};

// Every token read is copied a few times (the cache, the lookahead, TokenRef): keep it small.
static_assert(sizeof(Token) <= 40, "a Token grew past 40 bytes");

// How a token reads in a message: 'sphere', '{', "a string", end of file.
std::string describe(const Token& t);

}  // namespace solidray

template <>
struct fmt::formatter<solidray::TokenText> : fmt::formatter<std::string_view> {
  auto format(const solidray::TokenText& t, format_context& ctx) const {
    return fmt::formatter<std::string_view>::format(std::string_view(t), ctx);
  }
};
