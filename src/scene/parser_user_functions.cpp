// User-defined functions: `#declare F = function (a, b) { a * b + 1 }` and `function { … }`,
// whose parameters are x, y and z. A float function's body is kept as a place in its file
// and evaluated at each call, with the arguments bound as local identifiers (and the
// identifiers it names as they were at the declaration), by the same expression parser as
// the rest of the scene. functions.inc's internal functions are evaluated where solidray
// has them (scene/internal_functions.hpp); pattern functions give their pattern's value,
// pigment functions their pigment's colour, spline functions the spline's value and
// transform functions the transformed point; the other internal functions stay
// placeholders whose calls return zero. Isosurfaces and the function
// pattern compile bodies instead (parser_function_compiler.cpp).

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "scene/internal_functions.hpp"
#include "scene/parser_construction.hpp"
#include "scene/parser_impl.hpp"

namespace solidray {

void Parser::skip_braced_body(TokenRef open, std::vector<std::string>* identifiers) {
  for (int depth = 1; depth > 0;) {
    const TokenRef b = next();
    if (b->kind == TokenKind::end_of_file)
      error(open.where(), "this '{' is never closed: expected '}' before the end of the file");
    if (b->is_symbol("{")) ++depth;
    if (b->is_symbol("}")) --depth;
    if (identifiers && b->kind == TokenKind::identifier) identifiers->push_back(b->text);
  }
}

bool is_coordinate_name(std::string_view name) {
  return name == "x" || name == "y" || name == "z" || name == "u" || name == "v";
}

std::optional<std::size_t> coordinate_parameter(const std::vector<std::string>& params, std::string_view name) {
  const std::string_view partner = name == "x" ? "u" : name == "u" ? "x" : name == "y" ? "v" : name == "v" ? "y" : "";
  for (std::size_t i = 0; i < params.size(); ++i)
    if (params[i] == name) return i;
  for (std::size_t i = 0; i < params.size(); ++i)
    if (!partner.empty() && params[i] == partner) return i;
  return std::nullopt;
}

Value Parser::parse_function_declaration(TokenRef keyword) {
  auto function = std::make_shared<FunctionDef>();
  function->loc = keyword.loc();
  bool named_params = false;
  if (peek()->is_symbol("(")) {
    const TokenRef paren = next();
    named_params = true;
    while (true) {
      const TokenRef p = next();
      if (p->is_symbol(")")) break;
      if (p->kind == TokenKind::end_of_file)
        error(paren.where(), "this '(' is never closed: expected ')' before the end of the file");
      if (p->is_symbol(",") && !function->params.empty()) continue;
      if (p->kind != TokenKind::identifier)
        error(p.where(), fmt::format("expected a parameter name or ')' in the parameters of a function but found {}",
                                     describe(*p)));
      if (std::find(function->params.begin(), function->params.end(), p->text) != function->params.end())
        error(p.where(), fmt::format("the function has two parameters named '{}'", p->text));
      function->params.push_back(p->text);
    }
  }
  if (!named_params) function->params = {"x", "y", "z"};
  const TokenRef open = next();
  if (!open->is_symbol("{")) error_expected("'{' after 'function'", open);
  // Just after the '{', nothing looked ahead: the body starts here in this frame's file.
  function->file = frame().file;
  function->body_begin = frame().pos;
  const TokenRef first = peek();
  const std::string_view kind = first->is_word("pigment")     ? "pigment"
                                : first->is_word("transform") ? "transform"
                                : first->is_word("pattern")   ? "pattern"
                                : first->is_word("internal")  ? "internal"
                                : first->is_word("spline")    ? "spline"
                                                              : "";
  if (kind == "internal") {
    // functions.inc's `function { internal(N) }`: evaluated where solidray has it.
    next();
    expect("(", "'internal'");
    const double n = parse_float("the number of an internal function");
    expect(")", "the number of an internal function");
    if (const InternalFunction* f = internal_function(static_cast<int>(n)); f && n == std::floor(n)) {
      expect("}", "'internal({})'", std::to_string(f->number));
      function->internal = f->number;
      function->params = {"x", "y", "z"};
      for (int i = 3; i < f->parameters; ++i) function->params.push_back(fmt::format("P{}", i - 3));
      return Shared<FunctionDef>(std::move(function));
    }
    skip_braced_body(open);
    const std::string feature = "internal function";
    if (!warned(feature))
      warn_once(feature, keyword.where(), "this internal function is not supported yet; ignored");
    return UnsupportedValue{"function", 1};
  }
  if (kind == "pattern" || kind == "pigment") {
    // function { pattern { … } }: the pattern's value at (x, y, z), a float (list patterns
    // give their entry's number: checker 0 or 1, hexagon 0, 1 or 2); function { pigment { … } }:
    // the pigment's colour there. Both as POV-Ray 3.7 gives them (#debug).
    next();
    Pigment pigment = default_texture().pigment;
    parse_pigment_body(pigment);
    expect("}", "the {} of a function", kind);
    function->params = {"x", "y", "z"};
    function->file = nullptr;
    if (kind == "pigment") {
      function->pigment = std::make_shared<const Pigment>(std::move(pigment));
    } else {
      if (pigment.kind == PatternKind::solid || pigment.kind == PatternKind::image_map ||
          pigment.kind == PatternKind::layered)
        warn(keyword.where(), "this pattern function has no value pattern: it is 0 everywhere");
      function->compiled = pattern_function(std::move(pigment));
    }
    return Shared<FunctionDef>(std::move(function));
  }
  if (kind == "spline" || kind == "transform") {
    // function { spline { … } }: the spline's value at t; function { transform { … } }: the
    // point (x, y, z) transformed. Vector functions: a compiled function takes one component.
    const TokenRef word = next();
    function->file = nullptr;
    if (kind == "spline") {
      const Value v = parse_spline(word);
      function->spline = std::get<Shared<Spline>>(v);
      function->params = {"t"};
    } else {
      function->transform = std::make_shared<const Transform>(*parse_transform_item(word));
      function->params = {"x", "y", "z"};
    }
    expect("}", "the {} of a function", kind);
    return Shared<FunctionDef>(std::move(function));
  }
  // POV-Ray compiles a function where it is declared: the identifiers its body names (other
  // than its parameters) keep the values they have now, whatever is declared later.
  std::vector<std::string> named;
  skip_braced_body(open, &named);
  const auto& params = function->params;
  for (const std::string& name : named) {
    if (std::find(params.begin(), params.end(), name) != params.end()) continue;
    if (is_coordinate_name(name)) {
      if (std::none_of(function->coordinates.begin(), function->coordinates.end(),
                       [&](const auto& c) { return c.first == name; })) {
        const auto param = coordinate_parameter(params, name);
        function->coordinates.emplace_back(name, param ? static_cast<int>(*param) : -1);
      }
      continue;
    }
    if (std::any_of(function->captured.begin(), function->captured.end(),
                    [&](const auto& c) { return c.first == name; }))
      continue;
    if (auto value = symbols_.find(name)) function->captured.emplace_back(name, std::make_shared<Value>(*value));
  }
  return Shared<FunctionDef>(std::move(function));
}


Numeric Parser::call_function(TokenRef name, const std::shared_ptr<const FunctionDef>& function) {
  if (functions_.size() >= max_macro_depth)
    error(name.where(), fmt::format("function '{}': calls nested more than {} deep (endless recursion?)", name->text,
                                    max_macro_depth));
  // Calls count against the same budget as loop iterations: a function whose body calls
  // another twice, and so on down a chain, does exponential work.
  if (++function_calls_ > options_.max_iterations)
    error(name.where(), fmt::format("more than {} function calls in all: does a function call others endlessly "
                                    "often? (raise the limit with --max-iterations)",
                                    options_.max_iterations));
  expect("(", "the function name '{}'", name->text);
  // The arguments, in the caller's scope: floats (POV-Ray's functions take and give floats).
  std::vector<double> args;
  if (!accept(")")) {
    const LessCompares compares(*this, true);
    while (true) {
      const TokenRef at = peek();
      args.push_back(scalar_of(parse_expression(), at.where(), "a float argument of function '{}'", name->text));
      if (accept(",")) continue;
      expect(")", "the arguments of function '{}'", name->text);
      break;
    }
  }
  if (args.size() != function->params.size())
    error_argument_count(name, "function", std::string(name->text), function->loc, function->params.size(), args.size());
  if (function->internal >= 0) return Numeric::scalar(internal_function(function->internal)->evaluate(args.data()));
  if (function->pigment) return Numeric::color(function->pigment->at(Vec3(args[0], args[1], args[2])));
  if (function->transform) return Numeric::vector(function->transform->point(Vec3(args[0], args[1], args[2])));
  if (function->spline) {
    const Spline::Point p = function->spline->at(args[0]);
    Numeric r;
    r.kind = Numeric::Kind::vector;
    r.size = function->spline->components();
    for (int k = 0; k < r.size; ++k) r.c[static_cast<std::size_t>(k)] = p[static_cast<std::size_t>(k)];
    return r;
  }
  if (!function->file) return Numeric::scalar((*function->compiled)(std::span<const double>(args)));
  Frame f;
  f.kind = FrameKind::function;
  f.file = function->file;
  f.pos = function->body_begin;
  f.dir = frame().dir;
  f.context = std::make_shared<CallContext>(CallContext{name.loc(), std::string(name->text), name.context, true});
  push_frame(std::move(f));
  for (const auto& [captured_name, value] : function->captured) symbols_.bind_local(captured_name, value);
  for (std::size_t i = 0; i < args.size(); ++i)
    symbols_.bind_local(function->params[i], std::make_shared<Value>(Numeric::scalar(args[i])));
  for (const auto& [coordinate, param] : function->coordinates)
    symbols_.bind_local(coordinate, std::make_shared<Value>(Numeric::scalar(param >= 0 ? args[param] : 0.0)));
  functions_.push_back(function.get());
  const TokenRef body = peek();
  const LessCompares compares(*this, true);  // a function's body is one whole expression
  const double result = scalar_of(parse_expression(), body.where(), "a float from function '{}'", name->text);
  expect("}", "the body of function '{}'", name->text);  // the expression is the whole body
  functions_.pop_back();
  pop_frame();
  return Numeric::scalar(result);
}

}  // namespace solidray
