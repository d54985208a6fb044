#pragma once

#include <array>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/source_loc.hpp"
#include "scene/token.hpp"

namespace solidray {

// A source file the parser reads tokens from, one at a time and on demand: nothing is lexed
// ahead, so a file of any size costs its text plus a table of line starts (4 bytes a line),
// not a stored token stream. Comments (`//` to the end of the line and `/* */`, which nest)
// and white space are skipped, and so is a '#' with no directive name after it, as in
// POV-Ray. A lexing error (an unterminated comment or string, a stray
// character) throws InputError at the offending position
// when the parser reaches it — in reading order, as POV-Ray reports it.
class TokenSource {
 public:
  // Throws InputError for a file of 4 GiB or more (offsets are 32 bits).
  explicit TokenSource(std::shared_ptr<const SourceFile> file);

  // Where the first token is looked for: 0, or 3 after a UTF-8 byte order mark.
  TextPos begin() const { return begin_; }
  // The token at or after `pos` (a position from begin(), a Token's `offset` or `end`);
  // end_of_file, with offset = end = the text's size, once only white space and comments
  // are left. The same position always gives the same token.
  Token lex(TextPos pos) const {
    if (const Token* t = cached(pos)) return *t;
    return lex_and_cache(pos);
  }
  // The token lexed from `pos` if the cache below holds it, else null: the parser's token
  // path inline (a loop body read again finds every token here). The pointer is valid until
  // the next lex() of this source.
  const Token* cached(TextPos pos) const {
    if (!cache_) return nullptr;
    const CachedToken& slot = (*cache_)[cache_slot(pos)];
    return slot.from == pos ? &slot.token : nullptr;
  }
  // lex() without the cache of recent tokens (below), for a reader that goes straight
  // through a long run of text it will not read again.
  Token lex_once(TextPos pos) const;

  // 1-based line and column (in bytes) of a position, from the line-start table.
  SourceLoc loc(TextPos pos) const;
  SourceLoc loc(const Token& t) const { return loc(t.offset); }
  const std::shared_ptr<const SourceFile>& file() const { return file_; }

 private:
  friend class Lexer;
  std::shared_ptr<const SourceFile> file_;
  std::string_view text_;
  TextPos begin_ = 0;
  std::vector<TextPos> line_starts_;  // offset of each line's first byte; [0] is begin_
  // Strings with escapes, decoded, by the offset of their opening quote: Token::text views
  // these (the nodes of an unordered_map never move). Filled as the lexer meets them, which
  // is why lex() is const but this is mutable; a string re-read in a loop is decoded once.
  mutable std::unordered_map<TextPos, std::string> decoded_strings_;
  // The tokens lexed most recently, by the position they were lexed from: a loop body or a
  // macro read again and again is lexed once while it fits (a direct-mapped cache; a file
  // read straight through, such as a large mesh, just misses). Allocated on first use.
  struct CachedToken {
    TextPos from = invalid_pos;
    Token token;
  };
  static constexpr TextPos invalid_pos = ~TextPos{0};
  static constexpr int cache_bits = 9;
  static constexpr std::size_t cache_size = std::size_t{1} << cache_bits;
  mutable std::unique_ptr<std::array<CachedToken, cache_size>> cache_;
  // Fibonacci hashing spreads nearby offsets over the slots: the top bits of pos · 2³²/φ.
  static std::size_t cache_slot(TextPos pos) { return static_cast<TextPos>(pos * 2654435761u) >> (32 - cache_bits); }
  Token lex_and_cache(TextPos pos) const;  // lex() on a cache miss
};

// Every token of a file up to and including end_of_file: for tests and tools. The parser
// itself lexes on demand.
std::vector<Token> tokenize(const TokenSource& source);

}  // namespace solidray
