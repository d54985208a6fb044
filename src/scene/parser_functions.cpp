// Built-in functions. Arguments are full expressions; the result is a float, a vector or a
// string. Domain errors (sqrt of a negative, …) are input errors at the call.

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>

#include "scene/noise.hpp"
#include "scene/parser_impl.hpp"
#include "scene/scene.hpp"
#include "scene/parser_keywords.hpp"

namespace solidray {

namespace {

constexpr double degrees_per_radian = 57.29577951308232;

// str()'s formatting: `precision` digits after the point (6 when negative); at least |width|
// characters, padded with zeros after the sign when width < 0, else with spaces.
std::string format_float(double value, int width, int precision) {
  std::string s = fmt::format("{:.{}f}", value, precision < 0 ? 6 : std::min(precision, 40));
  const std::size_t w = static_cast<std::size_t>(std::min(std::abs(width), 1000));
  if (s.size() < w) {
    if (width < 0) {
      const std::size_t sign = (!s.empty() && s[0] == '-') ? 1 : 0;
      s.insert(sign, w - s.size(), '0');
    } else {
      s.insert(0, w - s.size(), ' ');
    }
  }
  return s;
}

// Whether the function's name `f` is `name`: the length, then the characters, inline (the
// chain below asks it dozens of times a call, and string_view's == called an out-of-line
// compare wherever two lengths matched).
constexpr bool is(std::string_view f, std::string_view name) {
  if (f.size() != name.size()) return false;
  for (std::size_t i = 0; i < name.size(); ++i)
    if (f[i] != name[i]) return false;
  return true;
}

}  // namespace

Value Parser::parse_function_call(const TokenRef& name) {
  // A view, so that each of the many `is(f, "name")` tests below compares lengths first and
  // runs memcmp only on a length match (std::string == const char* calls strlen and
  // compare every time): the chain is walked for every call of a built-in function.
  const std::string_view f = name->text;
  expect("(", "'{}'", f);
  if (is(f, "defined")) {
    const TokenRef id = lookahead_ ? next() : next_raw();
    if (id->kind != TokenKind::identifier) error_expected("an identifier after 'defined('", id);
    const bool defined =
        !lookahead_ && raw_peek().is_symbol("[") ? element_defined(id) : symbols_.find(id->text) != nullptr;
    expect(")", "defined(" + id->text);
    return Numeric::scalar(defined ? 1 : 0);
  }
  if (is(f, "trace") || is(f, "inside") || is(f, "min_extent") || is(f, "max_extent")) {
    // These ask about the object's geometry: it is built here as the scene would place it
    // at the top level (research: POV-Ray 3.7's answers, checked with #debug).
    const Where object_at = peek().where();
    const Value object = parse_rvalue();
    const Shape* shape = geometry_of(object, object_at, f);
    if (is(f, "trace")) {
      // trace(Object, Start, Direction [, Normal]): the nearest hit of the ray Start +
      // t·Direction (t > 0), else <0, 0, 0>; Normal gets the object's outward unit normal
      // there (out of the solid that remains in CSG; not turned towards the ray, not
      // perturbed by a normal pattern), else <0, 0, 0>. As POV-Ray, it misses what lies
      // beyond the primitives' reach (Shape::reach: 1e7 from Start for most kinds), measured
      // in world units whatever the length of Direction.
      expect(",", "the object of 'trace'");
      const Vec3 start = parse_vector("the start of 'trace'");
      expect(",", "the start of 'trace'");
      const Vec3 direction = parse_vector("the direction of 'trace'");
      Vec3 point(0), normal(0);
      if (shape && length_squared(direction) > 0) {
        const Ray ray{start, direction};
        if (const auto hit = intersect_within_reach(*shape, ray, 0, std::numeric_limits<double>::infinity())) {
          point = ray.at(hit->t);
          normal = surface_normal(ray, *hit);
        }
      }
      if (accept(",")) {
        const TokenRef id = lookahead_ ? next() : next_raw();
        if (id->kind != TokenKind::identifier || is_reserved_word(id->text))
          error_expected("an identifier for the normal of 'trace'", id);
        symbols_.declare(id->text, Numeric::vector(normal));
      }
      expect(")", "the arguments of 'trace'");
      return Numeric::vector(point);
    }
    if (is(f, "inside")) {
      expect(",", "the object of 'inside'");
      const Vec3 p = parse_vector("the point of 'inside'");
      expect(")", "the arguments of 'inside'");
      return Numeric::scalar(shape && shape->inside(p) ? 1 : 0);
    }
    expect(")", "the arguments of '{}'", f);
    // The object's bounding box. One unbounded along some axis (a plane) is ±10¹⁰ along
    // every axis, as POV-Ray gives: it bounds no half-space.
    Vec3 v(0);
    if (shape && !shape->bounds().empty()) {
      const Bounds3 b = shape->bounds();
      v = b.is_finite() ? (is(f, "min_extent") ? b.lo : b.hi) : Vec3(is(f, "min_extent") ? -1e10 : 1e10);
    }
    return Numeric::vector(v);
  }
  // The argument lists come from the parser's spares and go back there, emptied, when the
  // call returns or fails: a call in a loop allocates nothing (calls nest, so there is one
  // spare per level of nesting reached). Most calls take one to three arguments.
  ArgumentList list;
  if (spare_argument_lists_.empty()) {
    list.values.reserve(4);
    list.locs.reserve(4);
  } else {
    list = std::move(spare_argument_lists_.back());
    spare_argument_lists_.pop_back();
  }
  struct GiveBack {
    Parser& parser;
    ArgumentList& list;
    ~GiveBack() {
      list.values.clear();
      list.locs.clear();
      parser.spare_argument_lists_.push_back(std::move(list));
    }
  } give_back{*this, list};
  std::vector<Value>& args = list.values;
  std::vector<Where>& locs = list.locs;
  if (!accept(")")) {
    const LessCompares compares(*this, true);
    do {
      locs.push_back(peek().where());
      args.push_back(parse_expression());
    } while (accept(","));
    expect(")", "the arguments of '{}'", f);
  }
  const Where at = name.where();
  auto arity = [&](std::size_t lo, std::size_t hi) {
    if (args.size() >= lo && args.size() <= hi) return;
    const std::string wanted = lo == hi ? std::to_string(lo) : fmt::format("{} to {}", lo, hi);
    error(at, fmt::format("'{}' takes {} argument{} but {} {} given", f, wanted, hi == 1 ? "" : "s", args.size(),
                          args.size() == 1 ? "was" : "were"));
  };
  auto num = [&](std::size_t i) { return scalar_of(args[i], locs[i], "a float argument of '{}'", f); };
  auto vec = [&](std::size_t i) { return numeric_of(args[i], locs[i], "a vector argument of '{}'", f).as_vec3(); };
  auto str = [&](std::size_t i) -> const std::string& {
    if (const auto* s = std::get_if<std::string>(&args[i])) return *s;
    error(locs[i], fmt::format("expected a string argument of '{}' but found a {}", f, type_name(args[i])));
  };
  auto domain = [&](bool ok) {
    if (!ok) error(at, fmt::format("argument of '{}' out of its domain", f));
  };
  auto scalar = [](double v) -> Value { return Numeric::scalar(v); };

  using Fn = double (*)(double);
  // Names as views: a comparison is a length test, then memcmp (a `const char*` name
  // would be strlen'd for every entry of every call).
  static const std::pair<std::string_view, Fn> unary[] = {
      {"sin", [](double a) { return std::sin(a); }},
      {"cos", [](double a) { return std::cos(a); }},
      {"tan", [](double a) { return std::tan(a); }},
      {"atan", [](double a) { return std::atan(a); }},
      {"sinh", [](double a) { return std::sinh(a); }},
      {"cosh", [](double a) { return std::cosh(a); }},
      {"tanh", [](double a) { return std::tanh(a); }},
      {"asinh", [](double a) { return std::asinh(a); }},
      {"exp", [](double a) { return std::exp(a); }},
      {"abs", [](double a) { return std::abs(a); }},
      {"floor", [](double a) { return std::floor(a); }},
      {"ceil", [](double a) { return std::ceil(a); }},
      {"int", [](double a) { return std::trunc(a); }},
      {"sqr", [](double a) { return a * a; }},
      {"degrees", [](double a) { return a * degrees_per_radian; }},
      {"radians", [](double a) { return a / degrees_per_radian; }},
  };
  // The table's first letters, one bit each: a name starting with none of them (mod, max,
  // vlength, …) skips the table.
  static const std::uint32_t unary_initials = [] {
    std::uint32_t bits = 0;
    for (const auto& [fn_name, fn] : unary) bits |= std::uint32_t{1} << (fn_name[0] - 'a');
    return bits;
  }();
  if (f[0] >= 'a' && f[0] <= 'z' && (unary_initials >> (f[0] - 'a') & 1) != 0) {
    for (const auto& [fn_name, fn] : unary) {
      // The first letter before memcmp: most names of a length share none (sin against sqr, …).
      if (fn_name.size() == f.size() && fn_name[0] == f[0] && fn_name == f) {
        arity(1, 1);
        return scalar(fn(num(0)));
      }
    }
  }
  if (is(f, "asin") || is(f, "acos") || is(f, "atanh")) {
    arity(1, 1);
    const double a = num(0);
    domain(a >= -1 && a <= 1);
    return scalar(is(f, "asin") ? std::asin(a) : is(f, "acos") ? std::acos(a) : std::atanh(a));
  }
  if (is(f, "acosh")) {
    arity(1, 1);
    domain(num(0) >= 1);
    return scalar(std::acosh(num(0)));
  }
  if (is(f, "sqrt")) {
    arity(1, 1);
    domain(num(0) >= 0);
    return scalar(std::sqrt(num(0)));
  }
  if (is(f, "ln") || is(f, "log")) {
    arity(1, 1);
    domain(num(0) > 0);
    return scalar(is(f, "ln") ? std::log(num(0)) : std::log10(num(0)));
  }
  if (is(f, "atan2")) {
    arity(2, 2);
    return scalar(std::atan2(num(0), num(1)));
  }
  if (is(f, "pow")) {
    arity(2, 2);
    return scalar(std::pow(num(0), num(1)));
  }
  if (is(f, "mod") || is(f, "div")) {
    arity(2, 2);
    if (num(1) == 0) error(at, fmt::format("division by zero in '{}'", f));
    return scalar(is(f, "mod") ? std::fmod(num(0), num(1)) : std::trunc(num(0) / num(1)));
  }
  if (is(f, "min") || is(f, "max")) {
    arity(1, 1000);
    double r = num(0);
    for (std::size_t i = 1; i < args.size(); ++i) r = is(f, "min") ? std::min(r, num(i)) : std::max(r, num(i));
    return scalar(r);
  }
  if (is(f, "select")) {
    arity(3, 4);
    const double s = num(0);
    if (args.size() == 3) return s < 0 ? args[1] : args[2];
    return s < 0 ? args[1] : (s == 0 ? args[2] : args[3]);
  }
  if (is(f, "vlength")) {
    arity(1, 1);
    return scalar(length(vec(0)));
  }
  if (is(f, "vnormalize")) {
    arity(1, 1);
    return Numeric::vector(normalize(vec(0)));
  }
  if (is(f, "vdot")) {
    arity(2, 2);
    return scalar(dot(vec(0), vec(1)));
  }
  if (is(f, "vcross")) {
    arity(2, 2);
    return Numeric::vector(cross(vec(0), vec(1)));
  }
  if (is(f, "vrotate")) {
    arity(2, 2);
    return Numeric::vector(Transform::rotate_degrees(vec(1)).vector(vec(0)));
  }
  if (is(f, "vaxis_rotate")) {
    arity(3, 3);
    return Numeric::vector(Transform::axis_rotate_degrees(vec(1), num(2)).vector(vec(0)));
  }
  if (is(f, "concat")) {
    std::string out;
    for (std::size_t i = 0; i < args.size(); ++i) out += str(i);
    return out;
  }
  if (is(f, "str")) {
    // str(value, width, precision): width < 0 pads with zeros; precision < 0 means 6.
    arity(3, 3);
    return format_float(num(0), static_cast<int>(num(1)), static_cast<int>(num(2)));
  }
  if (is(f, "chr")) {
    arity(1, 1);
    return std::string(1, static_cast<char>(static_cast<int>(num(0))));
  }
  if (is(f, "strlen")) {
    arity(1, 1);
    return scalar(static_cast<double>(str(0).size()));
  }
  if (is(f, "strcmp")) {
    arity(2, 2);
    const int c = str(0).compare(str(1));
    return scalar(c < 0 ? -1 : (c > 0 ? 1 : 0));
  }
  if (is(f, "substr")) {
    // substr(s, start, length) with a 1-based start.
    arity(3, 3);
    const std::string& s = str(0);
    const long start = static_cast<long>(num(1)), len = static_cast<long>(num(2));
    if (start < 1 || len < 0 || static_cast<std::size_t>(start - 1 + len) > s.size())
      error(at, "substr: start and length fall outside the string");
    return s.substr(static_cast<std::size_t>(start - 1), static_cast<std::size_t>(len));
  }
  if (is(f, "strupr") || is(f, "strlwr")) {
    arity(1, 1);
    std::string s = str(0);
    for (char& c : s)
      c = static_cast<char>(is(f, "strupr") ? std::toupper(static_cast<unsigned char>(c))
                                          : std::tolower(static_cast<unsigned char>(c)));
    return s;
  }
  if (is(f, "val")) {
    arity(1, 1);
    double v = 0;
    const std::string& s = str(0);
    std::from_chars(s.data(), s.data() + s.size(), v);
    return scalar(v);
  }
  if (is(f, "seed")) {
    // A new random stream; the value is its number, which rand() takes.
    arity(1, 1);
    // POV-Ray converts the seed to a 32-bit int; out of that range x86 gives 0x80000000.
    const double n = std::trunc(num(0));
    const std::uint32_t state = n >= -2147483648.0 && n <= 2147483647.0
                                    ? static_cast<std::uint32_t>(static_cast<std::int32_t>(n))
                                    : 0x80000000U;
    rng_streams_.push_back(state);
    return scalar(static_cast<double>(rng_streams_.size() - 1));
  }
  if (is(f, "rand")) {
    // POV-Ray's generator: state = state * 1812433253 + 12345 (mod 2^32), state / (2^32 - 1).
    arity(1, 1);
    const double s = num(0);
    if (!(s >= 0 && s < static_cast<double>(rng_streams_.size())))
      error(locs[0], "the argument of 'rand' is not a random stream: make one with seed()");
    std::uint32_t& state = rng_streams_[static_cast<std::size_t>(s)];
    state = state * 1812433253U + 12345U;
    return scalar(static_cast<double>(state) / 4294967295.0);
  }
  if (is(f, "vstr")) {
    // vstr(components, vector, separator, width, precision)
    arity(5, 5);
    const Numeric v = numeric_of(args[1], locs[1], "a vector argument of '{}'", f);
    const int n = static_cast<int>(num(0));
    if (n < 1 || n > 5) error(locs[0], "vstr: the number of components must be 1 to 5");
    const std::string& sep = str(2);
    std::string out;
    for (int i = 0; i < n; ++i) {
      if (i > 0) out += sep;
      out += format_float(v.component(i), static_cast<int>(num(3)), static_cast<int>(num(4)));
    }
    return out;
  }
  if (is(f, "asc")) {
    arity(1, 1);
    const std::string& s = str(0);
    return scalar(s.empty() ? 0.0 : static_cast<double>(static_cast<unsigned char>(s[0])));
  }
  if (is(f, "file_exists")) {
    arity(1, 1);
    // A file the scene may not read does not exist for it (no probing outside its folders).
    const auto found = find_file(str(0));
    return scalar(!found.empty() && may_read(found) ? 1 : 0);
  }
  if (is(f, "bitwise_and") || is(f, "bitwise_or") || is(f, "bitwise_xor")) {
    arity(2, 1000);
    auto r = static_cast<std::int64_t>(num(0));
    for (std::size_t i = 1; i < args.size(); ++i) {
      const auto b = static_cast<std::int64_t>(num(i));
      r = is(f, "bitwise_and") ? (r & b) : is(f, "bitwise_or") ? (r | b) : (r ^ b);
    }
    return scalar(static_cast<double>(r));
  }
  if (is(f, "dimensions") || is(f, "dimension_size")) {
    arity(is(f, "dimensions") ? 1 : 2, is(f, "dimensions") ? 1 : 2);
    const auto* array = value_as<ArrayValue>(args[0]);
    if (!array) error(locs[0], fmt::format("expected an array argument of '{}' but found a {}", f, type_name(args[0])));
    if (is(f, "dimensions")) return scalar(static_cast<double>(array->sizes.size()));
    const double d = std::trunc(num(1));
    if (!(d >= 1 && d <= static_cast<double>(array->sizes.size())))
      error(locs[1], fmt::format("dimension_size: the array has {} dimension{}, not {}", array->sizes.size(),
                                 array->sizes.size() == 1 ? "" : "s", d));
    return scalar(array->sizes[static_cast<std::size_t>(d) - 1]);
  }
  if (is(f, "vturbulence")) {
    // vturbulence(Lambda, Omega, Octaves, P): the displacement that `turbulence 1` with these
    // settings gives the point P (POV-Ray 3.7: a gradient x pattern with turbulence 1 at P
    // equals P.x + vturbulence(…).x), so the vector turbulence Σ ωᵏ·noise(λᵏP) of solidray's
    // own noise. As POV-Ray does (measured), the octaves are truncated and kept in 1 … 10.
    arity(4, 4);
    TurbulenceParams params;
    params.lambda = num(0);
    params.omega = num(1);
    const double octaves = std::trunc(num(2));
    params.octaves = octaves >= 10 ? 10 : (octaves >= 1 ? static_cast<int>(octaves) : 1);  // NaN: 1
    return Numeric::vector(vector_turbulence(vec(3), params));
  }
  error(at, fmt::format("'{}' is not supported yet", f));
}

const Shape* Parser::geometry_of(const Value& object, const Where& at, std::string_view function) {
  const auto* held = std::get_if<Shared<SceneObject>>(&object);
  const ObjectDesc* desc = held ? std::get_if<ObjectDesc>(held->get()) : nullptr;
  if (!desc) {
    if (!std::holds_alternative<UnsupportedValue>(object))
      error(at, fmt::format("expected an object as the first argument of '{}' but found a {}", function,
                            held ? "light source" : type_name(object)));
    // An object solidray does not draw yet (its declaration warned): no geometry.
    warn_once(std::string(function) + " of an unsupported object", at,
              fmt::format("{}() of an object solidray cannot draw answers as for an empty object", function));
    return nullptr;
  }
  for (auto it = geometry_cache_.begin(); it != geometry_cache_.end(); ++it)
    if (it->object == *held) {
      std::rotate(it, it + 1, geometry_cache_.end());  // now the newest
      return geometry_cache_.back().shape.get();
    }
  if (geometry_cache_.size() == geometry_cache_size) geometry_cache_.erase(geometry_cache_.begin());
  geometry_cache_.push_back({*held, build_object_shape(*desc)});
  return geometry_cache_.back().shape.get();
}

}  // namespace solidray
