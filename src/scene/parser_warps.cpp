// warp { … }: the warps of a pattern (scene/warp.hpp), each added at its place among the
// pattern's transformations.

#include <fmt/format.h>

#include <cmath>

#include "scene/parser_impl.hpp"
#include "scene/parser_keywords.hpp"

namespace solidray {

// warp { turbulence T [octaves N] [omega F] [lambda F] }
//    | { repeat <w·axis> [offset <o>] [flip <f>] }
//    | { black_hole <c>, r [strength s] [falloff f] [inverse] [repeat <R>] [turbulence <t>] }
//    | { planar [<n>, d] } | { cylindrical | spherical [orientation <n>] [dist_exp e] }
//    | { toroidal [orientation <n>] [dist_exp e] [major_radius R] } | { cubic }
// Any other reserved word is parsed and ignored with a warning.
void Parser::parse_warp(Pattern& pattern) {
  expect("{", "warp");
  PatternWarp warp;
  warp.warp_from_pattern = pattern.world_from_pattern;
  const TokenRef first = peek();
  const std::string_view kind = first->kind == TokenKind::identifier ? std::string_view(first->text) : std::string_view{};
  auto positive = [&](std::string_view what) {
    const Where at = peek().where();
    const double v = parse_float(what);
    if (!(v > 0)) error(at, fmt::format("{} must be positive", what));
    return v;
  };
  auto unit = [&](std::string_view what) {
    const Where at = peek().where();
    const Vec3 v = parse_vector(what);
    if (!(length(v) > 0)) error(at, fmt::format("{} must not be a zero vector", what));
    return normalize(v);
  };
  if (kind == "repeat") {
    next();
    warp.kind = WarpKind::repeat;
    const Where at = peek().where();
    const Vec3 r = parse_vector("the repeat direction");
    const int axes = (r.x != 0) + (r.y != 0) + (r.z != 0);
    if (axes != 1) error(at, "a repeat warp's direction lies along one axis (two of its components are 0)");
    warp.repeat.axis = r.x != 0 ? 0 : (r.y != 0 ? 1 : 2);
    warp.repeat.width = r.x != 0 ? r.x : (r.y != 0 ? r.y : r.z);
    while (!peek()->is_symbol("}")) {
      const TokenRef t = next();
      if (t->is_word("offset")) {
        warp.repeat.offset = parse_vector("the repeat offset");
      } else if (t->is_word("flip")) {
        const Vec3 f = parse_vector("the repeat flip");
        warp.repeat.flip[0] = f.x != 0;
        warp.repeat.flip[1] = f.y != 0;
        warp.repeat.flip[2] = f.z != 0;
      } else {
        error_expected("offset, flip or '}' in a repeat warp", t);
      }
    }
  } else if (kind == "black_hole") {
    next();
    warp.kind = WarpKind::black_hole;
    BlackHoleWarp& b = warp.black_hole;
    b.centre = parse_vector("the black hole's centre");
    expect(",", "the black hole's centre");
    b.radius = positive("the black hole's radius");
    while (!peek()->is_symbol("}")) {
      const TokenRef t = next();
      if (t->is_word("strength")) {
        b.strength = parse_float("strength");
      } else if (t->is_word("falloff")) {
        b.falloff = parse_float("falloff");
      } else if (t->is_word("inverse")) {
        b.inverse = true;
      } else if (t->is_word("repeat")) {
        const Where at = peek().where();
        b.repeat = parse_vector("the black hole's repeat");
        if (b.repeat.x < 0 || b.repeat.y < 0 || b.repeat.z < 0) error(at, "a black hole's repeat must not be negative");
      } else if (t->is_word("turbulence")) {
        const Numeric n = parse_numeric("a float or vector for {}", "turbulence");
        b.jitter = n.is_scalar() ? Vec3(n.value(), n.value(), n.value()) : n.as_vec3();
      } else if (t->is_word("type")) {
        parse_float("type");  // POV-Ray has only type 0
      } else {
        error_expected("strength, falloff, inverse, repeat, turbulence or '}' in a black_hole warp", t);
      }
    }
    if (b.repeated()) {
      // As POV-Ray: along each repeated axis the hole lies inside its box, the centre at
      // least one radius in (moved silently), the box at least centre + radius + turbulence
      // wide (widened with a warning).
      double* centre[3] = {&b.centre.x, &b.centre.y, &b.centre.z};
      double* repeat[3] = {&b.repeat.x, &b.repeat.y, &b.repeat.z};
      const double jitter[3] = {b.jitter.x, b.jitter.y, b.jitter.z};
      bool widened = false;
      for (int i = 0; i < 3; ++i) {
        if (*repeat[i] == 0) continue;
        if (*centre[i] < b.radius) *centre[i] = b.radius;
        const double need = *centre[i] + b.radius + jitter[i];
        if (*repeat[i] < need) {
          *repeat[i] = need;
          widened = true;
        }
      }
      if (widened)
        warn(first.where(), fmt::format("black_hole repeat widened to <{}, {}, {}> so that each copy fits its box",
                                        b.repeat.x, b.repeat.y, b.repeat.z));
    } else if (b.jitter.x != 0 || b.jitter.y != 0 || b.jitter.z != 0) {
      warn(first.where(), "a black_hole's turbulence acts only with repeat; ignored");
    }
  } else if (kind == "planar" || kind == "cylindrical" || kind == "spherical" || kind == "toroidal") {
    next();
    warp.kind = kind == "planar"        ? WarpKind::planar
                : kind == "cylindrical" ? WarpKind::cylindrical
                : kind == "spherical"   ? WarpKind::spherical
                                        : WarpKind::toroidal;
    MappingWarp& m = warp.mapping;
    if (warp.kind == WarpKind::planar) {
      if (!peek()->is_symbol("}")) {
        m.orientation = unit("the planar warp's normal");
        expect(",", "the planar warp's normal");
        m.distance = parse_float("the planar warp's distance");
      }
    } else {
      while (!peek()->is_symbol("}")) {
        const TokenRef t = next();
        if (t->is_word("orientation")) {
          m.orientation = unit("orientation");
        } else if (t->is_word("dist_exp")) {
          m.dist_exp = parse_float("dist_exp");
        } else if (t->is_word("major_radius") && warp.kind == WarpKind::toroidal) {
          m.major_radius = parse_float("major_radius");
        } else {
          error_expected(fmt::format("orientation, dist_exp{} or '}}' in a {} warp",
                                     warp.kind == WarpKind::toroidal ? ", major_radius" : "", kind),
                         t);
        }
      }
    }
  } else if (kind == "cubic") {
    next();
    warp.kind = WarpKind::cubic;  // no parameters (POV-Ray's syntax: warp { cubic })
  } else {
    bool turbulence = false;
    while (true) {
      const TokenRef t = peek();
      if (t->is_symbol("}")) break;
      if (t->is_word("turbulence") || t->is_word("octaves") || t->is_word("omega") || t->is_word("lambda")) {
        turbulence = true;
        parse_turbulence_item(warp.turbulence);
        continue;
      }
      if (t->kind == TokenKind::identifier && is_reserved_word(t->text)) {
        next();
        if (!warned("warp " + t->text))
          warn_once("warp " + t->text, t.where(), fmt::format("warp '{}' is not supported yet; ignored", t->text));
        skip_to_block_end("warp");
        next();
        return;
      }
      error_expected("turbulence, repeat, black_hole, planar, cylindrical, spherical, toroidal, cubic or '}' in warp { }", t);
    }
    next();
    if (turbulence && warp.turbulence.active()) pattern.warps.push_back(warp);
    return;
  }
  expect("}", "warp");
  pattern.warps.push_back(warp);
}

}  // namespace solidray
