#include "scene/lexer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cstring>
#include <limits>
#include <string_view>

#include "core/error.hpp"
#include "scene/parser_keywords.hpp"

namespace solidray {

std::string describe(const Token& t) {
  switch (t.kind) {
    case TokenKind::end_of_file:
      return "end of file";
    case TokenKind::string:
      return fmt::format("\"{}\"", t.text);
    case TokenKind::directive:
      return fmt::format("'#{}'", t.text);
    default:
      return fmt::format("'{}'", t.text);
  }
}

TokenSource::TokenSource(std::shared_ptr<const SourceFile> file) : file_(std::move(file)), text_(file_->text) {
  if (text_.size() >= std::numeric_limits<TextPos>::max())
    throw InputError(SourceLoc{file_, 1, 1}, "the file is too large (4 GiB or more)");
  // A UTF-8 byte order mark is not part of the scene; columns on line 1 count after it.
  if (text_.substr(0, 3) == "\xEF\xBB\xBF") begin_ = 3;
  line_starts_.push_back(begin_);
  const char* const data = text_.data();
  const char* const last = data + text_.size();
  for (const char* p = data; (p = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(last - p))));)
    line_starts_.push_back(static_cast<TextPos>(++p - data));
}

SourceLoc TokenSource::loc(TextPos pos) const {
  // The last line starting at or before pos (inside a byte order mark: the first).
  pos = std::max(pos, begin_);
  const auto after = std::upper_bound(line_starts_.begin(), line_starts_.end(), pos);
  const auto line = static_cast<std::uint32_t>(after - line_starts_.begin());
  return SourceLoc{file_, line, pos - *(after - 1) + 1};
}

namespace {

// Character classes for the C locale, without <cctype>'s locale look-ups.
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_identifier_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_identifier_char(char c) { return is_identifier_start(c) || is_digit(c); }

}  // namespace

// Lexes one token from a position. Holds only the position; everything it returns views
// the TokenSource's text.
class Lexer {
 public:
  Lexer(const TokenSource& source, TextPos pos) : source_(source), text_(source.text_), pos_(pos) {}

  Token run() {
    while (true) {
      skip_space_and_comments();
      Token t;
      t.offset = pos_;
      if (pos_ >= text_.size()) {
        t.kind = TokenKind::end_of_file;
        t.offset = t.end = static_cast<TextPos>(text_.size());
        return t;
      }
      if (text_[pos_] == '#') {
        // POV-Ray reads a directive's name after '#' across blanks, line ends and comments
        // (`# declare`), and ignores a '#' with no name after it (examples/language/
        // image_size.pov ends a line with one).
        ++pos_;
        skip_space_and_comments();
        if (!is_identifier_start(peek())) continue;
        t.kind = TokenKind::directive;
        t.text = read_word();
        // Before any other keyword the '#' means nothing: POV-Ray 3.7 reads `#union { … }`
        // (templates/While_Loops_For_Loops/25_for_loop_circular) and `#sphere { … }` as
        // the keyword, while `#foo` is an error.
        if (!is_directive_name(t.text) && is_reserved_word(t.text)) {
          t.kind = TokenKind::identifier;
          t.name_hash = hash_name(t.text);
          t.reserved = true;
        }
      } else {
        lex_token(t);
      }
      t.end = pos_;
      return t;
    }
  }

 private:
  char peek(std::size_t ahead = 0) const { return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0'; }
  bool at_end() const { return pos_ >= text_.size(); }

  [[noreturn]] void fail(TextPos at, const std::string& message) const { throw InputError(source_.loc(at), message); }

  void skip_space_and_comments() {
    while (!at_end()) {
      const char c = text_[pos_];
      // 0x1A is the DOS end-of-file mark some old scene files still carry.
      if (c == ' ' || c == '\n' || c == '\t' || c == '\r' || c == '\f' || c == '\v' || c == '\x1a') {
        ++pos_;
      } else if (c == '/' && peek(1) == '/') {
        const auto newline = text_.find('\n', pos_);
        pos_ = newline == std::string_view::npos ? static_cast<TextPos>(text_.size()) : static_cast<TextPos>(newline);
      } else if (c == '/' && peek(1) == '*') {
        skip_block_comment();
      } else {
        break;
      }
    }
  }

  // Block comments nest in POV-Ray: each "/*" needs its own "*/".
  void skip_block_comment() {
    const TextPos start = pos_;
    int depth = 0;
    do {
      if (at_end()) fail(start, "unterminated comment: '/*' without a matching '*/'");
      if (peek() == '/' && peek(1) == '*') {
        ++depth;
        pos_ += 2;
      } else if (peek() == '*' && peek(1) == '/') {
        --depth;
        pos_ += 2;
      } else {
        ++pos_;
      }
    } while (depth > 0);
  }

  void lex_token(Token& t) {
    const char c = text_[pos_];
    if (is_identifier_start(c)) {
      t.kind = TokenKind::identifier;
      t.text = read_word();
      t.name_hash = hash_name(t.text);
      t.reserved = is_reserved_word(t.text, t.name_hash);
    } else if (is_digit(c) || (c == '.' && is_digit(peek(1)))) {
      lex_number(t);
    } else if (c == '"') {
      lex_string(t);
    } else {
      lex_symbol(t);
    }
  }

  std::string_view read_word() {
    const TextPos start = pos_;
    while (!at_end() && is_identifier_char(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }

  void lex_number(Token& t) {
    const TextPos start = pos_;
    while (is_digit(peek())) ++pos_;
    if (peek() == '.') {
      ++pos_;
      while (is_digit(peek())) ++pos_;
    }
    // An exponent only when digits follow: `2e` is not a number with an exponent.
    if ((peek() == 'e' || peek() == 'E') &&
        (is_digit(peek(1)) || ((peek(1) == '+' || peek(1) == '-') && is_digit(peek(2))))) {
      pos_ += 2;
      while (is_digit(peek())) ++pos_;
    }
    t.kind = TokenKind::number;
    t.text = text_.substr(start, pos_ - start);
    const auto result = std::from_chars(t.text.data(), t.text.data() + t.text.size(), t.number);
    if (result.ec != std::errc()) fail(t.offset, fmt::format("invalid number '{}'", t.text));
  }

  void lex_string(Token& t) {
    ++pos_;  // opening quote
    t.kind = TokenKind::string;
    const TextPos first = pos_;
    // A string may run over several lines (POV-Ray allows it; shapes3.inc does it), so an
    // unclosed one is found at the end of the file and reported where it opens.
    while (!at_end() && text_[pos_] != '"' && text_[pos_] != '\\') ++pos_;
    if (at_end()) fail(t.offset, "unterminated string: missing closing '\"' before the end of the file");
    if (text_[pos_] == '"') {  // no escapes: the text is the file's own
      t.text = text_.substr(first, pos_ - first);
      ++pos_;
      return;
    }
    // Escapes: decode into the source's store (once per string, however often it is read).
    auto [slot, fresh] = source_.decoded_strings_.try_emplace(t.offset);
    std::string decoded(text_.substr(first, pos_ - first));
    while (true) {
      if (at_end()) fail(t.offset, "unterminated string: missing closing '\"' before the end of the file");
      const char c = text_[pos_];
      if (c == '"') {
        ++pos_;
        break;
      }
      if (c == '\\') {
        decode_escape(t, decoded);
        continue;
      }
      decoded += c;
      ++pos_;
    }
    if (fresh) slot->second = std::move(decoded);
    t.text = std::string_view(slot->second);
  }

  void decode_escape(const Token& t, std::string& out) {
    const char e = peek(1);
    switch (e) {
      case 'n': out += '\n'; break;
      case 't': out += '\t'; break;
      case 'r': out += '\r'; break;
      case 'a': out += '\a'; break;
      case 'b': out += '\b'; break;
      case 'f': out += '\f'; break;
      case 'v': out += '\v'; break;
      case '\\': out += '\\'; break;
      case '"': out += '"'; break;
      case '\'': out += '\''; break;
      default:
        if (e == '\n' || e == '\0') fail(t.offset, "unterminated string: missing closing '\"'");
        // Unknown escapes (Windows paths such as "C:\scenes") keep their backslash.
        out += '\\';
        out += e;
        break;
    }
    pos_ += 2;
  }

  void lex_symbol(Token& t) {
    const char c = text_[pos_];
    t.kind = TokenKind::symbol;
    if ((c == '<' || c == '>' || c == '!') && peek(1) == '=') {
      t.text = text_.substr(pos_, 2);
      pos_ += 2;
      return;
    }
    static constexpr std::string_view singles = "{}<>()[],;:?!=+-*/.&|";
    if (singles.find(c) == std::string_view::npos) {
      const auto byte = static_cast<unsigned char>(c);
      if (byte < 0x20 || byte >= 0x7f) fail(t.offset, fmt::format("unexpected character (byte 0x{:02x})", byte));
      fail(t.offset, fmt::format("unexpected character '{}'", c));
    }
    t.text = text_.substr(pos_, 1);
    ++pos_;
  }

  const TokenSource& source_;
  std::string_view text_;
  TextPos pos_;
};

Token TokenSource::lex_once(TextPos pos) const { return Lexer(*this, pos).run(); }

Token TokenSource::lex_and_cache(TextPos pos) const {
  if (!cache_) cache_ = std::make_unique<std::array<CachedToken, cache_size>>();
  CachedToken& slot = (*cache_)[cache_slot(pos)];
  const Token t = Lexer(*this, pos).run();
  slot.from = pos;
  slot.token = t;
  return t;
}

std::vector<Token> tokenize(const TokenSource& source) {
  std::vector<Token> tokens;
  TextPos pos = source.begin();
  while (true) {
    tokens.push_back(source.lex(pos));
    if (tokens.back().kind == TokenKind::end_of_file) return tokens;
    pos = tokens.back().end;
  }
}

}  // namespace solidray
