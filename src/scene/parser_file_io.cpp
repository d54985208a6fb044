// #fopen, #read, #write and #fclose: a scene's own files. Reading follows the read rule of
// #include (find_include); writing goes to real files, inside the folders a scene may write
// (the scene's folder and --allow-path folders), with POV-Ray's bytes.

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string_view>

#include "scene/parser_impl.hpp"
#include "scene/parser_keywords.hpp"
#include "scene/source_reader.hpp"

namespace solidray {

namespace fs = std::filesystem;

// #fopen Id "name" read|write|append. `write` creates the file or empties it, `append` adds
// to its end (creating it when missing), as POV-Ray 3.7 does; both at the #fopen.
void Parser::directive_fopen(TokenRef d) {
  const std::string id = expect_raw_identifier("#fopen");
  if (is_reserved_word(id)) error(d.where(), fmt::format("'{}' is a reserved word and cannot name a file", id));
  const Where name_at = peek().where();
  const std::string name = parse_string("after #fopen " + id);
  const TokenRef mode = next();
  if (!mode->is_word("read") && !mode->is_word("write") && !mode->is_word("append"))
    error_expected("'read', 'write' or 'append' after the file name", mode);
  // Reopening an identifier closes its file first (its buffered bytes must not land in a
  // file that this #fopen has just emptied).
  if (auto old = open_files_.find(id); old != open_files_.end()) {
    close_file(old->second, d.where());
    open_files_.erase(old);
  }
  OpenFile file;
  file.name = name;
  file.opened_at = name_at;
  if (mode->is_word("read")) {
    file.reading = true;
    const fs::path path = find_include(name, name_at);
    flush_written_files();  // a file this parse is still writing is read as written so far
    auto text = read_whole_file(path);
    if (!text) error(name_at, fmt::format("cannot read '{}'", path.string()));
    auto source = std::make_shared<SourceFile>();
    source->path = name;
    source->text = std::move(*text);
    file.tokens = load(std::move(source));
    file.pos = file.tokens->begin();
  } else {
    open_for_writing(file, mode->is_word("append"), name_at);
  }
  open_files_[id] = std::move(file);
  symbols_.declare(id, UnsupportedValue{"file"});
}

fs::path Parser::output_path(const std::string& name, const Where& at) const {
  if (name.empty()) error(at, "#fopen needs a file name, not an empty string");
  // A relative name is written in the main scene's folder, where its image goes by default
  // and where a later #fopen … read or #include looks first (POV-Ray writes in the current
  // directory: the same folder when a scene is rendered from its own folder).
  const fs::path wanted(name);
  const fs::path path = wanted.is_absolute() ? wanted : scene_dir_ / wanted;
  if (!may_write(path)) {
    std::error_code ec;
    const fs::path folder = fs::weakly_canonical(scene_dir_.empty() ? "." : scene_dir_, ec);
    error(at, fmt::format("writing '{}' is not allowed: a scene writes files only in its own folder ('{}') "
                          "and its subfolders (--allow-path DIR permits another folder)",
                          path.lexically_normal().string(), folder.string()));
  }
  std::error_code ec;
  if (fs::is_directory(path, ec)) error(at, fmt::format("cannot write '{}': it is a folder", path.string()));
  // POV-Ray would empty the scene file being parsed; a slip of a name should not cost the scene.
  if (!scene_file_.empty() && file_cache_key(fs::absolute(path, ec)) == scene_file_)
    error(at, fmt::format("writing '{}' would overwrite the scene file being parsed", path.string()));
  return path;
}

void Parser::open_for_writing(OpenFile& file, bool append, const Where& at) {
  file.path = output_path(file.name, at);
  errno = 0;
  file.out.reset(std::fopen(file.path.c_str(), append ? "ab" : "wb"));
  if (!file.out)
    error(at, fmt::format("cannot open '{}' for writing: {}", file.path.string(),
                          errno ? std::strerror(errno) : "unknown error"));
  // An #include of this file from now on reads what is written now, not an earlier text.
  file_cache_.erase(file_cache_key(file.path));
  written_files_[file.name] = file.path;
}

void Parser::close_file(OpenFile& file, const Where& at) {
  if (!file.out) return;
  const bool failed = std::ferror(file.out.get()) != 0;
  errno = 0;
  const bool close_failed = std::fclose(file.out.release()) != 0;
  if (failed || close_failed)
    error(at,
          fmt::format("writing '{}' failed: {}", file.path.string(), errno ? std::strerror(errno) : "a write error"));
}

void Parser::flush_written_files() {
  for (auto& [id, file] : open_files_)
    if (file.out) std::fflush(file.out.get());
}

void Parser::close_written_files() {
  // POV-Ray closes a file the scene never closed at the end of the parse, silently.
  for (auto& [id, file] : open_files_) close_file(file, file.opened_at);
  open_files_.clear();
}

// #read (Id, Var, …): each variable gets the next float, vector or string of the file; at
// the end of the file the file identifier becomes undefined (POV-Ray's rule).
void Parser::directive_read(TokenRef d) {
  expect("(", "#read");
  const TokenRef id = next();
  auto it = open_files_.find(id->text);
  if (id->kind != TokenKind::identifier || it == open_files_.end() || !it->second.reading)
    error(id.where(), fmt::format("#read needs a file opened with #fopen … read, not {}", describe(*id)));
  OpenFile& file = it->second;
  const TokenSource& source = *file.tokens;
  // The file's next token, not consumed; take() consumes it.
  auto at = [&] { return source.lex(file.pos); };
  auto take = [&] {
    const Token t = at();
    file.pos = t.end;
    return t;
  };
  auto read_number = [&]() {
    double sign = 1;
    while (at().is_symbol("-") || at().is_symbol("+")) {
      if (take().is_symbol("-")) sign = -sign;
    }
    if (at().kind != TokenKind::number)
      error(id.where(), fmt::format("#read: expected a number in '{}' but found {}", file.name, describe(at())));
    return sign * take().number;
  };
  while (accept(",")) {
    const TokenRef var = lookahead_ ? next() : next_raw();
    if (var->kind != TokenKind::identifier || is_reserved_word(var->text))
      error_expected("an identifier to #read into", var);
    if (at().is_symbol(",")) take();
    if (at().kind == TokenKind::end_of_file) {
      symbols_.undefine(id->text);
      open_files_.erase(it);
      // The rest of the variables stay unread, up to the ')' (the scene's end never
      // supplies one: an error, not an endless wait).
      for (TokenRef t = next(); !t->is_symbol(")"); t = next())
        if (t->kind == TokenKind::end_of_file) error(d.where(), "this #read is never closed: expected ')'");
      return;
    }
    Value value;
    if (at().kind == TokenKind::string) {
      value = std::string(take().text);
    } else if (at().is_symbol("<")) {
      take();
      Numeric v;
      v.kind = Numeric::Kind::vector;
      v.size = 0;
      while (!at().is_symbol(">")) {
        if (v.size == 5)
          error(id.where(), fmt::format("#read: a vector in '{}' has more than 5 components", file.name));
        v.c[v.size++] = read_number();
        if (at().is_symbol(",")) take();
      }
      take();
      if (v.size < 2) error(id.where(), fmt::format("#read: a vector in '{}' needs 2 components", file.name));
      value = v;
    } else {
      value = Numeric::scalar(read_number());
    }
    symbols_.declare(var->text, std::move(value));
  }
  expect(")", "the variables of #read");
}

namespace {

// The binary types of #write: `uint16be <1, 258>` writes each component as that integer.
struct BinaryType {
  std::string_view word;
  int bytes;
  bool is_signed;
  bool big_endian;
};
constexpr BinaryType binary_types[] = {
    {"uint8", 1, false, false},    {"sint8", 1, true, false},    {"uint16be", 2, false, true},
    {"uint16le", 2, false, false}, {"sint16be", 2, true, true},  {"sint16le", 2, true, false},
    {"sint32be", 4, true, true},   {"sint32le", 4, true, false},
};

// A value as POV-Ray 3.7 writes it in that type: rounded to the nearest integer (halves up:
// 2.5 → 3, -1.5 → -1), clamped to the type's range (uint8 300 → 255, -1 → 0), two's
// complement, in the type's byte order.
void append_binary(std::string& out, const BinaryType& type, double value) {
  const int bits = 8 * type.bytes;
  const double lowest = type.is_signed ? -std::ldexp(1.0, bits - 1) : 0.0;
  const double highest = std::ldexp(1.0, type.is_signed ? bits - 1 : bits) - 1;
  const double rounded = std::floor(value + 0.5);
  const double clamped = std::isnan(rounded) ? 0.0 : std::clamp(rounded, lowest, highest);
  const auto word = static_cast<std::uint32_t>(static_cast<std::int64_t>(clamped));
  for (int k = 0; k < type.bytes; ++k) {
    const int shift = 8 * (type.big_endian ? type.bytes - 1 - k : k);
    out += static_cast<char>((word >> shift) & 0xff);
  }
}

}  // namespace

// #write (Id, value, …): strings as they are; floats as C's %g writes them (0.333333,
// 1e+06); vectors as <x,y,z> and a space, each component by %g; a binary type and a float or
// vector as bytes: POV-Ray 3.7's bytes. Each value is written as it is evaluated, so a
// later error in the list leaves the earlier ones in the file, as in POV-Ray.
void Parser::directive_write(TokenRef d) {
  expect("(", "#write");
  const TokenRef id = next();
  auto it = open_files_.find(id->text);
  if (id->kind != TokenKind::identifier || it == open_files_.end() || it->second.reading)
    error(id.where(), fmt::format("#write needs a file opened with #fopen … write, not {}", describe(*id)));
  std::string out;
  while (!peek()->is_symbol(")")) {  // commas between the values are optional
    if (accept(",")) continue;
    const BinaryType* binary = nullptr;
    for (const BinaryType& type : binary_types)
      if (peek()->is_word(type.word)) binary = &type;
    if (binary) next();
    const Where loc = peek().where();
    const Value v = parse_expression();
    out.clear();
    if (const auto* s = std::get_if<std::string>(&v); s && !binary) {
      out = *s;
    } else {
      const Numeric n =
          numeric_of(v, loc, binary ? "a float or vector to #write" : "a string, float or vector to #write");
      if (n.kind == Numeric::Kind::color)  // an error in POV-Ray too ("Expected 'string', colour …")
        error(loc, "#write takes strings, floats and vectors, not a colour (write its components: C.red, …)");
      if (binary) {
        for (int i = 0; i < n.size; ++i) append_binary(out, *binary, n.c[i]);
      } else if (n.is_scalar()) {
        out = fmt::format("{:g}", n.value());
      } else {
        out = fmt::format("<{:g}", n.c[0]);
        for (int i = 1; i < n.size; ++i) out += fmt::format(",{:g}", n.c[i]);
        out += "> ";
      }
    }
    // Looked up again: a macro among the values may have closed the file.
    it = open_files_.find(id->text);
    if (it == open_files_.end() || !it->second.out)
      error(loc, fmt::format("the file '{}' was closed while #write evaluated its values", id->text));
    if (std::fwrite(out.data(), 1, out.size(), it->second.out.get()) != out.size())
      error(d.where(), fmt::format("writing '{}' failed: {}", it->second.path.string(), std::strerror(errno)));
  }
  next();
}

void Parser::directive_close(TokenRef d) {
  const std::string id = expect_raw_identifier("#fclose");
  symbols_.undefine(id);
  auto it = open_files_.find(id);
  if (it == open_files_.end()) {
    warn(d.where(), fmt::format("#close of '{}', which is not an open file", id));
    return;
  }
  OpenFile file = std::move(it->second);
  open_files_.erase(it);
  close_file(file, d.where());
}

}  // namespace solidray
