#pragma once

#include <cstdint>
#include <vector>

#include "geometry/plane_curve.hpp"
#include "geometry/shape.hpp"

namespace solidray {

// POV-Ray's text: glyph outlines in the x-y plane extruded along z between 0 and a
// thickness. Each glyph is a set of closed contours made of quadratic Bézier pieces (a
// TrueType outline; a straight piece has its control point anywhere on the chord). A glyph's
// region is taken by the even-odd rule, as POV-Ray takes it (not TrueType's nonzero rule:
// where two contours of a glyph overlap, POV-Ray's inside() is 0); the string is the union of its glyphs, as in
// POV-Ray, where a text object is a union of one object per character, so glyphs that
// overlap (tight kerning, a negative offset) stay solid where they overlap. Like POV-Ray's
// union, intersect() keeps the walls of a glyph inside another (its nearest hit is the
// nearest of any glyph); spans() are the united solid, as for solidray's CSG unions.
//
// Exact: a ray meets a glyph's side wall where a curve point lies on the plane that holds
// the ray and is parallel to z, a·x(s) + b·y(s) + c = 0, a quadratic in the piece's
// parameter s; it meets the caps at z = 0 and z = thickness where the point lies in the
// region. The region test counts crossings of a ray towards +x with the pieces, which are
// split where y turns so that each is monotone in y: a piece then crosses a height at most
// once, and counting it on the half-open y range [min, max) counts a contour's vertices
// exactly once.
class Text final : public TransformedShape {
 public:
  // A quadratic Bézier piece: from (x0, y0) to (x2, y2), controlled by (x1, y1).
  struct Piece {
    double x0, y0, x1, y1, x2, y2;
  };
  using Glyph = std::vector<Piece>;

  // Glyphs without pieces are dropped. A glyph whose pieces all have zero length (a space,
  // placed as one point by the text's layout) is no surface but marks its place in bounds(),
  // as in POV-Ray, whose max_extent of "A " reaches the space's origin. `thickness` may be
  // negative (z from thickness to 0) but not zero.
  Text(const std::vector<Glyph>& glyphs, double thickness, const Transform& world_from_object = {},
       bool inverted = false);

  Bounds3 bounds() const override;
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;

  std::size_t glyph_count() const { return glyphs_.size(); }

 protected:
  Vec3 object_normal(const Vec3& p, std::int32_t part) const override;
  bool object_inside(const Vec3& p) const override;
  void object_spans(const Ray& object_ray, SpanList& out) const override;

 private:
  // A y-monotone piece as polynomials in s ∈ [0, 1] (PlaneCurve with u = x, v = y; the
  // cubic terms are zero), with its control points' x and y ranges.
  struct Curve {
    PlaneCurve c;
    double lo_x, hi_x, lo_y, hi_y;
    double y_start, y_end;  // y at s = 0 and s = 1
    std::int32_t glyph;
  };
  struct GlyphRange {
    std::int32_t first, count;  // its curves
    double lo_x, hi_x, lo_y, hi_y;
  };
  // Parts: a wall is its curve's index; glyph g's caps are front_part(g) (z = z_lo) and
  // front_part(g) + 1 (z = z_hi).
  std::int32_t front_part(std::size_t g) const { return static_cast<std::int32_t>(curves_.size() + 2 * g); }
  bool in_glyph(const GlyphRange& g, double x, double y) const;
  void glyph_spans(const GlyphRange& g, const Ray& r, SpanList& out) const;
  // Every glyph's spans; united into ordered, disjoint spans if `unite`, else glyph after
  // glyph.
  void glyphs_spans(const Ray& r, SpanList& out, bool unite) const;

  std::vector<Curve> curves_;
  std::vector<GlyphRange> glyphs_;
  double z_lo_, z_hi_;
  Bounds3 marks_;  // the places of glyphs without area (x, y; z spans the thickness)
};

}  // namespace solidray
