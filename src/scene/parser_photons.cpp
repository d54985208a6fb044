// The photons blocks of POV-Ray 3.7: global_settings { photons { … } }, an object's
// photons { target … } and a light's photons { reflection … }. What solidray does with each
// value is in render/photon_shooting.hpp and render/photon_map.hpp; those it reads but does
// not use warn once each.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "scene/parser_impl.hpp"
#include "scene/parser_keywords.hpp"

namespace solidray {

namespace {

bool ends_block(std::string_view w) {
  return is_object_keyword(w) || w == "camera" || w == "background" ||
         w == "global_settings" || w == "fog" || w == "sky_sphere" || w == "light_source";
}

}  // namespace

void Parser::parse_photons_body(PhotonSettings& p) {
  const TokenRef block = peek();
  expect("{", "photons");
  // A switch written `x on`, `x off` or `x` alone (on).
  auto parse_count = [&](std::string_view what, int lo) {
    const TokenRef v = peek();
    const double x = parse_float(what);
    if (!(x >= lo && x <= 1e9)) error(v.where(), fmt::format("photons {} must be at least {}, not {}", what, lo, x));
    return static_cast<int>(std::floor(x));
  };
  auto parse_nonnegative = [&](std::string_view what) {
    const TokenRef v = peek();
    const double x = parse_float(what);
    if (!(x >= 0)) error(v.where(), fmt::format("photons {} must not be negative, not {}", what, x));
    return x;
  };
  auto not_used = [&](TokenRef t, std::string_view why) {
    warn_once(fmt::format("photons {}", t->text), t.where(),
              fmt::format("photons '{}' is read but not used: {}", t->text, why));
  };
  bool amount_given = false;
  while (true) {
    const TokenRef t = next();
    if (t->is_symbol("}")) break;
    if (t->kind != TokenKind::identifier) error_expected("a photons setting or '}'", t);
    const std::string_view w = t->text;
    if (w == "spacing") {
      const TokenRef v = peek();
      p.spacing = parse_float("spacing");
      if (!(p.spacing > 0)) error(v.where(), fmt::format("photons spacing must be positive, not {}", p.spacing));
      p.count = 0;
      amount_given = true;
    } else if (w == "count") {
      p.count = parse_count("count", 1);
      p.spacing = 0;
      amount_given = true;
    } else if (w == "gather") {
      p.gather_min = parse_count("gather", 1);
      expect(",", "gather");
      const TokenRef v = peek();
      p.gather_max = parse_count("gather", 1);
      if (p.gather_max < p.gather_min)
        error(v.where(),
              fmt::format("photons gather maximum ({}) is below its minimum ({})", p.gather_max, p.gather_min));
    } else if (w == "media") {
      // media M [, F]: M below 1 turns media photons off, as in POV-Ray.
      const double steps = parse_float("media");
      p.media_steps = steps >= 1 ? int(std::min(steps, 1e6)) : 0;
      if (accept(",")) {
        const TokenRef v = peek();
        p.media_factor = parse_float("media");
        if (!(p.media_factor > 0))
          error(v.where(), fmt::format("photons media spacing factor must be positive, not {}", p.media_factor));
      }
    } else if (w == "jitter") {
      p.jitter = parse_nonnegative("jitter");
    } else if (w == "max_trace_level") {
      p.max_trace_level = parse_count("max_trace_level", 1);
    } else if (w == "adc_bailout") {
      p.adc_bailout = parse_nonnegative("adc_bailout");
    } else if (w == "autostop") {
      p.autostop = parse_nonnegative("autostop");
      not_used(t, "solidray always shoots a target's whole bounding cone");
    } else if (w == "expand_thresholds") {
      p.expand_increase = parse_nonnegative("expand_thresholds");
      expect(",", "expand_thresholds");
      p.expand_min = parse_count("expand_thresholds", 0);
    } else if (w == "radius") {
      // radius [gather_radius] [, multiplier [, media_radius [, multiplier]]]: any may be left out.
      if (!peek()->is_symbol(",")) p.radius = parse_nonnegative("radius");
      if (accept(",")) {
        if (!peek()->is_symbol(",")) {
          const TokenRef v = peek();
          p.radius_multiplier = parse_float("radius");
          if (!(p.radius_multiplier > 0))
            error(v.where(), fmt::format("photons radius multiplier must be positive, not {}", p.radius_multiplier));
        }
        if (accept(",")) {
          if (!peek()->is_symbol(",")) p.media_radius = parse_nonnegative("radius");
          if (accept(",")) {
            const TokenRef v = peek();
            p.media_radius_multiplier = parse_float("radius");
            if (!(p.media_radius_multiplier > 0))
              error(v.where(),
                    fmt::format("photons media radius multiplier must be positive, not {}", p.media_radius_multiplier));
          }
        }
      }
    } else if (w == "save_file" || w == "load_file") {
      parse_string(w);
      not_used(t, "photon maps are shot for every render");
    } else if (ends_block(w)) {
      error_expected("'}'", t);
    } else if (is_reserved_word(w)) {
      skip_unsupported(t, "photons");
    } else if (!symbols_.find(w)) {
      error_undefined(t);
    } else {
      error_expected("a photons setting or '}'", t);
    }
  }
  if (!amount_given) error(block.where(), "global photons need 'spacing' or 'count'");
}

void Parser::parse_object_photons(ObjectPhotons& o) {
  expect("{", "photons");
  auto parse_switch = [&](std::string_view what) { return starts_expression(peek()) ? parse_float(what) != 0 : true; };
  while (true) {
    const TokenRef t = next();
    if (t->is_symbol("}")) return;
    if (t->kind != TokenKind::identifier) error_expected("an object photons setting or '}'", t);
    const std::string_view w = t->text;
    if (w == "target") {
      o.target = true;
      if (starts_expression(peek())) {
        const TokenRef v = peek();
        o.spacing_multiplier = parse_float("target");
        if (!(o.spacing_multiplier > 0))
          error(v.where(),
                fmt::format("photons target spacing multiplier must be positive, not {}", o.spacing_multiplier));
      }
    } else if (w == "reflection") {
      o.reflection = parse_switch(w);
    } else if (w == "refraction") {
      o.refraction = parse_switch(w);
    } else if (w == "collect") {
      o.collect = parse_switch(w);
    } else if (w == "pass_through") {
      o.pass_through = parse_switch(w);
    } else if (w == "split_union") {
      parse_switch(w);
      warn_once("photons split_union", t.where(),
                "photons 'split_union' is read but not used: photons are shot at a target's whole bounding sphere");
    } else if (ends_block(w)) {
      error_expected("'}'", t);
    } else if (t->kind == TokenKind::identifier && !is_reserved_word(w) && !symbols_.find(w)) {
      error_undefined(t);
    } else {
      error_expected("'target', 'reflection', 'refraction', 'collect', 'pass_through' or '}' in an object's photons",
                     t);
    }
  }
}

void Parser::parse_light_photons(LightDesc& light) {
  expect("{", "photons");
  auto parse_switch = [&](std::string_view what) { return starts_expression(peek()) ? parse_float(what) != 0 : true; };
  while (true) {
    const TokenRef t = next();
    if (t->is_symbol("}")) return;
    if (t->kind != TokenKind::identifier) error_expected("a light photons setting or '}'", t);
    const std::string_view w = t->text;
    if (w == "reflection") {
      light.photon_reflection = parse_switch(w);
    } else if (w == "refraction") {
      light.photon_refraction = parse_switch(w);
    } else if (w == "area_light") {
      if (starts_expression(peek())) parse_float(w);
      warn_once("photons area_light", t.where(),
                "photons 'area_light' is read but not used: photons leave every light from its centre");
    } else if (ends_block(w)) {
      error_expected("'}'", t);
    } else if (!is_reserved_word(w) && !symbols_.find(w)) {
      error_undefined(t);
    } else {
      error_expected("'reflection', 'refraction', 'area_light' or '}' in a light's photons", t);
    }
  }
}

}  // namespace solidray
