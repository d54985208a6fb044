// Directives and macro calls. They run inside the input layer (Parser::fetch), so they may
// appear between any two tokens, even inside an object block or an argument list.

#include <fmt/format.h>

#include <algorithm>

#include <cmath>
#include <iostream>

#include "scene/parser_construction.hpp"
#include "scene/parser_impl.hpp"
#include "scene/source_reader.hpp"
#include "scene/parser_keywords.hpp"

namespace solidray {

namespace {

// POV-Ray's tolerance for `=` between floats, used for #case as well.
constexpr double equality_epsilon = 1e-10;

}  // namespace

void Parser::run_directive(TokenRef d) {
  const std::string_view name = d->text;
  if (name == "declare") return directive_declare(d, false);
  if (name == "local") return directive_declare(d, true);
  if (name == "undef") return directive_undef(d);
  if (name == "include") return directive_include(d);
  if (name == "version") return directive_version(d);
  if (name == "if") return directive_if(d);
  if (name == "ifdef") return directive_ifdef(d, true);
  if (name == "ifndef") return directive_ifdef(d, false);
  if (name == "else" || name == "elseif") return directive_else(d);
  if (name == "end") return directive_end(d);
  if (name == "while") return directive_while(d);
  if (name == "for") return directive_for(d);
  if (name == "switch") return directive_switch(d);
  if (name == "case") return directive_case(d, false);
  if (name == "range") return directive_case(d, true);
  if (name == "break") return directive_break(d);
  if (name == "macro") return directive_macro(d);
  if (name == "debug" || name == "warning" || name == "error") return directive_message(d);
  if (name == "default") return directive_default(d);
  if (name == "fopen") return directive_fopen(d);
  if (name == "read") return directive_read(d);
  if (name == "write") return directive_write(d);
  if (name == "fclose") return directive_close(d);
  if (is_directive_name(name)) error(d.where(), fmt::format("#{} is not supported yet", name));
  error(d.where(), fmt::format("unknown directive '#{}'", name));
}

void Parser::directive_declare(TokenRef d, bool local) {
  TokenRef name = lookahead_ ? next() : next_raw();
  if (name->is_word("deprecated")) {
    // `#declare deprecated [once] "message" Name = …`: the deprecation message is not shown.
    if (raw_peek().is_word("once")) next_raw();
    parse_string("after 'deprecated'");
    name = lookahead_ ? next() : next_raw();
  }
  if (name->kind != TokenKind::identifier)
    error(name.where(), fmt::format("expected an identifier after #{} but found {}", d->text, describe(*name)));
  if (is_reserved_word(name->text))
    error(name.where(), fmt::format("'{}' is a reserved word and cannot be declared", name->text));
  if (!lookahead_ && raw_peek().is_symbol("[")) {
    assign_array_element(name);  // #declare A[i] = …, #local likewise changes the array
    if (accept_before_directive(";")) accept_before_directive(";");  // as after a float (below)
    return;
  }
  expect("=", "the name {}", name->text);
  const std::size_t scope = symbols_.scopes();  // #local's, even if the value ends in a macro
  // In an include file, warnings about the value wait until the scene uses the identifier.
  std::vector<DeferredWarning> deferred;
  std::vector<DeferredWarning>* const outer = deferring_;
  const bool defer = outer || frame().kind == FrameKind::include;
  if (defer) deferring_ = &deferred;
  Value value;
  const int outer_defer = defer_directives_;
  try {
    defer_directives_ = 1;
    const LessCompares compares(*this, false);  // `#declare N = 14 <…` even inside ( … )
    value = parse_rvalue();
  } catch (...) {
    deferring_ = outer;
    defer_directives_ = outer_defer;
    throw;
  }
  defer_directives_ = outer_defer;
  deferring_ = outer;
  if (outer) outer->insert(outer->end(), deferred.begin(), deferred.end());
  if (deferred.empty())
    deferred_warnings_.erase(name->text);
  else
    deferred_warnings_[name->text] = std::move(deferred);
  const bool numeric = std::holds_alternative<Numeric>(value);
  if (local)
    symbols_.declare_local(name->text, std::move(value), scope);
  else
    symbols_.declare(name->text, std::move(value));
  // The value is stored before looking for the optional ';', so that a directive read
  // while looking already sees it. After a float, vector or colour POV-Ray 3.7 reads up
  // to two (`#declare A = 1;;` parses, `;;;` and `#declare S = "a";;` do not): so a macro
  // whose body ends in `expression;`, as meshmaker.inc's FindPoint, can be called as
  // `#local P = FindPoint(u, v);`.
  if (accept_before_directive(";") && numeric) accept_before_directive(";");
}

// #default { texture { … } | pigment { … } | finish { … } | normal { … } }: changes the
// texture that objects, textures, pigments and finishes declared afterwards start from.
void Parser::directive_default(TokenRef d) {
  expect("{", "#default");
  Texture texture = default_texture();
  while (true) {
    const TokenRef t = next();
    if (t->is_symbol("}")) break;
    if (t->is_word("texture"))
      parse_texture_body(texture);
    else if (t->is_word("pigment"))
      parse_pigment_body(texture.pigment);
    else if (t->is_word("finish"))
      parse_finish_body(texture.finish);
    else if (t->is_word("normal"))
      parse_normal_body(texture.normal);
    else if (t->kind == TokenKind::identifier && is_reserved_word(t->text))
      skip_unsupported(t, "#default");
    else
      error_expected("texture, pigment, finish, normal or '}' in #default", t);
  }
  (void)d;
  set_default_texture(texture);
  scene_default_texture_ = std::move(texture);
}

void Parser::directive_undef(TokenRef d) {
  const TokenRef name = lookahead_ ? next() : next_raw();
  if (name->kind != TokenKind::identifier)
    error(name.where(), fmt::format("expected an identifier after #undef but found {}", describe(*name)));
  if (!symbols_.undefine(name->text))
    warn(name.where(), fmt::format("#undef of '{}', which is not defined", name->text));
  (void)d;
}

std::vector<std::filesystem::path> Parser::include_candidates(const std::string& name) const {
  namespace fs = std::filesystem;
  const fs::path wanted(name);
  std::vector<fs::path> candidates;
  if (wanted.is_absolute()) {
    candidates.push_back(wanted);
  } else {
    candidates.push_back(frames_.back().dir / wanted);
    for (const auto& dir : options_.library_paths) candidates.push_back(dir / wanted);
    if (!options_.standard_include_dir.empty()) candidates.push_back(options_.standard_include_dir / wanted);
  }
  return candidates;
}

std::filesystem::path Parser::find_file(const std::string& name) const {
  namespace fs = std::filesystem;
  if (auto it = written_files_.find(name); it != written_files_.end()) return it->second;
  const bool has_extension = fs::path(name).has_extension();
  std::error_code ec;
  for (const auto& c : include_candidates(name)) {
    if (fs::is_regular_file(c, ec)) return c;
    if (!has_extension) {
      fs::path with_inc = c;
      with_inc += ".inc";
      if (fs::is_regular_file(with_inc, ec)) return with_inc;
    }
  }
  return {};
}

bool Parser::lies_below(const std::filesystem::path& path, const std::vector<std::filesystem::path>& roots) {
  std::error_code ec;
  // Absolute first: weakly_canonical leaves a relative path none of whose parts exists
  // (a file about to be written in the current folder) relative.
  const auto canonical = std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec);
  if (ec) return false;
  for (const auto& root : roots) {
    // `canonical` lies below `root` when root's components are a prefix of its components.
    auto [r, c] = std::mismatch(root.begin(), root.end(), canonical.begin(), canonical.end());
    if (r == root.end() || (std::next(r) == root.end() && r->empty())) return true;
  }
  return false;
}

std::string Parser::file_cache_key(const std::filesystem::path& path) {
  std::error_code ec;
  std::string key = std::filesystem::weakly_canonical(path, ec).string();
  return ec ? path.string() : key;
}

bool Parser::may_read(const std::filesystem::path& path) const { return lies_below(path, readable_roots_); }

bool Parser::may_write(const std::filesystem::path& path) const { return lies_below(path, writable_roots_); }

void Parser::count_loop_iteration(const Where& loop) {
  if (++loop_iterations_ > options_.max_iterations)
    error(loop, fmt::format("more than {} loop iterations in all: is this loop endless? (raise the limit with "
                            "--max-iterations)",
                            options_.max_iterations));
}

std::filesystem::path Parser::find_include(const std::string& name, const Where& at) const {
  if (auto found = find_file(name); !found.empty()) {
    if (!may_read(found))
      error(at, fmt::format("reading '{}' is not allowed: a scene reads files only in its own folder, the library "
                            "paths and the standard include folder (--allow-path DIR permits another folder)",
                            found.string()));
    return found;
  }
  const auto candidates = include_candidates(name);
  std::string looked;
  for (const auto& c : candidates) {
    const std::filesystem::path folder = c.parent_path();
    looked += fmt::format("{}'{}'", looked.empty() ? "" : ", ", folder.empty() ? "." : folder.string());
  }
  error(at, fmt::format("cannot find include file \"{}\" (looked in {})", name, looked));
}

void Parser::directive_include(TokenRef d) {
  if (include_depth_ >= max_include_depth)
    error(d.where(), fmt::format("#include nested more than {} deep (does a file include itself?)", max_include_depth));
  const std::string name = parse_string("after #include");
  const std::filesystem::path path = find_include(name, d.where());
  const std::string key = file_cache_key(path);
  std::shared_ptr<const TokenSource> tokens;
  if (auto it = file_cache_.find(key); it != file_cache_.end()) {
    tokens = it->second;
  } else {
    flush_written_files();  // strings.inc's Parse_String includes the file it has just written
    auto text = read_whole_file(path);
    if (!text) error(d.where(), fmt::format("cannot read include file '{}'", path.string()));
    auto file = std::make_shared<SourceFile>();
    file->path = path.lexically_normal().string();
    file->text = std::move(*text);
    try {
      tokens = load(std::move(file));
    } catch (const InputError& e) {
      // A file the lexer cannot take (too large): add where it was included from.
      auto chain = notes(d.context);
      chain.insert(chain.begin(), DiagnosticNote{d.loc(), "included from here"});
      throw InputError(e.loc(), e.what(), chain);
    }
    file_cache_[key] = tokens;
  }
  Frame f;
  f.kind = FrameKind::include;
  f.file = tokens.get();
  f.pos = tokens->begin();
  f.dir = path.parent_path();
  f.context = std::make_shared<CallContext>(CallContext{d.loc(), {}, d.context});
  push_frame(std::move(f));
}

void Parser::directive_version(TokenRef) {
  version_ = parse_float("#version");
  version_set_ = true;
  accept(";");
}

double Parser::parse_condition(std::string_view directive) {
  expect("(", directive);
  const LessCompares compares(*this, true);
  const double value = parse_float(directive);
  expect(")", "the condition of {}", directive);
  return value;
}

void Parser::enter_if(bool condition, const Where& loc, std::string_view opener) {
  while (!condition) {
    const TokenRef stop = skip_region(SkipStop::else_or_end, loc, opener);
    if (stop->text == "end") return;
    if (stop->text == "else") break;
    condition = parse_condition("#elseif") != 0;  // #elseif (…)
  }
  frame().blocks.emplace_back(BlockKind::if_, loc);
}

void Parser::directive_if(TokenRef d) { enter_if(parse_condition("#if") != 0, d.where(), "#if"); }

void Parser::directive_ifdef(TokenRef d, bool want_defined) {
  const std::string directive = want_defined ? "#ifdef" : "#ifndef";
  expect("(", directive);
  const TokenRef id = lookahead_ ? next() : next_raw();
  if (id->kind != TokenKind::identifier)
    error(id.where(), fmt::format("expected an identifier after '{} (' but found {}", directive, describe(*id)));
  const std::string name = id->text;
  const bool defined = !lookahead_ && raw_peek().is_symbol("[") ? element_defined(id) : symbols_.find(name) != nullptr;
  expect(")", directive + " (" + name);
  enter_if(defined == want_defined, d.where(), directive);
}

void Parser::directive_else(TokenRef d) {
  auto& blocks = frame().blocks;
  if (!blocks.empty() && blocks.back().kind == BlockKind::if_) {
    // The branch that ran is over: skip the rest up to #end.
    const Where opened = blocks.back().loc;
    blocks.pop_back();
    skip_region(SkipStop::end_only, opened, "#if");
    return;
  }
  if (!blocks.empty() && blocks.back().kind == BlockKind::switch_ && d->text == "else") {
    blocks.back().switch_running = true;  // the default branch (or a fall-through into it)
    return;
  }
  error(d.where(), fmt::format("#{} without a matching #if", d->text));
}

void Parser::directive_end(TokenRef d) {
  Frame& f = frame();
  if (f.blocks.empty()) {
    if (f.kind == FrameKind::macro) {
      pop_frame();  // the end of a macro body: return to the caller
      return;
    }
    error(d.where(), "#end without a matching #if, #while, #for, #switch or #macro");
  }
  Block& b = f.blocks.back();
  switch (b.kind) {
    case BlockKind::if_:
    case BlockKind::switch_:
      f.blocks.pop_back();
      return;
    case BlockKind::while_:
      // Back to the #while itself, which tests its condition again.
      count_loop_iteration(b.loc);
      f.pos = b.restart;
      f.blocks.pop_back();
      return;
    case BlockKind::for_: {
      const auto variable = symbols_.find(b.loop_variable);
      const Numeric* n = variable ? value_as<Numeric>(*variable) : nullptr;
      if (!n || !n->is_scalar())
        error(d.where(), fmt::format("the #for variable '{}' is no longer a float", b.loop_variable));
      const double value = n->value() + b.loop_step;
      *variable = Numeric::scalar(value);
      const bool more =
          b.loop_step > 0 ? value <= b.loop_end + equality_epsilon : value >= b.loop_end - equality_epsilon;
      if (more) {
        count_loop_iteration(b.loc);
        f.pos = b.restart;
      } else {
        f.blocks.pop_back();
      }
      return;
    }
  }
}

void Parser::directive_while(TokenRef d) {
  const TextPos restart = d->offset;  // the #while token itself
  if (parse_condition("#while") != 0) {
    Block b(BlockKind::while_, d.where());
    b.restart = restart;
    frame().blocks.push_back(std::move(b));
  } else {
    skip_region(SkipStop::end_only, d.where(), "#while");
  }
}

void Parser::directive_for(TokenRef d) {
  expect("(", "#for");
  const std::string variable = expect_raw_identifier("'#for ('");
  if (is_reserved_word(variable))
    error(d.where(), fmt::format("'{}' is a reserved word and cannot be declared", variable));
  expect(",", "the #for variable");
  const double start = parse_float("the start of #for");
  expect(",", "the start of #for");
  const double end = parse_float("the end of #for");
  double step = 1;
  if (accept(",")) step = parse_float("the step of #for");
  expect(")", "#for (…");
  if (step == 0) error(d.where(), "#for with a step of 0 never ends");
  symbols_.declare_local(variable, Numeric::scalar(start));
  const bool run = step > 0 ? start <= end + equality_epsilon : start >= end - equality_epsilon;
  if (!run) {
    skip_region(SkipStop::end_only, d.where(), "#for");
    return;
  }
  Block b(BlockKind::for_, d.where());
  b.restart = frame().pos;
  b.loop_variable = variable;
  b.loop_end = end;
  b.loop_step = step;
  frame().blocks.push_back(std::move(b));
}

// #switch reads nothing up to its first #case/#range/#else; each of those decides whether
// its tokens are read. A matching branch runs until #break (falling through later #case
// lines) or #end.
void Parser::directive_switch(TokenRef d) {
  Block b(BlockKind::switch_, d.where());
  b.switch_value = parse_condition("#switch");
  frame().blocks.push_back(std::move(b));
  const TokenRef stop = skip_region(SkipStop::case_or_end, d.where(), "#switch");
  frame().pos = stop->offset;  // let the #case/#range/#else/#end run as usual
}

void Parser::directive_case(TokenRef d, bool range) {
  auto& blocks = frame().blocks;
  if (blocks.empty() || blocks.back().kind != BlockKind::switch_)
    error(d.where(), fmt::format("#{} outside a #switch", d->text));
  bool match = false;
  const double value = blocks.back().switch_value;
  if (range) {
    expect("(", "#range");
    const double lo = parse_float("the low end of #range");
    expect(",", "the low end of #range");
    const double hi = parse_float("the high end of #range");
    expect(")", "#range (…");
    match = lo <= value && value <= hi;
  } else {
    match = std::abs(parse_condition("#case") - value) < equality_epsilon;
  }
  Block& sw = frame().blocks.back();
  if (sw.switch_running) return;  // falling through from the previous branch
  if (match) {
    sw.switch_running = true;
    return;
  }
  const Where opened = sw.loc;
  const TokenRef stop = skip_region(SkipStop::case_or_end, opened, "#switch");
  frame().pos = stop->offset;
}

void Parser::directive_break(TokenRef d) {
  auto& blocks = frame().blocks;
  int levels = 0;
  for (auto b = blocks.rbegin(); b != blocks.rend(); ++b) {
    ++levels;
    if (b->kind != BlockKind::if_) {
      const Where opened = b->loc;
      blocks.erase(blocks.end() - levels, blocks.end());
      skip_nested_ends(levels, opened);
      return;
    }
  }
  error(d.where(), "#break outside a #switch, #while or #for");
}

void Parser::directive_macro(TokenRef d) {
  auto macro = std::make_shared<MacroDef>();
  macro->name = expect_raw_identifier("#macro");
  macro->loc = d.loc();
  if (is_reserved_word(macro->name))
    error(d.where(), fmt::format("'{}' is a reserved word and cannot name a macro", macro->name));
  expect("(", "#macro " + macro->name);
  // Read raw, so that a parameter named like an existing macro is not called. As in POV-Ray
  // the commas are optional and a trailing one is allowed: shapes3.inc has both a missing
  // comma (Half_Hollowed_Rounded_Cylinder2) and a trailing one (Rounded_Tube).
  while (true) {
    const TokenRef p = lookahead_ ? next() : next_raw();
    if (p->is_symbol(")")) break;
    if (p->is_symbol(",") && !macro->params.empty()) continue;
    if (p->kind != TokenKind::identifier)
      error(p.where(), fmt::format("expected a parameter name or ')' in the parameters of macro {} but found {}",
                                   macro->name, describe(*p)));
    macro->params.push_back(p->text);
  }
  macro->file = frame().file;
  macro->body_begin = frame().pos;
  skip_region(SkipStop::end_only, d.where(), "#macro");
  const std::string name = macro->name;
  symbols_.declare(name, Value(Shared<MacroDef>(std::move(macro))));
}

void Parser::directive_message(TokenRef d) {
  const std::string text = parse_string("after #" + d->text);
  if (d->text == "debug") {
    std::cerr << text;
  } else if (d->text == "warning") {
    warn(d.where(), text);
  } else {
    error(d.where(), text);
  }
}

// A macro call runs its body as if its tokens stood at the call: the arguments are evaluated
// first, in the caller's scope; the body then reads from a frame with its own local scope
// holding the parameters. A plain identifier argument is passed by reference.
void Parser::call_macro(TokenRef name, const std::shared_ptr<const MacroDef>& macro) {
  if (macro_depth_ >= max_macro_depth)
    error(name.where(),
          fmt::format("macro '{}': calls nested more than {} deep (endless recursion?)", macro->name, max_macro_depth));
  expect("(", "the macro name '{}'", macro->name);
  std::vector<std::shared_ptr<Value>> args;
  if (!accept(")")) {
    while (true) {
      // The next two tokens, without running anything: the lookahead (if any) then raw ones.
      const Frame& f = frames_.back();
      const Token first = lookahead_ ? **lookahead_ : raw_peek();
      const Token second = lex(f, lookahead_ ? f.pos : first.end);
      std::shared_ptr<Value> by_reference;
      if (first.kind == TokenKind::identifier && (second.is_symbol(",") || second.is_symbol(")"))) {
        by_reference = symbols_.find(first.text);
        if (by_reference && value_as<MacroDef>(*by_reference)) by_reference.reset();
      }
      if (by_reference) {
        if (lookahead_)
          lookahead_.reset();
        else
          next_raw();
        args.push_back(std::move(by_reference));
      } else {
        const LessCompares compares(*this, true);  // commas end the arguments
        args.push_back(std::make_shared<Value>(parse_rvalue()));
      }
      // Commas between the arguments are optional, as in POV-Ray (incdemo/shapes.pov:
      // `Align_Object(Center_Object(…, x) -y, <0, 0, 0>)`), and one may follow the last
      // (POV-Ray 3.7 reads M(1, 2,) as M(1, 2); meshmaker's SweepSpline templates end so).
      if (accept(",")) {
        if (accept(")")) break;
        continue;
      }
      const TokenRef after = peek();
      const bool another = after->kind == TokenKind::number || after->kind == TokenKind::string ||
                           after->kind == TokenKind::identifier || after->is_symbol("<") || after->is_symbol("(") ||
                           after->is_symbol("-") || after->is_symbol("+") || after->is_symbol("!");
      if (another) continue;
      expect(")", "the arguments of macro '{}'", macro->name);
      break;
    }
  }
  if (args.size() != macro->params.size())
    error_argument_count(name, "macro", macro->name, macro->loc, macro->params.size(), args.size());
  Frame f;
  f.kind = FrameKind::macro;
  f.file = macro->file;
  f.pos = macro->body_begin;
  f.dir = frame().dir;
  f.context = std::make_shared<CallContext>(CallContext{name.loc(), macro->name, name.context});
  push_frame(std::move(f));
  for (std::size_t i = 0; i < args.size(); ++i) symbols_.bind_local(macro->params[i], std::move(args[i]));
}

}  // namespace solidray
