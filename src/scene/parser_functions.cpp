// Built-in functions. Arguments are full expressions; the result is a float, a vector or a
// string. Domain errors (sqrt of a negative, …) are input errors at the call.

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include "scene/parser_impl.hpp"

namespace solidray {

namespace {

constexpr double degrees_per_radian = 57.29577951308232;

}  // namespace

Value Parser::parse_function_call(TokenRef name) {
  const std::string& f = name->text;
  expect("(", "'{}'", f);
  if (f == "defined") {
    const std::string id = expect_raw_identifier("'defined('");
    expect(")", "defined(" + id);
    return Numeric::scalar(symbols_.find(id) ? 1 : 0);
  }
  std::vector<Value> args;
  std::vector<Where> locs;
  if (!accept(")")) {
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
  static const std::pair<const char*, Fn> unary[] = {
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
  for (const auto& [fn_name, fn] : unary) {
    if (f == fn_name) {
      arity(1, 1);
      return scalar(fn(num(0)));
    }
  }
  if (f == "asin" || f == "acos" || f == "atanh") {
    arity(1, 1);
    const double a = num(0);
    domain(a >= -1 && a <= 1);
    return scalar(f == "asin" ? std::asin(a) : f == "acos" ? std::acos(a) : std::atanh(a));
  }
  if (f == "acosh") {
    arity(1, 1);
    domain(num(0) >= 1);
    return scalar(std::acosh(num(0)));
  }
  if (f == "sqrt") {
    arity(1, 1);
    domain(num(0) >= 0);
    return scalar(std::sqrt(num(0)));
  }
  if (f == "ln" || f == "log") {
    arity(1, 1);
    domain(num(0) > 0);
    return scalar(f == "ln" ? std::log(num(0)) : std::log10(num(0)));
  }
  if (f == "atan2") {
    arity(2, 2);
    return scalar(std::atan2(num(0), num(1)));
  }
  if (f == "pow") {
    arity(2, 2);
    return scalar(std::pow(num(0), num(1)));
  }
  if (f == "mod" || f == "div") {
    arity(2, 2);
    if (num(1) == 0) error(at, fmt::format("division by zero in '{}'", f));
    return scalar(f == "mod" ? std::fmod(num(0), num(1)) : std::trunc(num(0) / num(1)));
  }
  if (f == "min" || f == "max") {
    arity(1, 1000);
    double r = num(0);
    for (std::size_t i = 1; i < args.size(); ++i) r = f == "min" ? std::min(r, num(i)) : std::max(r, num(i));
    return scalar(r);
  }
  if (f == "select") {
    arity(3, 4);
    const double s = num(0);
    if (args.size() == 3) return s < 0 ? args[1] : args[2];
    return s < 0 ? args[1] : (s == 0 ? args[2] : args[3]);
  }
  if (f == "vlength") {
    arity(1, 1);
    return scalar(length(vec(0)));
  }
  if (f == "vnormalize") {
    arity(1, 1);
    return Numeric::vector(normalize(vec(0)));
  }
  if (f == "vdot") {
    arity(2, 2);
    return scalar(dot(vec(0), vec(1)));
  }
  if (f == "vcross") {
    arity(2, 2);
    return Numeric::vector(cross(vec(0), vec(1)));
  }
  if (f == "vrotate") {
    arity(2, 2);
    return Numeric::vector(Transform::rotate_degrees(vec(1)).vector(vec(0)));
  }
  if (f == "vaxis_rotate") {
    arity(3, 3);
    return Numeric::vector(Transform::axis_rotate_degrees(vec(1), num(2)).vector(vec(0)));
  }
  if (f == "concat") {
    std::string out;
    for (std::size_t i = 0; i < args.size(); ++i) out += str(i);
    return out;
  }
  if (f == "str") {
    // str(value, width, precision): width < 0 pads with zeros; precision < 0 means 6.
    arity(3, 3);
    const int width = static_cast<int>(num(1));
    const int precision = num(2) < 0 ? 6 : static_cast<int>(num(2));
    std::string s = fmt::format("{:.{}f}", num(0), precision);
    const std::size_t w = static_cast<std::size_t>(std::abs(width));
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
  if (f == "chr") {
    arity(1, 1);
    return std::string(1, static_cast<char>(static_cast<int>(num(0))));
  }
  if (f == "strlen") {
    arity(1, 1);
    return scalar(static_cast<double>(str(0).size()));
  }
  if (f == "strcmp") {
    arity(2, 2);
    const int c = str(0).compare(str(1));
    return scalar(c < 0 ? -1 : (c > 0 ? 1 : 0));
  }
  if (f == "substr") {
    // substr(s, start, length) with a 1-based start.
    arity(3, 3);
    const std::string& s = str(0);
    const long start = static_cast<long>(num(1)), len = static_cast<long>(num(2));
    if (start < 1 || len < 0 || static_cast<std::size_t>(start - 1 + len) > s.size())
      error(at, "substr: start and length fall outside the string");
    return s.substr(static_cast<std::size_t>(start - 1), static_cast<std::size_t>(len));
  }
  if (f == "strupr" || f == "strlwr") {
    arity(1, 1);
    std::string s = str(0);
    for (char& c : s)
      c = static_cast<char>(f == "strupr" ? std::toupper(static_cast<unsigned char>(c))
                                          : std::tolower(static_cast<unsigned char>(c)));
    return s;
  }
  if (f == "val") {
    arity(1, 1);
    double v = 0;
    const std::string& s = str(0);
    std::from_chars(s.data(), s.data() + s.size(), v);
    return scalar(v);
  }
  error(at, fmt::format("'{}' is not supported yet", f));
}

}  // namespace solidray
