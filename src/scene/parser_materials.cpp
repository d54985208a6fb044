// pigment, finish, texture and transform blocks, and the skipping of features that are
// parsed but not supported yet.

#include <fmt/format.h>

#include <array>
#include <set>

#include "scene/parser_construction.hpp"
#include "scene/parser_impl.hpp"
#include "scene/parser_keywords.hpp"

namespace solidray {

namespace {

// Keywords that begin a statement or an object: met inside a block they mean a missing '}'.
bool is_statement_keyword(std::string_view w) {
  static const std::set<std::string, std::less<>> words = {"background",
                                                           "bicubic_patch",
                                                           "blob",
                                                           "box",
                                                           "camera",
                                                           "cone",
                                                           "cubic",
                                                           "cylinder",
                                                           "difference",
                                                           "disc",
                                                           "fog",
                                                           "global_settings",
                                                           "height_field",
                                                           "intersection",
                                                           "isosurface",
                                                           "julia_fractal",
                                                           "lathe",
                                                           "light_group",
                                                           "light_source",
                                                           "merge",
                                                           "mesh",
                                                           "mesh2",
                                                           "nurbs_patch",
                                                           "ovus",
                                                           "parametric",
                                                           "plane",
                                                           "poly",
                                                           "polygon",
                                                           "polynomial",
                                                           "prism",
                                                           "quadric",
                                                           "quartic",
                                                           "rainbow",
                                                           "sky_sphere",
                                                           "smooth_triangle",
                                                           "sor",
                                                           "sphere",
                                                           "sphere_sweep",
                                                           "superellipsoid",
                                                           "text",
                                                           "torus",
                                                           "triangle",
                                                           "union"};
  return words.contains(w);
}

}  // namespace

std::optional<Transform> Parser::parse_transform_item(TokenRef keyword) {
  const std::string_view w = keyword->text;
  if (w == "translate") return Transform::translate(parse_vector("translate"));
  if (w == "rotate") return Transform::rotate_degrees(parse_vector("rotate"));
  if (w == "scale") {
    bool fixed = false;
    const Vec3 s = nonzero_scale(parse_vector("scale"), fixed);
    if (fixed) warn(keyword.where(), "scale with a zero component: that component is replaced by 1");
    return Transform::scale(s);
  }
  if (w == "matrix") {
    expect("<", "matrix");
    std::array<double, 12> v{};
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i > 0) expect(",", "a matrix element");
      const Where loc = peek().where();
      v[i] = scalar_of(parse_additive(), loc, "a float matrix element");
    }
    expect(">", "the 12 matrix elements");
    const auto m = povray_matrix(v);
    if (!m) error(keyword.where(), "singular matrix: it flattens space and cannot be inverted");
    return *m;
  }
  if (w == "transform") {
    if (peek()->is_symbol("{")) return parse_transform_block();
    const TokenRef name = next();
    const auto value = name->kind == TokenKind::identifier ? symbols_.find(name->text) : nullptr;
    if (!value && name->kind == TokenKind::identifier && !is_reserved_word(name->text)) error_undefined(name);
    if (const auto* t = value ? value_as<Transform>(*value) : nullptr) return *t;
    error_expected("'{' or a transform identifier after 'transform'", name);
  }
  return std::nullopt;
}

// transform { [Ident] translate … rotate … scale … matrix … transform … [inverse] }
Transform Parser::parse_transform_block() {
  expect("{", "transform");
  Transform total;
  bool inverse = false;
  while (true) {
    const TokenRef t = next();
    if (t->is_symbol("}")) break;
    if (t->is_word("inverse")) {
      inverse = !inverse;
      continue;
    }
    if (t->kind == TokenKind::identifier) {
      if (auto item = parse_transform_item(t)) {
        total = total.then(*item);
        continue;
      }
      if (const auto value = symbols_.find(t->text)) {
        if (const auto* tr = value_as<Transform>(*value)) {
          total = total.then(*tr);
          continue;
        }
      }
    }
    error_expected("a transformation or '}' in transform { }", t);
  }
  return inverse ? total.inverse() : total;
}

// finish { [Ident] ambient … emission … diffuse … brilliance … phong … phong_size …
//          specular … roughness … }
void Parser::parse_finish_body(Finish& finish) {
  expect("{", "finish");
  auto color_or_float = [&](std::string_view what) {
    const Numeric n = parse_numeric("a float or colour for {}", what);
    return n.is_scalar() ? Color(n.value()) : n.as_color().rgb;
  };
  // `albedo`: the amount given is the share of the light reflected over the hemisphere, so
  // the lobe's peak is scaled by the lobe's normalisation, (e+1)/2 for a cos^e lobe: diffuse
  // by (brilliance+1)/2 (both amounts), phong by (phong_size+1)/2. As POV-Ray 3.7 does
  // (measured), once the body is read, with the last brilliance and phong_size, and on the
  // last amount even when a later `diffuse` leaves the word out.
  bool diffuse_albedo = false, phong_albedo = false;
  while (true) {
    const TokenRef t = next();
    if (t->is_symbol("}")) {
      if (diffuse_albedo) {
        finish.diffuse *= (finish.brilliance + 1) / 2;
        finish.diffuse_back *= (finish.brilliance + 1) / 2;
      }
      if (phong_albedo) finish.phong *= (finish.phong_size + 1) / 2;
      return;
    }
    if (t->is_symbol(",")) continue;  // POV-Ray's optional commas (texture lists)
    if (t->kind != TokenKind::identifier) error_expected("a finish item or '}'", t);
    const std::string_view w = t->text;
    if (w == "ambient")
      finish.ambient = color_or_float("ambient");
    else if (w == "emission")
      finish.emission = color_or_float("emission");
    else if (w == "diffuse") {
      // diffuse [albedo] Front [, Back]
      if (peek()->is_word("albedo")) {
        next();
        diffuse_albedo = true;
      }
      finish.diffuse = parse_float("diffuse");
      finish.diffuse_back = accept(",") ? parse_float("the backside diffuse") : 0.0;
    } else if (w == "brilliance")
      finish.brilliance = parse_float("brilliance");
    else if (w == "phong") {
      if (peek()->is_word("albedo")) {
        next();
        phong_albedo = true;
      }
      finish.phong = parse_float("phong");
    } else if (w == "phong_size")
      finish.phong_size = parse_float("phong_size");
    else if (w == "specular") {
      if (peek()->is_word("albedo")) {
        warn_once("specular albedo", peek().where(), "'specular albedo' is not supported yet; the amount is taken as it is");
        next();
      }
      finish.specular = parse_float("specular");
    }
    else if (w == "roughness")
      finish.roughness = parse_float("roughness");
    else if (w == "metallic")
      finish.metallic = starts_expression(peek()) ? parse_float("metallic") : 1.0;
    else if (w == "reflection")
      parse_reflection(finish);
    else if (w == "conserve_energy")
      finish.conserve_energy = starts_expression(peek()) ? parse_float("conserve_energy") != 0 : true;
    else if (w == "crand")
      finish.crand = parse_float("crand");
    else if (w == "irid")
      parse_irid(finish);
    else if (w == "subsurface")
      parse_finish_subsurface(finish, t);
    else if (const auto value = symbols_.find(w); value && value_as<Finish>(*value))
      finish = *value_as<Finish>(*value);
    else if (is_statement_keyword(w))
      error_expected("'}'", t);
    else if (is_reserved_word(w))
      skip_unsupported(t, "finish");
    else if (!value)
      error_undefined(t);
    else
      error(t.where(), fmt::format("expected a finish identifier but '{}' is a {}", w, type_name(*value)));
  }
}

// irid { Amount [thickness T] [turbulence U] }: POV-Ray 3.7's iridescence. The amount and
// the thickness are read as they are (POV-Ray 3.7 takes them in microns, against
// irid_wavelength's; render/iridescence.hpp has the formula).
void Parser::parse_irid(Finish& finish) {
  expect("{", "irid");
  finish.irid = parse_float("irid");
  while (true) {
    const TokenRef t = next();
    if (t->is_symbol("}")) return;
    if (t->is_symbol(",")) continue;
    if (t->is_word("thickness")) {
      finish.irid_thickness = parse_float("thickness");
    } else if (t->is_word("turbulence")) {
      // One float: the thickness is the only thing it varies (a vector is an error in POV-Ray).
      finish.irid_turbulence = parse_float("irid turbulence");
    } else {
      error_expected("thickness, turbulence or '}' in irid { }", t);
    }
  }
}

// reflection C  |  reflection { [C_min,] C_max [fresnel [on]] [falloff F] [exponent E] [metallic [M]] }
void Parser::parse_reflection(Finish& finish) {
  auto color_or_float = [&](std::string_view what) {
    const Numeric n = parse_numeric("a float or colour for {}", what);
    return n.is_scalar() ? Color(n.value()) : n.as_color().rgb;
  };
  if (!peek()->is_symbol("{")) {
    finish.reflection_min = finish.reflection_max = color_or_float("reflection");
    return;
  }
  next();
  const Color first = color_or_float("reflection");
  const bool two_colours = accept(",") || (starts_expression(peek()) && !peek()->is_word("fresnel"));
  if (two_colours) {
    finish.reflection_min = first;
    finish.reflection_max = color_or_float("reflection");
  } else {
    // One colour: POV-Ray uses it as both the minimum and the maximum, except with
    // fresnel, where it is the maximum and the minimum is 0.
    finish.reflection_min = finish.reflection_max = first;
  }
  while (true) {
    const TokenRef t = next();
    if (t->is_symbol("}")) {
      if (!two_colours && finish.reflection_fresnel) finish.reflection_min = Color(0.0);
      return;
    }
    const std::string_view w = t->text;
    if (w == "fresnel")
      finish.reflection_fresnel = starts_expression(peek()) ? parse_float("fresnel") != 0 : true;
    else if (w == "falloff")
      finish.reflection_falloff = parse_float("falloff");
    else if (w == "exponent") {
      finish.reflection_exponent = parse_float("exponent");
      if (!(finish.reflection_exponent > 0)) error(t.where(), "reflection exponent must be positive");
    } else if (w == "metallic")
      finish.reflection_metallic = starts_expression(peek()) ? parse_float("metallic") : 1.0;
    else
      error_expected("fresnel, falloff, exponent, metallic or '}' in reflection { }", t);
  }
}

// interior { ior F  fade_distance F  fade_power F  fade_color C  caustics F  dispersion F
//            dispersion_samples N  media {…}  [unsupported items] }
void Parser::parse_interior_body(Interior& interior) {
  expect("{", "interior");
  while (true) {
    const TokenRef t = next();
    if (t->is_symbol("}")) return;
    if (t->kind != TokenKind::identifier) error_expected("an interior item or '}'", t);
    const std::string_view w = t->text;
    if (w == "ior") {
      interior.ior = parse_float("ior");
      if (!(interior.ior > 0)) error(t.where(), "ior must be positive");
    } else if (w == "fade_distance") {
      interior.fade_distance = parse_float("fade_distance");
    } else if (w == "fade_power") {
      interior.fade_power = parse_float("fade_power");
    } else if (w == "fade_color" || w == "fade_colour") {
      interior.fade_color = parse_color(w).rgb;
    } else if (w == "caustics") {
      const TokenRef v = peek();
      interior.caustics = parse_float("caustics");
      if (interior.caustics < 0) error(v.where(), fmt::format("caustics must not be negative, not {}", interior.caustics));
    } else if (w == "dispersion") {
      const TokenRef v = peek();
      interior.dispersion = parse_float("dispersion");
      if (!(interior.dispersion > 0))
        error(v.where(), fmt::format("dispersion must be positive, not {}", interior.dispersion));
    } else if (w == "dispersion_samples") {
      // POV-Ray refuses fewer than 2 ("Dispersion samples minimum is 2"); the cap keeps the
      // count in a ray's 16-bit band number (each sample is a whole refracted ray tree).
      const TokenRef v = peek();
      const double samples = parse_float("dispersion_samples");
      if (!(samples >= 2) || samples > 65535)
        error(v.where(), fmt::format("dispersion_samples must be from 2 to 65535, not {}", samples));
      interior.dispersion_samples = static_cast<int>(samples);
    } else if (w == "media") {
      Media media;
      parse_media_body(media);
      interior.media.push_back(std::make_shared<const Media>(std::move(media)));
    } else if (is_statement_keyword(w)) {
      error_expected("'}'", t);
    } else if (is_reserved_word(w)) {
      skip_unsupported(t, "interior");
    } else if (const auto value = symbols_.find(w); value && value_as<Interior>(*value)) {
      interior = *value_as<Interior>(*value);
    } else if (value && std::holds_alternative<UnsupportedValue>(*value)) {
      // warned about where it was declared
    } else if (value) {
      error(t.where(), fmt::format("expected an interior identifier but '{}' is a {}", w, type_name(*value)));
    } else {
      error_undefined(t);
    }
  }
}

// material { [Ident] [texture { … }] [interior { … }] [transformations] }
void Parser::parse_material_body(Material& material) {
  expect("{", "material");
  while (true) {
    const TokenRef t = next();
    if (t->is_symbol("}")) return;
    if (t->kind != TokenKind::identifier) error_expected("texture, interior, a transformation or '}' in material", t);
    const std::string_view w = t->text;
    if (w == "texture") {
      Texture texture;
      parse_texture_body(texture);
      material.texture = texture;
    } else if (w == "interior_texture") {
      Texture texture;
      expect("{", "interior_texture");
      parse_texture_items(texture, "}");
      next();
      material.interior_texture = texture;
    } else if (w == "interior") {
      Interior interior = material.interior.value_or(Interior{});
      parse_interior_body(interior);
      material.interior = interior;
    } else if (auto tr = parse_transform_item(t)) {
      if (material.texture) transform_texture(*material.texture, *tr);
      if (material.interior_texture) transform_texture(*material.interior_texture, *tr);
    } else if (const auto value = symbols_.find(w); value && value_as<Material>(*value)) {
      material = *value_as<Material>(*value);
    } else if (is_statement_keyword(w)) {
      error_expected("'}'", t);
    } else if (is_reserved_word(w)) {
      skip_unsupported(t, "material");
    } else if (value && std::holds_alternative<UnsupportedValue>(*value)) {
      // warned about where it was declared
    } else if (value) {
      error(t.where(), fmt::format("expected a material identifier but '{}' is a {}", w, type_name(*value)));
    } else {
      error_undefined(t);
    }
  }
}

// texture { [Ident] pigment {…} finish {…} [transformations] }, or a pattern of textures
// (parse_texture_pattern, parser_texture_maps.cpp).
void Parser::parse_texture_body(Texture& texture) {
  expect("{", "texture");
  parse_texture_items(texture, "}");
  next();
}

// The items of a texture up to (not including) `closer`: '}' for a texture block, ']' for a
// texture_map entry.
void Parser::parse_texture_items(Texture& texture, std::string_view closer) {
  bool uv_mapping = false;  // `uv_mapping` among the texture's items: all its patterns are
  while (true) {
    if (peek()->is_symbol(closer)) break;
    // After a texture's pattern: the pattern's own modifiers (turbulence, frequency, warp…).
    if (texture.map_pattern.kind != PatternKind::solid && parse_pattern_modifier(texture.map_pattern)) continue;
    const TokenRef t = next();
    if (t->is_symbol(",")) continue;  // POV-Ray's optional commas (`diffuse 0.7, 0.2`, texture lists)
    if (t->kind != TokenKind::identifier) error_expected(fmt::format("a texture item or '{}'", closer), t);
    const std::string_view w = t->text;
    if (w == "pigment") {
      parse_pigment_body(texture.pigment);
    } else if (w == "finish") {
      parse_finish_body(texture.finish);
    } else if (w == "normal") {
      parse_normal_body(texture.normal);
    } else if (list_pattern(w) || value_pattern(w)) {
      parse_texture_pattern(texture, t);
    } else if (w == "average") {
      // average texture_map { [w T] … }: every entry lit on its own, the colours weighted.
      texture.map_pattern = Pattern{};
      texture.map_pattern.kind = PatternKind::average;
      texture.map_textures.clear();
      texture.map_values.clear();
    } else if (w == "uv_mapping") {
      uv_mapping = true;
    } else if (w == "object") {
      parse_object_texture(texture);
    } else if (w == "tiles") {
      parse_tiles_texture(texture);
    } else if (w == "texture_map") {
      parse_texture_map(texture, t);
    } else if (w == "material_map") {
      parse_material_map(texture, t);
    } else if (auto tr = parse_transform_item(t)) {
      transform_texture(texture, *tr);
    } else if (const auto value = symbols_.find(w); value && value_as<Texture>(*value)) {
      texture = *value_as<Texture>(*value);
    } else if (is_statement_keyword(w)) {
      error_expected(fmt::format("'{}'", closer), t);
    } else if (is_reserved_word(w)) {
      skip_unsupported(t, "texture");
    } else if (!value) {
      error_undefined(t);
    } else {
      error(t.where(), fmt::format("expected a texture identifier but '{}' is a {}", w, type_name(*value)));
    }
  }
  if (texture.map_pattern.kind != PatternKind::solid && !texture.mapped())
    error(peek().where(), fmt::format("a texture with a {} pattern needs a texture_map before this '{}'",
                                      texture.map_pattern.is_list() ? "list" : "value", closer));
  if (uv_mapping) set_uv_mapping(texture);
  texture.update_blended_pigment();
}

// A declared layered texture (`#declare T = texture {…} texture {…}`): the further layers
// go on top of `texture` (add_texture_layer). Looks at the raw next token so no directive
// runs before the caller stores its value.
void Parser::skip_extra_textures(Texture& texture) {
  while (!lookahead_ && raw_peek().is_word("texture")) {
    next();
    Texture layer = default_texture();
    parse_texture_body(layer);
    add_texture_layer(texture, layer);
  }
}

// A keyword solidray knows but does not support: one warning per feature, then its block
// `{ … }` (balanced) or its values are skipped.
void Parser::skip_unsupported(TokenRef keyword, std::string_view where) {
  const std::string_view w = keyword->text;
  if (!warned(w)) {
    warn_once(w, keyword.where(),
              where == "global_settings" ? fmt::format("global setting '{}' is not supported yet; ignored", w)
                                         : fmt::format("'{}' is not supported yet; ignored", w));
  }
  if (w == "function" && peek()->is_symbol("(")) {
    // function(a, b) { … }: the parameter list, then the body.
    for (TokenRef t = next(); !t->is_symbol(")"); t = next())
      if (t->kind == TokenKind::end_of_file) error_expected("')' to close the function's parameters", t);
  }
  skip_arguments();
}

void Parser::skip_arguments() {
  if (peek()->is_symbol("{")) {
    skip_balanced_block();
    return;
  }
  while (starts_expression(peek())) {
    parse_expression();
    if (!accept(",")) break;
  }
}

// Skips the rest of the current block up to (not including) its closing '}'.
void Parser::skip_to_block_end(std::string_view block) {
  while (!peek()->is_symbol("}")) {
    if (peek()->is_symbol("{"))
      skip_balanced_block();
    else if (peek()->kind == TokenKind::end_of_file)
      error_expected(fmt::format("'}}' to close the {}", block), peek());
    else
      next();
  }
}

void Parser::skip_balanced_block() {
  const TokenRef open = next();
  if (!open->is_symbol("{")) error_expected("'{'", open);
  int depth = 1;
  while (depth > 0) {
    const TokenRef t = next();
    if (t->kind == TokenKind::end_of_file)
      error(open.where(), "this '{' is never closed: expected '}' before the end of the file");
    if (t->is_symbol("{")) ++depth;
    if (t->is_symbol("}")) --depth;
  }
}

}  // namespace solidray
