#include "geometry/text.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "core/error.hpp"
#include "core/roots.hpp"
#include "geometry/crossing_spans.hpp"

namespace solidray {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// Appends the piece as one or two pieces monotone in y: a quadratic Bézier's y turns once at
// most, where y'(s) ∝ (y1 − y0)(1 − s) + (y2 − y1)s vanishes; it is split there by de
// Casteljau, and the two new control points get the turning point's y exactly, so that
// each half is monotone also after rounding.
void split_monotone(const Text::Piece& p, std::vector<Text::Piece>& out) {
  const double denominator = p.y0 - 2 * p.y1 + p.y2;
  const double s = denominator != 0 ? (p.y0 - p.y1) / denominator : -1;
  if (!(s > 0 && s < 1)) {
    out.push_back(p);
    return;
  }
  auto lerp = [s](double a, double b) { return a + s * (b - a); };
  const double qx0 = lerp(p.x0, p.x1), qx1 = lerp(p.x1, p.x2);
  const double mx = lerp(qx0, qx1), my = lerp(lerp(p.y0, p.y1), lerp(p.y1, p.y2));
  out.push_back({p.x0, p.y0, qx0, my, mx, my});
  out.push_back({mx, my, qx1, my, p.x2, p.y2});
}

// x(s) = (x0 − 2x1 + x2)s² + 2(x1 − x0)s + x0, likewise y.
PlaneCurve power_form(const Text::Piece& p) {
  PlaneCurve c;
  c.u = {0, p.x0 - 2 * p.x1 + p.x2, 2 * (p.x1 - p.x0), p.x0};
  c.v = {0, p.y0 - 2 * p.y1 + p.y2, 2 * (p.y1 - p.y0), p.y0};
  return c;
}

// Of the roots of a quadratic known to have one in [0, 1] (a monotone piece at a height
// inside its range), the one nearest to that interval, clamped into it.
double unit_root(double a, double b, double c) {
  double r[2];
  const int n = solve_quadratic(a, b, c, r);
  double best = 0, best_distance = inf;
  for (int i = 0; i < n; ++i) {
    const double d = r[i] < 0 ? -r[i] : r[i] > 1 ? r[i] - 1 : 0;
    if (d < best_distance) {
      best_distance = d;
      best = r[i];
    }
  }
  return std::clamp(best, 0.0, 1.0);
}

}  // namespace

Text::Text(const std::vector<Glyph>& glyphs, double thickness, const Transform& world_from_object, bool inverted)
    : TransformedShape(world_from_object, inverted), z_lo_(std::min(0.0, thickness)), z_hi_(std::max(0.0, thickness)) {
  if (!(thickness != 0) || !std::isfinite(thickness)) throw InputError("a text's thickness must not be zero");
  std::vector<Piece> monotone;
  for (const Glyph& glyph : glyphs) {
    monotone.clear();
    for (const Piece& p : glyph) split_monotone(p, monotone);
    if (monotone.empty()) continue;
    GlyphRange range{static_cast<std::int32_t>(curves_.size()), 0, inf, -inf, inf, -inf};
    for (const Piece& p : monotone) {
      if (!std::isfinite(p.x0 + p.y0 + p.x1 + p.y1 + p.x2 + p.y2))
        throw InputError("a text glyph has a non-finite point");
      // A piece of zero length is no wall and crosses no height.
      if (p.x0 == p.x2 && p.y0 == p.y2 && p.x1 == p.x0 && p.y1 == p.y0) {
        marks_.grow(Vec3(p.x0, p.y0, z_lo_));
        marks_.grow(Vec3(p.x0, p.y0, z_hi_));
        continue;
      }
      Curve c{power_form(p),
              std::min({p.x0, p.x1, p.x2}),
              std::max({p.x0, p.x1, p.x2}),
              std::min({p.y0, p.y1, p.y2}),
              std::max({p.y0, p.y1, p.y2}),
              p.y0,
              p.y2,
              static_cast<std::int32_t>(glyphs_.size())};
      range.lo_x = std::min(range.lo_x, c.lo_x);
      range.hi_x = std::max(range.hi_x, c.hi_x);
      range.lo_y = std::min(range.lo_y, c.lo_y);
      range.hi_y = std::max(range.hi_y, c.hi_y);
      curves_.push_back(c);
      ++range.count;
    }
    if (range.count > 0) glyphs_.push_back(range);
  }
}

Bounds3 Text::bounds() const {
  if (inverted()) return Bounds3::infinite();
  if (glyphs_.empty()) return {};  // nothing to hit, whatever marks its place
  Bounds3 b = marks_;
  for (const GlyphRange& g : glyphs_) {
    b.grow(Vec3(g.lo_x, g.lo_y, z_lo_));
    b.grow(Vec3(g.hi_x, g.hi_y, z_hi_));
  }
  if (b.empty()) return b;
  return world_from_object().bounds(b);
}

bool Text::in_glyph(const GlyphRange& g, double x, double y) const {
  if (!(x >= g.lo_x && x <= g.hi_x && y >= g.lo_y && y <= g.hi_y)) return false;
  // Crossings of the ray from (x, y) towards +x. A monotone piece spans the heights between
  // its ends; taking that range half-open counts a vertex shared by two pieces once when
  // the contour passes through it and twice or not at all where it turns back.
  bool odd = false;
  for (std::int32_t i = g.first; i < g.first + g.count; ++i) {
    const Curve& c = curves_[static_cast<std::size_t>(i)];
    const bool rising = c.y_start < c.y_end;
    const double lo = rising ? c.y_start : c.y_end, hi = rising ? c.y_end : c.y_start;
    if (!(y >= lo && y < hi) || c.hi_x <= x) continue;
    if (c.lo_x > x) {
      odd = !odd;  // wholly to the right: no need to find where
      continue;
    }
    const double s = unit_root(c.c.v[1], c.c.v[2], c.c.v[3] - y);
    if (PlaneCurve::at(c.c.u, s) > x) odd = !odd;
  }
  return odd;
}

void Text::glyph_spans(const GlyphRange& g, const Ray& r, SpanList& out) const {
  thread_local std::vector<Crossing> t;
  t.clear();
  const Vec3 &o = r.origin, &d = r.direction;
  // The plane that holds the ray and is parallel to z: a·x + b·y + c = 0.
  const double a = d.y, b = -d.x, c = d.x * o.y - d.y * o.x;
  if (a != 0 || b != 0) {
    const bool along_x = std::abs(d.x) >= std::abs(d.y);
    for (std::int32_t i = g.first; i < g.first + g.count; ++i) {
      const Curve& cv = curves_[static_cast<std::size_t>(i)];
      // The piece lies in its control box: if the plane misses the box, it misses the piece.
      const double c00 = a * cv.lo_x + b * cv.lo_y + c, c10 = a * cv.hi_x + b * cv.lo_y + c;
      const double c01 = a * cv.lo_x + b * cv.hi_y + c, c11 = a * cv.hi_x + b * cv.hi_y + c;
      if ((c00 > 0 && c10 > 0 && c01 > 0 && c11 > 0) || (c00 < 0 && c10 < 0 && c01 < 0 && c11 < 0)) continue;
      double s[2];
      const int n = solve_quadratic(a * cv.c.u[1] + b * cv.c.v[1], a * cv.c.u[2] + b * cv.c.v[2],
                                    a * cv.c.u[3] + b * cv.c.v[3] + c, s);
      for (int k = 0; k < n; ++k) {
        // Slightly past the ends too: a ray through a vertex must not fall between the two
        // pieces that meet there (a crossing found twice changes nothing: the spans are
        // decided between crossings).
        if (!(s[k] >= -1e-9 && s[k] <= 1 + 1e-9)) continue;
        const double x = PlaneCurve::at(cv.c.u, s[k]), y = PlaneCurve::at(cv.c.v, s[k]);
        const double tk = along_x ? (x - o.x) / d.x : (y - o.y) / d.y;
        const double z = o.z + tk * d.z;
        if (z >= z_lo_ && z <= z_hi_ && std::isfinite(tk)) t.emplace_back(tk, i);
      }
    }
  }
  if (d.z != 0) {
    const std::int32_t front = front_part(static_cast<std::size_t>(&g - glyphs_.data()));
    for (const auto& [z, part] : {std::pair{z_lo_, front}, std::pair{z_hi_, front + 1}}) {
      const double tz = (z - o.z) / d.z;
      if (in_glyph(g, o.x + tz * d.x, o.y + tz * d.y)) t.emplace_back(tz, part);
    }
  }
  if (t.empty()) return;
  std::sort(t.begin(), t.end());
  spans_from_crossings(
      this, r, t, [&](const Vec3& p) { return p.z >= z_lo_ && p.z <= z_hi_ && in_glyph(g, p.x, p.y); }, out);
}

void Text::object_spans(const Ray& r, SpanList& out) const { glyphs_spans(r, out, true); }

void Text::glyphs_spans(const Ray& r, SpanList& out, bool unite) const {
  const Vec3 &o = r.origin, &d = r.direction;
  // The ray's stretch between the two z planes, then each glyph's box within it.
  double z0 = -inf, z1 = inf;
  if (d.z != 0) {
    z0 = (z_lo_ - o.z) / d.z;
    z1 = (z_hi_ - o.z) / d.z;
    if (z0 > z1) std::swap(z0, z1);
  } else if (!(o.z >= z_lo_ && o.z <= z_hi_)) {
    return;
  }
  const std::size_t first = out.size();
  int glyphs_met = 0;
  for (const GlyphRange& g : glyphs_) {
    double t0 = z0, t1 = z1;
    bool miss = false;
    for (const auto& [origin, direction, lo, hi] :
         {std::tuple{o.x, d.x, g.lo_x, g.hi_x}, std::tuple{o.y, d.y, g.lo_y, g.hi_y}}) {
      // Padded by a hair: the hits computed on a wall at the box's edge may round outside.
      const double pad = 1e-9 * (1 + std::abs(lo) + std::abs(hi));
      if (direction == 0) {
        if (!(origin >= lo - pad && origin <= hi + pad)) miss = true;
        continue;
      }
      double a = (lo - pad - origin) / direction, b = (hi + pad - origin) / direction;
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
    }
    if (miss || t0 > t1) continue;
    const std::size_t before = out.size();
    glyph_spans(g, r, out);
    if (out.size() > before) ++glyphs_met;
  }
  if (glyphs_met < 2 || !unite) return;
  // The union of the glyphs' spans: sorted by entry, overlapping ones merged.
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(),
            [](const Span& x, const Span& y) { return x.enter.t < y.enter.t; });
  std::size_t kept = first;
  for (std::size_t i = first + 1; i < out.size(); ++i) {
    if (out[i].enter.t <= out[kept].exit.t) {
      if (out[i].exit.t > out[kept].exit.t) out[kept].exit = out[i].exit;
    } else {
      out[++kept] = out[i];
    }
  }
  out.resize(kept + 1);
}

std::optional<Hit> Text::intersect(const Ray& ray, double t_min, double t_max) const {
  // Through each glyph's spans, so that a crossing counts only where the inside changes. Not
  // united: POV-Ray's text is a union, whose nearest hit is the nearest of any of its
  // objects, so a glyph's wall inside another glyph is hit (and shows through a transparent
  // text) as in POV-Ray. An inverted union is the intersection of the glyphs' complements,
  // which has no inner surfaces: there, the united spans.
  thread_local SpanList spans;
  spans.clear();
  glyphs_spans(object_ray(ray), spans, inverted());
  std::optional<Hit> best;
  for (const Span& s : spans)
    for (const SpanEnd* e : {&s.enter, &s.exit})
      if (e->t > t_min && e->t < t_max && (!best || e->t < best->t)) best = Hit{e->t, this, e->part};  // all surfaces
  return best;
}

Vec3 Text::object_normal(const Vec3& p, std::int32_t part) const {
  const auto walls = static_cast<std::int32_t>(curves_.size());
  if (part >= walls) return (part - walls) % 2 == 0 ? Vec3(0, 0, -1) : Vec3(0, 0, 1);
  const Curve& c = curves_[static_cast<std::size_t>(part)];
  const double s = c.c.nearest(p.x, p.y);
  const double tx = PlaneCurve::slope(c.c.u, s), ty = PlaneCurve::slope(c.c.v, s);
  const Vec3 n(ty, -tx, 0);
  if (length_squared(n) == 0) return {1, 0, 0};
  // Outward: TrueType fixes the contours' direction, but not every font keeps the rule, so
  // ask which side is solid.
  const Vec3 step = normalize(n) * (1e-7 * std::max(1.0, max_component(abs(p))));
  const Vec3 q = p + step;
  return in_glyph(glyphs_[static_cast<std::size_t>(c.glyph)], q.x, q.y) ? -n : n;
}

bool Text::object_inside(const Vec3& p) const {
  if (!(p.z >= z_lo_ && p.z <= z_hi_)) return false;
  for (const GlyphRange& g : glyphs_)
    if (in_glyph(g, p.x, p.y)) return true;
  return false;
}

}  // namespace solidray
