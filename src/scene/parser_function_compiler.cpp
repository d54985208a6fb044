// Compiling a function's body for the render (isosurfaces, the `function` pattern): the
// body is read once more, by a grammar of its own that builds a FunctionProgram instead of
// computing a value. The precedence is the scene expressions' (parser_expressions.cpp):
//   c ? a : b  →  & |  →  < <= = != >= >  →  + -  →  * /  →  unary + - !  →  primary
// Names are looked up when compiled: parameters (and sum/prod loop variables) become
// variables; other identifiers must hold floats (or vectors with `.x`-style members), or
// functions, which are compiled in turn and called; identifiers a declared function's body
// names keep their values from the declaration, as at a parse-time call.
//
// Pattern functions are programs of their own (their pattern's value), and a pigment,
// spline or transform function's colour or vector is read one component at a time
// (`P(x, y, z).red`, `S(t).y`). What cannot be compiled yet (an unsupported internal
// function) throws NotCompiled: the caller drops the object or pattern with a warning. Anything else wrong
// is an ordinary parse error.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "scene/internal_functions.hpp"
#include "scene/parser_construction.hpp"
#include "scene/parser_impl.hpp"
#include "scene/parser_keywords.hpp"

namespace solidray {

namespace {

using Op = FunctionProgram::Op;
using Unary = FunctionProgram::Unary;
using Binary = FunctionProgram::Binary;

std::optional<Unary> unary_named(std::string_view f) {
  static constexpr std::pair<std::string_view, Unary> table[] = {
      {"abs", Unary::abs},     {"acos", Unary::acos},       {"acosh", Unary::acosh},     {"asin", Unary::asin},
      {"asinh", Unary::asinh}, {"atan", Unary::atan},       {"atanh", Unary::atanh},     {"ceil", Unary::ceil},
      {"cos", Unary::cos},     {"cosh", Unary::cosh},       {"degrees", Unary::degrees}, {"exp", Unary::exp},
      {"floor", Unary::floor}, {"int", Unary::int_},        {"ln", Unary::ln},           {"log", Unary::log},
      {"radians", Unary::radians}, {"sin", Unary::sin},     {"sinh", Unary::sinh},       {"sqrt", Unary::sqrt},
      {"tan", Unary::tan},     {"tanh", Unary::tanh},       {"sqr", Unary::sqr}};
  for (const auto& [name, u] : table)
    if (name == f) return u;
  return std::nullopt;
}

std::optional<Binary> binary_named(std::string_view f) {
  if (f == "atan2") return Binary::atan2;
  if (f == "mod") return Binary::mod;
  if (f == "pow") return Binary::pow;
  return std::nullopt;
}

// A pattern function's pattern: its value at the point (list patterns: the entry's number).
class PatternValue final : public FunctionProgram::External {
 public:
  explicit PatternValue(Pigment pattern) : pattern_(std::move(pattern)) {}
  double operator()(const double* a, std::uint32_t) const override {
    const Vec3 p(a[0], a[1], a[2]);
    if (pattern_.is_list()) return pattern_.index(p);
    if (pattern_.kind == PatternKind::solid || pattern_.kind == PatternKind::image_map ||
        pattern_.kind == PatternKind::layered)
      return 0;
    return pattern_.value(p);
  }

 private:
  Pigment pattern_;
};

// One component of a pigment function's colour: red, green, blue, filter, transmit (0 … 4)
// or gray (5, POV-Ray's 0.297 r + 0.589 g + 0.114 b).
class PigmentComponent final : public FunctionProgram::External {
 public:
  PigmentComponent(std::shared_ptr<const Pigment> pigment, int component)
      : pigment_(std::move(pigment)), component_(component) {}
  double operator()(const double* a, std::uint32_t) const override {
    const ColorFT c = pigment_->at(Vec3(a[0], a[1], a[2]));
    switch (component_) {
      case 0: return c.rgb.r;
      case 1: return c.rgb.g;
      case 2: return c.rgb.b;
      case 3: return c.filter;
      case 4: return c.transmit;
      default: return 0.297 * c.rgb.r + 0.589 * c.rgb.g + 0.114 * c.rgb.b;
    }
  }

 private:
  std::shared_ptr<const Pigment> pigment_;
  int component_;
};

// One component (0 … 4) of a spline function's value at t.
class SplineComponent final : public FunctionProgram::External {
 public:
  SplineComponent(std::shared_ptr<const Spline> spline, int component)
      : spline_(std::move(spline)), component_(component) {}
  double operator()(const double* a, std::uint32_t) const override {
    return spline_->at(a[0])[static_cast<std::size_t>(component_)];
  }

 private:
  std::shared_ptr<const Spline> spline_;
  int component_;
};

// One coordinate of a transform function's image of the point.
class TransformComponent final : public FunctionProgram::External {
 public:
  TransformComponent(std::shared_ptr<const Transform> transform, int component)
      : transform_(std::move(transform)), component_(component) {}
  double operator()(const double* a, std::uint32_t) const override {
    return transform_->point(Vec3(a[0], a[1], a[2]))[component_];
  }

 private:
  std::shared_ptr<const Transform> transform_;
  int component_;
};

// The program of x, y, z that calls `external` with them.
std::shared_ptr<const FunctionProgram> program_calling(std::shared_ptr<const FunctionProgram::External> external) {
  auto program = std::make_shared<FunctionProgram>();
  std::vector<std::int32_t> args;
  for (int i = 0; i < 3; ++i) {
    FunctionProgram::Node n;
    n.op = Op::variable;
    n.a = i;
    args.push_back(program->add(n));
  }
  FunctionProgram::Node call;
  call.op = Op::external;
  call.c = program->add_external(std::move(external));
  call.first_argument = program->add_arguments(args);
  call.argument_count = 3;
  program->set_root(program->add(call), 3, 3);
  return program;
}

}  // namespace

std::shared_ptr<const FunctionProgram> pattern_function(Pigment pattern) {
  return program_calling(std::make_shared<PatternValue>(std::move(pattern)));
}

struct Parser::FunctionCompilation {
  std::shared_ptr<FunctionProgram> program = std::make_shared<FunctionProgram>();
  std::vector<std::pair<std::string, int>> names;  // parameters, then loop variables in scope
  int variables = 0;                               // slots in use (the most at any time below)
  int depth = 0;

  std::int32_t constant(double v) {
    FunctionProgram::Node n;
    n.op = Op::constant;
    n.value = v;
    return program->add(n);
  }
  // A node of the given children, folded to a constant when they all are.
  std::int32_t node(Op op, std::int32_t a, std::int32_t b = -1, std::int32_t c = -1, std::int32_t d = -1,
                    std::uint8_t function = 0) {
    FunctionProgram::Node n;
    n.op = op;
    n.a = a;
    n.b = b;
    n.c = c;
    n.d = d;
    n.function = function;
    if (op == Op::select) n.select_arity = d >= 0 ? 4 : 3;
    const std::int32_t i = program->add(n);
    if (program->is_constant(i)) return constant(program->constant_value(i));
    return i;
  }
  // i, once its depth is checked (the evaluator recurses that deep).
  std::int32_t checked(Parser& parser, std::int32_t i, const Where& at) const {
    if (program->depth(i) > FunctionProgram::max_depth)
      parser.error(at, fmt::format("this function nests more than {} operations deep", FunctionProgram::max_depth));
    return i;
  }
  std::optional<int> slot_of(std::string_view name) const {
    for (auto it = names.rbegin(); it != names.rend(); ++it)
      if (it->first == name) return it->second;
    return std::nullopt;
  }
};

std::shared_ptr<const FunctionProgram> Parser::compile_function_body(const std::vector<std::string>& params,
                                                                     const Where& at) {
  FunctionCompilation c;
  if (params.size() > FunctionProgram::max_arguments)
    error(at, fmt::format("a function compiled for the render takes at most {} parameters",
                          FunctionProgram::max_arguments));
  for (const std::string& p : params) c.names.emplace_back(p, c.variables++);
  // x is also u, y also v, whatever the parameters' names (coordinate_parameter); the
  // coordinate names that stand for no parameter are 0 (compile_primary).
  for (std::string_view coordinate : {"x", "y", "z", "u", "v"}) {
    if (std::find(params.begin(), params.end(), coordinate) != params.end()) continue;
    if (const auto param = coordinate_parameter(params, coordinate))
      c.names.emplace_back(std::string(coordinate), static_cast<int>(*param));
  }
  const int parameters = c.variables;
  const std::int32_t root = compile_ternary(c);
  c.program->set_root(root, parameters, std::max(c.variables, parameters));
  return c.program;
}

std::shared_ptr<const FunctionProgram> Parser::compiled(const FunctionDef& def, TokenRef name) {
  if (def.compiled) return def.compiled;
  if (def.internal >= 0) {
    const InternalFunction* f = internal_function(def.internal);
    if (!f)
      throw NotCompiled{name.where(),
                        fmt::format("internal function {} cannot be compiled for the render yet", def.internal)};
    auto program = std::make_shared<FunctionProgram>();
    std::vector<std::int32_t> args;
    for (int i = 0; i < f->parameters; ++i) {
      FunctionProgram::Node n;
      n.op = Op::variable;
      n.a = i;
      args.push_back(program->add(n));
    }
    FunctionProgram::Node call;
    call.op = Op::native;
    call.c = program->add_native(f->evaluate);
    call.first_argument = program->add_arguments(args);
    call.argument_count = static_cast<std::uint32_t>(args.size());
    program->set_root(program->add(call), f->parameters, f->parameters);
    def.compiled = program;
    return program;
  }
  // The body is read again in a frame of its own, with the identifiers it names bound to
  // their values at the declaration (as call_function binds them).
  if (frames_.size() > 64 + std::size_t(max_include_depth))
    error(name.where(), fmt::format("function '{}': calls nested too deep to compile", name->text));
  Frame f;
  f.kind = FrameKind::function;
  f.file = def.file;
  f.pos = def.body_begin;
  f.dir = frame().dir;
  f.context = std::make_shared<CallContext>(CallContext{name.loc(), std::string(name->text), name.context, true});
  push_frame(std::move(f));
  try {
    for (const auto& [captured_name, value] : def.captured) symbols_.bind_local(captured_name, value);
    const Where body = peek().where();
    auto program = compile_function_body(def.params, body);
    expect("}", "the body of function '{}'", name->text);
    pop_frame();
    def.compiled = program;
    return program;
  } catch (...) {
    pop_frame();
    throw;
  }
}

std::int32_t Parser::compile_ternary(FunctionCompilation& c) {
  if (++c.depth > FunctionProgram::max_depth) error(peek().where(), "this function is nested too deeply to compile");
  const std::int32_t condition = compile_logical(c);
  std::int32_t result = condition;
  if (peek_operator()->is_symbol("?")) {
    next();
    const std::int32_t a = compile_ternary(c);
    expect(":", "the first branch of '?'");
    const std::int32_t b = compile_ternary(c);
    result = c.node(Op::ternary, condition, a, b);
  }
  --c.depth;
  return result;
}

std::int32_t Parser::compile_logical(FunctionCompilation& c) {
  std::int32_t left = compile_relational(c);
  while (peek_operator()->is_symbol("&") || peek_operator()->is_symbol("|")) {
    const bool is_and = next()->is_symbol("&");
    const Where at = peek().where();
    left = c.checked(*this, c.node(is_and ? Op::logical_and : Op::logical_or, left, compile_relational(c)), at);
  }
  return left;
}

std::int32_t Parser::compile_relational(FunctionCompilation& c) {
  std::int32_t left = compile_additive(c);
  while (true) {
    const TokenRef& op = peek_operator();
    if (op->kind != TokenKind::symbol) return left;
    const std::string s = op->text;
    Op o;
    if (s == "<") o = Op::less;
    else if (s == "<=") o = Op::less_equal;
    else if (s == ">") o = Op::greater;
    else if (s == ">=") o = Op::greater_equal;
    else if (s == "=") o = Op::equal;
    else if (s == "!=") o = Op::not_equal;
    else return left;
    next();
    const Where at = peek().where();
    left = c.checked(*this, c.node(o, left, compile_additive(c)), at);
  }
}

std::int32_t Parser::compile_additive(FunctionCompilation& c) {
  std::int32_t left = compile_term(c);
  while (peek_operator()->is_symbol("+") || peek_operator()->is_symbol("-")) {
    const bool plus = next()->is_symbol("+");
    const Where at = peek().where();
    left = c.checked(*this, c.node(plus ? Op::add : Op::sub, left, compile_term(c)), at);
  }
  return left;
}

std::int32_t Parser::compile_term(FunctionCompilation& c) {
  std::int32_t left = compile_unary(c);
  while (peek_operator()->is_symbol("*") || peek_operator()->is_symbol("/")) {
    const bool times = next()->is_symbol("*");
    const Where at = peek().where();
    left = c.checked(*this, c.node(times ? Op::mul : Op::div, left, compile_unary(c)), at);
  }
  return left;
}

std::int32_t Parser::compile_unary(FunctionCompilation& c) {
  const TokenRef t = peek();
  if (t->is_symbol("-") || t->is_symbol("+") || t->is_symbol("!")) {
    next();
    const std::int32_t operand = compile_unary(c);
    if (t->is_symbol("+")) return operand;
    return c.checked(*this, c.node(t->is_symbol("-") ? Op::neg : Op::logical_not, operand), t.where());
  }
  return compile_primary(c);
}

std::int32_t Parser::compile_primary(FunctionCompilation& c) {
  const TokenRef t = next();
  if (t->kind == TokenKind::number) return c.constant(t->number);
  if (t->is_symbol("(")) {
    const std::int32_t v = compile_ternary(c);
    expect(")", "a parenthesised expression");
    return v;
  }
  if (t->kind != TokenKind::identifier) error_expected("a float expression in the function", t);
  const std::string_view w = t->text;
  if (const auto slot = c.slot_of(w)) {
    FunctionProgram::Node n;
    n.op = Op::variable;
    n.a = *slot;
    return c.program->add(n);
  }
  if (is_reserved_word(w) && peek()->is_symbol("(")) return compile_builtin_call(c, t);
  if (is_coordinate_name(w)) return c.constant(0);  // no parameter's name (see above)
  // A constant: a float, or a member of a vector or colour (`V.x`, `C.red`).
  std::optional<Value> value;
  if (auto constant = builtin_constant(w)) {
    value = *constant;
  } else if (is_reserved_word(w)) {
    error(t.where(), fmt::format("'{}' cannot be used in a function", w));
  } else {
    const auto found = symbols_.find(w);
    if (!found) error_undefined(t);
    value = *found;
  }
  if (const auto* function = std::get_if<Shared<FunctionDef>>(&*value)) {
    const Shared<FunctionDef> held = *function;
    return compile_user_call(c, t, held);
  }
  if (const auto* placeholder = std::get_if<UnsupportedValue>(&*value))
    throw NotCompiled{t.where(), fmt::format("{} cannot be compiled for the render yet",
                                             placeholder->feature == "function" ? "an unsupported internal function"
                                                                                : placeholder->feature)};
  const auto* n = std::get_if<Numeric>(&*value);
  if (!n) error(t.where(), fmt::format("a function can use floats only, but '{}' is a {}", w, type_name(*value)));
  if (n->is_scalar()) return c.constant(n->value());
  // A vector: only one of its components can be used.
  if (!peek_operator()->is_symbol(".")) error(t.where(), fmt::format("'{}' is a vector: a function needs a float (its .x, .y or .z)", w));
  next();
  const TokenRef member = next();
  const std::string_view m = member->text;
  int index = m == "x" || m == "u" || m == "red" ? 0
              : m == "y" || m == "v" || m == "green" ? 1
              : m == "z" || m == "blue" ? 2
              : m == "t" || m == "filter" ? 3
              : m == "transmit" ? 4 : -1;
  if (index < 0 || (n->kind == Numeric::Kind::vector && index >= n->size))
    error(member.where(), fmt::format("'{}' has no component '.{}'", w, m));
  return c.constant(n->c[index]);
}

std::vector<std::int32_t> Parser::compile_arguments(FunctionCompilation& c, TokenRef name) {
  std::vector<std::int32_t> args;
  if (accept(")")) return args;
  while (true) {
    args.push_back(compile_ternary(c));
    if (accept(",")) continue;
    expect(")", "the arguments of '{}'", name->text);
    return args;
  }
}

std::int32_t Parser::compile_builtin_call(FunctionCompilation& c, TokenRef name) {
  const std::string_view f = name->text;
  expect("(", "'{}'", f);
  if (f == "sum" || f == "prod") {
    // sum(i, from, to, body): the loop variable is a name of its own, in scope in the body.
    const TokenRef var = next();
    if (var->kind != TokenKind::identifier) error_expected(fmt::format("a loop variable name after '{}('", f), var);
    expect(",", "the loop variable of '{}'", f);
    const std::int32_t from = compile_ternary(c);
    expect(",", "the start of '{}'", f);
    const std::int32_t to = compile_ternary(c);
    expect(",", "the end of '{}'", f);
    if (c.variables >= FunctionProgram::max_variables)
      error(var.where(), fmt::format("more than {} variables in one function", FunctionProgram::max_variables));
    const int slot = c.variables++;
    c.names.emplace_back(std::string(var->text), slot);
    const std::int32_t body = compile_ternary(c);
    c.names.pop_back();
    expect(")", "the body of '{}'", f);
    FunctionProgram::Node n;
    n.op = f == "sum" ? Op::sum : Op::product;
    n.a = from;
    n.b = to;
    n.c = slot;
    n.first_argument = c.program->add_arguments(std::span(&body, 1));
    n.argument_count = 1;
    return c.program->add(n);
  }
  const std::vector<std::int32_t> args = compile_arguments(c, name);
  auto need = [&](std::size_t lo, std::size_t hi) {
    if (args.size() < lo || args.size() > hi)
      error(name.where(), lo == hi ? fmt::format("'{}' takes {} argument(s), not {}", f, lo, args.size())
                                   : fmt::format("'{}' takes {} to {} arguments, not {}", f, lo, hi, args.size()));
  };
  if (const auto u = unary_named(f)) {
    need(1, 1);
    return c.node(Op::unary, args[0], -1, -1, -1, static_cast<std::uint8_t>(*u));
  }
  if (const auto b = binary_named(f)) {
    need(2, 2);
    return c.node(Op::binary, args[0], args[1], -1, -1, static_cast<std::uint8_t>(*b));
  }
  if (f == "min" || f == "max") {
    if (args.empty()) error(name.where(), fmt::format("'{}' needs at least one argument", f));
    std::int32_t v = args[0];
    for (std::size_t i = 1; i < args.size(); ++i)
      v = c.node(Op::binary, v, args[i], -1, -1, static_cast<std::uint8_t>(f == "min" ? Binary::min : Binary::max));
    return v;
  }
  if (f == "select") {
    need(3, 4);
    return c.node(Op::select, args[0], args[1], args[2], args.size() == 4 ? args[3] : -1);
  }
  error(name.where(), fmt::format("'{}' cannot be used in a function (only the float functions POV-Ray allows there)", f));
}

std::int32_t Parser::compile_user_call(FunctionCompilation& c, TokenRef name, const Shared<FunctionDef>& def) {
  if (def->pigment || def->spline || def->transform) {
    // A pigment, spline or transform function's colour or vector: one component is the value.
    expect("(", "the function '{}'", name->text);
    const std::vector<std::int32_t> args = compile_arguments(c, name);
    if (args.size() != def->params.size())
      error_argument_count(name, "function", std::string(name->text), def->loc, def->params.size(), args.size());
    const std::string_view what = def->pigment ? "a colour" : "a vector";
    if (!peek_operator()->is_symbol("."))
      error(name.where(), fmt::format("'{}' gives {}: a function needs one of its components ({})", name->text, what,
                                      def->pigment ? ".red, .green, .blue, .filter, .transmit or .gray" : ".x, .y or .z"));
    next();
    const TokenRef member = next();
    const std::string_view m = member->text;
    const int component = m == "red" || m == "x" || m == "u" ? 0
                          : m == "green" || m == "y" || m == "v" ? 1
                          : m == "blue" || m == "z" ? 2
                          : m == "filter" || m == "t" ? 3
                          : m == "transmit" ? 4
                          : (m == "gray" || m == "grey") && def->pigment ? 5 : -1;
    const int components = def->pigment ? 6 : def->spline ? def->spline->components() : 3;
    if (component < 0 || component >= components) error(member.where(), fmt::format("{} has no component '.{}'", what, m));
    FunctionProgram::Node n;
    n.op = Op::external;
    n.c = def->pigment     ? c.program->add_external(std::make_shared<PigmentComponent>(def->pigment, component))
          : def->spline    ? c.program->add_external(std::make_shared<SplineComponent>(def->spline, component))
                           : c.program->add_external(std::make_shared<TransformComponent>(def->transform, component));
    n.first_argument = c.program->add_arguments(args);
    n.argument_count = static_cast<std::uint32_t>(args.size());
    return c.checked(*this, c.program->add(n), name.where());
  }
  // Compiled first, while no token is looked ahead: the callee's body is read in a frame of
  // its own, which must not start with a token of this one pending.
  const std::shared_ptr<const FunctionProgram> callee = compiled(*def, name);
  std::vector<std::int32_t> args;
  if (peek()->is_symbol("(")) {
    next();
    args = compile_arguments(c, name);
  } else {
    // A function named alone (`function { F }`) is called with x, y and z.
    for (std::string_view p : {"x", "y", "z"}) {
      const auto slot = c.slot_of(p);
      if (!slot) error_expected(fmt::format("'(' after the function name '{}'", name->text), next());
      FunctionProgram::Node n;
      n.op = Op::variable;
      n.a = *slot;
      args.push_back(c.program->add(n));
    }
  }
  if (args.size() != static_cast<std::size_t>(callee->parameter_count()))
    error_argument_count(name, "function", std::string(name->text), def->loc,
                         static_cast<std::size_t>(callee->parameter_count()), args.size());
  if (args.size() > FunctionProgram::max_arguments)
    error(name.where(), fmt::format("more than {} arguments in a call", FunctionProgram::max_arguments));
  // An internal function is called directly; a user-defined one through its program.
  FunctionProgram::Node n;
  n.first_argument = c.program->add_arguments(args);
  n.argument_count = static_cast<std::uint32_t>(args.size());
  const InternalFunction* internal = def->internal >= 0 ? internal_function(def->internal) : nullptr;
  if (internal) {
    n.op = Op::native;
    n.c = c.program->add_native(internal->evaluate);
  } else {
    n.op = Op::call;
    n.c = c.program->add_callee(callee);
  }
  return c.checked(*this, c.program->add(n), name.where());
}

std::shared_ptr<const FunctionProgram> Parser::parse_inline_function(TokenRef keyword) {
  expect("{", "'function'");
  const Where body = peek().where();
  try {
    auto program = compile_function_body({"x", "y", "z"}, body);
    expect("}", "the function of {}", keyword->text);
    return program;
  } catch (const NotCompiled&) {
    skip_to_block_end("function");  // the rest of the body: the caller skips what it is in
    next();
    throw;
  }
}

void Parser::parse_container(bool& sphere, Vec3& box_lo, Vec3& box_hi, Vec3& centre, double& radius) {
  expect("{", "'contained_by'");
  const TokenRef shape = next();
  if (shape->is_word("box")) {
    expect("{", "'box'");
    box_lo = parse_vector("a corner of the container box");
    accept(",");
    box_hi = parse_vector("a corner of the container box");
    sphere = false;
  } else if (shape->is_word("sphere")) {
    expect("{", "'sphere'");
    centre = parse_vector("the container sphere's centre");
    accept(",");
    const Where at = peek().where();
    radius = parse_float("the container sphere's radius");
    if (!(radius > 0)) error(at, "the container sphere's radius must be positive");
    sphere = true;
  } else {
    error_expected("a box or a sphere in 'contained_by'", shape);
  }
  // POV-Ray reads the container's own modifiers and ignores them.
  skip_to_block_end(shape->text);
  next();
  expect("}", "'contained_by'");
}

IsosurfaceDesc Parser::parse_isosurface_parameters() {
  IsosurfaceDesc d;
  Isosurface::Settings& s = d.settings;
  const TokenRef keyword = next();
  if (!keyword->is_word("function")) error_expected("'function { … }' first in an isosurface", keyword);
  s.function = parse_inline_function(keyword);
  // The isosurface's own items, in any order, before the object modifiers.
  while (true) {
    const TokenRef& t = peek();
    if (t->is_word("contained_by")) {
      next();
      parse_container(s.sphere_container, s.box_lo, s.box_hi, s.centre, s.radius);
    } else if (t->is_word("threshold")) {
      next();
      s.threshold = parse_float("the isosurface's threshold");
    } else if (t->is_word("accuracy")) {
      next();
      const Where at = peek().where();
      s.accuracy = parse_float("the isosurface's accuracy");
      if (!(s.accuracy > 0)) error(at, "the isosurface's accuracy must be positive");
    } else if (t->is_word("max_gradient")) {
      next();
      const Where at = peek().where();
      s.max_gradient = parse_float("the isosurface's max_gradient");
      if (!(s.max_gradient > 0)) error(at, "the isosurface's max_gradient must be positive");
    } else if (t->is_word("evaluate")) {
      // POV-Ray adapts the gradient during the render from P0 up; solidray takes the
      // gradient P0·P1 throughout (P2 only damps POV-Ray's adaptation).
      const TokenRef word = next();
      const double p0 = parse_float("evaluate's minimum gradient");
      accept(",");
      const double p1 = parse_float("evaluate's over-estimate");
      accept(",");
      parse_float("evaluate's attenuation");
      if (!(p0 * p1 > 0)) error(word.where(), "evaluate's gradient P0·P1 must be positive");
      s.max_gradient = p0 * p1;
      warn_once("isosurface evaluate", word.where(),
                "'evaluate' is approximated: the isosurface is searched with max_gradient P0·P1 throughout");
    } else if (t->is_word("open")) {
      next();
      s.open = true;
    } else if (t->is_word("max_trace")) {
      // solidray always finds every crossing (CSG needs them all): the count changes nothing.
      next();
      parse_float("max_trace");
    } else if (t->is_word("all_intersections")) {
      next();
    } else {
      return d;
    }
  }
}

// parametric { function { x(u, v) } function { y(u, v) } function { z(u, v) } <u1, v1>, <u2, v2>
//              [contained_by { … }] [max_gradient F] [accuracy F] [precompute D [x] [,] [y] [,] [z]] … }
ParametricDesc Parser::parse_parametric_parameters() {
  ParametricDesc d;
  Parametric::Settings& s = d.settings;
  for (int i = 0; i < 3; ++i) {
    const TokenRef keyword = next();
    if (!keyword->is_word("function"))
      error_expected(fmt::format("'function {{ … }}' ({} of 3) in a parametric", i + 1), keyword);
    s.functions[static_cast<std::size_t>(i)] = parse_inline_function(keyword);
    accept(",");
  }
  const Where range_at = peek().where();
  const Vec3 a = parse_vector("the parametric's <u1, v1>");
  accept(",");
  const Vec3 b = parse_vector("the parametric's <u2, v2>");
  s.u1 = a.x;
  s.v1 = a.y;
  s.u2 = b.x;
  s.v2 = b.y;
  if (!(s.u2 > s.u1) || !(s.v2 > s.v1))
    error(range_at, fmt::format("the parametric's range <{}, {}>, <{}, {}> is empty: u2 must exceed u1 and v2 v1",
                                s.u1, s.v1, s.u2, s.v2));
  while (true) {
    const TokenRef& t = peek();
    if (t->is_word("contained_by")) {
      next();
      parse_container(s.sphere_container, s.box_lo, s.box_hi, s.centre, s.radius);
    } else if (t->is_word("max_gradient")) {
      next();
      const Where at = peek().where();
      s.max_gradient = parse_float("the parametric's max_gradient");
      if (!(s.max_gradient > 0)) error(at, "the parametric's max_gradient must be positive");
    } else if (t->is_word("accuracy")) {
      next();
      const Where at = peek().where();
      s.accuracy = parse_float("the parametric's accuracy");
      if (!(s.accuracy > 0)) error(at, "the parametric's accuracy must be positive");
    } else if (t->is_word("precompute")) {
      // POV-Ray's speed-up (precomputed ranges to depth D); solidray's quadtree does that.
      next();
      const Where at = peek().where();
      const double depth = parse_float("precompute's depth");
      if (depth < 0 || depth > 20) error(at, "precompute's depth must be 0 to 20");
      while (peek()->is_word("x") || peek()->is_word("y") || peek()->is_word("z") || peek()->is_symbol(",")) next();
    } else {
      return d;
    }
  }
}

}  // namespace solidray
