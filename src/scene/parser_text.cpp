// text { ttf "font.ttf" "String" [,] Thickness [,] <Offset> modifiers } and
// text { internal N "String" … }: the font is read (once per file) and the string laid out
// as POV-Ray 3.7 lays it out, which was measured with its trace() and min/max_extent():
//  - glyph coordinates are divided by the font's em size (1 unit = 1 em);
//  - the pen starts at 0 and moves by each glyph's advance width, plus the kerning of each
//    pair (the kern table), plus Offset's x and y after each character (its z is ignored);
//  - the whole string is moved left by the first glyph's x_min (its header's), so that the
//    first character starts at the origin ("AV": V's walls at 0.557 = 0.750 − 0.187 − 0.006);
//  - it is extruded from z = 0 to z = Thickness;
//  - its box (min_extent, max_extent) holds each glyph's header box (which may reach past
//    its outline) and each blank character's origin.

#include <fmt/format.h>

#include <array>
#include <cmath>

#include "scene/parser_construction.hpp"
#include "scene/parser_impl.hpp"

namespace solidray {

namespace {

// The fonts POV-Ray 3.7 builds in, by number (out of range: 0); solidray reads the same
// files from the standard include folder, where Debian's povray-includes puts them.
constexpr std::array<const char*, 4> internal_fonts = {"povlogo.ttf", "timrom.ttf", "cyrvetic.ttf", "crystal.ttf"};

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// The string's characters: UTF-8 decoded (a byte that starts no valid sequence stands for
// itself, as Latin-1), and POV-Ray's \uXXXX escapes, which the lexer leaves in the text.
std::vector<char32_t> code_points(const std::string& s) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c == '\\' && i + 6 <= s.size() && s[i + 1] == 'u') {
      char32_t v = 0;
      bool ok = true;
      for (std::size_t k = 2; k < 6; ++k) {
        const int d = hex_digit(s[i + k]);
        if (d < 0) ok = false;
        v = v * 16 + static_cast<char32_t>(std::max(d, 0));
      }
      if (ok) {
        out.push_back(v);
        i += 6;
        continue;
      }
    }
    const int length = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    bool valid = length > 0 && i + static_cast<std::size_t>(length) <= s.size();
    char32_t v = length == 1 ? c : length == 2 ? c & 0x1F : length == 3 ? c & 0x0F : c & 0x07;
    for (int k = 1; valid && k < length; ++k) {
      const auto b = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
      if ((b >> 6) != 0x2) valid = false;
      v = v << 6 | (b & 0x3F);
    }
    if (valid) {
      out.push_back(v);
      i += static_cast<std::size_t>(length);
    } else {
      out.push_back(c);
      ++i;
    }
  }
  return out;
}

}  // namespace

TextDesc Parser::parse_text_parameters() {
  const TokenRef kind = next();
  std::string font_name;
  Where font_at = kind.where();
  if (kind->is_word("ttf")) {
    font_at = peek().where();
    font_name = parse_string("naming the font file");
  } else if (kind->is_word("internal")) {
    const double n = parse_float("the number of a built-in font");
    const bool known = n >= 0 && n < static_cast<double>(internal_fonts.size()) && n == std::floor(n);
    font_name = internal_fonts[known ? static_cast<std::size_t>(n) : 0];
  } else {
    error_expected("'ttf \"font.ttf\"' or 'internal N' after 'text {'", kind);
  }
  accept(",");
  const Where text_at = peek().where();
  const std::string text = parse_string("the text to draw");
  accept(",");
  const Where thickness_at = peek().where();
  TextDesc d;
  d.thickness = parse_float("the text's thickness");
  accept(",");
  const Vec3 offset = parse_vector("the text's offset between characters");
  if (!std::isfinite(d.thickness) || !std::isfinite(offset.x) || !std::isfinite(offset.y))
    error(thickness_at, "a text's thickness and offset must be finite");
  if (d.thickness == 0) throw NotCompiled{thickness_at, "a text of thickness 0 is flat"};

  // The font, found like an #include file and read once.
  // POV-Ray adds ".ttf" to a name without an extension (example scenes write "cyrvetic").
  if (std::filesystem::path(font_name).extension().empty()) font_name += ".ttf";
  const std::filesystem::path path = find_file(font_name);
  if (path.empty()) {
    std::string looked;
    for (const auto& c : include_candidates(font_name)) {
      const std::filesystem::path folder = c.parent_path();
      looked += fmt::format("{}'{}'", looked.empty() ? "" : ", ", folder.empty() ? "." : folder.string());
    }
    error(font_at, fmt::format("cannot find the font file \"{}\" (looked in {})", font_name, looked));
  }
  // Debian links the fonts into the standard include folder from the fonts-povray package
  // (/usr/share/fonts/truetype/povray): found there by name, a font is trusted like the
  // folder itself, though its link leads out of it.
  const bool standard_font = !options_.standard_include_dir.empty() &&
                             path.parent_path().lexically_normal() == options_.standard_include_dir.lexically_normal();
  if (!standard_font && !may_read(path))
    error(font_at, fmt::format("reading '{}' is not allowed: a scene reads files only in its own folder, the library "
                               "paths and the standard include folder (--allow-path DIR permits another folder)",
                               path.string()));
  std::error_code ec;
  std::string key = std::filesystem::weakly_canonical(path, ec).string();
  if (ec) key = path.string();
  auto cached = font_cache_.find(key);
  if (cached == font_cache_.end()) {
    std::shared_ptr<const TrueTypeFont> font;
    try {
      font = std::make_shared<const TrueTypeFont>(TrueTypeFont::read_file(path));
    } catch (const InputError& e) {
      error(font_at, fmt::format("text: font '{}': {}", path.string(), e.what()));
    }
    cached = font_cache_.emplace(key, std::move(font)).first;
  }
  const TrueTypeFont& font = *cached->second;

  const double scale = 1.0 / font.units_per_em();
  double pen_x = 0, pen_y = 0, shift = 0;
  std::uint16_t previous = 0;
  bool first = true, any_outline = false;
  const std::vector<char32_t> characters = code_points(text);
  // A bound on memory, far beyond any scene's captions: a string doubled in a loop must not
  // turn into millions of extruded glyphs.
  constexpr std::size_t max_characters = 20'000;
  if (characters.size() > max_characters)
    error(text_at, fmt::format("a text of {} characters; at most {} are drawn in one text object", characters.size(),
                               max_characters));
  for (const char32_t c : characters) {
    const std::uint16_t g = font.glyph_index(c);
    TrueTypeFont::Outline outline;
    try {
      outline = font.outline(g);
    } catch (const InputError& e) {
      error(text_at, fmt::format("text: font '{}', glyph {} (for U+{:04X}): {}", path.string(), g,
                                 static_cast<std::uint32_t>(c), e.what()));
    }
    if (first)
      shift = -outline.x_min * scale;
    else
      pen_x += font.kerning(previous, g) * scale;
    const double x = pen_x + shift, y = pen_y;
    Text::Glyph glyph;
    glyph.reserve(outline.pieces.size());
    for (const Text::Piece& p : outline.pieces)
      glyph.push_back(
          {x + p.x0 * scale, y + p.y0 * scale, x + p.x1 * scale, y + p.y1 * scale, x + p.x2 * scale, y + p.y2 * scale});
    any_outline = any_outline || !glyph.empty();
    if (!glyph.empty()) {
      // The text's box (min_extent, max_extent) holds each glyph's box from its header, as
      // POV-Ray's does, also where that reaches past the outline (timrom.ttf's "b": 0.476
      // wide, its outline 0.472): its corners as two points of zero length.
      const double x_lo = x + outline.x_min * scale, y_lo = y + outline.y_min * scale;
      const double x_hi = x + outline.x_max * scale, y_hi = y + outline.y_max * scale;
      glyph.push_back({x_lo, y_lo, x_lo, y_lo, x_lo, y_lo});
      glyph.push_back({x_hi, y_hi, x_hi, y_hi, x_hi, y_hi});
    } else {
      // A glyph without an outline (a space) still marks its place in the text's box, as in
      // POV-Ray: a point of zero length.
      glyph.push_back({x, y, x, y, x, y});
    }
    d.glyphs.push_back(std::move(glyph));
    pen_x += font.advance_width(g) * scale + offset.x;
    pen_y += offset.y;
    previous = g;
    first = false;
  }
  if (!any_outline) throw NotCompiled{text_at, "this text has no visible characters"};
  return d;
}

}  // namespace solidray
