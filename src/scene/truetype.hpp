#pragma once
// A reader of TrueType fonts (.ttf, and the first font of a .ttc collection), enough to
// draw POV-Ray's text objects: the em size (head), the character-to-glyph map (cmap
// formats 0, 4, 6 and 12), the glyph outlines (loca, glyf: simple and composite glyphs),
// the advance widths (hhea, hmtx) and the pair kerning (kern, format 0). Hinting is not
// read: POV-Ray draws the outlines as designed.
//
// The file is untrusted: every offset and count is checked against the data before it is
// followed, composite glyphs may nest only so deep, and anything inconsistent throws an
// InputError that says what is wrong — never a read outside the file.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "geometry/text.hpp"

namespace solidray {

class TrueTypeFont {
 public:
  // Reads the tables' directory and the small tables; throws InputError.
  explicit TrueTypeFont(std::vector<std::uint8_t> bytes);
  static TrueTypeFont read_file(const std::filesystem::path& path);

  int units_per_em() const { return units_per_em_; }
  int glyph_count() const { return glyph_count_; }
  // The glyph for a Unicode code point; 0 (the font's "missing character" glyph) when the
  // font has none.
  std::uint16_t glyph_index(char32_t code) const;
  // How far the pen moves after the glyph, in font units.
  int advance_width(std::uint16_t glyph) const;
  // The kerning between two glyphs written one after the other, in font units (negative:
  // closer); 0 when the font has no kern table or no entry for the pair.
  int kerning(std::uint16_t left, std::uint16_t right) const;

  struct Outline {
    std::vector<Text::Piece> pieces;  // closed contours of quadratic pieces, font units
    int contours = 0;
    bool composite = false;
    // The bounding box written in the glyph's header (0 for an empty glyph). Not always
    // the points' box: fonts round it.
    int x_min = 0, y_min = 0, x_max = 0, y_max = 0;
  };
  // The glyph's outline; throws InputError where its data are corrupt.
  Outline outline(std::uint16_t glyph) const;

 private:
  struct Table {
    std::uint32_t offset = 0, length = 0;
  };
  void read_cmap();
  void read_kern();
  void append_outline(std::uint16_t glyph, const double m[6], int depth, int& budget, Outline& out) const;
  std::uint16_t lookup(std::uint32_t code) const;

  std::vector<std::uint8_t> data_;
  Table head_, hhea_, hmtx_, maxp_, loca_, glyf_, cmap_, kern_;
  int units_per_em_ = 0, glyph_count_ = 0, metrics_count_ = 0;
  bool long_loca_ = false;
  // The chosen cmap subtable: its offset in the file and format; `symbol` for a Microsoft
  // symbol font, whose characters sit at U+F000 + code.
  std::uint32_t cmap_offset_ = 0;
  int cmap_format_ = -1;
  bool symbol_ = false;
  struct KernPair {
    std::uint32_t pair;  // left << 16 | right
    int value;
  };
  std::vector<KernPair> kern_pairs_;  // sorted by pair
};

}  // namespace solidray
