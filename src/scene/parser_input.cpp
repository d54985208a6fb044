// The token cursor: frames, lookahead, directive dispatch and the skipping of inactive
// regions. Everything above this layer sees one flat stream of tokens.
//
// Each frame holds a byte offset into its file (Frame::pos) and lexes the token there when
// it is asked for one; consuming a token moves pos to the token's end. Going back — a loop
// to its start, a macro call to its body, a deferred directive to itself — sets pos to a
// saved offset. No token outlives the step that reads it except as a copy (TokenRef), whose
// text views the file's text.

#include <fmt/format.h>

#include "scene/lexer.hpp"
#include "scene/parser_impl.hpp"

namespace solidray {

namespace {

bool opens_block(const Token& t) {
  return t.text == "if" || t.text == "ifdef" || t.text == "ifndef" || t.text == "while" || t.text == "for" ||
         t.text == "switch" || t.text == "macro";
}

// The token at the frame's position when its file's token cache holds it and fetch() would
// do nothing but return it: a symbol, number or string. (A directive runs, an identifier
// may be a macro call or an array element, the end of a file pops its frame: those go
// through fetch().) Most tokens of a loop body read again are such: the three callers
// below take them without fetch()'s call and the copies of its result.
template <class FrameOfParser>
const Token* plain_cached_token(const FrameOfParser& f) {
  const Token* t = f.file->cached(f.pos);
  if (!t) return nullptr;
  return t->kind == TokenKind::symbol || t->kind == TokenKind::number || t->kind == TokenKind::string ? t : nullptr;
}

}  // namespace

// next() without an ordinary token in the lookahead (parser_impl.hpp has the rest).
TokenRef Parser::next_fetching() {
  if (lookahead_) {
    // A directive or macro call seen by peek_operator() has not run yet: it runs now.
    lookahead_.reset();
    lookahead_deferred_ = false;
  }
  Frame& f = frame();
  if (const Token* t = plain_cached_token(f)) {
    f.pos = t->end;
    return TokenRef{*t, f.file, f.context};
  }
  return fetch();
}

const TokenRef& Parser::peek_fetching() {
  if (lookahead_deferred_) {
    lookahead_.reset();
    lookahead_deferred_ = false;
  }
  if (!lookahead_) {
    Frame& f = frame();
    if (const Token* t = plain_cached_token(f)) {
      f.pos = t->end;
      return lookahead_.emplace(TokenRef{*t, f.file, f.context});  // braces: clang 14 has no aggregate ( ) init
    }
    lookahead_ = fetch();
  }
  return *lookahead_;
}

// While a #declare reads its value, looking for an operator after an operand stops at a
// directive or macro call without running it: the value ends there (`#declare A = 1
// #declare B = A`, `#declare S = "" Macro(S)`) and is stored before it runs, as in POV-Ray.
// Its first token stands in the lookahead, not consumed, until next() or peek() runs it.
const TokenRef& Parser::peek_operator_fetching() {
  Frame& f = frame();
  if (const Token* t = plain_cached_token(f)) {  // never deferred
    f.pos = t->end;
    lookahead_deferred_ = false;
    return lookahead_.emplace(TokenRef{*t, f.file, f.context});  // braces: clang 14 has no aggregate ( ) init
  }
  lookahead_ = fetch(defer_directives_ > 0);
  lookahead_deferred_ = fetch_deferred_;
  fetch_deferred_ = false;
  return *lookahead_;
}

// Runs directives and macro calls until an ordinary token comes up. A directive may itself
// read ahead (an expression without its ';'); the token it left in the lookahead is then
// the next one of the stream.
TokenRef Parser::fetch(bool defer_directives) {
  while (true) {
    Frame& f = frame();
    TokenRef ref{lex(f, f.pos), f.file, f.context};  // not const: the returns below move it
    const Token& t = ref.token;
    if (t.kind == TokenKind::end_of_file) {
      if (!f.blocks.empty()) {
        const Block& open = f.blocks.back();
        const char* name = open.kind == BlockKind::if_      ? "#if"
                           : open.kind == BlockKind::while_ ? "#while"
                           : open.kind == BlockKind::for_   ? "#for"
                                                            : "#switch";
        error(open.loc, fmt::format("missing #end: the {} opened here is never closed", name));
      }
      if (frames_.size() == 1) return ref;  // the main file stays at its end
      pop_frame();
      continue;
    }
    // peek_operator() in a #declare's value: the directive runs later. Not the ends of
    // blocks: a macro's #end closes the scope the value must not be stored in.
    if (t.kind == TokenKind::directive && defer_directives && t.text != "end" && t.text != "else" &&
        t.text != "elseif" && t.text != "break") {
      fetch_deferred_ = true;
      return ref;
    }
    f.pos = t.end;
    if (t.kind == TokenKind::directive) {
      run_directive(ref);
    } else if (t.kind == TokenKind::identifier) {
      if (!deferred_warnings_.empty()) use_deferred_warnings(ref);
      // Only looked at (no reference count taken): most identifiers are neither.
      const std::shared_ptr<Value>* holder = symbols_.entry(t);
      const Value* value = holder ? holder->get() : nullptr;
      if (const auto* array = value ? std::get_if<ArrayRef>(value) : nullptr; array && raw_peek().is_symbol("[")) {
        const ArrayRef held = *array;
        return array_element_token(ref, *held);
      }
      const auto* macro = value ? std::get_if<Shared<MacroDef>>(value) : nullptr;
      if (!macro) return ref;
      if (defer_directives) {  // likewise the macro call
        f.pos = t.offset;
        fetch_deferred_ = true;
        return ref;
      }
      const Shared<MacroDef> held = *macro;  // the call may rebind the name
      call_macro(ref, held);
    } else {
      return ref;
    }
    if (lookahead_) {
      TokenRef r = std::move(*lookahead_);
      lookahead_.reset();
      if (!lookahead_deferred_) return r;
      // A directive or macro call the directive only looked at (accept_before_directive):
      // the stream still stands before it, so it runs now, on this loop's next turn.
      lookahead_deferred_ = false;
    }
  }
}

// A lexing error is reported like a parse error: with the include files and macro calls
// the frame was entered through.
Token Parser::lex_uncached(const Frame& f, TextPos pos, bool once) const {
  try {
    return once ? f.file->lex_once(pos) : f.file->lex(pos);
  } catch (const InputError& e) {
    throw InputError(e.loc(), e.what(), notes(f.context));
  }
}

TokenRef Parser::next_raw() {
  Frame& f = frame();
  TokenRef ref{lex(f, f.pos), f.file, f.context};
  f.pos = ref.token.end;  // end_of_file's end is the end of the text: it stays there
  return ref;
}

Token Parser::raw_peek() const {
  const Frame& f = frames_.back();
  return lex(f, f.pos);
}


// A #declare's optional ';' is looked for this way: had the look ahead run the directive
// after it (the next #declare), each statement would run inside the one before — one more
// level of C++ calls per statement, through every iteration of a #while, until the stack
// gave out (a meshmaker.inc loop did under AddressSanitizer).
bool Parser::accept_before_directive(std::string_view symbol) {
  const int outer = defer_directives_;
  defer_directives_ = 1;
  const bool found = peek_operator()->is_symbol(symbol);
  defer_directives_ = outer;
  if (found) next();
  return found;
}

void Parser::error_not_expected(std::string_view symbol, std::string_view after, std::string_view detail) {
  const TokenRef t = next();
  if (after.empty()) error(t.where(), fmt::format("expected '{}' but found {}", symbol, describe(*t)));
  error(t.where(), fmt::format("expected '{}' after {} but found {}", symbol, fill(after, detail), describe(*t)));
}

bool Parser::accept_word(std::string_view word) {
  if (!peek()->is_word(word)) return false;
  next();
  return true;
}

std::string Parser::expect_raw_identifier(std::string_view after) {
  const TokenRef t = lookahead_ ? next() : next_raw();
  if (t->kind != TokenKind::identifier)
    error(t.where(), fmt::format("expected an identifier after {} but found {}", after, describe(*t)));
  return t->text;
}

void Parser::push_frame(Frame frame) {
  if (frame.kind != FrameKind::main) symbols_.push_scope();
  if (frame.kind == FrameKind::macro) ++macro_depth_;
  if (frame.kind == FrameKind::include) ++include_depth_;
  frames_.push_back(std::move(frame));
}

void Parser::pop_frame() {
  const FrameKind kind = frames_.back().kind;
  frames_.pop_back();
  symbols_.pop_scope();
  if (kind == FrameKind::macro) --macro_depth_;
  if (kind == FrameKind::include) --include_depth_;
}

TokenRef Parser::skip_region(SkipStop stop, const Where& opened_at, std::string_view opener) {
  int depth = 0;
  while (true) {
    Frame& f = frame();
    const Token t = lex(f, f.pos);
    if (t.kind == TokenKind::end_of_file)
      error(opened_at, fmt::format("missing #end: the {} opened here is never closed", opener));
    f.pos = t.end;
    if (t.kind != TokenKind::directive) continue;
    const TokenRef ref{t, f.file, f.context};
    if (opens_block(t)) {
      ++depth;
    } else if (t.text == "end") {
      if (depth == 0) return ref;
      --depth;
    } else if (depth == 0) {
      if (stop == SkipStop::else_or_end && (t.text == "else" || t.text == "elseif")) return ref;
      if (stop == SkipStop::case_or_end && (t.text == "case" || t.text == "range" || t.text == "else")) return ref;
    }
  }
}

void Parser::skip_nested_ends(int levels, const Where& opened_at) {
  while (levels > 0) {
    skip_region(SkipStop::end_only, opened_at, "block");
    --levels;
  }
}

std::shared_ptr<const TokenSource> Parser::load(std::shared_ptr<const SourceFile> file) {
  auto source = std::make_shared<const TokenSource>(std::move(file));
  files_.push_back(source);
  return source;
}

}  // namespace solidray
