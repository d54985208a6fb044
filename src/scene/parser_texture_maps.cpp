// Patterns of textures: texture { PATTERN texture_map { [v TEXTURE] … } [modifiers] } and
// texture { checker|hexagon|brick|square|triangular texture {…} texture {…} … }. The entries are whole textures,
// lit one by one where the pattern selects them (Texture::blend_at, render/shading.cpp).

#include <fmt/format.h>

#include <algorithm>

#include "scene/parser_construction.hpp"
#include "scene/parser_impl.hpp"
#include "scene/parser_keywords.hpp"

namespace solidray {

// The pattern keyword (already read) and, for a list pattern, its texture entries.
void Parser::parse_texture_pattern(Texture& texture, TokenRef keyword) {
  const std::string_view w = keyword->text;
  Pattern pattern;
  texture.map_textures.clear();
  texture.map_values.clear();
  if (const auto list = list_pattern(w)) {
    pattern.kind = *list;
    // Up to list_size() textures, commas optional; missing ones are the default texture.
    const std::size_t n = static_cast<std::size_t>(pattern.list_size());
    std::vector<Texture> entries(n, default_texture());
    for (std::size_t i = 0; i < n && peek()->is_word("texture"); ++i) {
      next();
      parse_texture_body(entries[i]);
      accept(",");
    }
    texture.map_pattern = pattern;
    texture.map_textures = std::move(entries);
    return;
  }
  parse_value_pattern(pattern, keyword);
  texture.map_pattern = pattern;
}

// material_map { png "file" [map_type M] [once] [interpolate I] texture {…} … [transformations] }:
// the image's pixels choose among the textures (material_map.hpp), a list pattern of
// textures whose pattern is the image. The transformations move the image and the textures.
void Parser::parse_material_map(Texture& texture, TokenRef keyword) {
  std::vector<Texture> entries;
  Transform moved;
  Pattern pattern;
  pattern.kind = PatternKind::material_map;
  pattern.image_map = parse_image_map("material_map", {}, &entries, &moved);
  if (entries.empty()) error(keyword.where(), "a material_map needs at least one texture");
  pattern.material_count = static_cast<int>(entries.size());
  texture.map_pattern = std::move(pattern);
  texture.map_values.clear();
  texture.map_textures = std::move(entries);
  texture.map_pattern.transform(moved);
  for (Texture& entry : texture.map_textures) entry.transform(moved);
}

// texture_map { [v texture items] … } | texture_map { Ident }: the textures at pattern
// values, sorted by value like a pigment_map. An entry holds texture items (`[0.5 T_Stone1]`,
// `[0 pigment {…} finish {…}]`) or a `texture {…}` block.
void Parser::parse_texture_map(Texture& texture, TokenRef keyword) {
  if (texture.map_pattern.kind == PatternKind::solid) {
    // No pattern, or one solidray does not render (cells, facets, …: skipped with their own
    // warning): the map is skipped too and the texture keeps its other items.
    warn_once("texture_map without pattern", keyword.where(),
              "texture_map without a pattern solidray supports before it; ignored");
    skip_balanced_block();
    return;
  }
  if (texture.map_pattern.is_list())
    error(keyword.where(), "a list pattern (checker, hexagon, brick, square, triangular) takes textures, not a texture_map");
  const Where at = peek().where();
  expect("{", "texture_map");
  // An average's map holds weights, optional (1) and kept in their order.
  const bool weights = texture.map_pattern.kind == PatternKind::average;
  std::vector<std::pair<double, Texture>> entries;
  while (!accept("}")) {
    const TokenRef open = next();
    if (!open->is_symbol("[")) error_expected("'[' or '}' in texture_map", open);
    const auto declared = peek()->kind == TokenKind::identifier ? symbols_.find(peek()->text) : nullptr;
    const bool item = peek()->is_word("texture") || peek()->is_word("pigment") || peek()->is_word("finish") ||
                      peek()->is_word("normal") || (declared && value_as<Texture>(*declared));
    const bool valued = !weights || !item;
    const double v = valued ? parse_float(weights ? "a texture_map entry's weight" : "a texture_map entry's value") : 1.0;
    accept(",");
    Texture entry = default_texture();
    if (peek()->is_word("texture")) {
      next();
      parse_texture_body(entry);
    }
    parse_texture_items(entry, "]");
    next();
    entries.emplace_back(v, std::move(entry));
  }
  if (entries.empty()) error(at, "a texture_map needs at least one entry");
  const auto by_value = [](const auto& a, const auto& b) { return a.first < b.first; };
  if (!weights && !std::is_sorted(entries.begin(), entries.end(), by_value)) {
    warn(at, "texture_map entries are not in increasing order of their values; sorting them");
    std::stable_sort(entries.begin(), entries.end(), by_value);
  }
  texture.map_values.clear();
  texture.map_textures.clear();
  for (auto& [v, t] : entries) {
    texture.map_values.push_back(v);
    texture.map_textures.push_back(std::move(t));
  }
}

}  // namespace solidray
