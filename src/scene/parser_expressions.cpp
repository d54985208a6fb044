// Expressions, POV-Ray precedence from loosest to tightest:
//   c ? a : b  →  & |  →  < <= = != >= >  →  + -  →  * /  →  unary + - !  →  .x  →  primary
// Vector literal components are read at the + - level, as POV-Ray does: a relational
// operator inside <…> needs parentheses, and '>' always closes the vector. Outside
// parentheses (and a directive's condition, and a function's arguments) '<' after a float
// starts the next value rather than comparing: POV-Ray's `vertex_vectors { 14 <-1, …> }`.
// (POV-Ray accepts no comparison, & | or ?: outside parentheses at all; solidray takes the
// others anywhere, where nothing else could be meant.)

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "scene/parser_construction.hpp"
#include "scene/parser_impl.hpp"
#include "scene/parser_keywords.hpp"

namespace solidray {

namespace {

constexpr double equality_epsilon = 1e-10;

// The binary operators' precedence levels, loosest first (Parser::parse_binary); 0 is none.
constexpr int logical_level = 1;     // & |
constexpr int relational_level = 2;  // < <= = != >= >
constexpr int additive_level = 3;    // + -
constexpr int term_level = 4;        // * /

// The level of the binary operator `t` is, or 0. By its characters: every token after an
// operand (',', '>', ')', '}', a keyword, …) is tested here.
int binary_level(const Token& t) {
  if (t.kind != TokenKind::symbol) return 0;
  const std::string_view s = t.text;
  if (s.size() == 2) return s[1] == '=' && (s[0] == '<' || s[0] == '!' || s[0] == '>') ? relational_level : 0;
  if (s.size() != 1) return 0;
  switch (s[0]) {
    case '&': case '|':
      return logical_level;
    case '<': case '=': case '>':
      return relational_level;
    case '+': case '-':
      return additive_level;
    case '*': case '/':
      return term_level;
    default:
      return 0;
  }
}

bool is_color_keyword(const Token& t) {
  if (t.kind != TokenKind::identifier) return false;
  const std::string_view w = t.text;
  // Asked of nearly every token of a colour or an expression (165,000 times for the
  // 1,000-sphere bench scene): the first letter rules out almost every identifier before
  // any string comparison.
  if (w.empty()) return false;
  switch (w[0]) {
    case 'r':
      return w == "rgb" || w == "rgbf" || w == "rgbt" || w == "rgbft" || w == "red";
    case 's':
      return w == "srgb" || w == "srgbf" || w == "srgbt" || w == "srgbft";
    case 'g':
      return w == "green";
    case 'b':
      return w == "blue";
    case 'f':
      return w == "filter";
    case 't':
      return w == "transmit";
    default:
      return false;
  }
}

bool is_color_word(const Token& t) { return t.is_word("color") || t.is_word("colour") || is_color_keyword(t); }

Numeric::Kind wider(Numeric::Kind a, Numeric::Kind b) { return a > b ? a : b; }

template <class Op>
Numeric combine(const Numeric& a, const Numeric& b, Op op) {
  Numeric r;
  r.kind = wider(a.kind, b.kind);
  r.size = r.kind == Numeric::Kind::color ? 5 : std::max(a.size, b.size);
  for (int i = 0; i < r.size; ++i) r.c[i] = op(a.component(i), b.component(i));
  return r;
}

double srgb_decode(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

// number_in's error, out of line so that its test inlines where operands are read.
[[noreturn, gnu::cold, gnu::noinline]] void fail_not_a(const Parser& parser, const Value& v, const Where& loc,
                                                      std::string_view what, std::string_view detail) {
  parser.error(loc, fmt::format("expected {} but found a {}", Parser::fill(what, detail), type_name(v)));
}

}  // namespace

const Numeric& Parser::number_in(const Value& v, const Where& loc, std::string_view what, std::string_view detail) {
  if (const auto* n = std::get_if<Numeric>(&v)) [[likely]]
    return *n;
  fail_not_a(*this, v, loc, what, detail);
}

Numeric Parser::numeric_of(const Value& v, const Where& loc, std::string_view what, std::string_view detail) {
  return number_in(v, loc, what, detail);
}

double Parser::scalar_of(const Value& v, const Where& loc, std::string_view what, std::string_view detail) {
  const Numeric& n = number_in(v, loc, what, detail);
  if (!n.is_scalar()) [[unlikely]]
    fail_not_a(*this, v, loc, what, detail);
  return n.value();
}

Value Parser::parse_rvalue() {
  const TokenRef t = peek();
  if (t->kind == TokenKind::identifier) {
    const std::string_view w = t->text;
    if (w == "sky_sphere") {  // before the object keywords, whose list it is in
      next();
      SkySphereDesc sky;
      sky.loc = t.loc();
      parse_sky_sphere_body(sky);
      return make_value(std::move(sky));
    }
    if (w == "media") {
      next();
      Media media;
      parse_media_body(media);
      return make_value(std::move(media));
    }
    if (w == "density") {
      next();
      Pigment density;
      parse_density_body(density);
      return make_value(std::move(density));
    }
    if (w == "fog") {
      next();
      FogDesc fog;
      fog.loc = t.loc();
      parse_fog_body(fog);
      return make_value(std::move(fog));
    }
    if (w == "rainbow") {
      next();
      RainbowDesc rainbow;
      rainbow.loc = t.loc();
      parse_rainbow_body(rainbow);
      return make_value(std::move(rainbow));
    }
    if (is_object_keyword(w)) {
      next();
      auto object = parse_object(t);
      if (!object) return UnsupportedValue{std::string(w)};
      return make_value(std::move(*object));
    }
    if (w == "pigment") {
      next();
      Pigment p = default_texture().pigment;
      parse_pigment_body(p);
      return make_value(std::move(p));
    }
    if (w == "color_map" || w == "colour_map") {
      next();
      ColorMap map;
      parse_color_map(map);
      return make_value(std::move(map));
    }
    if (w == "normal") {
      next();
      Normal normal = default_texture().normal;
      parse_normal_body(normal);
      return make_value(std::move(normal));
    }
    if (w == "density_map") {
      next();
      PigmentMap map;
      parse_density_map(map);
      return make_value(std::move(map));
    }
    if (w == "pigment_map") {
      next();
      PigmentMap map;
      parse_pigment_map(map);
      return make_value(std::move(map));
    }
    if (w == "finish") {
      next();
      Finish f = default_texture().finish;
      parse_finish_body(f);
      return make_value(std::move(f));
    }
    if (w == "texture") {
      next();
      Texture tex = default_texture();
      parse_texture_body(tex);
      skip_extra_textures(tex);
      return make_value(std::move(tex));
    }
    if (w == "interior") {
      next();
      Interior interior;
      parse_interior_body(interior);
      return make_value(std::move(interior));
    }
    if (w == "material") {
      next();
      Material material;
      parse_material_body(material);
      return make_value(std::move(material));
    }
    if (w == "transform") {
      next();
      return make_value(*parse_transform_item(t));
    }
    if (w == "camera") {
      next();
      CameraDesc camera;
      camera.loc = t.loc();
      parse_camera_body(camera);
      return make_value(std::move(camera));
    }
    if (w == "array") {
      next();
      return parse_array(t);
    }
    if (w == "function") {
      next();
      return parse_function_declaration(t);
    }
    if (w == "spline") {
      next();
      return parse_spline(t);
    }
    if (t->reserved && !starts_expression(t)) {
      next();
      skip_unsupported(t, "declaration");
      return UnsupportedValue{std::string(w)};
    }
    if (auto value = symbols_.find(*t);
        value && !std::holds_alternative<Numeric>(*value) && !std::holds_alternative<std::string>(*value)) {
      // A call of a user-defined function or spline (`#declare P = S(0.5);`) is an
      // expression; the token after the identifier is looked at raw, nothing run.
      const bool call = (std::holds_alternative<UnsupportedValue>(*value) ||
                         std::holds_alternative<Shared<FunctionDef>>(*value) ||
                         std::holds_alternative<Shared<Spline>>(*value)) &&
                        [&] {
        const Frame& f = frames_.back();
        return lex(f, lookahead_ ? f.pos : raw_peek().end).is_symbol("(");
      }();
      if (!call) {
        next();
        return *value;
      }
    }
  }
  return parse_expression();
}

Value Parser::parse_expression() {
  // A lone number is the whole expression when the token after it is one that neither
  // continues an expression nor runs anything: `1` in `mod(I * 0.618, 1)`, `0.2` in
  // `specular 0.2 }`. Its value is returned without the operator loop below. The
  // token after is looked at raw (not consumed, nothing run): only a plain , ) } ] or ; in
  // the same frame qualifies — an operator, an identifier (a macro call), a directive or the
  // end of a macro body or include file takes the general path, which reads it the same way.
  if (const TokenRef& t = peek(); t->kind == TokenKind::number) {
    const Token after = raw_peek();
    if (after.kind == TokenKind::symbol && after.text.size() == 1) {
      switch (after.text[0]) {
        case ',': case ')': case '}': case ']': case ';': {
          const double value = t->number;
          next();
          return Numeric::scalar(value);
        }
        default:
          break;
      }
    }
  }
  const Where at = peek().where();
  const NestingGuard guard(*this, at);
  return parse_ternary(at);
}

Numeric Parser::parse_numeric(std::string_view what, std::string_view detail) {
  const Where loc = peek().where();
  return numeric_of(parse_expression(), loc, what, detail);
}

double Parser::parse_float(std::string_view what) {
  const Where loc = peek().where();
  const Value v = parse_expression();
  return scalar_of(v, loc, "a float for {}", what);
}

Vec3 Parser::parse_vector(std::string_view what) { return parse_numeric("a vector for {}", what).as_vec3(); }

ColorFT Parser::parse_color(std::string_view what) {
  (void)what;
  return parse_color_value(std::nullopt).as_color();
}

// A string where the token after it must not be read yet (#include, #debug): a literal, a
// string identifier or a string function call.
std::string Parser::parse_string(std::string_view what) {
  const TokenRef t = next();
  if (t->kind == TokenKind::string) return t->text;
  Value v;
  if (t->kind == TokenKind::identifier && !t->reserved) {
    const auto found = symbols_.find(*t);
    if (!found) error_undefined(t);
    v = *found;
  } else if (t->kind == TokenKind::identifier) {
    v = parse_function_call(t);
  } else {
    error(t.where(), fmt::format("expected a string {} but found {}", what, describe(*t)));
  }
  if (auto* s = std::get_if<std::string>(&v)) return *s;
  error(t.where(), fmt::format("expected a string {} but found a {}", what, type_name(v)));
}

Value Parser::parse_ternary(const Where& at) {
  Value condition = parse_binary(logical_level, at);
  if (!peek_operator()->is_symbol("?")) return condition;
  next();
  const bool chosen = scalar_of(condition, at, "a float condition before '?'") != 0;
  Value a = parse_ternary(peek().where());
  expect(":", "the first branch of '?'");
  Value b = parse_ternary(peek().where());
  return chosen ? a : b;
}

Value Parser::parse_additive() { return parse_binary(additive_level, peek().where()); }

// Precedence climbing: an operand, then each operator of `min_level` or tighter with its
// right operand, which takes only operators tighter than its own (so all four levels
// associate to the left). It reads what the old one-function-per-level descent read, in the
// same order: every level started at the same token, so one `at` serves as the left
// operand's position at each, and a right operand's position is taken where it starts.
Value Parser::parse_binary(int min_level, const Where& at) {
  Value left = parse_unary(at);
  while (true) {
    const TokenRef& peeked = peek_operator();
    const int level = binary_level(*peeked);
    if (level < min_level) return left;  // 0: no binary operator
    if (level == relational_level && peeked->is_symbol("<")) {
      // A vector followed by '<' is two vectors in a row (`box { <0,0,0> <1,1,1> }`, commas
      // being optional in POV-Ray): '<' only compares floats, so it starts the next value.
      // (Declined here, it is declined again by any looser level that sees it: the
      // expression ends at it, as when each level was a function of its own.)
      if (!less_compares_) {
        declined_less_file_ = peeked.file;
        declined_less_offset_ = peeked->offset;
        return left;
      }
      const auto* n = std::get_if<Numeric>(&left);
      if ((n && !n->is_scalar()) || std::holds_alternative<std::string>(left)) return left;
    }
    const TokenRef op = next();
    const Where rloc = peek().where();
    const Value right = level == term_level ? parse_unary(rloc) : parse_binary(level + 1, rloc);
    const std::string_view s = op->text;
    switch (level) {
      case logical_level: {
        const bool a = scalar_of(left, at, "a float operand of a logical operator") != 0;
        const bool b = scalar_of(right, rloc, "a float operand of a logical operator") != 0;
        left = Numeric::scalar(op->is_symbol("&") ? (a && b) : (a || b));
        break;
      }
      case relational_level:
        left = compare(op, left, at, right, rloc);
        break;
      case additive_level: {
        const Numeric& a = number_in(left, at, "a number before '{}'", s);
        const Numeric& b = number_in(right, rloc, "a number after '{}'", s);
        left = op->is_symbol("+") ? combine(a, b, [](double x, double y) { return x + y; })
                                  : combine(a, b, [](double x, double y) { return x - y; });
        break;
      }
      default: {  // term_level
        const Numeric& a = number_in(left, at, "a number before '{}'", s);
        const Numeric& b = number_in(right, rloc, "a number after '{}'", s);
        if (op->is_symbol("*")) {
          left = combine(a, b, [](double x, double y) { return x * y; });
          break;
        }
        const Numeric quotient = combine(a, b, [](double x, double y) { return x / y; });
        for (int i = 0; i < quotient.size; ++i)
          if (b.component(i) == 0) error(op.where(), "division by zero");
        left = quotient;
        break;
      }
    }
  }
}

// One of < <= = != >= > between `left` (read at `loc`) and `right` (at `rloc`).
Value Parser::compare(const TokenRef& op, const Value& left, const Where& loc, const Value& right, const Where& rloc) {
  const std::string_view s = op->text;
  // Strings: equal or not (`#if (Name != "")`); strcmp orders them.
  if (const auto* sa = std::get_if<std::string>(&left); sa && (s == "=" || s == "!=")) {
    const auto* sb = std::get_if<std::string>(&right);
    if (!sb) error(rloc, fmt::format("expected a string after '{}' but found a {}", s, type_name(right)));
    return Numeric::scalar(((*sa == *sb) == (s == "=")) ? 1 : 0);
  }
  const Numeric& a = number_in(left, loc, "a number before '{}'", s);
  const Numeric& b = number_in(right, rloc, "a number after '{}'", s);
  // POV-Ray's scene expressions take floats within 1e-10 as equal, and `<=` and `>=`
  // as "less (greater) or equal" in that sense: x <= y when x − y < 1e-10, so that a loop
  // `#while (J <= 1)` stepping J by 1/50 still runs its last step when the sum of fifty
  // 0.02s lands just above 1 (measured: (1 + 0.9e-10) <= 1 is 1, (1 + 1.1e-10) <= 1 is 0;
  // `<` and `>` are strict). A function's body compares exactly, as POV-Ray's compiled
  // functions do (function(a, b) { a = b } gives 0 for 1 − 0.5e-10 and 1), and it is
  // being evaluated exactly when a call is in progress.
  const double epsilon = functions_.empty() ? equality_epsilon : 0.0;
  bool result = false;
  if (s == "=" || s == "!=") {
    const int n = std::max(a.is_scalar() ? 1 : a.size, b.is_scalar() ? 1 : b.size);
    bool equal = true;
    for (int i = 0; i < n; ++i) {
      const double d = std::abs(a.component(i) - b.component(i));
      equal = equal && (epsilon > 0 ? d < epsilon : d == 0);
    }
    result = (s == "=") == equal;
  } else {
    if (!a.is_scalar() || !b.is_scalar())
      error(op.where(), fmt::format("'{}' compares floats, not vectors or colours", s));
    const double x = a.value(), y = b.value();
    result = s == "<"    ? x < y
             : s == ">"  ? x > y
             : s == "<=" ? (epsilon > 0 ? x - y < epsilon : x <= y)
                         : (epsilon > 0 ? y - x < epsilon : x >= y);
  }
  return Numeric::scalar(result ? 1 : 0);
}

Value Parser::parse_unary(const Where& at) {
  const Token& t = peek().token;
  if (t.is_symbol("-") || t.is_symbol("+") || t.is_symbol("!")) {
    const TokenRef sign = next();
    const Where loc = peek().where();
    const Value operand = parse_unary(loc);
    Numeric n = numeric_of(operand, loc, "a number after '{}'", sign->text);
    if (sign->is_symbol("-")) {
      for (double& c : n.c) c = -c;
    } else if (sign->is_symbol("!")) {
      if (!n.is_scalar()) error(loc, "'!' needs a float");
      n = Numeric::scalar(n.value() == 0 ? 1 : 0);
    }
    return n;
  }
  Value v = parse_primary();
  if (!peek_operator()->is_symbol(".")) return v;  // nearly always: no call for the members
  return parse_members(std::move(v), at);
}

// `.x .y .z .t .u .v` and `.red .green .blue .filter .transmit .gray` after the value `v`,
// which was read at `loc`; the first '.' is next.
Value Parser::parse_members(Value v, const Where& loc) {
  while (peek_operator()->is_symbol(".")) {
    next();
    const TokenRef member = next();
    if (member->kind != TokenKind::identifier) error_expected("a component name after '.'", member);
    const Numeric n = numeric_of(v, loc, "a vector or colour before '.{}'", member->text);
    const std::string_view m = member->text;
    if (n.is_scalar()) error(member.where(), fmt::format("a float has no component '.{}'", m));
    int index = -1;
    if (m == "x" || m == "u" || m == "red")
      index = 0;
    else if (m == "y" || m == "v" || m == "green")
      index = 1;
    else if (m == "z" || m == "blue")
      index = 2;
    else if (m == "t" || m == "filter")
      index = 3;
    else if (m == "transmit")
      index = 4;
    if (m == "gray" || m == "grey") {
      v = Numeric::scalar(0.297 * n.component(0) + 0.589 * n.component(1) + 0.114 * n.component(2));
      continue;
    }
    if (index < 0) error(member.where(), fmt::format("unknown component '.{}'", m));
    if (n.kind == Numeric::Kind::vector && index >= n.size)
      error(member.where(), fmt::format("a {}-component vector has no component '.{}'", n.size, m));
    v = Numeric::scalar(n.c[index]);
  }
  return v;
}

std::optional<Value> Parser::builtin_constant(std::string_view w) const {
  // Asked of every identifier in an expression (twice for a loop variable such as I in
  // mod(I * 0.618, 1)): every built-in name starts with a lower-case letter from this set, so
  // one test rules out nearly all user identifiers before the comparisons below.
  if (w.empty()) return std::nullopt;
  switch (w[0]) {
    case 'c': case 'f': case 'i': case 'n': case 'o': case 'p': case 't': case 'u': case 'v': case 'x': case 'y':
    case 'z':
      break;
    default:
      return std::nullopt;
  }
  if (w == "x") return Numeric::vector({1, 0, 0});
  if (w == "y") return Numeric::vector({0, 1, 0});
  if (w == "z") return Numeric::vector({0, 0, 1});
  if (w == "u") return Numeric{Numeric::Kind::vector, 2, {1, 0, 0, 0, 0}};
  if (w == "v") return Numeric{Numeric::Kind::vector, 2, {0, 1, 0, 0, 0}};
  if (w == "t") return Numeric{Numeric::Kind::vector, 4, {0, 0, 0, 1, 0}};
  if (w == "pi") return Numeric::scalar(3.14159265358979323846);
  if (w == "true" || w == "yes" || w == "on") return Numeric::scalar(1);
  if (w == "false" || w == "no" || w == "off") return Numeric::scalar(0);
  if (w == "version") return Numeric::scalar(version_);
  if (w == "clock") return Numeric::scalar(options_.clock);
  if (w == "clock_delta") return Numeric::scalar(options_.clock_delta);
  if (w == "clock_on") return Numeric::scalar(options_.clock_on ? 1 : 0);
  if (w == "frame_number") return Numeric::scalar(options_.frame_number);
  if (w == "initial_frame") return Numeric::scalar(options_.initial_frame);
  if (w == "final_frame") return Numeric::scalar(options_.final_frame);
  if (w == "initial_clock") return Numeric::scalar(options_.initial_clock);
  if (w == "final_clock") return Numeric::scalar(options_.final_clock);
  if (w == "image_width") return Numeric::scalar(options_.image_width);
  if (w == "image_height") return Numeric::scalar(options_.image_height);
  if (w == "now") {
    // Days since 2000-01-01 00:00 UTC, as POV-Ray defines it.
    const auto since_epoch = std::chrono::system_clock::now().time_since_epoch();
    const double seconds = std::chrono::duration<double>(since_epoch).count();
    return Numeric::scalar((seconds - 946684800.0) / 86400.0);
  }
  return std::nullopt;
}

Value Parser::parse_primary() {
  // A number, the most common operand, read from the lookahead (peek() and skip() do what
  // next() does) without moving the token out.
  if (const TokenRef& p = peek(); p->kind == TokenKind::number) {
    const double value = p->number;
    skip();
    return Numeric::scalar(value);
  }
  const TokenRef t = next();
  switch (t->kind) {
    case TokenKind::number:
      return Numeric::scalar(t->number);
    case TokenKind::string:
      return t->text;
    case TokenKind::symbol:
      if (t->is_symbol("(")) {
        const LessCompares compares(*this, true);
        Value v = parse_expression();
        expect(")", "a parenthesised expression");
        return v;
      }
      if (t->is_symbol("<")) return parse_vector_literal(t);
      break;
    case TokenKind::identifier:
      return identifier_value(t);
    default:
      break;
  }
  error_expected("an expression", t);
}

Value Parser::identifier_value(const TokenRef& t) {
  const std::string_view w = t->text;
  if (!functions_.empty()) {
    // In a function's body its parameters come first (`function { x * y }` reads the
    // arguments, not the unit vectors), and the coordinate names are floats, bound by the
    // call (coordinate_parameter).
    const auto& params = functions_.back()->params;
    if (std::find(params.begin(), params.end(), w) != params.end() || is_coordinate_name(w))
      if (auto bound = symbols_.find(*t)) return *bound;
  }
  if (auto constant = builtin_constant(w)) return *constant;
  if (is_color_word(*t)) return parse_color_value(t);
  if (t->reserved) {
    // A built-in function, or a keyword that cannot start an expression.
    if (peek()->is_symbol("(")) return parse_function_call(t);
    error(t.where(), fmt::format("expected an expression but found the keyword '{}'", w));
  }
  const auto value = symbols_.find(*t);
  if (!value) error_undefined(t);
  if (const auto* function = std::get_if<Shared<FunctionDef>>(value.get()); function && peek()->is_symbol("(")) {
    const Shared<FunctionDef> held = *function;  // the call may rebind the name
    return call_function(t, held);
  }
  if (const auto* spline = std::get_if<Shared<Spline>>(value.get()); spline && peek()->is_symbol("(")) {
    const Shared<Spline> held = *spline;
    return call_spline(t, *held);
  }
  if (const auto* placeholder = std::get_if<UnsupportedValue>(value.get()); placeholder && peek()->is_symbol("(")) {
    // A user-defined function or spline is parsed but not evaluated: the call's arguments
    // are read and it returns zero (a float, vector or colour, as the function would).
    const int components = placeholder->call_components;
    const std::string feature = placeholder->feature;
    const TokenRef open = next();
    for (int depth = 1; depth > 0;) {
      const TokenRef a = next();
      if (a->kind == TokenKind::end_of_file) error(open.where(), "this '(' is never closed");
      if (a->is_symbol("(")) ++depth;
      if (a->is_symbol(")")) --depth;
    }
    warn_once("call of " + w, t.where(),
              fmt::format("calling the user-defined {} '{}' is not supported yet; it returns {}", feature, w,
                          components == 1   ? "0"
                          : components == 5 ? "rgb 0"
                                            : "<0, 0, 0>"));
    if (components == 1) return Numeric::scalar(0);
    if (components == 5) return Numeric::color(ColorFT{});
    return Numeric::vector({0, 0, 0});
  }
  return *value;
}

Numeric Parser::parse_vector_literal(TokenRef open) {
  Numeric v;
  v.kind = Numeric::Kind::vector;
  v.size = 0;
  while (true) {
    const Where loc = peek().where();
    const Value component = parse_binary(additive_level, loc);
    if (v.size == 5) error(open.where(), "a vector has at most 5 components");
    v.c[v.size++] = scalar_of(component, loc, "a float vector component");
    // POV-Ray's commas between components are optional (`<1 0 0>`), and one may follow
    // the last component (`<1, 0, 0,>`).
    if (accept(">")) break;
    if (accept(",")) {
      if (accept(">")) break;
      continue;
    }
    if (!starts_expression(peek())) error_expected("',' or '>' in a vector", next());
  }
  if (v.size < 2) error(open.where(), "a vector needs at least 2 components");
  return v;
}

// POV-Ray's colour syntax: `color`/`colour` are optional; then a colour expression
// (`Red`, `<1,0,0>`, `0.5` — which sets all five components) and/or component keywords,
// later ones overriding earlier ones: `rgb <…>`, `rgbf`, `rgbt`, `rgbft`, `srgb…`,
// `red r`, `green g`, `blue b`, `filter f`, `transmit t`.
Numeric Parser::parse_color_value(std::optional<TokenRef> first) {
  if (!first && (peek()->is_word("color") || peek()->is_word("colour"))) first = next();
  if (first && !is_color_keyword(**first)) first.reset();  // the optional `color` keyword
  ColorFT col;
  bool whole = false;
  if (!first && !is_color_keyword(*peek())) {
    col = parse_numeric("a colour").as_color();
    whole = true;
  }
  // After a whole colour (rgb…, or a colour expression), only component keywords (red, green,
  // blue, filter, transmit) modify it; another rgb… starts the next colour, as in
  // `checker rgb <1, 1, 1> rgb <0, 0, 0>`.
  auto is_whole_form = [](const Token& t) { return t.text.starts_with("rgb") || t.text.starts_with("srgb"); };
  while (true) {
    TokenRef k;
    if (first) {
      k = *first;
      first.reset();
    } else if (is_color_keyword(*peek())) {
      if (whole && is_whole_form(*peek())) break;
      k = next();
    } else {
      break;
    }
    const std::string_view w = k->text;
    const Numeric n = parse_numeric("a value after '{}'", w);
    auto single = [&]() {
      if (!n.is_scalar()) error(k.where(), fmt::format("'{}' takes a float", w));
      return n.value();
    };
    if (w == "red")
      col.rgb.r = single();
    else if (w == "green")
      col.rgb.g = single();
    else if (w == "blue")
      col.rgb.b = single();
    else if (w == "filter")
      col.filter = single();
    else if (w == "transmit")
      col.transmit = single();
    else {
      whole = true;
      const bool srgb = w.starts_with("srgb");
      const std::string_view form = std::string_view(w).substr(srgb ? 4 : 3);  // "", "f", "t", "ft"
      col.rgb = Color(n.component(0), n.component(1), n.component(2));
      if (form == "f") col.filter = n.component(3);
      if (form == "t") col.transmit = n.component(3);
      if (form == "ft") {
        col.filter = n.component(3);
        col.transmit = n.component(4);
      }
      if (srgb) col.rgb = Color(srgb_decode(col.rgb.r), srgb_decode(col.rgb.g), srgb_decode(col.rgb.b));
    }
  }
  return Numeric::color(col);
}

bool Parser::starts_expression(const TokenRef& t) {
  switch (t->kind) {
    case TokenKind::number:
    case TokenKind::string:
      return true;
    case TokenKind::symbol:
      return t->is_symbol("<") || t->is_symbol("(") || t->is_symbol("-") || t->is_symbol("+") || t->is_symbol("!");
    case TokenKind::identifier: {
      if (builtin_constant(t->text) || is_color_word(*t)) return true;
      if (t->reserved) {
        // Built-in functions are reserved words followed by '('; peeking further is not
        // possible here, so list the ones that return values.
        static const std::set<std::string, std::less<>> functions = {
            "abs",        "acos",        "acosh",       "asin",       "asinh",       "atan",         "atan2",
            "atanh",      "ceil",        "chr",         "concat",     "cos",         "cosh",         "defined",
            "degrees",    "div",         "exp",         "floor",      "int",         "ln",           "log",
            "max",        "min",         "mod",         "pow",        "radians",     "select",       "sin",
            "sinh",       "sqr",         "sqrt",        "str",        "strcmp",      "strlen",       "strlwr",
            "strupr",     "substr",      "tan",         "tanh",       "val",         "vaxis_rotate", "vcross",
            "vdot",       "vlength",     "vnormalize",  "vrotate",    "seed",        "rand",         "vstr",
            "asc",        "file_exists", "bitwise_and", "bitwise_or", "bitwise_xor", "dimensions",   "dimension_size",
            "vturbulence", "trace",       "inside",      "min_extent", "max_extent"};
        return functions.contains(t->text);
      }
      const auto value = symbols_.find(*t);
      return value && (std::holds_alternative<Numeric>(*value) || std::holds_alternative<std::string>(*value));
    }
    default:
      return false;
  }
}

bool Parser::starts_color(TokenRef t) {
  if (t->kind == TokenKind::string) return false;
  return starts_expression(t);
}

}  // namespace solidray
