// The rainbow statement: rainbow { [Ident] [rainbow items] }, and rainbows declared with
// #declare R = rainbow { … }. What the items mean is in render/rainbow.hpp.

#include <fmt/format.h>

#include "scene/parser_impl.hpp"
#include "scene/parser_keywords.hpp"

namespace solidray {

// A rainbow statement adds a rainbow; all of a scene's rainbows apply (render/rainbow.hpp).
// POV-Ray's errors are kept (a zero direction, an arc or falloff angle outside 0…360 or an
// arc smaller than its falloff); what it draws nothing for gets a warning here.
void Parser::parse_rainbow(TokenRef keyword) {
  RainbowDesc rainbow;
  rainbow.loc = keyword.loc();
  parse_rainbow_body(rainbow);
  if (rainbow.colours.empty()) {
    warn(keyword.where(), "rainbow without a color_map shows nothing (as in POV-Ray); ignored");
    return;
  }
  if (!(rainbow.width > 0)) {
    warn(keyword.where(), "rainbow with a width of 0 or less shows nothing (as in POV-Ray); ignored");
    return;
  }
  scene_.rainbows.push_back(std::move(rainbow));
}

// The block of a rainbow statement or declaration. A declared rainbow named inside replaces
// what came before it; later items change its copy. The checks that need the whole block
// (the direction given, the arc not below the falloff) come at its '}'.
void Parser::parse_rainbow_body(RainbowDesc& rainbow) {
  const Where at = peek().where();
  expect("{", "rainbow");
  while (true) {
    const TokenRef t = next();
    if (t->is_symbol("}")) break;
    if (t->kind != TokenKind::identifier) error_expected("a rainbow item or '}'", t);
    const std::string_view w = t->text;
    if (!is_reserved_word(w)) {
      const auto value = symbols_.find(w);
      if (!value) error_undefined(t);
      const RainbowDesc* declared = value_as<RainbowDesc>(*value);
      if (!declared) error(t.where(), fmt::format("expected a rainbow identifier but '{}' is a {}", w, type_name(*value)));
      const SourceLoc loc = rainbow.loc;
      rainbow = *declared;
      rainbow.loc = loc;
      continue;
    }
    // An angle in degrees that POV-Ray limits to 0…360.
    auto arc = [&](std::string_view what) {
      const TokenRef v = peek();
      const double a = parse_float(what);
      if (!(a >= 0 && a <= 360)) error(v.where(), fmt::format("rainbow {} must be from 0 to 360 degrees, not {}", what, a));
      return a;
    };
    if (w == "direction") {
      rainbow.direction = parse_vector("rainbow direction");
    } else if (w == "angle") {
      rainbow.angle = parse_float("rainbow angle");
    } else if (w == "width") {
      rainbow.width = parse_float("rainbow width");
    } else if (w == "distance") {
      const TokenRef v = peek();
      rainbow.distance = parse_float("rainbow distance");
      if (!(rainbow.distance > 0))
        error(v.where(), fmt::format("rainbow distance must be positive, not {}", rainbow.distance));
    } else if (w == "jitter") {
      rainbow.jitter = parse_float("rainbow jitter");
    } else if (w == "up") {
      const TokenRef v = peek();
      rainbow.up = parse_vector("rainbow up");
      if (length_squared(rainbow.up) == 0) error(v.where(), "rainbow up must not be the zero vector");
    } else if (w == "arc_angle") {
      rainbow.arc_angle = arc("arc_angle");
    } else if (w == "falloff_angle") {
      rainbow.falloff_angle = arc("falloff_angle");
    } else if (w == "color_map" || w == "colour_map") {
      parse_color_map(rainbow.colours);
    } else if (is_object_keyword(w) || w == "camera" || w == "background" ||
               w == "global_settings" || w == "fog" || w == "sky_sphere" || w == "rainbow") {
      error_expected("'}'", t);
    } else {
      error_expected("a rainbow item or '}'", t);
    }
  }
  if (length_squared(rainbow.direction) == 0) error(at, "rainbow needs a direction (a non-zero vector), as in POV-Ray");
  if (rainbow.arc_angle < rainbow.falloff_angle)
    error(at, fmt::format("rainbow arc_angle {} is smaller than its falloff_angle {}", rainbow.arc_angle,
                          rainbow.falloff_angle));
}

}  // namespace solidray
