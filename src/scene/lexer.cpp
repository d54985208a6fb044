#include "scene/lexer.hpp"

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <string_view>

#include "core/error.hpp"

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

namespace {

bool is_identifier_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

class Lexer {
 public:
  explicit Lexer(std::shared_ptr<const SourceFile> file) : file_(std::move(file)), text_(file_->text) {}

  std::shared_ptr<const TokenizedFile> run() {
    auto out = std::make_shared<TokenizedFile>();
    out->file = file_;
    // A UTF-8 byte order mark is not part of the scene.
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") {
      advance(3);
      column_ = 1;
    }
    while (true) {
      skip_space_and_comments();
      Token t;
      t.line = line_;
      t.column = column_;
      if (at_end()) {
        t.kind = TokenKind::end_of_file;
        out->tokens.push_back(std::move(t));
        break;
      }
      lex_token(t);
      out->tokens.push_back(std::move(t));
    }
    return out;
  }

 private:
  bool at_end() const { return pos_ >= text_.size(); }
  char peek(std::size_t ahead = 0) const { return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0'; }

  void advance(std::size_t n = 1) {
    for (std::size_t i = 0; i < n && pos_ < text_.size(); ++i, ++pos_) {
      if (text_[pos_] == '\n') {
        ++line_;
        column_ = 1;
      } else {
        ++column_;
      }
    }
  }

  [[noreturn]] void fail(std::uint32_t line, std::uint32_t column, const std::string& message) const {
    throw InputError(SourceLoc{file_, line, column}, message);
  }

  void skip_space_and_comments() {
    while (!at_end()) {
      const char c = peek();
      // 0x1A is the DOS end-of-file mark some old scene files still carry.
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v' || c == '\x1a') {
        advance();
      } else if (c == '/' && peek(1) == '/') {
        while (!at_end() && peek() != '\n') advance();
      } else if (c == '/' && peek(1) == '*') {
        skip_block_comment();
      } else {
        break;
      }
    }
  }

  // Block comments nest in POV-Ray: each "/*" needs its own "*/".
  void skip_block_comment() {
    const std::uint32_t line = line_, column = column_;
    int depth = 0;
    do {
      if (at_end()) fail(line, column, "unterminated comment: '/*' without a matching '*/'");
      if (peek() == '/' && peek(1) == '*') {
        ++depth;
        advance(2);
      } else if (peek() == '*' && peek(1) == '/') {
        --depth;
        advance(2);
      } else {
        advance();
      }
    } while (depth > 0);
  }

  void lex_token(Token& t) {
    const char c = peek();
    if (is_identifier_start(c)) {
      t.kind = TokenKind::identifier;
      t.text = read_word();
    } else if (is_digit(c) || (c == '.' && is_digit(peek(1)))) {
      lex_number(t);
    } else if (c == '"') {
      lex_string(t);
    } else if (c == '#') {
      advance();
      while (peek() == ' ' || peek() == '\t') advance();
      if (!is_identifier_start(peek())) fail(t.line, t.column, "expected a directive name after '#'");
      t.kind = TokenKind::directive;
      t.text = read_word();
    } else {
      lex_symbol(t);
    }
  }

  std::string read_word() {
    const std::size_t start = pos_;
    while (!at_end() && is_identifier_char(peek())) advance();
    return std::string(text_.substr(start, pos_ - start));
  }

  void lex_number(Token& t) {
    const std::size_t start = pos_;
    while (is_digit(peek())) advance();
    if (peek() == '.') {
      advance();
      while (is_digit(peek())) advance();
    }
    // An exponent only when digits follow: `2e` is not a number with an exponent.
    if ((peek() == 'e' || peek() == 'E') &&
        (is_digit(peek(1)) || ((peek(1) == '+' || peek(1) == '-') && is_digit(peek(2))))) {
      advance(2);
      while (is_digit(peek())) advance();
    }
    t.kind = TokenKind::number;
    t.text = std::string(text_.substr(start, pos_ - start));
    const char* first = t.text.data();
    const auto result = std::from_chars(first, first + t.text.size(), t.number);
    if (result.ec != std::errc()) fail(t.line, t.column, fmt::format("invalid number '{}'", t.text));
  }

  void lex_string(Token& t) {
    advance();  // opening quote
    t.kind = TokenKind::string;
    while (true) {
      // A string may run over several lines (POV-Ray allows it; shapes3.inc does it), so an
      // unclosed one is found at the end of the file and reported where it opens.
      if (at_end()) fail(t.line, t.column, "unterminated string: missing closing '\"' before the end of the file");
      const char c = peek();
      if (c == '"') {
        advance();
        return;
      }
      if (c == '\\') {
        const char e = peek(1);
        switch (e) {
          case 'n':
            t.text += '\n';
            break;
          case 't':
            t.text += '\t';
            break;
          case 'r':
            t.text += '\r';
            break;
          case 'a':
            t.text += '\a';
            break;
          case 'b':
            t.text += '\b';
            break;
          case 'f':
            t.text += '\f';
            break;
          case 'v':
            t.text += '\v';
            break;
          case '\\':
            t.text += '\\';
            break;
          case '"':
            t.text += '"';
            break;
          case '\'':
            t.text += '\'';
            break;
          default:
            if (e == '\n' || e == '\0') fail(t.line, t.column, "unterminated string: missing closing '\"'");
            // Unknown escapes (Windows paths such as "C:\scenes") keep their backslash.
            t.text += '\\';
            t.text += e;
            break;
        }
        advance(2);
        continue;
      }
      t.text += c;
      advance();
    }
  }

  void lex_symbol(Token& t) {
    const char c = peek();
    t.kind = TokenKind::symbol;
    if ((c == '<' || c == '>' || c == '!') && peek(1) == '=') {
      t.text.assign({c, '='});
      advance(2);
      return;
    }
    static constexpr std::string_view singles = "{}<>()[],;:?!=+-*/.&|";
    if (singles.find(c) == std::string_view::npos) {
      const auto byte = static_cast<unsigned char>(c);
      if (byte < 0x20 || byte >= 0x7f)
        fail(t.line, t.column, fmt::format("unexpected character (byte 0x{:02x})", byte));
      fail(t.line, t.column, fmt::format("unexpected character '{}'", c));
    }
    t.text.assign(1, c);
    advance();
  }

  std::shared_ptr<const SourceFile> file_;
  std::string_view text_;
  std::size_t pos_ = 0;
  std::uint32_t line_ = 1;
  std::uint32_t column_ = 1;
};

}  // namespace

std::shared_ptr<const TokenizedFile> tokenize(std::shared_ptr<const SourceFile> file) {
  return Lexer(std::move(file)).run();
}

}  // namespace solidray
