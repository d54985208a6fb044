// The TrueType reader: the fonts POV-Ray ships (numbers read off the files), a font made
// here byte by byte (composite glyphs, implied on-curve points, kerning), and corrupt
// files, which must give an InputError, never a crash or a read past the data.
#include "scene/truetype.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <random>

#include "core/error.hpp"

namespace solidray {
namespace {

const std::filesystem::path fonts = SOLIDRAY_POVRAY_INCLUDE_DIR;

struct Box {
  double lo_x = 1e300, hi_x = -1e300, lo_y = 1e300, hi_y = -1e300;
};
Box box_of(const TrueTypeFont::Outline& o) {
  Box b;
  for (const Text::Piece& p : o.pieces)
    for (auto [x, y] : {std::pair{p.x0, p.y0}, std::pair{p.x2, p.y2}}) {
      b.lo_x = std::min(b.lo_x, x);
      b.hi_x = std::max(b.hi_x, x);
      b.lo_y = std::min(b.lo_y, y);
      b.hi_y = std::max(b.hi_y, y);
    }
  return b;
}

// Every contour is closed: each piece starts where the one before ended, contour by contour.
int closed_loops(const TrueTypeFont::Outline& o) {
  int loops = 0;
  std::size_t first = 0;
  for (std::size_t i = 0; i < o.pieces.size(); ++i) {
    const Text::Piece& p = o.pieces[i];
    const Text::Piece& start = o.pieces[first];
    if (p.x2 == start.x0 && p.y2 == start.y0) {
      ++loops;
      first = i + 1;
    } else if (i + 1 < o.pieces.size()) {
      EXPECT_EQ(p.x2, o.pieces[i + 1].x0);
      EXPECT_EQ(p.y2, o.pieces[i + 1].y0);
    }
  }
  EXPECT_EQ(first, o.pieces.size()) << "the last contour is not closed";
  return loops;
}

TEST(TrueType, TheFontsPovRayShips) {
  const TrueTypeFont timrom = TrueTypeFont::read_file(fonts / "timrom.ttf");
  EXPECT_EQ(timrom.units_per_em(), 1000);
  EXPECT_EQ(timrom.glyph_count(), 144);
  const std::uint16_t a = timrom.glyph_index(U'A'), v = timrom.glyph_index(U'V');
  EXPECT_EQ(a, 34);
  EXPECT_EQ(timrom.advance_width(a), 750);
  EXPECT_EQ(timrom.advance_width(timrom.glyph_index(U' ')), 254);
  EXPECT_EQ(timrom.kerning(a, v), -187);
  EXPECT_EQ(timrom.kerning(v, a), -150);
  EXPECT_EQ(timrom.kerning(a, a), 0);
  const auto outline_a = timrom.outline(a);
  EXPECT_EQ(outline_a.contours, 2);  // the outside and the triangle of the crossbar
  EXPECT_EQ(closed_loops(outline_a), 2);
  // The points reach x = 742 though the header says 736: POV-Ray's trace() meets the
  // right foot there too.
  const Box box = box_of(outline_a);
  EXPECT_EQ(box.lo_x, 6);
  EXPECT_EQ(box.hi_x, 742);
  EXPECT_EQ(box.lo_y, 0);
  EXPECT_EQ(box.hi_y, 696);
  EXPECT_EQ(outline_a.x_max, 736);
  EXPECT_TRUE(timrom.outline(timrom.glyph_index(U' ')).pieces.empty());
  EXPECT_EQ(timrom.outline(timrom.glyph_index(U'O')).contours, 2);
  EXPECT_EQ(timrom.outline(timrom.glyph_index(U'B')).contours, 3);
  EXPECT_EQ(timrom.glyph_index(U'\u4e2d'), 0);  // no CJK: the missing glyph

  const TrueTypeFont crystal = TrueTypeFont::read_file(fonts / "crystal.ttf");
  EXPECT_EQ(crystal.units_per_em(), 2048);
  EXPECT_GT(crystal.outline(crystal.glyph_index(U'A')).pieces.size(), 3u);
  // povlogo is a symbol font with 5 glyphs: 'P' is the logo (U+F050 in its Windows map).
  const TrueTypeFont logo = TrueTypeFont::read_file(fonts / "povlogo.ttf");
  EXPECT_EQ(logo.units_per_em(), 512);
  EXPECT_EQ(logo.glyph_index(U'P'), 4);
  EXPECT_EQ(logo.outline(4).contours, 2);
  // Every glyph of every font reads.
  for (const char* name : {"timrom.ttf", "cyrvetic.ttf", "crystal.ttf", "povlogo.ttf"}) {
    const TrueTypeFont font = TrueTypeFont::read_file(fonts / name);
    for (int g = 0; g < font.glyph_count(); ++g) {
      const auto o = font.outline(static_cast<std::uint16_t>(g));
      EXPECT_EQ(closed_loops(o), o.pieces.empty() ? 0 : o.contours) << name << " glyph " << g;
    }
  }
}

// A font made byte by byte: glyph 1 a square (on-curve points), glyph 2 a "circle" of four
// off-curve points only, glyph 3 a composite of glyph 1 moved and glyph 2 scaled; 'A' → 1,
// 'B' → 2, 'C' → 3; the pair (1, 2) kerned by −40.
class FontBuilder {
 public:
  std::vector<std::uint8_t> build() const {
    std::vector<std::vector<std::uint8_t>> glyphs = {{}, square(), circle(), composite()};
    std::vector<std::uint8_t> glyf, loca;
    for (const auto& g : glyphs) {
      put32(loca, static_cast<std::uint32_t>(glyf.size()));
      glyf.insert(glyf.end(), g.begin(), g.end());
      while (glyf.size() % 4) glyf.push_back(0);
    }
    put32(loca, static_cast<std::uint32_t>(glyf.size()));
    std::vector<std::uint8_t> head(54, 0), hhea(36, 0), maxp(6, 0), hmtx, cmap, kern;
    set16(head, 18, 1000);  // unitsPerEm
    set16(head, 50, 1);     // long loca
    set16(hhea, 34, 4);     // advance widths for 4 glyphs
    set32(maxp, 0, 0x00005000);
    set16(maxp, 4, 4);
    for (int advance : {500, 600, 700, 800}) {
      put16(hmtx, static_cast<std::uint16_t>(advance));
      put16(hmtx, 0);
    }
    // cmap: one Windows Unicode subtable, format 4: 'A'..'C' → 1..3 by a delta, and the end.
    put16(cmap, 0);
    put16(cmap, 1);
    put16(cmap, 3);
    put16(cmap, 1);
    put32(cmap, 12);
    const std::vector<std::uint16_t> format4 = {
        4, 32, 0, 4, 0, 0, 0, 'C', 0xFFFF, 0, 'A', 0xFFFF, static_cast<std::uint16_t>(1 - 'A'), 1, 0, 0};
    for (std::uint16_t w : format4) put16(cmap, w);
    // kern: version 0, one format 0 horizontal subtable with one pair.
    for (std::uint16_t w : {0, 1, 0, 20, 1, 1, 6, 0, 0, 1, 2}) put16(kern, w);
    put16(kern, static_cast<std::uint16_t>(-40));
    const std::vector<std::pair<const char*, const std::vector<std::uint8_t>*>> tables = {
        {"cmap", &cmap}, {"glyf", &glyf}, {"head", &head}, {"hhea", &hhea},
        {"hmtx", &hmtx}, {"kern", &kern}, {"loca", &loca}, {"maxp", &maxp}};
    std::vector<std::uint8_t> out;
    put32(out, 0x00010000);
    put16(out, static_cast<std::uint16_t>(tables.size()));
    for (int i = 0; i < 3; ++i) put16(out, 0);
    std::uint32_t offset = static_cast<std::uint32_t>(12 + 16 * tables.size());
    for (const auto& [tag, data] : tables) {
      for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(tag[i]));
      put32(out, 0);
      put32(out, offset);
      put32(out, static_cast<std::uint32_t>(data->size()));
      offset += static_cast<std::uint32_t>((data->size() + 3) / 4 * 4);
    }
    for (const auto& [tag, data] : tables) {
      out.insert(out.end(), data->begin(), data->end());
      while (out.size() % 4) out.push_back(0);
    }
    return out;
  }

  // The offset of a table's entry in the directory (its offset field is 8 bytes on).
  static std::size_t directory_entry(int index) { return 12 + 16 * static_cast<std::size_t>(index); }

  static void put16(std::vector<std::uint8_t>& v, std::uint16_t x) {
    v.push_back(static_cast<std::uint8_t>(x >> 8));
    v.push_back(static_cast<std::uint8_t>(x));
  }
  static void put32(std::vector<std::uint8_t>& v, std::uint32_t x) {
    put16(v, static_cast<std::uint16_t>(x >> 16));
    put16(v, static_cast<std::uint16_t>(x));
  }
  static void set16(std::vector<std::uint8_t>& v, std::size_t at, std::uint16_t x) {
    v[at] = static_cast<std::uint8_t>(x >> 8);
    v[at + 1] = static_cast<std::uint8_t>(x);
  }
  static void set32(std::vector<std::uint8_t>& v, std::size_t at, std::uint32_t x) {
    set16(v, at, static_cast<std::uint16_t>(x >> 16));
    set16(v, at + 2, static_cast<std::uint16_t>(x));
  }

 private:
  // A simple glyph of one contour; coordinates as 16-bit deltas.
  static std::vector<std::uint8_t> simple(const std::vector<std::pair<int, int>>& points, bool on_curve) {
    std::vector<std::uint8_t> g;
    put16(g, 1);
    for (int i = 0; i < 4; ++i) put16(g, 0);  // the header's box (not used)
    put16(g, static_cast<std::uint16_t>(points.size() - 1));
    put16(g, 0);  // no instructions
    for (std::size_t i = 0; i < points.size(); ++i) g.push_back(on_curve ? 1 : 0);
    int last = 0;
    for (const auto& p : points) {
      put16(g, static_cast<std::uint16_t>(p.first - last));
      last = p.first;
    }
    last = 0;
    for (const auto& p : points) {
      put16(g, static_cast<std::uint16_t>(p.second - last));
      last = p.second;
    }
    return g;
  }
  static std::vector<std::uint8_t> square() { return simple({{0, 0}, {0, 100}, {100, 100}, {100, 0}}, true); }
  static std::vector<std::uint8_t> circle() { return simple({{0, 100}, {100, 100}, {100, 0}, {0, 0}}, false); }
  static std::vector<std::uint8_t> composite() {
    std::vector<std::uint8_t> g;
    put16(g, static_cast<std::uint16_t>(-1));
    for (int i = 0; i < 4; ++i) put16(g, 0);
    // Glyph 1 moved by (200, 50): word arguments, xy values, more components.
    put16(g, 1 | 2 | 32);
    put16(g, 1);
    put16(g, 200);
    put16(g, 50);
    // Glyph 2 scaled by 0.5: byte arguments (0, 0), a scale.
    put16(g, 2 | 8);
    put16(g, 2);
    g.push_back(0);
    g.push_back(0);
    put16(g, 8192);
    return g;
  }
};

TEST(TrueType, AFontMadeByHand) {
  const TrueTypeFont font(FontBuilder().build());
  EXPECT_EQ(font.units_per_em(), 1000);
  EXPECT_EQ(font.glyph_index(U'A'), 1);
  EXPECT_EQ(font.glyph_index(U'C'), 3);
  EXPECT_EQ(font.glyph_index(U'D'), 0);
  EXPECT_EQ(font.advance_width(2), 700);
  EXPECT_EQ(font.kerning(1, 2), -40);
  EXPECT_EQ(font.kerning(2, 1), 0);
  const auto square = font.outline(1);
  ASSERT_EQ(square.pieces.size(), 4u);  // straight: control points at the middles
  EXPECT_EQ(square.pieces[0].x1, 0);
  EXPECT_EQ(square.pieces[0].y1, 50);
  // Only off-curve points: four pieces through the midpoints, starting between the last
  // point and the first.
  const auto circle = font.outline(2);
  ASSERT_EQ(circle.pieces.size(), 4u);
  EXPECT_EQ(circle.pieces[0].x0, 0);
  EXPECT_EQ(circle.pieces[0].y0, 50);
  EXPECT_EQ(circle.pieces[0].x1, 0);
  EXPECT_EQ(circle.pieces[0].y1, 100);
  EXPECT_EQ(circle.pieces[0].x2, 50);
  EXPECT_EQ(circle.pieces[0].y2, 100);
  EXPECT_EQ(closed_loops(circle), 1);
  const auto both = font.outline(3);
  EXPECT_TRUE(both.composite);
  EXPECT_EQ(both.contours, 2);
  ASSERT_EQ(both.pieces.size(), 8u);
  EXPECT_EQ(both.pieces[0].x0, 200);
  EXPECT_EQ(both.pieces[0].y0, 50);
  const Box small = box_of({{both.pieces.begin() + 4, both.pieces.end()}, 1});
  EXPECT_EQ(small.lo_x, 0);
  EXPECT_EQ(small.hi_x, 50);
  EXPECT_EQ(small.hi_y, 50);
}

// Reads everything a text object would: a corrupt file must fail with an InputError.
void read_all(const std::vector<std::uint8_t>& bytes) {
  const TrueTypeFont font(bytes);
  for (char32_t c : {U'A', U'B', U'C', U'D'}) {
    const std::uint16_t g = font.glyph_index(c);
    font.advance_width(g);
    font.kerning(g, 1);
    font.outline(g);
  }
}

TEST(TrueType, CorruptFilesGiveErrors) {
  const std::vector<std::uint8_t> good = FontBuilder().build();
  read_all(good);
  // Every truncation.
  for (std::size_t n = 0; n < good.size(); ++n) {
    const std::vector<std::uint8_t> cut(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(n));
    try {
      read_all(cut);
    } catch (const InputError&) {
    }
  }
  EXPECT_THROW(TrueTypeFont(std::vector<std::uint8_t>(good.begin(), good.begin() + 100)), InputError);
  // A table that points past the end of the file.
  auto far = good;
  FontBuilder::set32(far, FontBuilder::directory_entry(1) + 8, 0x7FFFFFF0);  // glyf's offset
  try {
    TrueTypeFont{far};
    ADD_FAILURE() << "a table past the end was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated or corrupt"), std::string::npos) << e.what();
  }
  // A glyph whose loca entry lies past the glyf table.
  auto loca = good;
  const std::size_t loca_offset = (std::size_t(loca[FontBuilder::directory_entry(6) + 8]) << 24) |
                                  (std::size_t(loca[FontBuilder::directory_entry(6) + 9]) << 16) |
                                  (std::size_t(loca[FontBuilder::directory_entry(6) + 10]) << 8) |
                                  loca[FontBuilder::directory_entry(6) + 11];
  FontBuilder::set32(loca, loca_offset + 12, 0x00FFFFFF);  // glyph 2's end
  const TrueTypeFont bad_glyph(loca);
  EXPECT_NO_THROW(bad_glyph.outline(1));
  EXPECT_THROW(bad_glyph.outline(2), InputError);
  // Seeded random damage: 3 bytes changed at a time, many times.
  std::mt19937 rng(7);
  int errors = 0;
  for (int i = 0; i < 3000; ++i) {
    auto damaged = good;
    for (int k = 0; k < 3; ++k) damaged[rng() % damaged.size()] = static_cast<std::uint8_t>(rng());
    try {
      read_all(damaged);
    } catch (const InputError&) {
      ++errors;
    }
  }
  EXPECT_GT(errors, 100);
  // The same on a real font (cmap format 4 with glyph id arrays, a kern table, short loca).
  std::ifstream in(fonts / "timrom.ttf", std::ios::binary);
  const std::vector<std::uint8_t> timrom((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(timrom.size(), 10000u);
  for (int i = 0; i < 300; ++i) {
    auto damaged = timrom;
    // Mostly in the first 4 KiB, where the directory and the small tables lie.
    for (int k = 0; k < 4; ++k) damaged[rng() % (k < 3 ? 4096 : damaged.size())] = static_cast<std::uint8_t>(rng());
    try {
      const TrueTypeFont font(damaged);
      for (char32_t c = U' '; c <= U'~'; ++c) {
        const std::uint16_t g = font.glyph_index(c);
        font.advance_width(g);
        font.kerning(g, font.glyph_index(U'A'));
        font.outline(g);
      }
    } catch (const InputError&) {
    }
  }
  EXPECT_THROW(TrueTypeFont::read_file(fonts / "no such font.ttf"), InputError);
  EXPECT_THROW(TrueTypeFont::read_file(fonts / "colors.inc"), InputError);
}

}  // namespace
}  // namespace solidray
