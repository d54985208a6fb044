// POV-Ray 3.7's subsurface light transport blocks: global_settings { mm_per_unit F
// subsurface { samples A, B  radiosity B } } and a finish's subsurface { translucency C
// anisotropy C }, read and checked. The transport is drawn by its diffusion term
// (render/subsurface.hpp); the first finish that asks for it warns what is left out
// (docs/scene-language.md, "Subsurface scattering").

#include <cmath>

#include <fmt/format.h>

#include "scene/parser_impl.hpp"
#include "scene/parser_keywords.hpp"

namespace solidray {

void Parser::parse_mm_per_unit(SubsurfaceSettings& s) {
  const TokenRef v = peek();
  const double x = parse_float("mm_per_unit");
  // POV-Ray takes any value; a length scale that is not positive means nothing, so it is
  // kept out (the default stays) rather than failing a scene POV-Ray renders.
  if (!(x > 0)) {
    warn(v.where(), fmt::format("mm_per_unit must be positive, not {}; the default {} is kept", x, s.mm_per_unit));
    return;
  }
  s.mm_per_unit = x;
}

// subsurface { samples A, B  radiosity B }: POV-Ray requires both sample counts.
void Parser::parse_subsurface_settings(SubsurfaceSettings& s) {
  expect("{", "subsurface");
  auto parse_samples = [&](std::string_view what) {
    const TokenRef v = peek();
    const double x = parse_float(what);
    if (!(x >= 0 && x <= 1e6)) error(v.where(), fmt::format("subsurface {} must be 0 to 1000000, not {}", what, x));
    return static_cast<int>(std::floor(x));
  };
  while (true) {
    const TokenRef t = next();
    if (t->is_symbol("}")) return;
    if (t->kind != TokenKind::identifier) error_expected("'samples', 'radiosity' or '}' in subsurface", t);
    const std::string_view w = t->text;
    if (w == "samples") {
      s.diffuse_samples = parse_samples("samples");
      expect(",", "subsurface samples (samples Diffuse, Single)");
      s.single_samples = parse_samples("samples");
    } else if (w == "radiosity") {
      s.radiosity = starts_expression(peek()) ? parse_float("radiosity") != 0 : true;
    } else {
      error_expected("'samples', 'radiosity' or '}' in subsurface", t);
    }
  }
}

// finish { subsurface { translucency C  anisotropy C } }: each a colour or a float (all
// three channels).
void Parser::parse_finish_subsurface(Finish& finish, TokenRef keyword) {
  expect("{", "subsurface");
  auto color_or_float = [&](std::string_view what) {
    const Numeric n = parse_numeric("a float or colour for {}", what);
    return n.is_scalar() ? Color(n.value()) : n.as_color().rgb;
  };
  finish.subsurface = true;
  while (true) {
    const TokenRef t = next();
    if (t->is_symbol("}")) break;
    if (t->kind != TokenKind::identifier) error_expected("'translucency', 'anisotropy' or '}' in subsurface", t);
    const std::string_view w = t->text;
    if (w == "translucency") {
      finish.translucency = color_or_float("translucency");
    } else if (w == "anisotropy") {
      const TokenRef v = peek();
      finish.anisotropy = color_or_float("anisotropy");
      const Color& g = finish.anisotropy;
      // Henyey–Greenstein's mean cosine: outside (−1, 1) the phase function is not one.
      if (!(std::abs(g.r) < 1 && std::abs(g.g) < 1 && std::abs(g.b) < 1))
        error(v.where(), "subsurface anisotropy must lie strictly between -1 and 1");
    } else {
      error_expected("'translucency', 'anisotropy' or '}' in subsurface", t);
    }
  }
  warn_once("subsurface light transport", keyword.where(),
            "subsurface light transport is drawn as its diffusion term only: single scattering, anisotropy and "
            "radiosity's light inside are not drawn yet");
}

}  // namespace solidray
