// The fog statement: fog { [Ident] [fog items] [transformations] }, and fogs declared with
// #declare F = fog { … }.

#include <fmt/format.h>

#include "scene/parser_impl.hpp"
#include "scene/parser_keywords.hpp"

namespace solidray {

// A fog statement adds a fog: all of a scene's fogs apply, in order, as in POV-Ray. POV-Ray
// treats distance 0 (also the default) as "fog off"; so does solidray, with a warning.
void Parser::parse_fog(TokenRef keyword) {
  FogDesc fog;
  fog.loc = keyword.loc();
  parse_fog_body(fog);
  if (fog.distance == 0) {
    warn(keyword.where(), "fog without a distance (or with distance 0) is off, as in POV-Ray; ignored");
    return;
  }
  scene_.fogs.push_back(std::move(fog));
}

// The block of a fog statement or declaration. A declared fog named inside replaces what
// came before it; later items change its copy. The transformations turn `up` (applied when
// the scene is built).
void Parser::parse_fog_body(FogDesc& fog) {
  expect("{", "fog");
  while (true) {
    const TokenRef t = peek();
    if (t->is_symbol("}")) {
      next();
      break;
    }
    if (t->kind == TokenKind::identifier && !is_reserved_word(t->text)) {
      const auto value = symbols_.find(t->text);
      if (!value) error_undefined(t);
      if (const FogDesc* declared = value_as<FogDesc>(*value)) {
        next();
        const SourceLoc loc = fog.loc;
        fog = *declared;
        fog.loc = loc;
      } else {
        fog.colour = parse_color("fog");  // a colour identifier or expression
      }
      continue;
    }
    if (t->is_word("turbulence") || t->is_word("octaves") || t->is_word("omega") || t->is_word("lambda")) {
      parse_turbulence_item(fog.turbulence);  // reads the keyword too
      continue;
    }
    next();
    if (t->kind != TokenKind::identifier) error_expected("a fog item, a colour or '}'", t);
    const std::string_view w = t->text;
    if (w == "color" || w == "colour" || w.starts_with("rgb") || w.starts_with("srgb")) {
      fog.colour = parse_color_value(t).as_color();
    } else if (w == "fog_type") {
      const TokenRef v = peek();
      const double type = parse_float("fog_type");
      if (type != 1 && type != 2)
        error(v.where(), fmt::format("fog_type must be 1 (constant fog) or 2 (ground fog), not {}", type));
      fog.type = static_cast<int>(type);
    } else if (w == "distance") {
      const TokenRef v = peek();
      fog.distance = parse_float("fog distance");
      // exp(−d/D) with D < 0 grows with depth: POV-Ray renders it, brightening beyond the
      // object's colour; solidray refuses it.
      if (fog.distance < 0) error(v.where(), fmt::format("fog distance must be positive, not {}", fog.distance));
    } else if (w == "turb_depth") {
      fog.turb_depth = parse_float("turb_depth");
    } else if (w == "fog_offset") {
      fog.offset = parse_float("fog_offset");
    } else if (w == "fog_alt") {
      const TokenRef v = peek();
      fog.alt = parse_float("fog_alt");
      if (fog.alt < 0) error(v.where(), fmt::format("fog_alt must not be negative, not {}", fog.alt));
    } else if (w == "up") {
      const TokenRef v = peek();
      fog.up = parse_vector("fog up");
      if (length_squared(fog.up) == 0) error(v.where(), "fog up must not be the zero vector");
    } else if (auto tr = parse_transform_item(t)) {
      fog.world_from_fog = fog.world_from_fog.then(*tr);
    } else if (is_object_keyword(w) || w == "camera" || w == "background" ||
               w == "global_settings" || w == "fog" || w == "sky_sphere") {
      error_expected("'}'", t);
    } else if (is_reserved_word(w)) {
      skip_unsupported(t, "fog");
    } else {
      error_expected("a fog item, a colour or '}'", t);
    }
  }
}

}  // namespace solidray
