// global_settings { radiosity { … } }: every setting of POV-Ray 3.7's radiosity block. What
// solidray does with each is in render/radiosity.hpp; those it reads but does not use warn
// once each.

#include <cmath>

#include <fmt/format.h>

#include "scene/parser_impl.hpp"
#include "scene/parser_keywords.hpp"

namespace solidray {

// The items of a radiosity block, into `r` (a second radiosity block in the same scene
// changes the first one's values, as a repeated item does).
void Parser::parse_radiosity_body(RadiositySettings& r) {
  expect("{", "radiosity");
  // A switch written `normal on`, `normal off` or `normal` alone (on).
  auto parse_switch = [&](std::string_view what) {
    return starts_expression(peek()) ? parse_float(what) != 0 : true;
  };
  // A whole number in [lo, hi]; a fraction is rounded down, as POV-Ray does.
  auto parse_count = [&](std::string_view what, int lo, int hi) {
    const TokenRef v = peek();
    const double x = parse_float(what);
    if (!(x >= lo && x <= hi)) error(v.where(), fmt::format("radiosity {} must be {} to {}, not {}", what, lo, hi, x));
    return static_cast<int>(std::floor(x));
  };
  auto parse_positive = [&](std::string_view what) {
    const TokenRef v = peek();
    const double x = parse_float(what);
    if (!(x > 0)) error(v.where(), fmt::format("radiosity {} must be positive, not {}", what, x));
    return x;
  };
  auto parse_fraction = [&](std::string_view what) {  // in (0, 1]
    const TokenRef v = peek();
    const double x = parse_float(what);
    if (!(x > 0 && x <= 1)) error(v.where(), fmt::format("radiosity {} must be in (0, 1], not {}", what, x));
    return x;
  };
  auto not_used = [&](TokenRef t, std::string_view why) {
    warn_once(fmt::format("radiosity {}", t->text), t.where(),
              fmt::format("radiosity '{}' is read but not used: {}", t->text, why));
  };
  bool minimum_given = false, maximum_given = false;
  TokenRef reuse_at = peek();
  while (true) {
    const TokenRef t = next();
    if (t->is_symbol("}")) break;
    if (t->kind != TokenKind::identifier) error_expected("a radiosity setting or '}'", t);
    const std::string_view w = t->text;
    if (w == "adc_bailout") {
      r.adc_bailout = parse_float("adc_bailout");
      not_used(t, "gathering rays stop where other rays do (max_trace_level, the global adc_bailout)");
    } else if (w == "always_sample") {
      r.always_sample = parse_switch("always_sample");
      if (r.always_sample)
        not_used(t, "solidray's final pass never adds samples to the cache (that keeps images the same for any thread count); "
                    "where no sample is near it computes one for that point alone");
    } else if (w == "brightness") {
      r.brightness = parse_float("brightness");
    } else if (w == "count") {
      // POV-Ray switches to a Halton sequence above 1600 rays; solidray's set has no limit
      // but time: 10,000 rays a sample is far beyond any use.
      r.count = parse_count("count", 1, 10000);
      if (accept(",")) {
        r.count_pool = parse_count("count", 1, 1000000);
        not_used(t, "solidray draws each sample's directions from its own rotation of one set (no pool of directions)");
      }
    } else if (w == "error_bound") {
      r.error_bound = parse_positive("error_bound");
    } else if (w == "gray_threshold") {
      const TokenRef v = peek();
      r.gray_threshold = parse_float("gray_threshold");
      if (!(r.gray_threshold >= 0 && r.gray_threshold <= 1))
        error(v.where(), fmt::format("radiosity gray_threshold must be in [0, 1], not {}", r.gray_threshold));
    } else if (w == "low_error_factor") {
      r.low_error_factor = parse_fraction("low_error_factor");
    } else if (w == "max_sample") {
      r.max_sample = parse_float("max_sample");  // ≤ 0: no limit
    } else if (w == "maximum_reuse") {
      r.maximum_reuse = parse_positive("maximum_reuse");
      maximum_given = true;
      reuse_at = t;
    } else if (w == "minimum_reuse") {
      r.minimum_reuse = parse_positive("minimum_reuse");
      minimum_given = true;
      reuse_at = t;
    } else if (w == "nearest_count") {
      r.nearest_count = parse_count("nearest_count", 1, 20);
      if (accept(",")) {
        r.nearest_count_max = parse_count("nearest_count", 1, 20);
        not_used(t, "the pretrace passes run over the whole image (no adaptive pretrace)");
      }
    } else if (w == "normal") {
      r.normal = parse_switch("normal");
    } else if (w == "media") {
      r.media = parse_switch("media");
    } else if (w == "pretrace_start") {
      r.pretrace_start = parse_fraction("pretrace_start");
    } else if (w == "pretrace_end") {
      r.pretrace_end = parse_fraction("pretrace_end");
    } else if (w == "recursion_limit") {
      r.recursion_limit = parse_count("recursion_limit", 1, 20);
    } else if (w == "subsurface") {
      r.subsurface = parse_switch("subsurface");
      if (r.subsurface) not_used(t, "radiosity's gathered light takes no part in subsurface transport");
    } else if (is_object_keyword(w) || w == "camera" || w == "background" ||
               w == "global_settings" || w == "fog" || w == "sky_sphere") {
      error_expected("'}'", t);
    } else if (is_reserved_word(w)) {
      // POV-Ray 3.6's load_file, save_file, distance_maximum and the like.
      skip_unsupported(t, "radiosity");
    } else if (!symbols_.find(w)) {
      error_undefined(t);
    } else {
      error_expected("a radiosity setting or '}'", t);
    }
  }
  // POV-Ray's rules for the reuse bounds: one given that crosses half the other moves the
  // other; both given and crossing warn; a minimum at or above the maximum is an error.
  if (r.minimum_reuse >= r.maximum_reuse && minimum_given && maximum_given)
    error(reuse_at.where(), fmt::format("radiosity minimum_reuse ({}) must be below maximum_reuse ({})", r.minimum_reuse,
                                        r.maximum_reuse));
  if (r.minimum_reuse > r.maximum_reuse / 2) {
    if (minimum_given && maximum_given) {
      warn(reuse_at.where(), "radiosity minimum_reuse is more than half maximum_reuse");
    } else if (minimum_given) {
      warn(reuse_at.where(), "radiosity minimum_reuse is more than half maximum_reuse; maximum_reuse raised to twice it");
      r.maximum_reuse = 2 * r.minimum_reuse;
    } else {
      warn(reuse_at.where(), "radiosity minimum_reuse is more than half maximum_reuse; minimum_reuse lowered to half it");
      r.minimum_reuse = r.maximum_reuse / 2;
    }
  }
  if (r.pretrace_end > r.pretrace_start) {
    warn(reuse_at.where(), "radiosity pretrace_end is above pretrace_start; one pretrace pass at pretrace_start");
    r.pretrace_end = r.pretrace_start;
  }
}

// An object's radiosity { importance I }: I in (0, 1], the share of gathering rays POV-Ray
// computes fully where they meet the object. solidray computes every gathering ray, so the
// value is checked and not used (one warning).
void Parser::parse_object_radiosity(TokenRef keyword) {
  expect("{", "radiosity");
  while (true) {
    const TokenRef t = next();
    if (t->is_symbol("}")) return;
    if (t->is_word("importance")) {
      const TokenRef v = peek();
      const double importance = parse_float("importance");
      if (!(importance > 0 && importance <= 1))
        error(v.where(), fmt::format("radiosity importance must be in (0, 1], not {}", importance));
      warn_once("radiosity importance", t.where(),
                "radiosity 'importance' is read but not used: solidray traces every gathering ray");
    } else if (t->kind == TokenKind::identifier && !is_reserved_word(t->text) && !symbols_.find(t->text)) {
      error_undefined(t);
    } else {
      error_expected(fmt::format("'importance' or '}}' in the {} block of an object", keyword->text), t);
    }
  }
}

}  // namespace solidray
