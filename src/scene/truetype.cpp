#include "scene/truetype.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <iterator>

#include "core/error.hpp"

namespace solidray {

namespace {

// Big-endian reads, each checked against the end of the data (TrueType is big-endian).
class Bytes {
 public:
  Bytes(const std::vector<std::uint8_t>& d) : d_(d) {}
  void need(std::uint64_t at, std::uint64_t n, const char* what) const {
    if (at > d_.size() || n > d_.size() - at)
      throw InputError(fmt::format("the font file is truncated or corrupt ({} at byte {} lies past its end, {} bytes)",
                                   what, at, d_.size()));
  }
  std::uint8_t u8(std::uint64_t at, const char* what) const {
    need(at, 1, what);
    return d_[at];
  }
  std::uint16_t u16(std::uint64_t at, const char* what) const {
    need(at, 2, what);
    return static_cast<std::uint16_t>(d_[at] << 8 | d_[at + 1]);
  }
  std::int16_t s16(std::uint64_t at, const char* what) const { return static_cast<std::int16_t>(u16(at, what)); }
  std::uint32_t u32(std::uint64_t at, const char* what) const {
    need(at, 4, what);
    return std::uint32_t(d_[at]) << 24 | std::uint32_t(d_[at + 1]) << 16 | std::uint32_t(d_[at + 2]) << 8 | d_[at + 3];
  }

 private:
  const std::vector<std::uint8_t>& d_;
};

[[noreturn]] void corrupt(const std::string& what) {
  throw InputError(fmt::format("the font file is corrupt: {}", what));
}

// A table's tag, four ASCII letters, as the big-endian number the directory holds.
constexpr std::uint32_t four_cc(const char* s) {
  return std::uint32_t(std::uint8_t(s[0])) << 24 | std::uint32_t(std::uint8_t(s[1])) << 16 |
         std::uint32_t(std::uint8_t(s[2])) << 8 | std::uint8_t(s[3]);
}

// Composite glyphs may refer to composites; deeper than this is a loop or an attack.
constexpr int max_composite_depth = 8;
// And components of components multiply: a glyph reads at most this many in all.
constexpr int max_components = 4096;

struct FontPoint {
  double x, y;
  bool on;
};

// A contour's points as quadratic pieces. Between two off-curve points lies an implied
// on-curve point, their midpoint; a straight piece gets its control point at its middle.
// A contour with no on-curve point at all starts at the midpoint of its last and first.
void contour_pieces(const std::vector<FontPoint>& p, std::vector<Text::Piece>& out) {
  const std::size_t n = p.size();
  if (n < 2) return;  // a lone point encloses nothing (fonts use them as anchors)
  std::size_t first = n;
  for (std::size_t i = 0; i < n; ++i)
    if (p[i].on) {
      first = i;
      break;
    }
  FontPoint start;
  std::size_t from;
  if (first == n) {
    start = {0.5 * (p[n - 1].x + p[0].x), 0.5 * (p[n - 1].y + p[0].y), true};
    from = 0;
  } else {
    start = p[first];
    from = first + 1;
  }
  FontPoint current = start;
  bool have_control = false;
  FontPoint control{};
  for (std::size_t k = 0; k < n; ++k) {
    const FontPoint q = p[(from + k) % n];
    if (q.on) {
      if (have_control) {
        out.push_back({current.x, current.y, control.x, control.y, q.x, q.y});
      } else {
        out.push_back({current.x, current.y, 0.5 * (current.x + q.x), 0.5 * (current.y + q.y), q.x, q.y});
      }
      current = q;
      have_control = false;
    } else if (have_control) {
      const FontPoint middle{0.5 * (control.x + q.x), 0.5 * (control.y + q.y), true};
      out.push_back({current.x, current.y, control.x, control.y, middle.x, middle.y});
      current = middle;
      control = q;
    } else {
      control = q;
      have_control = true;
    }
  }
  // Back to the start. (With an on-curve start the loop above already ended on it, unless
  // the last points were off-curve; without one, the start is not among the points.)
  if (have_control) {
    out.push_back({current.x, current.y, control.x, control.y, start.x, start.y});
  } else if (current.x != start.x || current.y != start.y) {
    out.push_back({current.x, current.y, 0.5 * (current.x + start.x), 0.5 * (current.y + start.y), start.x, start.y});
  }
}

}  // namespace

TrueTypeFont TrueTypeFont::read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("cannot open the font file '{}'", path.string()));
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return TrueTypeFont(std::move(bytes));
}

TrueTypeFont::TrueTypeFont(std::vector<std::uint8_t> bytes) : data_(std::move(bytes)) {
  const Bytes b(data_);
  std::uint64_t directory = 0;
  std::uint32_t version = b.u32(0, "the file's version");
  if (version == four_cc("ttcf")) {  // a collection: POV-Ray takes its first font
    if (b.u32(8, "the collection's font count") == 0) corrupt("the collection holds no font");
    directory = b.u32(12, "the collection's first font");
    version = b.u32(directory, "the font's version");
  }
  if (version == four_cc("OTTO"))
    throw InputError("this is an OpenType font with PostScript outlines (CFF); only TrueType outlines are supported");
  if (version != 0x00010000 && version != four_cc("true"))
    corrupt("this is not a TrueType font (its first bytes are wrong)");
  const int tables = b.u16(directory + 4, "the table count");
  for (int i = 0; i < tables; ++i) {
    const std::uint64_t entry = directory + 12 + 16 * std::uint64_t(i);
    const std::uint32_t tag = b.u32(entry, "the table directory");
    const Table t{b.u32(entry + 8, "the table directory"), b.u32(entry + 12, "the table directory")};
    Table* slot = nullptr;
    for (const auto& [name, table] :
         {std::pair{"head", &head_}, std::pair{"hhea", &hhea_}, std::pair{"hmtx", &hmtx_}, std::pair{"maxp", &maxp_},
          std::pair{"loca", &loca_}, std::pair{"glyf", &glyf_}, std::pair{"cmap", &cmap_}, std::pair{"kern", &kern_}})
      if (tag == four_cc(name)) slot = table;
    if (!slot) continue;
    b.need(t.offset, t.length, "a table");
    *slot = t;
  }
  for (const auto& [t, name] :
       {std::pair{&head_, "head"}, std::pair{&hhea_, "hhea"}, std::pair{&hmtx_, "hmtx"}, std::pair{&maxp_, "maxp"},
        std::pair{&loca_, "loca"}, std::pair{&glyf_, "glyf"}, std::pair{&cmap_, "cmap"}})
    if (t->length == 0) corrupt(fmt::format("it has no '{}' table", name));
  if (head_.length < 54 || hhea_.length < 36 || maxp_.length < 6) corrupt("a header table is too short");

  units_per_em_ = b.u16(head_.offset + 18, "head");
  if (units_per_em_ < 16 || units_per_em_ > 16384)
    corrupt(fmt::format("its em size of {} units is out of range", units_per_em_));
  const int loca_format = b.s16(head_.offset + 50, "head");
  if (loca_format != 0 && loca_format != 1) corrupt("its glyph index format is neither 0 nor 1");
  long_loca_ = loca_format == 1;
  glyph_count_ = b.u16(maxp_.offset + 4, "maxp");
  if (glyph_count_ == 0) corrupt("it has no glyphs");
  if (std::uint64_t(glyph_count_ + 1) * (long_loca_ ? 4 : 2) > loca_.length)
    corrupt("its glyph index (loca) is too short");
  metrics_count_ = b.u16(hhea_.offset + 34, "hhea");
  if (metrics_count_ == 0 || std::uint64_t(metrics_count_) * 4 > hmtx_.length)
    corrupt("its advance widths (hmtx) are too short");
  read_cmap();
  if (kern_.length > 0) read_kern();
}

void TrueTypeFont::read_cmap() {
  const Bytes b(data_);
  const std::uint64_t base = cmap_.offset;
  const int subtables = b.u16(base + 2, "cmap");
  // The preferred subtable: full Unicode, then the basic plane, then a symbol font's, then
  // the Macintosh Roman one (ASCII agrees with it).
  int best_rank = 0;
  for (int i = 0; i < subtables; ++i) {
    const std::uint64_t entry = base + 4 + 8 * std::uint64_t(i);
    const int platform = b.u16(entry, "cmap"), encoding = b.u16(entry + 2, "cmap");
    const std::uint64_t offset = base + b.u32(entry + 4, "cmap");
    const int format = b.u16(offset, "a cmap subtable");
    int rank = 0;
    const bool unicode = platform == 0 || (platform == 3 && (encoding == 1 || encoding == 10));
    if (unicode && format == 12)
      rank = 6;
    else if (unicode && format == 4)
      rank = 5;
    else if (platform == 3 && encoding == 0 && format == 4)
      rank = 4;
    else if (unicode && (format == 6 || format == 0))
      rank = 3;
    else if (platform == 1 && encoding == 0 && (format == 0 || format == 6))
      rank = 2;
    if (rank > best_rank) {
      best_rank = rank;
      cmap_offset_ = static_cast<std::uint32_t>(offset);
      cmap_format_ = format;
      symbol_ = platform == 3 && encoding == 0;
    }
  }
  if (best_rank == 0) corrupt("it has no character map (cmap) that solidray reads (formats 0, 4, 6 and 12)");
  // The subtable's fixed part, so that lookups only check their own entries.
  const std::uint64_t at = cmap_offset_;
  switch (cmap_format_) {
    case 0:
      b.need(at, 6 + 256, "cmap format 0");
      break;
    case 4: {
      const int seg_x2 = b.u16(at + 6, "cmap format 4");
      if (seg_x2 == 0 || seg_x2 % 2 != 0) corrupt("cmap format 4 has a bad segment count");
      b.need(at, 16 + 4 * std::uint64_t(seg_x2), "cmap format 4 segments");
      break;
    }
    case 6:
      b.need(at, 10 + 2 * std::uint64_t(b.u16(at + 8, "cmap format 6")), "cmap format 6");
      break;
    case 12:
      b.need(at, 16 + 12 * std::uint64_t(b.u32(at + 12, "cmap format 12")), "cmap format 12 groups");
      break;
  }
}

std::uint16_t TrueTypeFont::lookup(std::uint32_t code) const {
  const Bytes b(data_);
  const std::uint64_t at = cmap_offset_;
  std::uint32_t glyph = 0;
  switch (cmap_format_) {
    case 0:
      if (code < 256) glyph = b.u8(at + 6 + code, "cmap format 0");
      break;
    case 6: {
      const std::uint32_t first = b.u16(at + 6, "cmap format 6"), count = b.u16(at + 8, "cmap format 6");
      if (code >= first && code - first < count)
        glyph = b.u16(at + 10 + 2 * std::uint64_t(code - first), "cmap format 6");
      break;
    }
    case 4: {
      if (code > 0xFFFF) break;
      const std::uint32_t segments = b.u16(at + 6, "cmap format 4") / 2;
      const std::uint64_t ends = at + 14, starts = ends + 2 * segments + 2, deltas = starts + 2 * segments,
                          ranges = deltas + 2 * segments;
      // The segments are sorted by their last code: the first whose end is ≥ code.
      std::uint32_t lo = 0, hi = segments;
      while (lo < hi) {
        const std::uint32_t mid = (lo + hi) / 2;
        if (b.u16(ends + 2 * mid, "cmap format 4") < code)
          lo = mid + 1;
        else
          hi = mid;
      }
      if (lo == segments) break;
      const std::uint32_t start = b.u16(starts + 2 * lo, "cmap format 4");
      if (code < start) break;
      const std::uint16_t delta = b.u16(deltas + 2 * lo, "cmap format 4");
      const std::uint16_t range = b.u16(ranges + 2 * lo, "cmap format 4");
      if (range == 0) {
        glyph = (code + delta) & 0xFFFF;
      } else {
        // idRangeOffset counts bytes from its own entry into the glyph id array.
        const std::uint64_t entry = ranges + 2 * lo + range + 2 * std::uint64_t(code - start);
        const std::uint32_t g = b.u16(entry, "cmap format 4 glyph ids");
        glyph = g == 0 ? 0 : (g + delta) & 0xFFFF;
      }
      break;
    }
    case 12: {
      const std::uint32_t groups = b.u32(at + 12, "cmap format 12");
      std::uint32_t lo = 0, hi = groups;
      while (lo < hi) {  // the groups are sorted: the first whose end is ≥ code
        const std::uint32_t mid = lo + (hi - lo) / 2;
        if (b.u32(at + 16 + 12 * std::uint64_t(mid) + 4, "cmap format 12") < code)
          lo = mid + 1;
        else
          hi = mid;
      }
      if (lo == groups) break;
      const std::uint64_t g = at + 16 + 12 * std::uint64_t(lo);
      const std::uint32_t start = b.u32(g, "cmap format 12");
      if (code >= start) glyph = b.u32(g + 8, "cmap format 12") + (code - start);
      break;
    }
  }
  return glyph < static_cast<std::uint32_t>(glyph_count_) ? static_cast<std::uint16_t>(glyph) : 0;
}

std::uint16_t TrueTypeFont::glyph_index(char32_t code) const {
  const std::uint16_t g = lookup(code);
  // A symbol font maps its characters at U+F000 + code (Windows' convention for them).
  if (g == 0 && symbol_ && code < 0x100) return lookup(0xF000 + code);
  return g;
}

int TrueTypeFont::advance_width(std::uint16_t glyph) const {
  // Glyphs past the last metric share its advance (monospaced tails).
  const int i = std::min<int>(glyph, metrics_count_ - 1);
  return Bytes(data_).u16(hmtx_.offset + 4 * std::uint64_t(i), "hmtx");
}

void TrueTypeFont::read_kern() {
  const Bytes b(data_);
  const std::uint64_t base = kern_.offset, end = base + kern_.length;
  // Version 0 (Microsoft): a 16-bit version and count. Apple's version 1 is not read.
  if (kern_.length < 4 || b.u16(base, "kern") != 0) return;
  const int subtables = b.u16(base + 2, "kern");
  std::uint64_t at = base + 4;
  for (int i = 0; i < subtables && at + 6 <= end; ++i) {
    const std::uint32_t length = b.u16(at + 2, "kern");
    const std::uint16_t coverage = b.u16(at + 4, "kern");
    // Format 0, horizontal, kerning values (not minimums), along the line (not across).
    if ((coverage >> 8) == 0 && (coverage & 0x7) == 0x1) {
      const std::uint32_t pairs = b.u16(at + 6, "kern");
      // Bounded by the count, not the 16-bit length, which large tables overflow.
      if (at + 14 + 6 * std::uint64_t(pairs) > end) corrupt("its kerning table (kern) is too short for its pairs");
      for (std::uint32_t k = 0; k < pairs; ++k) {
        const std::uint64_t p = at + 14 + 6 * std::uint64_t(k);
        const std::uint32_t pair = std::uint32_t(b.u16(p, "kern")) << 16 | b.u16(p + 2, "kern");
        kern_pairs_.push_back({pair, b.s16(p + 4, "kern")});
      }
    }
    if (length < 6) break;
    at += length;
  }
  // Sorted (fonts should be; several tables add up), duplicates summed.
  std::sort(kern_pairs_.begin(), kern_pairs_.end(),
            [](const KernPair& x, const KernPair& y) { return x.pair < y.pair; });
  std::size_t kept = 0;
  for (std::size_t i = 0; i < kern_pairs_.size(); ++i) {
    if (kept > 0 && kern_pairs_[kept - 1].pair == kern_pairs_[i].pair)
      kern_pairs_[kept - 1].value += kern_pairs_[i].value;
    else
      kern_pairs_[kept++] = kern_pairs_[i];
  }
  kern_pairs_.resize(kept);
}

int TrueTypeFont::kerning(std::uint16_t left, std::uint16_t right) const {
  const std::uint32_t pair = std::uint32_t(left) << 16 | right;
  const auto it = std::lower_bound(kern_pairs_.begin(), kern_pairs_.end(), pair,
                                   [](const KernPair& p, std::uint32_t key) { return p.pair < key; });
  return it != kern_pairs_.end() && it->pair == pair ? it->value : 0;
}

TrueTypeFont::Outline TrueTypeFont::outline(std::uint16_t glyph) const {
  Outline out;
  const double identity[6] = {1, 0, 0, 1, 0, 0};
  int budget = 0;
  append_outline(glyph, identity, 0, budget, out);
  return out;
}

// Appends the glyph's contours mapped by m = [a b c d e f]: (x, y) → (a·x + c·y + e,
// b·x + d·y + f), the transform a composite glyph gives its components. `budget` counts the
// components read so far for the outermost glyph.
void TrueTypeFont::append_outline(std::uint16_t glyph, const double m[6], int depth, int& budget, Outline& out) const {
  const Bytes b(data_);
  if (glyph >= glyph_count_) corrupt(fmt::format("a composite glyph refers to glyph {} of {}", glyph, glyph_count_));
  const std::uint64_t entry = loca_.offset + std::uint64_t(glyph) * (long_loca_ ? 4 : 2);
  const std::uint64_t start = long_loca_ ? b.u32(entry, "loca") : 2 * std::uint64_t(b.u16(entry, "loca"));
  const std::uint64_t end = long_loca_ ? b.u32(entry + 4, "loca") : 2 * std::uint64_t(b.u16(entry + 2, "loca"));
  if (end < start || end > glyf_.length)
    corrupt(fmt::format("glyph {}'s place in the glyf table is out of range", glyph));
  if (end == start) return;  // an empty glyph (a space)
  if (end - start < 10) corrupt(fmt::format("glyph {} is shorter than its header", glyph));
  const std::uint64_t at = glyf_.offset + start, limit = glyf_.offset + end;
  // Reads within the glyph's own data.
  auto need = [&](std::uint64_t p, std::uint64_t n) {
    if (p > limit || n > limit - p) corrupt(fmt::format("glyph {}'s data run past its end", glyph));
  };
  const int contours = b.s16(at, "glyf");
  if (depth == 0) {
    out.x_min = b.s16(at + 2, "glyf");
    out.y_min = b.s16(at + 4, "glyf");
    out.x_max = b.s16(at + 6, "glyf");
    out.y_max = b.s16(at + 8, "glyf");
  }
  auto map = [&](double x, double y) {
    return FontPoint{m[0] * x + m[2] * y + m[4], m[1] * x + m[3] * y + m[5], true};
  };

  if (contours >= 0) {
    need(at + 10, 2 * std::uint64_t(contours) + 2);
    std::vector<std::uint32_t> ends(static_cast<std::size_t>(contours));
    for (int i = 0; i < contours; ++i) {
      ends[static_cast<std::size_t>(i)] = b.u16(at + 10 + 2 * std::uint64_t(i), "glyf");
      if (i > 0 && ends[static_cast<std::size_t>(i)] <= ends[static_cast<std::size_t>(i) - 1])
        corrupt(fmt::format("glyph {}'s contours do not end in order", glyph));
    }
    if (contours == 0) return;
    const std::size_t points = ends.back() + 1;
    const std::uint64_t instructions = at + 10 + 2 * std::uint64_t(contours);
    std::uint64_t p = instructions + 2 + b.u16(instructions, "glyf");
    // Flags, with repeats: bit 0 on-curve, 1/2 x/y is one byte, 3 repeat, 4/5 same-or-positive.
    std::vector<std::uint8_t> flags;
    flags.reserve(points);
    while (flags.size() < points) {
      need(p, 1);
      const std::uint8_t f = data_[p++];
      flags.push_back(f);
      if (f & 8) {
        need(p, 1);
        const std::size_t repeat = data_[p++];
        if (repeat > points - flags.size()) corrupt(fmt::format("glyph {}'s flags repeat past its last point", glyph));
        flags.insert(flags.end(), repeat, f);
      }
    }
    std::vector<FontPoint> pts(points);
    for (int axis = 0; axis < 2; ++axis) {
      const std::uint8_t one_byte = axis == 0 ? 2 : 4, same = axis == 0 ? 16 : 32;
      int value = 0;
      for (std::size_t i = 0; i < points; ++i) {
        const std::uint8_t f = flags[i];
        if (f & one_byte) {
          need(p, 1);
          value += (f & same) ? data_[p] : -int(data_[p]);
          ++p;
        } else if (!(f & same)) {
          need(p, 2);
          value += b.s16(p, "glyf");
          p += 2;
        }
        (axis == 0 ? pts[i].x : pts[i].y) = value;
        pts[i].on = f & 1;
      }
    }
    std::vector<FontPoint> contour;
    std::size_t first = 0;
    for (std::uint32_t last : ends) {
      contour.clear();
      for (std::size_t i = first; i <= last; ++i) {
        FontPoint q = map(pts[i].x, pts[i].y);
        q.on = pts[i].on;
        contour.push_back(q);
      }
      contour_pieces(contour, out.pieces);
      ++out.contours;
      first = last + 1;
    }
    return;
  }

  // A composite: components, each another glyph placed by an offset and a 2×2 matrix.
  out.composite = true;
  if (depth >= max_composite_depth) corrupt(fmt::format("glyph {}'s composite glyphs nest too deep (a loop?)", glyph));
  std::uint64_t p = at + 10;
  constexpr std::uint16_t words = 1, xy_values = 2, has_scale = 8, more = 32, xy_scale = 64, two_by_two = 128;
  while (true) {
    need(p, 4);
    const std::uint16_t flags = b.u16(p, "glyf"), component = b.u16(p + 2, "glyf");
    p += 4;
    double dx, dy;
    if (flags & words) {
      need(p, 4);
      dx = (flags & xy_values) ? b.s16(p, "glyf") : b.u16(p, "glyf");
      dy = (flags & xy_values) ? b.s16(p + 2, "glyf") : b.u16(p + 2, "glyf");
      p += 4;
    } else {
      need(p, 2);
      dx = (flags & xy_values) ? static_cast<std::int8_t>(data_[p]) : data_[p];
      dy = (flags & xy_values) ? static_cast<std::int8_t>(data_[p + 1]) : data_[p + 1];
      p += 2;
    }
    // Point-matched placement (the arguments are point numbers) is not supported: such a
    // component is placed at the glyph's origin.
    if (!(flags & xy_values)) dx = dy = 0;
    double a = 1, bb = 0, c = 0, d = 1;
    auto f2dot14 = [&](std::uint64_t q) { return b.s16(q, "glyf") / 16384.0; };
    if (flags & has_scale) {
      need(p, 2);
      a = d = f2dot14(p);
      p += 2;
    } else if (flags & xy_scale) {
      need(p, 4);
      a = f2dot14(p);
      d = f2dot14(p + 2);
      p += 4;
    } else if (flags & two_by_two) {
      need(p, 8);
      a = f2dot14(p);
      bb = f2dot14(p + 2);
      c = f2dot14(p + 4);
      d = f2dot14(p + 6);
      p += 8;
    }
    // The component's transform, then this glyph's: m ∘ (a b c d dx dy).
    const double composed[6] = {m[0] * a + m[2] * bb, m[1] * a + m[3] * bb,         m[0] * c + m[2] * d,
                                m[1] * c + m[3] * d,  m[0] * dx + m[2] * dy + m[4], m[1] * dx + m[3] * dy + m[5]};
    if (++budget > max_components) corrupt("its composite glyphs have too many components");
    append_outline(component, composed, depth + 1, budget, out);
    if (!(flags & more)) break;
  }
}

}  // namespace solidray
