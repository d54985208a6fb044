// media { [Ident] [media items] [transformations] } (in an interior, as a statement, or
// declared), and the density { … } blocks inside it. A density is read as a pigment is
// (the same patterns, modifiers, colour maps and transformations) with three differences:
// `density_map` takes whole densities as entries, block patterns take `density { … }`
// entries, and a value pattern with no map is its plain value (the grey ramp, also for
// bozo, marble, wood and agate, whose pigments have colourful default maps).

#include <fmt/format.h>

#include <algorithm>

#include "scene/parser_construction.hpp"
#include "scene/parser_impl.hpp"
#include "scene/parser_keywords.hpp"

namespace solidray {

namespace {

// A density with no pattern: 1 everywhere.
Pigment unit_density() {
  Pigment d;
  d.colors = {ColorFT{Color(1.0)}};
  return d;
}

// A value pattern read without a map gives its value as the density.
void default_to_value(Pigment& d) {
  const bool valued = d.kind != PatternKind::solid && !d.is_list() && d.kind != PatternKind::image_map &&
                      d.kind != PatternKind::average && d.kind != PatternKind::layered;
  if (valued && d.color_map.empty() && d.pigment_map.empty()) d.color_map = default_color_map(PatternKind::gradient);
}

}  // namespace

void Parser::parse_density_body(Pigment& density) {
  expect("{", "density");
  density = unit_density();
  parse_density_items(density, "}");
  next();
}

// The items of a density up to (not including) `closer`. What only densities have is read
// here; everything else by parse_pigment_items, one item at a time (it returns at `closer`
// or, with density_items_ set, before any token a density reads itself).
void Parser::parse_density_items(Pigment& density, std::string_view closer) {
  while (true) {
    const TokenRef t = peek();
    if (t->is_symbol(closer)) break;
    if (t->kind == TokenKind::end_of_file) error_expected(fmt::format("'{}' to close the density", closer), t);
    if (t->is_word("density_map")) {
      next();
      parse_density_map(density.pigment_map);
      density.color_map = {};
      continue;
    }
    if (t->kind == TokenKind::identifier && list_pattern(t->text)) {
      next();
      density.kind = *list_pattern(t->text);
      density.list_pigments.clear();
      const std::size_t n = static_cast<std::size_t>(density.list_size());
      // POV-Ray's block densities default to full and empty cells in turn.
      density.colors.assign(n, ColorFT{Color(0.0)});
      for (std::size_t i = 0; i < n; i += 2) density.colors[i] = ColorFT{Color(1.0)};
      if (peek()->is_word("density")) {
        std::vector<Pigment> list;
        for (const ColorFT& c : density.colors) {
          Pigment solid;
          solid.colors = {c};
          list.push_back(solid);
        }
        for (std::size_t i = 0; i < n && peek()->is_word("density"); ++i) {
          next();
          parse_density_body(list[i]);
          accept(",");
        }
        density.list_pigments = std::move(list);
      } else {
        for (std::size_t i = 0; i < n && starts_color(peek()); ++i) {
          density.colors[i] = parse_color("a density list entry");
          accept(",");
        }
      }
      continue;
    }
    density_items_ = true;
    parse_pigment_items(density, closer);
  }
  default_to_value(density);
}

// density_map { [Ident] | [v density items]… }: whole densities at pattern values, sorted,
// as a pigment_map holds whole pigments.
void Parser::parse_density_map(PigmentMap& map) {
  const Where at = peek().where();
  expect("{", "density_map");
  if (peek()->kind == TokenKind::identifier && !is_reserved_word(peek()->text)) {
    const TokenRef name = next();
    const auto value = symbols_.find(name->text);
    if (!value) error_undefined(name);
    const auto* declared = value_as<PigmentMap>(*value);
    if (!declared)
      error(name.where(), fmt::format("expected a density_map identifier but '{}' is a {}", name->text, type_name(*value)));
    map = *declared;
    expect("}", "density_map");
    return;
  }
  std::vector<std::pair<double, Pigment>> entries;
  while (!accept("}")) {
    const TokenRef open = next();
    if (!open->is_symbol("[")) error_expected("'[' or '}' in density_map", open);
    const double v = parse_float("a density_map entry's value");
    accept(",");
    Pigment entry = unit_density();
    parse_density_items(entry, "]");
    next();
    entries.emplace_back(v, std::move(entry));
  }
  if (entries.empty()) error(at, "a density_map needs at least one entry");
  std::stable_sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  PigmentMap out;
  for (auto& [v, d] : entries) {
    out.values.push_back(v);
    out.pigments.push_back(std::move(d));
  }
  map = std::move(out);
}

// A media block. A declared media named first is copied; later items change the copy.
void Parser::parse_media_body(Media& media) {
  expect("{", "media");
  bool first = true;
  while (true) {
    const TokenRef t = next();
    if (t->is_symbol("}")) break;
    if (t->kind != TokenKind::identifier) error_expected("a media item or '}'", t);
    const std::string_view w = t->text;
    auto count = [&](std::string_view what, int least) {
      const TokenRef v = peek();
      const double x = parse_float(what);
      if (!(x >= least) || x > 1e6) error(v.where(), fmt::format("{} must be a whole number of at least {}, not {}", what, least, x));
      return static_cast<int>(x);
    };
    if (w == "method") {
      const TokenRef v = peek();
      const double m = parse_float("method");
      if (m != 1 && m != 2 && m != 3) error(v.where(), fmt::format("media method must be 1, 2 or 3, not {}", m));
      media.method = static_cast<int>(m);
      if (media.method != 3)
        warn_once("media method 1/2", t.where(), "media methods 1 and 2 are sampled as method 3 (POV-Ray's default)");
    } else if (w == "intervals") {
      media.intervals = count("intervals", 1);
      if (media.intervals > 1000) error(t.where(), "intervals above 1000 are not supported");
    } else if (w == "samples") {
      media.samples_min = count("samples", 1);
      media.samples_max = media.samples_min;
      if (accept(",")) media.samples_max = count("the maximum number of samples", 1);
      if (media.samples_min > 10000 || media.samples_max > 10000) error(t.where(), "samples above 10000 are not supported");
      if (media.samples_max < media.samples_min) media.samples_max = media.samples_min;
    } else if (w == "confidence") {
      media.confidence = parse_float("confidence");
    } else if (w == "variance") {
      media.variance = parse_float("variance");
    } else if (w == "ratio") {
      media.ratio = parse_float("ratio");
    } else if (w == "jitter") {
      media.jitter = parse_float("jitter");
    } else if (w == "aa_threshold") {
      media.aa_threshold = parse_float("aa_threshold");
    } else if (w == "aa_level") {
      media.aa_level = count("aa_level", 1);
    } else if (w == "absorption") {
      media.absorption = parse_color("absorption").rgb;
    } else if (w == "emission") {
      media.emission = parse_color("emission").rgb;
    } else if (w == "scattering") {
      expect("{", "scattering");
      const TokenRef v = peek();
      const double type = parse_float("the scattering type");
      if (type != 1 && type != 2 && type != 3 && type != 4 && type != 5)
        error(v.where(), fmt::format("the scattering type must be 1 (isotropic), 2 (Mie haze), 3 (Mie murky), "
                                     "4 (Rayleigh) or 5 (Henyey-Greenstein), not {}",
                                     type));
      media.scattering_type = static_cast<ScatteringType>(static_cast<int>(type));
      accept(",");
      media.scattering = parse_color("the scattering colour").rgb;
      while (!accept("}")) {
        const TokenRef item = next();
        if (item->is_word("eccentricity")) {
          const TokenRef e = peek();
          media.eccentricity = parse_float("eccentricity");
          if (!(std::abs(media.eccentricity) < 1)) error(e.where(), "eccentricity must lie strictly between -1 and 1");
        } else if (item->is_word("extinction")) {
          media.extinction = parse_float("extinction");
        } else {
          error_expected("eccentricity, extinction or '}' in scattering", item);
        }
      }
    } else if (w == "density") {
      Pigment density;
      parse_density_body(density);
      media.densities.push_back(std::move(density));
    } else if (auto tr = parse_transform_item(t)) {
      media.transform(*tr);
    } else if (is_reserved_word(w)) {
      if (is_object_keyword(w) || w == "camera" || w == "background" ||
          w == "global_settings" || w == "fog" || w == "sky_sphere" || w == "interior" || w == "texture")
        error_expected("'}'", t);
      skip_unsupported(t, "media");
    } else if (const auto value = symbols_.find(w); value && value_as<Media>(*value)) {
      if (!first) warn(t.where(), "a media identifier should come first in the media block; it replaces the items before it");
      media = *value_as<Media>(*value);
    } else if (value) {
      error(t.where(), fmt::format("expected a media identifier but '{}' is a {}", w, type_name(*value)));
    } else {
      error_undefined(t);
    }
    first = false;
  }
}

}  // namespace solidray
