// spline { [linear_spline | quadratic_spline | cubic_spline | natural_spline] [Spline]
//          t, V [,] t, V … } and its calls S(t) and S(t, kind), evaluated as POV-Ray does
// (scene/spline.hpp). A float value V stands for <V, V>, as in POV-Ray.

#include <fmt/format.h>

#include <optional>

#include "scene/parser_impl.hpp"

namespace solidray {

namespace {

std::optional<Spline::Kind> spline_kind(std::string_view w) {
  if (w == "linear_spline") return Spline::Kind::linear;
  if (w == "quadratic_spline") return Spline::Kind::quadratic;
  if (w == "cubic_spline") return Spline::Kind::cubic;
  if (w == "natural_spline") return Spline::Kind::natural;
  return std::nullopt;
}

}  // namespace

Value Parser::parse_spline(TokenRef keyword) {
  expect("{", "spline");
  auto spline = std::make_shared<Spline>();
  while (!accept("}")) {
    const TokenRef t = peek();
    if (t->kind == TokenKind::end_of_file) error(keyword.where(), "this spline is never closed: expected '}'");
    if (t->kind == TokenKind::identifier) {
      if (const auto kind = spline_kind(t->text)) {
        next();
        spline->kind = *kind;
        continue;
      }
      if (const auto value = symbols_.find(t->text)) {
        if (const auto* other = std::get_if<Shared<Spline>>(value.get())) {
          next();
          *spline = **other;  // a copy, to change or extend
          continue;
        }
      }
    }
    // The parameter without relational operators, as a vector component is read: in
    // `2 <3, 3, 3>` (commas are optional) the '<' opens the value.
    const Where param_at = peek().where();
    const double at = scalar_of(parse_additive(), param_at, "a float parameter of a spline point");
    accept(",");
    const Where where = peek().where();
    const Numeric v = numeric_of(parse_expression(), where, "a spline's value after its parameter");
    Spline::Point point{};
    int components = 2;
    if (v.is_scalar()) {
      point[0] = point[1] = v.value();
    } else {
      components = std::max(2, v.size);
      for (int k = 0; k < v.size && k < Spline::max_components; ++k) point[static_cast<std::size_t>(k)] = v.c[k];
    }
    spline->add(at, point, components);
    accept(",");
  }
  if (spline->empty()) error(keyword.where(), "a spline needs at least one point");
  return Shared<Spline>(std::move(spline));
}

Numeric Parser::call_spline(TokenRef name, const Spline& spline) {
  expect("(", "the spline name '{}'", name->text);
  const double t = parse_float(fmt::format("the parameter of spline '{}'", name->text));
  Spline::Kind kind = spline.kind;
  if (accept(",")) {
    const TokenRef k = next();
    const auto given = spline_kind(k->text);
    if (!given) error_expected("linear_spline, quadratic_spline, cubic_spline or natural_spline", k);
    kind = *given;
  }
  expect(")", "the arguments of spline '{}'", name->text);
  const Spline::Point p = spline.at(t, kind);
  Numeric r;
  r.kind = Numeric::Kind::vector;
  r.size = spline.components();
  for (int k = 0; k < r.size; ++k) r.c[static_cast<std::size_t>(k)] = p[static_cast<std::size_t>(k)];
  return r;
}

}  // namespace solidray
