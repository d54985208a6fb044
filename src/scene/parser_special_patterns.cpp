// Patterns with blocks of their own: slope { … }, the object pattern (object { OBJECT A B }
// in pigments and textures) and the old tiles texture (tiles { T1 tile2 T2 }).

#include <fmt/format.h>

#include "geometry/shape.hpp"
#include "scene/parser_construction.hpp"
#include "scene/parser_impl.hpp"
#include "scene/parser_keywords.hpp"
#include "scene/scene.hpp"

namespace solidray {

// { <direction> [, lo, hi] [altitude <a> [, lo_alt, hi_alt]] } | { point_at <p> [, lo, hi] }
// after `slope` (see slope_pattern.hpp) — or, POV-Ray 3.5's form that 3.7 still reads (the
// examples' advanced/balcony/terrain.inc: `slope -z`), the direction alone without braces.
void Parser::parse_slope(SlopeParams& slope) {
  slope = SlopeParams{};
  if (!peek()->is_symbol("{")) {
    const Where at = peek().where();
    const Vec3 d = parse_vector("the slope direction");
    if (!(length(d) > 0)) error(at, "the slope direction must not be a zero vector");
    slope.direction = normalize(d);
    slope.direction_length = length(d);
    return;
  }
  expect("{", "slope");
  if (peek()->is_word("point_at")) {
    next();
    slope.point_at = true;
    slope.point = parse_vector("the point of slope's point_at");
  } else {
    const Where at = peek().where();
    const Vec3 d = parse_vector("the slope direction");
    if (!(length(d) > 0)) error(at, "the slope direction must not be a zero vector");
    slope.direction = normalize(d);
    slope.direction_length = length(d);
  }
  if (accept(",")) {
    slope.lo = parse_float("the low slope");
    expect(",", "the low slope");
    slope.hi = parse_float("the high slope");
  }
  if (!slope.point_at && peek()->is_word("altitude")) {
    next();
    const Where at = peek().where();
    const Vec3 a = parse_vector("the altitude direction");
    if (!(length(a) > 0)) error(at, "the altitude direction must not be a zero vector");
    slope.altitude = true;
    slope.altitude_direction = normalize(a);
    slope.altitude_length = length(a);
    if (accept(",")) {
      slope.alt_lo = parse_float("the low altitude");
      expect(",", "the low altitude");
      slope.alt_hi = parse_float("the high altitude");
    }
  }
  expect("}", "slope");
}

// After `object {`, the object: a declared object's identifier or an object statement. Its
// solid is built now (as trace() and inside() build theirs), in pattern space.
std::shared_ptr<const Shape> Parser::parse_pattern_object() {
  const TokenRef first = next();
  const auto value = first->kind == TokenKind::identifier ? symbols_.find(first->text) : nullptr;
  std::optional<SceneObject> object;
  if (value && value_as<SceneObject>(*value)) {
    object = *value_as<SceneObject>(*value);
  } else if (value && std::holds_alternative<UnsupportedValue>(*value)) {
    return nullptr;  // warned about where it was declared: nothing is inside
  } else if (first->kind == TokenKind::identifier && is_object_keyword(first->text)) {
    object = parse_object(first);
    if (!object) return nullptr;
  } else if (first->kind == TokenKind::identifier && !value && !is_reserved_word(first->text)) {
    error_undefined(first);
  } else {
    error_expected("an object identifier or an object in the object pattern", first);
  }
  const auto* desc = std::get_if<ObjectDesc>(&*object);
  if (!desc) error(first.where(), "the object pattern needs an object, not a light_source");
  return std::shared_ptr<const Shape>(build_object_shape(*desc));
}

// object { OBJECT [colour | pigment {…}], [colour | pigment {…}] }: the first entry outside,
// the second inside; POV-Ray's defaults are blue and green, as checker's.
void Parser::parse_object_pattern(Pigment& pigment) {
  expect("{", "the object pattern");
  const std::shared_ptr<const Shape> shape = parse_pattern_object();
  pigment.kind = PatternKind::object;
  pigment.object = shape;
  pigment.list_pigments.clear();
  pigment.colors = {ColorFT{Color(0, 0, 1)}, ColorFT{Color(0, 1, 0)}};
  accept(",");
  parse_list_entries(pigment);
  expect("}", "the object pattern");
}

// texture { object { OBJECT texture {…}, texture {…} } … }: the texture outside, then inside.
void Parser::parse_object_texture(Texture& texture) {
  expect("{", "the object pattern");
  Pattern pattern;
  pattern.kind = PatternKind::object;
  pattern.object = parse_pattern_object();
  accept(",");
  std::vector<Texture> entries(2, default_texture());
  for (std::size_t i = 0; i < entries.size() && peek()->is_word("texture"); ++i) {
    next();
    parse_texture_body(entries[i]);
    accept(",");
  }
  expect("}", "the object pattern");
  texture.map_values.clear();
  texture.map_pattern = pattern;
  texture.map_textures = std::move(entries);
}

// texture { tiles { texture {…}… tile2 texture {…}… } }: POV-Ray's old checker of textures,
// the first where ⌊x⌋ + ⌊y⌋ + ⌊z⌋ is odd, tile2's where it is even (checker's entries 1 and 0:
// compared with POV-Ray 3.7's renders); several textures in a tile are layers.
void Parser::parse_tiles_texture(Texture& texture) {
  expect("{", "tiles");
  std::vector<Texture> entries(2, default_texture());
  for (std::size_t i = 0; i < 2; ++i) {
    if (i == 1) {
      const TokenRef t = next();
      if (!t->is_word("tile2")) error_expected("'tile2' and its texture in tiles", t);
    }
    bool first = true;
    while (peek()->is_word("texture")) {
      next();
      Texture layer = default_texture();
      parse_texture_body(layer);
      if (first) entries[i] = std::move(layer);
      else add_texture_layer(entries[i], layer);
      first = false;
      accept(",");
    }
    if (first) error_expected(i == 0 ? "a texture in tiles" : "a texture after tile2", peek());
  }
  expect("}", "tiles");
  Pattern pattern;
  pattern.kind = PatternKind::checker;
  texture.map_values.clear();
  texture.map_pattern = pattern;
  std::swap(entries[0], entries[1]);
  texture.map_textures = std::move(entries);
}

}  // namespace solidray
