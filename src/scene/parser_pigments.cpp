// pigment { … }: patterns, their parameters and modifiers, colour maps, pigment maps and the
// entries of list patterns.

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>
#include <utility>

#include "scene/parser_construction.hpp"
#include "scene/parser_impl.hpp"
#include "scene/parser_keywords.hpp"
#include "scene/tiling.hpp"

namespace solidray {

namespace {

// Patterns solidray does not render yet. A pigment using one becomes a solid mid grey (the
// mean of POV-Ray's default grey colour map) and the rest of its block is skipped.
bool is_unsupported_pattern(std::string_view w) {
  static const std::set<std::string, std::less<>> patterns = {
      "facets"};
  return patterns.contains(w);
}

}  // namespace

// The value patterns solidray renders, by keyword.
std::optional<PatternKind> value_pattern(std::string_view w) {
  static const std::map<std::string, PatternKind, std::less<>> patterns = {
      {"gradient", PatternKind::gradient}, {"radial", PatternKind::radial},       {"onion", PatternKind::onion},
      {"leopard", PatternKind::leopard},   {"spherical", PatternKind::spherical}, {"cylindrical", PatternKind::cylindrical},
      {"planar", PatternKind::planar},     {"boxed", PatternKind::boxed},         {"bozo", PatternKind::bozo},
      {"spotted", PatternKind::spotted},   {"marble", PatternKind::marble},       {"wood", PatternKind::wood},
      {"agate", PatternKind::agate},       {"granite", PatternKind::granite},     {"wrinkles", PatternKind::wrinkles},
      {"ripples", PatternKind::ripples},   {"waves", PatternKind::waves},         {"crackle", PatternKind::crackle},
      {"bumps", PatternKind::bumps},       {"dents", PatternKind::dents},         {"spiral1", PatternKind::spiral1},
      {"mandel", PatternKind::fractal},    {"julia", PatternKind::fractal},       {"magnet", PatternKind::fractal},
      {"pigment_pattern", PatternKind::pigment_pattern}, {"quilted", PatternKind::quilted},
      {"cells", PatternKind::cells},       {"slope", PatternKind::slope},         {"spiral2", PatternKind::spiral2},
      {"density_file", PatternKind::density_file}, {"tiling", PatternKind::tiling},
      {"pavement", PatternKind::pavement}};
  const auto it = patterns.find(w);
  if (it == patterns.end()) return std::nullopt;
  return it->second;
}

std::optional<PatternKind> list_pattern(std::string_view w) {
  if (w == "checker") return PatternKind::checker;
  if (w == "hexagon") return PatternKind::hexagon;
  if (w == "brick") return PatternKind::brick;
  if (w == "square") return PatternKind::square;
  if (w == "triangular") return PatternKind::triangular;
  return std::nullopt;
}

namespace {

std::optional<WaveType> wave_keyword(std::string_view w) {
  if (w == "ramp_wave") return WaveType::ramp;
  if (w == "sine_wave") return WaveType::sine;
  if (w == "triangle_wave") return WaveType::triangle;
  if (w == "scallop_wave") return WaveType::scallop;
  if (w == "cubic_wave") return WaveType::cubic;
  if (w == "poly_wave") return WaveType::poly;
  return std::nullopt;
}

// Keywords that begin a statement or an object: met inside a pigment they mean a missing '}'.
bool starts_statement(std::string_view w) {
  static const std::set<std::string, std::less<>> words = {
      "background", "box",    "camera", "cone",   "cylinder", "difference",   "disc",     "global_settings",
      "intersection", "light_source", "merge", "mesh", "mesh2", "plane", "sphere", "torus", "union"};
  return words.contains(w);
}

// Switches a pigment to a pattern, with the pattern's POV-Ray defaults.
void set_list_pattern(Pigment& pigment, PatternKind kind) {
  pigment.kind = kind;
  pigment.list_pigments.clear();
  auto rgb = [](double r, double g, double b) { return ColorFT{Color(r, g, b)}; };
  switch (kind) {
    case PatternKind::checker:
      pigment.colors = {rgb(0, 0, 1), rgb(0, 1, 0)};
      break;
    case PatternKind::hexagon:
      pigment.colors = {rgb(0, 0, 1), rgb(0, 1, 0), rgb(1, 0, 0)};
      break;
    case PatternKind::square:  // measured (POV-Ray's documentation gives another order)
      pigment.colors = {rgb(1, 0, 0), rgb(0, 1, 0), rgb(0, 0, 1), rgb(1, 1, 0)};
      break;
    case PatternKind::triangular:  // measured, likewise
      pigment.colors = {rgb(1, 0, 0), rgb(0, 1, 0), rgb(0, 0, 1), rgb(1, 1, 0), rgb(0, 1, 1), rgb(1, 0, 1)};
      break;
    default:  // brick: grey mortar, red-brown bricks
      pigment.colors = {rgb(0.5, 0.5, 0.5), rgb(0.6, 0.15, 0.15)};
      break;
  }
}

}  // namespace

void make_checker(Pigment& pigment) { set_list_pattern(pigment, PatternKind::checker); }

// pigment { [Ident] [colour | pattern [entries] | pattern modifiers | map | transformations]… }.
// Modifies `pigment` in place, as POV-Ray does for a pigment written on an object.
void Parser::parse_pigment_body(Pigment& pigment) {
  expect("{", "pigment");
  parse_pigment_items(pigment, "}");
  next();
}

// The items of a pigment up to (not including) `closer`: '}' for a pigment block, ']' for a
// pigment_map entry.
void Parser::parse_pigment_items(Pigment& pigment, std::string_view closer) {
  // For a density (parser_media.cpp): stop before the items it reads itself.
  const bool in_density = std::exchange(density_items_, false);
  while (true) {
    const TokenRef t = peek();
    if (t->is_symbol(closer)) return;
    if (in_density && (t->is_word("density_map") || (t->kind == TokenKind::identifier && list_pattern(t->text))))
      return;
    if (t->kind == TokenKind::end_of_file) error_expected(fmt::format("'{}' to close the pigment", closer), t);
    if (t->is_symbol(",")) {
      next();
      continue;
    }
    if (t->kind == TokenKind::identifier) {
      const std::string_view w = t->text;
      if (const auto list = list_pattern(w)) {
        next();
        set_list_pattern(pigment, *list);
        parse_list_entries(pigment);
        continue;
      }
      if (value_pattern(w)) {
        parse_value_pattern(pigment, next());
        continue;
      }
      if (w == "object") {
        next();
        parse_object_pattern(pigment);
        continue;
      }
      if (w == "function") {
        // pigment { function { … } }: the function's value at the point, wrapped into [0, 1)
        // as other values are, through the colour map.
        next();
        try {
          pigment.function = parse_inline_function(t);
          pigment.kind = PatternKind::function;
          pigment.wave = WaveType::ramp;
          pigment.list_pigments.clear();
        } catch (const NotCompiled& e) {
          warn(e.at, fmt::format("{}; the pigment is a solid mid grey", e.what));
          pigment.kind = PatternKind::solid;
          pigment.colors = {ColorFT{Color(0.5)}};
        }
        continue;
      }
      if (w == "image_map") {
        next();
        pigment.image_map = parse_image_map(w);
        pigment.kind = PatternKind::image_map;
        pigment.list_pigments.clear();
        continue;
      }
      if (w == "image_pattern") {
        // A value pattern: the image's brightness, through the colour or pigment map.
        next();
        pigment.image_map = parse_image_map(w);
        pigment.kind = PatternKind::image_pattern;
        pigment.wave = WaveType::ramp;
        continue;
      }
      if (w == "color_map" || w == "colour_map") {
        next();
        parse_color_map(pigment.color_map);
        pigment.pigment_map = {};
        continue;
      }
      if (w == "average") {
        // The weighted mean of the pigment_map's entries (their values are the weights).
        next();
        pigment.kind = PatternKind::average;
        pigment.list_pigments.clear();
        continue;
      }
      if (w == "pigment_map") {
        next();
        parse_pigment_map(pigment.pigment_map, pigment.kind == PatternKind::average);
        continue;
      }
      if (parse_pattern_modifier(pigment)) continue;
      if (w == "quick_color" || w == "quick_colour") {
        next();  // the colour of POV-Ray's low-quality previews; never used here
        parse_color(w);
        continue;
      }
      const auto value = symbols_.find(w);
      if (value && value_as<Pigment>(*value)) {
        next();
        pigment = *value_as<Pigment>(*value);
        continue;
      }
      if (!value && !is_reserved_word(w)) error_undefined(next());
      if (is_reserved_word(w) && !starts_color(t)) {
        next();
        if (auto tr = parse_transform_item(t)) {
          transform_pigment(pigment, *tr);
        } else if (is_unsupported_pattern(w)) {
          if (!warned("pattern " + w))
            warn_once("pattern " + w, t.where(),
                      fmt::format("pigment pattern '{}' is not supported yet; using a solid mid grey", w));
          pigment.kind = PatternKind::solid;
          pigment.colors = {ColorFT{Color(0.5)}};
          while (!peek()->is_symbol(closer)) {
            if (peek()->is_symbol("{") || peek()->is_symbol("["))
              skip_balanced_group();
            else if (peek()->kind == TokenKind::end_of_file)
              error_expected(fmt::format("'{}' to close the pigment", closer), peek());
            else
              next();
          }
        } else if (starts_statement(w)) {
          error_expected("'}'", t);
        } else {
          skip_unsupported(t, "pigment");
        }
        continue;
      }
    }
    if (!starts_color(t)) error_expected("a colour, a pattern or '}' in pigment", t);
    pigment.kind = PatternKind::solid;
    pigment.colors = {parse_color("pigment")};
  }
}

// A modifier any pattern takes (wave type, frequency, phase, turbulence, warp, the brick and
// agate parameters), when the next token starts one: read it and return true.
void Parser::parse_value_pattern(Pattern& pattern, TokenRef keyword) {
  const std::string_view w = keyword->text;
  pattern.kind = *value_pattern(w);
  // marble and wood default to a triangle wave (POV-Ray's documented defaults), in normals
  // as well as in pigments (POV-Ray 3.7's `normal { marble 1 }` and `wood 1` render as with
  // triangle_wave and differ with ramp_wave); so do spiral1 and spiral2 (POV-Ray's render
  // of `normal { spiral1 5, 1 }` is the same with and without triangle_wave, and differs
  // with ramp_wave).
  const bool spiral = pattern.kind == PatternKind::spiral1 || pattern.kind == PatternKind::spiral2;
  const bool triangle = pattern.kind == PatternKind::marble || pattern.kind == PatternKind::wood;
  pattern.wave = triangle || spiral ? WaveType::triangle : WaveType::ramp;
  if (pattern.kind == PatternKind::ripples || pattern.kind == PatternKind::waves) {
    pattern.wave_count = number_of_waves_;
    wave_pattern_read_ = true;
  }
  if (pattern.kind == PatternKind::gradient) {
    const Where at = peek().where();
    const Vec3 axis = parse_vector("gradient");
    if (length(axis) == 0) {
      warn(at, "gradient with a zero vector: using <1, 0, 0>");
      pattern.gradient_axis = {1, 0, 0};
    } else {
      pattern.gradient_axis = normalize(axis);
    }
  } else if (pattern.kind == PatternKind::pigment_pattern) {
    expect("{", "pigment_pattern");
    Pigment inner = default_texture().pigment;
    parse_pigment_items(inner, "}");
    next();
    pattern.sub_pigment = std::make_shared<const Pigment>(std::move(inner));
  } else if (pattern.kind == PatternKind::slope) {
    SlopeParams slope;
    parse_slope(slope);
    pattern.slope = std::make_shared<const SlopeParams>(slope);
  } else if (pattern.kind == PatternKind::spiral1 || pattern.kind == PatternKind::spiral2) {
    // POV-Ray truncates the number of arms towards zero (spiral1 2.5 has two arms: measured).
    const Where at = peek().where();
    const double arms = parse_float(fmt::format("the number of arms of {}", w));
    if (!(std::abs(arms) < 2147483647.0)) error(at, fmt::format("{}'s number of arms must be below 2³¹ in size", w));
    pattern.spiral_arms = static_cast<int>(arms);
  } else if (pattern.kind == PatternKind::tiling) {
    const Where at = peek().where();
    const double n = parse_float("the tiling's number");
    if (!(n >= 1 && n < 28)) error(at, fmt::format("tiling takes a number from 1 to 27, not {}", n));
    pattern.tiling_type = static_cast<int>(n);
    if (!tiling_supported(pattern.tiling_type) && !warned("tiling"))
      warn_once("tiling", at,
                fmt::format("'tiling {}' is not supported yet (tilings 25 to 27 are not drawn); its value is 0.5 "
                            "everywhere",
                            pattern.tiling_type));
  } else if (pattern.kind == PatternKind::density_file) {
    parse_density_file(pattern);
  } else if (pattern.kind == PatternKind::fractal) {
    // mandel N | julia <c>, N | magnet 1|2 (mandel N | julia <c>, N); exponent, exterior and
    // interior follow among the modifiers.
    FractalParams f;
    std::string_view set = w;
    if (w == "magnet") {
      const Where at = peek().where();
      const double type = parse_float("the magnet type");
      if (type != 1 && type != 2) error(at, "a magnet pattern's type is 1 or 2");
      f.magnet = static_cast<int>(type);
      const TokenRef s = next();
      if (!s->is_word("mandel") && !s->is_word("julia")) error_expected("'mandel' or 'julia' after the magnet type", s);
      set = s->text;
    }
    if (set == "julia") {
      f.set = FractalParams::Set::julia;
      const Where at = peek().where();
      const Numeric c = parse_numeric("the complex constant <re, im> of julia");
      if (c.is_scalar()) error(at, "julia's constant is a 2-D vector <re, im>");
      f.cx = c.component(0);
      f.cy = c.component(1);
      accept(",");
    }
    const Where at = peek().where();
    const double n = scalar_of(parse_additive(), at, "a float for the number of iterations of {}", set);
    if (!(n >= 1) || n > 4294967295.0) error(at, fmt::format("{} needs at least 1 iteration (and at most 2³² − 1)", set));
    f.iterations = static_cast<std::uint32_t>(n);
    pattern.fractal = f;
  }
}

bool Parser::parse_pattern_modifier(Pattern& pattern) {
  const TokenRef t = peek();
  if (t->kind != TokenKind::identifier) return false;
  const std::string_view w = t->text;
  if (const auto wave = wave_keyword(w)) {
    next();
    pattern.wave = *wave;
    if (*wave == WaveType::poly) pattern.wave_exponent = starts_expression(peek()) ? parse_float("poly_wave") : 1.0;
    return true;
  }
  if (w == "frequency") {
    next();
    pattern.frequency = parse_float("frequency");
    return true;
  }
  if (w == "uv_mapping") {
    next();
    pattern.uv_mapping = true;
    return true;
  }
  if (pattern.kind == PatternKind::crackle && (w == "form" || w == "metric" || w == "offset" || w == "solid")) {
    // crackle's modifiers (noise_patterns.hpp, crackle_value).
    next();
    if (w == "solid") {
      pattern.crackle.solid = true;
    } else if (w == "form") {
      pattern.crackle.form = parse_vector("crackle's form");
    } else if (w == "offset") {
      pattern.crackle.offset = parse_float("crackle's offset");
    } else {
      const Where at = peek().where();
      const double m = parse_float("crackle's metric");
      if (!(m > 0)) error(at, fmt::format("crackle's metric (the power of its distances) must be above 0, not {}", m));
      pattern.crackle.metric = m;
    }
    return true;
  }
  if (pattern.kind == PatternKind::fractal && (w == "exponent" || w == "exterior" || w == "interior")) {
    next();
    const Where at = peek().where();
    if (w == "exponent") {
      const double e = parse_float("the fractal's exponent");
      if (e != std::floor(e) || e < 2 || e > 33) error(at, "a fractal's exponent is a whole number from 2 to 33");
      if (pattern.fractal.magnet != 0) warn(at, "a magnet pattern has no exponent; ignored");
      else pattern.fractal.exponent = static_cast<int>(e);
      return true;
    }
    const double type = parse_float(w == "exterior" ? "the exterior type" : "the interior type");
    if (type != std::floor(type) || type < 0 || type > 6)
      error(at, fmt::format("a fractal's {} type is a whole number from 0 to 6", w));
    accept(",");
    const double factor = parse_float(w == "exterior" ? "the exterior factor" : "the interior factor");
    if (w == "exterior") {
      pattern.fractal.exterior = static_cast<int>(type);
      pattern.fractal.exterior_factor = factor;
    } else {
      pattern.fractal.interior = static_cast<int>(type);
      pattern.fractal.interior_factor = factor;
    }
    return true;
  }
  if (pattern.kind == PatternKind::pavement && (w == "number_of_sides" || w == "number_of_tiles" || w == "pattern" ||
                                                 w == "exterior" || w == "interior" || w == "form")) {
    // pavement's modifiers, checked against POV-Ray's table of how many patterns each number
    // of sides and tiles has (number_of_sides and number_of_tiles must come before pattern).
    next();
    const Where at = peek().where();
    const double v = parse_float(fmt::format("pavement's {}", w));
    if (v != std::floor(v)) error(at, fmt::format("pavement's {} is a whole number, not {}", w, v));
    if (w == "number_of_sides") {
      if (v != 3 && v != 4 && v != 6) error(at, fmt::format("pavement's number_of_sides is 3, 4 or 6, not {}", v));
      pattern.pavement_sides = static_cast<int>(v);
    } else if (w == "number_of_tiles") {
      const int most = pattern.pavement_sides == 6 ? 5 : 6;
      if (v < 1 || v > most)
        error(at, fmt::format("pavement's number_of_tiles is from 1 to {} with {} sides, not {}", most,
                              pattern.pavement_sides, v));
      pattern.pavement_tiles = static_cast<int>(v);
      if (!pavement_supported(pattern.pavement_sides, pattern.pavement_tiles) && !warned("pavement"))
        warn_once("pavement", at,
                  fmt::format("'pavement' with {} sides and number_of_tiles {} is not supported yet (drawn: 1 tile, "
                              "or 2 with 3 or 4 sides); its value is 0.5 everywhere",
                              pattern.pavement_sides, pattern.pavement_tiles));
    } else if (w == "pattern") {
      // POV-Ray 3.7's counts of polyforms (sides 3, 4, 6; tiles 1 … 6).
      static constexpr int counts[7][7] = {{}, {}, {}, {0, 1, 1, 1, 3, 4, 12}, {0, 1, 1, 2, 5, 12, 35}, {}, {0, 1, 1, 3, 7, 22, 0}};
      const int most = counts[pattern.pavement_sides][pattern.pavement_tiles];
      if (v < 1 || v > most)
        error(at, fmt::format("pavement with {} sides and {} tiles has patterns 1 to {}, not {}", pattern.pavement_sides,
                              pattern.pavement_tiles, most, v));
    } else {
      const int most = w == "form" && pattern.pavement_sides == 4 ? 3 : 2;
      if (v < 0 || v > most) error(at, fmt::format("pavement's {} is from 0 to {}, not {}", w, most, v));
      // The corner shapes: exterior (triangles, squares) and form (hexagons) change single
      // cells' corners in POV-Ray; interior only matters for tiles of several cells.
      const bool matters = (w == "exterior" && pattern.pavement_sides != 6) || (w == "form" && pattern.pavement_sides == 6);
      if (v != 0 && matters && !warned("pavement corners"))
        warn_once("pavement corners", at,
                  fmt::format("pavement's {} {} is not supported yet: the corners are drawn sharp ({} 0)", w, v, w));
    }
    return true;
  }
  if (pattern.kind == PatternKind::facets && (w == "size" || w == "coords")) {
    next();
    const Where at = peek().where();
    const double v = parse_float(w);
    if (w == "size") {
      if (!(v > 0)) error(at, "facets' size must be positive");
      pattern.facets_size = v;
    } else {
      if (v < 0) error(at, "facets' coords must not be negative");
      pattern.facets_coords = v;
    }
    return true;
  }
  if (pattern.kind == PatternKind::density_file && w == "interpolate") {
    next();
    const Where at = peek().where();
    const double v = parse_float("density_file's interpolate");
    if (v != 0 && v != 1 && v != 2)
      error(at, "density_file: interpolate takes 0 (none), 1 (trilinear) or 2 (tricubic)");
    pattern.density_interpolate = static_cast<int>(v);
    return true;
  }
  if (pattern.kind == PatternKind::quilted && (w == "control0" || w == "control1")) {
    next();
    (w == "control0" ? pattern.control0 : pattern.control1) = parse_float(w);
    return true;
  }
  if (w == "phase") {
    next();
    pattern.phase = parse_float("phase");
    return true;
  }
  if (w == "turbulence" || w == "octaves" || w == "omega" || w == "lambda") {
    parse_turbulence_item(pattern.turbulence);
    return true;
  }
  if (w == "warp") {
    next();
    parse_warp(pattern);
    return true;
  }
  if (w == "brick_size") {
    next();
    const Vec3 s = parse_vector("brick_size");
    if (!(s.x > 0 && s.y > 0 && s.z > 0)) error(t.where(), "brick_size must be positive in x, y and z");
    pattern.brick_size = s;
    return true;
  }
  if (w == "mortar") {
    next();
    pattern.mortar = parse_float("mortar");
    return true;
  }
  if (w == "agate_turb") {
    next();
    pattern.agate_turb = parse_float("agate_turb");
    return true;
  }
  return false;
}

// The entries after a list pattern: up to list_size() colours (2, 3 for hexagon, 4 for square,
// 6 for triangular), or as many
// `pigment { … }` blocks, commas optional. Entries not given keep their defaults.
void Parser::parse_list_entries(Pigment& pigment) {
  const std::size_t n = static_cast<std::size_t>(pigment.list_size());
  if (peek()->is_word("pigment")) {
    // Pigment entries: the missing ones take the default colours as solid pigments.
    std::vector<Pigment> entries;
    for (const ColorFT& c : pigment.colors) {
      Pigment solid;
      solid.colors = {c};
      entries.push_back(solid);
    }
    for (std::size_t i = 0; i < n && peek()->is_word("pigment"); ++i) {
      next();
      Pigment entry = default_texture().pigment;
      parse_pigment_body(entry);
      entries[i] = std::move(entry);
      accept(",");
    }
    pigment.list_pigments = std::move(entries);
    return;
  }
  for (std::size_t i = 0; i < n && starts_color(peek()); ++i) {
    pigment.colors[i] = parse_color("a list pattern entry");
    accept(",");
  }
}

// turbulence T | octaves N | omega F | lambda F (the keyword is next).
void Parser::parse_turbulence_item(Turbulence& turbulence) {
  const TokenRef t = next();
  const std::string_view w = t->text;
  if (w == "turbulence") {
    const Numeric n = parse_numeric("a float or vector for {}", "turbulence");
    turbulence.amount = n.is_scalar() ? Vec3(n.value(), n.value(), n.value()) : n.as_vec3();
  } else if (w == "octaves") {
    const double o = parse_float("octaves");
    if (!(o >= 1 && o <= 10)) warn(t.where(), "octaves is limited to 1 … 10");
    turbulence.params.octaves = static_cast<int>(std::clamp(o, 1.0, 10.0));
  } else if (w == "omega") {
    turbulence.params.omega = parse_float("omega");
  } else {
    turbulence.params.lambda = parse_float("lambda");
  }
}

// color_map { [v colour] … } | color_map { Ident } | the old form [v0 v1 colour0 colour1].
// Unsorted entries are sorted (stable) with a warning.
void Parser::parse_color_map(ColorMap& map) {
  const Where at = peek().where();
  expect("{", "color_map");
  if (peek()->kind == TokenKind::identifier && !is_reserved_word(peek()->text)) {
    const TokenRef name = next();
    const auto value = symbols_.find(name->text);
    if (!value) error_undefined(name);
    const auto* declared = value_as<ColorMap>(*value);
    if (!declared) error(name.where(), fmt::format("expected a color_map identifier but '{}' is a {}", name->text, type_name(*value)));
    map = *declared;
    expect("}", "color_map");
    return;
  }
  ColorMap out;
  while (!accept("}")) {
    const TokenRef open = next();
    if (!open->is_symbol("[")) error_expected("'[' or '}' in color_map", open);
    const double v0 = parse_float("a color_map entry's value");
    accept(",");
    // A number (or an expression in parentheses) here is the old form's second value;
    // a colour starts with a keyword, an identifier or '<'.
    const TokenRef after = peek();
    const bool second_value = starts_expression(after) && after->kind != TokenKind::identifier && !after->is_symbol("<");
    if (!second_value) {
      out.entries.push_back({v0, parse_color("a color_map entry")});
    } else {
      // [v0 v1 colour0 colour1]: POV-Ray's old form, a band from v0 to v1.
      const double v1 = parse_float("a color_map entry's second value");
      accept(",");
      const ColorFT c0 = parse_color("a color_map entry");
      accept(",");
      const ColorFT c1 = parse_color("a color_map entry");
      out.entries.push_back({v0, c0});
      out.entries.push_back({v1, c1});
    }
    expect("]", "a color_map entry");
  }
  if (out.entries.empty()) error(at, "a color_map needs at least one entry");
  if (out.entries.size() > 256) error(at, "a color_map has at most 256 entries");
  if (!std::is_sorted(out.entries.begin(), out.entries.end(),
                      [](const ColorMapEntry& a, const ColorMapEntry& b) { return a.value < b.value; })) {
    warn(at, "color_map entries are not in increasing order of their values; sorting them");
    std::stable_sort(out.entries.begin(), out.entries.end(),
                     [](const ColorMapEntry& a, const ColorMapEntry& b) { return a.value < b.value; });
  }
  map = std::move(out);
}

// pigment_map { [v pigment items] … } | pigment_map { Ident }.
void Parser::parse_pigment_map(PigmentMap& map, bool weights) {
  const Where at = peek().where();
  expect("{", "pigment_map");
  if (peek()->kind == TokenKind::identifier && !is_reserved_word(peek()->text)) {
    const TokenRef name = next();
    const auto value = symbols_.find(name->text);
    if (!value) error_undefined(name);
    const auto* declared = value_as<PigmentMap>(*value);
    if (!declared) error(name.where(), fmt::format("expected a pigment_map identifier but '{}' is a {}", name->text, type_name(*value)));
    map = *declared;
    expect("}", "pigment_map");
    return;
  }
  std::vector<std::pair<double, Pigment>> entries;
  while (!accept("}")) {
    const TokenRef open = next();
    if (!open->is_symbol("[")) error_expected("'[' or '}' in pigment_map", open);
    // An average's weight is optional (1 by default): `[function {…} color_map {…}]`.
    const bool valued = !weights || peek()->kind == TokenKind::number || peek()->is_symbol("(") ||
                        (starts_expression(peek()) && !starts_color(peek()));
    const double v = valued ? parse_float(weights ? "a pigment_map entry's weight" : "a pigment_map entry's value") : 1.0;
    accept(",");
    Pigment entry = default_texture().pigment;
    parse_pigment_items(entry, "]");
    next();
    entries.emplace_back(v, std::move(entry));
  }
  if (entries.empty()) error(at, "a pigment_map needs at least one entry");
  if (!weights && !std::is_sorted(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.first < b.first; })) {
    warn(at, "pigment_map entries are not in increasing order of their values; sorting them");
    std::stable_sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  }
  PigmentMap out;
  for (auto& [v, p] : entries) {
    out.values.push_back(v);
    out.pigments.push_back(std::move(p));
  }
  map = std::move(out);
}

// Skips a balanced { … } or [ … ] group.
void Parser::skip_balanced_group() {
  const TokenRef open = next();
  const bool brace = open->is_symbol("{");
  const std::string_view close = brace ? "}" : "]";
  int depth = 1;
  while (depth > 0) {
    const TokenRef t = next();
    if (t->kind == TokenKind::end_of_file)
      error(open.where(), fmt::format("this '{}' is never closed: expected '{}' before the end of the file",
                                      open->text, close));
    if (t->is_symbol(open->text)) ++depth;
    if (t->is_symbol(close)) --depth;
  }
}

// normal { [Ident] PATTERN [amount] [bump_size F] [normal_map {…}] [pattern modifiers]
// [transformations] }. Patterns solidray cannot use as a normal (and slope_map) are ignored
// with a warning: the surface stays smooth.
void Parser::parse_normal_body(Normal& normal) {
  expect("{", "normal");
  parse_normal_items(normal, "}");
  next();
}

// The items of a normal up to `closer` (left unread): the body of `normal { … }` or of a
// normal_map entry.
void Parser::parse_normal_items(Normal& normal, std::string_view closer) {
  while (true) {
    const TokenRef t = peek();
    if (t->is_symbol(closer)) return;
    if (t->kind == TokenKind::end_of_file) error_expected(fmt::format("'{}' to close the normal", closer), t);
    if (t->is_symbol(",")) {
      next();
      continue;
    }
    if (t->kind != TokenKind::identifier) error_expected(fmt::format("a normal pattern, a modifier or '{}' in normal", closer), t);
    const std::string_view w = t->text;
    // Skips the rest of the normal after a pattern solidray cannot use: the surface stays smooth.
    auto skip_unsupported = [&] {
      normal.kind = PatternKind::solid;
      normal.map_normals.clear();
      while (!peek()->is_symbol(closer)) {
        if (peek()->is_symbol("{") || peek()->is_symbol("["))
          skip_balanced_group();
        else if (peek()->kind == TokenKind::end_of_file)
          error_expected(fmt::format("'{}' to close the normal", closer), peek());
        else
          next();
      }
    };
    if (const auto list = list_pattern(w)) {
      next();
      if (!peek()->is_word("normal")) {
        // `hexagon 1.6`: the pattern with a bump amount is differentiated numerically as a
        // value pattern whose value is the entry's number (POV-Ray's normals, measured: the
        // surface stays flat inside the cells and tilts within the slope's step of an edge).
        normal.kind = *list;
        normal.map_values.clear();
        normal.map_normals.clear();
        normal.wave = WaveType::ramp;
        accept(",");
        normal.amount = starts_expression(peek()) && !peek()->is_symbol("<") ? parse_float("the bump amount") : 0.5;
        continue;
      }
      // `checker normal {A} normal {B}`: the entry the list pattern selects perturbs alone;
      // entries not written are the default normal.
      normal.kind = *list;
      normal.map_values.clear();
      normal.map_normals.clear();
      const auto size = static_cast<std::size_t>(normal.list_size());
      while (normal.map_normals.size() < size && peek()->is_word("normal")) {
        next();
        Normal entry = default_texture().normal;
        parse_normal_body(entry);
        normal.map_normals.push_back(std::move(entry));
        accept(",");
      }
      while (normal.map_normals.size() < size) normal.map_normals.push_back(default_texture().normal);
      continue;
    }
    if (value_pattern(w)) {
      if (normal.is_list()) normal.map_normals.clear();  // a value pattern replaces a list
      parse_value_pattern(normal, next());
      // The amount after the pattern is optional (POV-Ray's default is 0.5), and may follow
      // a comma (`gradient x, 0.5`, as POV-Ray's example gradient.pov writes it).
      accept(",");
      normal.amount = starts_expression(peek()) && !peek()->is_symbol("<") ? parse_float("the bump amount") : 0.5;
      continue;
    }
    if (w == "function") {
      // function { … } [amount]: the function's value as a value pattern (wrapped into [0, 1)
      // like the pigment's), tilting the normal by its numerical slope as the others do.
      next();
      normal.map_normals.clear();
      try {
        normal.function = parse_inline_function(t);
        normal.kind = PatternKind::function;
        normal.wave = WaveType::ramp;
      } catch (const NotCompiled& e) {
        warn(e.at, fmt::format("{}; the normal stays smooth", e.what));
        normal.kind = PatternKind::solid;
      }
      accept(",");
      normal.amount = starts_expression(peek()) && !peek()->is_symbol("<") ? parse_float("the bump amount") : 0.5;
      continue;
    }
    if (w == "facets") {
      // facets [amount] [size S | coords C]: the amount is read and unused, as in POV-Ray.
      next();
      normal.map_normals.clear();
      normal.kind = PatternKind::facets;
      normal.facets_size = 0.1;
      normal.facets_coords = 0;
      accept(",");
      if (starts_expression(peek()) && !peek()->is_symbol("<")) parse_float("the facets amount");
      normal.amount = 1;
      continue;
    }
    if (w == "bump_map") {
      // bump_map { png "file" [map_type M] [once] [interpolate I] [bump_size F]
      // [use_index | use_color] }: the image's heights tilt the normal (bump_map.hpp).
      next();
      normal.map_normals.clear();
      normal.slope_map.clear();
      normal.kind = PatternKind::image_map;
      normal.amount = 0.5;  // POV-Ray's default bump_size
      normal.bump_use_index = false;
      normal.image_map = parse_image_map("bump_map", [&](const TokenRef& item) {
        if (item->is_word("bump_size")) {
          normal.amount = parse_float("bump_size");
        } else if (item->is_word("use_index")) {
          normal.bump_use_index = true;
        } else if (item->is_word("use_color") || item->is_word("use_colour")) {
          normal.bump_use_index = false;
        } else {
          return false;
        }
        return true;
      });
      continue;
    }
    if (w == "image_pattern") {
      // The brightness of the image as a value pattern, differentiated like the others.
      next();
      normal.map_normals.clear();
      normal.kind = PatternKind::image_pattern;
      normal.image_map = parse_image_map("image_pattern");
      accept(",");
      normal.amount = starts_expression(peek()) && !peek()->is_symbol("<") ? parse_float("the bump amount") : 0.5;
      continue;
    }
    if (w == "accuracy") {
      next();
      const Where at = peek().where();
      normal.accuracy = parse_float("the normal's accuracy");
      if (!(normal.accuracy > 0))
        error(at, fmt::format("a normal's accuracy (the step of its numerical slope) must be above 0, not {}",
                              normal.accuracy));
      continue;
    }
    if (w == "slope_map") {
      next();
      parse_slope_map(normal);
      continue;
    }
    if (w == "average") {
      // `average normal_map { [w N] … }`: the entries' perturbed normals, weighted.
      next();
      normal.kind = PatternKind::average;
      normal.map_values.clear();
      normal.map_normals.clear();
      continue;
    }
    if (w == "normal_map") {
      next();
      if (normal.kind == PatternKind::average) {
        parse_normal_map(normal, true);
        continue;
      }
      if (normal.is_list()) error(t.where(), "a normal_map cannot follow a list pattern (checker, hexagon, brick, square, triangular); give its normals as 'normal {…}' entries");
      if (normal.kind == PatternKind::solid) {
        // No pattern before it (as in texture_map, the surface keeps whatever else it has).
        warn_once("normal_map without pattern", t.where(), "normal_map without a pattern before it; ignored");
        Normal ignored;
        ignored.kind = PatternKind::gradient;
        parse_normal_map(ignored);  // still checked
        continue;
      }
      parse_normal_map(normal);
      continue;
    }
    if (w == "bump_size") {
      next();
      normal.amount = parse_float("bump_size");
      continue;
    }
    if (parse_pattern_modifier(normal)) continue;
    const auto value = symbols_.find(w);
    if (value && value_as<Normal>(*value)) {
      next();
      normal = *value_as<Normal>(*value);
      continue;
    }
    if (!value && !is_reserved_word(w)) error_undefined(next());
    next();
    if (auto tr = parse_transform_item(t)) {
      normal.transform(*tr);
    } else if (starts_statement(w)) {
      error_expected("'}'", t);
    } else if (is_reserved_word(w)) {
      if (!warned("normal " + w))
        warn_once("normal " + w, t.where(), fmt::format("'{}' in a normal is not supported yet; ignored", w));
      if (w == "object" || w == "tiles" || w == "average" ||
          w == "image_map" || is_unsupported_pattern(w)) {
        skip_unsupported();  // an unsupported normal pattern: smooth
      } else {
        skip_arguments();
      }
    } else if (value && std::holds_alternative<UnsupportedValue>(*value)) {
      // warned about where it was declared
    } else {
      error(t.where(), fmt::format("expected a normal identifier but '{}' is a {}", w, type_name(*value)));
    }
  }
}

// slope_map { [v, <h, s>] … } (or `{ Ident }` of a declared one is not supported: POV-Ray
// has no slope_map identifiers): entries sorted by value (stable, with a warning when they
// were not). The height and slope are the vector's first two components.
void Parser::parse_slope_map(Normal& normal) {
  const Where at = peek().where();
  expect("{", "slope_map");
  SlopeMap entries;
  while (!accept("}")) {
    const TokenRef open = next();
    if (!open->is_symbol("[")) error_expected("'[' or '}' in slope_map", open);
    SlopeMapEntry entry;
    entry.value = parse_float("a slope_map entry's value");
    accept(",");
    const Vec3 hs = parse_vector("a slope_map entry's <height, slope>");
    entry.height = hs.x;
    entry.slope = hs.y;
    expect("]", "slope_map entry");
    entries.push_back(entry);
  }
  if (entries.empty()) error(at, "a slope_map needs at least one entry");
  if (!std::is_sorted(entries.begin(), entries.end(),
                      [](const SlopeMapEntry& a, const SlopeMapEntry& b) { return a.value < b.value; })) {
    warn(at, "slope_map entries are not in increasing order of their values; sorting them");
    std::stable_sort(entries.begin(), entries.end(),
                     [](const SlopeMapEntry& a, const SlopeMapEntry& b) { return a.value < b.value; });
  }
  normal.slope_map = std::move(entries);
}

// normal_map { [v normal items] … }: entries sorted by value (stable, with a warning when
// they were not), each starting from the default normal as POV-Ray's do.
void Parser::parse_normal_map(Normal& normal, bool weights) {
  const Where at = peek().where();
  expect("{", "normal_map");
  std::vector<std::pair<double, Normal>> entries;
  while (!accept("}")) {
    const TokenRef open = next();
    if (!open->is_symbol("[")) error_expected("'[' or '}' in normal_map", open);
    // An average's weight is optional (1 by default), as in an average pigment_map.
    const auto declared = peek()->kind == TokenKind::identifier ? symbols_.find(peek()->text) : nullptr;
    const bool valued = !weights || peek()->kind == TokenKind::number || peek()->is_symbol("(") ||
                        (starts_expression(peek()) && !value_pattern(peek()->text) && !list_pattern(peek()->text) &&
                         !(declared && value_as<Normal>(*declared)));
    const double v = valued ? parse_float(weights ? "a normal_map entry's weight" : "a normal_map entry's value") : 1.0;
    accept(",");
    Normal entry = default_texture().normal;
    parse_normal_items(entry, "]");
    next();
    entries.emplace_back(v, std::move(entry));
  }
  if (entries.empty()) error(at, "a normal_map needs at least one entry");
  if (!weights && !std::is_sorted(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.first < b.first; })) {
    warn(at, "normal_map entries are not in increasing order of their values; sorting them");
    std::stable_sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  }
  normal.map_values.clear();
  normal.map_normals.clear();
  for (auto& [v, n] : entries) {
    normal.map_values.push_back(v);
    normal.map_normals.push_back(std::move(n));
  }
}

}  // namespace solidray
