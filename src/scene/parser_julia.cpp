// julia_fractal { <p₀, p₁, p₂, p₃> [quaternion | hypercomplex] [sqr | cube | exp | … |
// pwr(X, Y)] [max_iteration N] [precision P] [slice <n₀, n₁, n₂, n₃>, D] modifiers }: the
// items in any order before the object modifiers (geometry/julia_fractal.hpp).

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <string_view>
#include <utility>

#include "scene/parser_impl.hpp"

namespace solidray {

namespace {

using Function = JuliaFractal::Function;

constexpr std::array<std::pair<std::string_view, Function>, 17> function_words = {{
    {"sqr", Function::sqr},     {"cube", Function::cube},   {"exp", Function::exp},
    {"reciprocal", Function::reciprocal},                   {"sin", Function::sin},
    {"asin", Function::asin},   {"sinh", Function::sinh},   {"asinh", Function::asinh},
    {"cos", Function::cos},     {"acos", Function::acos},   {"cosh", Function::cosh},
    {"acosh", Function::acosh}, {"tan", Function::tan},     {"atan", Function::atan},
    {"tanh", Function::tanh},   {"atanh", Function::atanh}, {"ln", Function::ln},
}};

}  // namespace

JuliaFractalDesc Parser::parse_julia_fractal_parameters() {
  JuliaFractalDesc d;
  JuliaFractal::Settings& s = d.settings;
  const Where p_at = peek().where();
  const Numeric p = parse_numeric("the julia_fractal's 4-D parameter <p0, p1, p2, p3>");
  if (p.is_scalar() || p.size < 4)
    error(p_at, "the julia_fractal's parameter needs four components, <p0, p1, p2, p3>");
  for (int i = 0; i < 4; ++i) s.parameter[i] = p.component(i);
  Where function_at = p_at;
  bool function_given = false;
  while (true) {
    const TokenRef& t = peek();
    if (t->is_word("quaternion")) {
      next();
      s.algebra = JuliaFractal::Algebra::quaternion;
    } else if (t->is_word("hypercomplex")) {
      next();
      s.algebra = JuliaFractal::Algebra::hypercomplex;
    } else if (t->is_word("max_iteration")) {
      next();
      const Where at = peek().where();
      const double n = parse_float("the julia_fractal's max_iteration");
      // (A cap, so that one ray cannot take hours: 10⁵ samples of 10⁴ steps at the most.)
      if (!(n >= 1) || n > 1e4) error(at, "a julia_fractal's max_iteration must be from 1 to 10000");
      s.max_iteration = static_cast<int>(n);
    } else if (t->is_word("precision")) {
      next();
      s.precision = parse_float("the julia_fractal's precision");  // below 1: 1, as POV-Ray
      if (!(s.precision <= 1e6)) s.precision = 1e6;  // a step of 10⁻⁶ at the finest (and no NaN)
    } else if (t->is_word("slice")) {
      next();
      const Where at = peek().where();
      const Numeric n = parse_numeric("the julia_fractal's slice normal <n0, n1, n2, n3>");
      if (n.is_scalar() || n.size < 4) error(at, "the julia_fractal's slice normal needs four components");
      for (int i = 0; i < 4; ++i) s.slice_normal[i] = n.component(i);
      if (s.slice_normal[3] == 0 ||
          !(std::abs(s.slice_normal[0]) + std::abs(s.slice_normal[1]) + std::abs(s.slice_normal[2]) +
                std::abs(s.slice_normal[3]) > 0))
        error(at, "a julia_fractal's slice normal must have a nonzero fourth component");
      accept(",");
      s.slice_distance = parse_float("the julia_fractal's slice distance");
    } else if (t->is_word("pwr")) {
      function_at = t.where();
      function_given = true;
      next();
      expect("(", "'pwr'");
      const double x = parse_float("pwr's real exponent");
      accept(",");
      const double y = parse_float("pwr's imaginary exponent");
      expect(")", "pwr's exponents");
      s.function = Function::pwr;
      s.exponent = {x, y};
    } else {
      bool found = false;
      for (const auto& [word, function] : function_words)
        if (t->is_word(word)) {
          function_at = t.where();
          function_given = true;
          next();
          s.function = function;
          found = true;
          break;
        }
      if (!found) break;
    }
  }
  if (s.algebra == JuliaFractal::Algebra::quaternion && s.function != Function::sqr && s.function != Function::cube)
    error(function_at, "a quaternion julia_fractal takes only sqr or cube (the others need 'hypercomplex')");
  if (function_given && s.algebra == JuliaFractal::Algebra::hypercomplex && s.function == Function::cube)
    warn_once("julia hypercomplex cube", function_at,
              "a hypercomplex 'cube' julia_fractal is drawn as 'sqr', as POV-Ray 3.7 draws it");
  return d;
}

}  // namespace solidray
