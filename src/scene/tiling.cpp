// The tiling pattern: see tiling.hpp. This file holds the evaluator (find the tile that holds
// the point, then its distance to the tile's edges) and, below it, the measured geometry of
// every tiling.

#include "scene/tiling.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <numbers>
#include <utility>
#include <vector>

namespace solidray {

namespace {

struct Point2 {
  double x, z;
};

constexpr double pi = std::numbers::pi;

constexpr int max_edges = 12;  // dodecagons
constexpr int max_tiles = 24;  // per period cell

// A convex tile as the intersection of half-planes n·q ≤ c (n the unit outward normal of an
// edge), so c − n·q is the distance from q to that edge's line and the smallest of them,
// over the edges, the distance to the boundary for a point inside (negative outside). Each
// distance is kept divided by its edge's bevel width (scale = 1/width), so that the smallest
// scaled distance, clamped to 1, is the ramp of the value.
// (cu, cw) is its centre in lattice coordinates, inside [0, 1)², and (eu, ew) how far its
// vertices reach from there: the lattice offsets worth trying for a point follow from them.
struct Tile {
  int kind = 0;
  int edges = 0;
  std::array<double, max_edges> nx{}, nz{}, c{}, scale{};
  double cu = 0, cw = 0, eu = 0, ew = 0;
};

struct Tiling {
  bool drawn = false;
  Point2 a{1, 0}, b{0, 1};        // the periods
  Point2 inv_u{1, 0}, inv_w{0, 1};  // rows of the inverse: u = inv_u·q, w = inv_w·q
  int kinds = 1;
  double bevel = 0.5;  // the smallest inradius among the tiles: the usual bevel width
  int count = 0;
  std::array<Tile, max_tiles> tiles{};
};

// One tile as written in the table below: its kind, its vertices in either turning sense,
// and bevel widths other than the tiling's for the edges whose outward normals point at the
// given angles (degrees from +x towards +z).
struct EdgeWidth {
  int normal_degrees;
  double width;
};
struct TileSpec {
  int kind;
  std::vector<Point2> vertices;
  std::vector<EdgeWidth> widths = {};
};

// bevel_width > 0 replaces the smallest inradius as the tiling's bevel width.
Tiling make_tiling(Point2 a, Point2 b, int kinds, const std::vector<TileSpec>& specs, double bevel_width = 0) {
  Tiling t;
  t.drawn = true;
  t.a = a;
  t.b = b;
  t.kinds = kinds;
  const double det = a.x * b.z - a.z * b.x;
  t.inv_u = {b.z / det, -b.x / det};
  t.inv_w = {-a.z / det, a.x / det};
  auto lattice = [&](Point2 q) { return Point2{t.inv_u.x * q.x + t.inv_u.z * q.z, t.inv_w.x * q.x + t.inv_w.z * q.z}; };
  double bevel = 1e300;
  std::vector<std::array<double, max_edges>> widths;  // per edge; 0: the tiling's
  for (const TileSpec& spec : specs) {
    std::vector<Point2> v = spec.vertices;
    const std::size_t n = v.size();
    // Counter-clockwise (in x, z) so that (dz, −dx) along each edge points out.
    double area2 = 0;
    for (std::size_t i = 0; i < n; ++i) area2 += v[i].x * v[(i + 1) % n].z - v[(i + 1) % n].x * v[i].z;
    if (area2 < 0) std::reverse(v.begin(), v.end());
    // The vertex average: the centre of every tile here (regular polygons, rectangles,
    // rhombs), from which the inradius is the distance to the nearest edge line.
    Point2 centre{0, 0};
    for (const Point2& q : v) centre = {centre.x + q.x / n, centre.z + q.z / n};
    // Move the tile by whole periods so that its centre lies in the cell [0, 1)².
    const Point2 cl = lattice(centre);
    const double su = std::floor(cl.x), sw = std::floor(cl.z);
    const Point2 shift{su * a.x + sw * b.x, su * a.z + sw * b.z};
    for (Point2& q : v) q = {q.x - shift.x, q.z - shift.z};
    centre = {centre.x - shift.x, centre.z - shift.z};
    Tile tile;
    tile.kind = spec.kind;
    tile.edges = static_cast<int>(n);
    double inradius = 1e300;
    std::array<double, max_edges> width{};
    for (std::size_t i = 0; i < n; ++i) {
      const Point2 p0 = v[i], p1 = v[(i + 1) % n];
      const double dx = p1.x - p0.x, dz = p1.z - p0.z, len = std::hypot(dx, dz);
      tile.nx[i] = dz / len;
      tile.nz[i] = -dx / len;
      tile.c[i] = tile.nx[i] * p0.x + tile.nz[i] * p0.z;
      const double degrees = std::atan2(tile.nz[i], tile.nx[i]) * 180 / pi;
      for (const EdgeWidth& ew : spec.widths)
        if (std::abs(std::remainder(degrees - ew.normal_degrees, 360.0)) < 1e-6) width[i] = ew.width;
      inradius = std::min(inradius, tile.c[i] - (tile.nx[i] * centre.x + tile.nz[i] * centre.z));
    }
    const Point2 cc = lattice(centre);
    tile.cu = cc.x;
    tile.cw = cc.z;
    for (const Point2& q : v) {
      const Point2 ql = lattice(q);
      tile.eu = std::max(tile.eu, std::abs(ql.x - cc.x));
      tile.ew = std::max(tile.ew, std::abs(ql.z - cc.z));
    }
    bevel = std::min(bevel, inradius);
    widths.push_back(width);
    t.tiles[t.count++] = tile;
  }
  if (bevel_width > 0) bevel = bevel_width;
  for (int i = 0; i < t.count; ++i)
    for (int e = 0; e < t.tiles[i].edges; ++e) t.tiles[i].scale[e] = 1 / (widths[i][e] > 0 ? widths[i][e] : bevel);
  t.bevel = bevel;
  return t;
}

// Shapes for the table.
std::vector<Point2> rect(double x0, double z0, double x1, double z1) { return {{x0, z0}, {x1, z0}, {x1, z1}, {x0, z1}}; }

// A regular n-gon of circumradius r about (cx, cz), its first vertex at angle a0 from +x.
std::vector<Point2> regular(int n, double cx, double cz, double r, double a0) {
  std::vector<Point2> v;
  for (int i = 0; i < n; ++i) {
    const double a = a0 + 2 * std::numbers::pi * i / n;
    v.push_back({cx + r * std::cos(a), cz + r * std::sin(a)});
  }
  return v;
}

constexpr double s3 = std::numbers::sqrt3;
constexpr double h = s3 / 2;  // the height of an equilateral triangle of side 1

// The triangles of side 1 of the triangular lattice (edges along x and at ±60°, corners at
// the integers of the x axis) that lie in no hexagon of side 1 about the points `hexagon` +
// the periods: one copy of each, up-pointing ones of kind `up`, down-pointing ones `down`.
std::vector<TileSpec> lattice_triangles_outside(Point2 a, Point2 b, Point2 hexagon, int up, int down) {
  const double det = a.x * b.z - a.z * b.x;
  std::vector<TileSpec> out;
  for (int j = -12; j <= 12; ++j) {
    for (int i = -12; i <= 12; ++i) {
      const double x0 = i + 0.5 * (j & 1), z0 = j * h;
      for (bool pointing_up : {true, false}) {
        std::vector<Point2> v = pointing_up ? std::vector<Point2>{{x0, z0}, {x0 + 1, z0}, {x0 + 0.5, z0 + h}}
                                            : std::vector<Point2>{{x0 + 0.5, z0 + h}, {x0 + 1.5, z0 + h}, {x0 + 1, z0}};
        const double cx = (v[0].x + v[1].x + v[2].x) / 3, cz = (v[0].z + v[1].z + v[2].z) / 3;
        const double u = (cx * b.z - cz * b.x) / det, w = (a.x * cz - a.z * cx) / det;
        if (!(u >= 0 && u < 1 && w >= 0 && w < 1)) continue;  // one copy: centre in the cell
        bool in_hexagon = false;
        for (int du = -3; du <= 3; ++du)
          for (int dw = -3; dw <= 3; ++dw)
            in_hexagon |= std::hypot(cx - hexagon.x - du * a.x - dw * b.x, cz - hexagon.z - du * a.z - dw * b.z) < 0.9;
        if (!in_hexagon) out.push_back({pointing_up ? up : down, v});
      }
    }
  }
  return out;
}

// The measured tilings, numbered as POV-Ray numbers them. Every edge is 1 long unless said.
std::array<Tiling, 28> make_tilings() {
  std::array<Tiling, 28> t{};
  // 1: unit squares, corners on the integers.
  t[1] = make_tiling({1, 0}, {0, 1}, 1, {{0, rect(0, 0, 1, 1)}});
  // 2: hexagons of side 1 with two corners on the x axis, one corner at the origin.
  t[2] = make_tiling({1.5, h}, {0, s3}, 1, {{0, regular(6, -1, 0, 1, 0)}});
  // 3: triangles with edges along x (at z = j·h), corners at the integers of the x axis;
  // those pointing up (+z) are kind 0, those pointing down kind 1.
  t[3] = make_tiling({1, 0}, {0.5, h}, 2, {{1, {{0, 0}, {0.5, h}, {-0.5, h}}}, {0, {{-0.5, h}, {0.5, h}, {0, s3}}}});
  // 4: 60° rhombs all alike, two of triangle 3's triangles each (their long diagonals
  // along +x tilted 30° down).
  t[4] = make_tiling({1, 0}, {0.5, h}, 1, {{0, {{-0.5, -h}, {0.5, -h}, {1, 0}, {0, 0}}}});
  // 5: the same rhombs in three directions, three to a hexagon (a cube seen along its
  // diagonal); one kind per direction.
  t[5] = make_tiling({1.5, h}, {0, s3}, 3,
                     {{0, {{0, 0}, {1, 0}, {1.5, h}, {0.5, h}}},
                      {1, {{0, 0}, {0.5, h}, {0, s3}, {-0.5, h}}},
                      {2, {{-1, 0}, {0, 0}, {-0.5, h}, {-1.5, h}}}});
  // 6: 2 × 1 bricks, horizontal ones (kind 0) and upright ones (kind 1) in a staircase.
  t[6] = make_tiling({1, 1}, {-3, 1}, 2, {{1, rect(0, 0, 1, 2)}, {0, rect(1, 0, 3, 1)}});
  // 7: octagons (kind 1) about the points (i, j)·(1 + √2) and squares (kind 0) turned 45°
  // between them.
  {
    const double period = 1 + std::numbers::sqrt2, c = period / 2;
    t[7] = make_tiling({period, 0}, {0, period}, 2,
                       {{1, regular(8, 0, 0, 0.5 / std::sin(pi / 8), pi / 8)},
                        {0, regular(4, c, c, std::numbers::sqrt2 / 2, 0)}});
  }
  // 8: rows of unit squares (kind 2) between rows of triangles, pointing up (kind 0) and down
  // (kind 1); each square row is shifted by ½ from the one below.
  t[8] = make_tiling({1, 0}, {0.5, 1 + h}, 3,
                     {{2, rect(0, 0, 1, 1)}, {0, {{0, 1}, {1, 1}, {0.5, 1 + h}}}, {1, {{1, 1}, {1.5, 1 + h}, {0.5, 1 + h}}}});
  // 9: hexagons (kind 2) with triangles between them pointing up (kind 0) and down (kind 1),
  // two triangles round each hexagon corner.
  t[9] = make_tiling({2, 0}, {1, s3}, 3,
                     {{0, {{-1, 0}, {0, 0}, {-0.5, h}}}, {1, {{-1, s3}, {0, s3}, {-0.5, h}}}, {2, regular(6, 0.5, h, 1, 0)}});
  // 10: unit squares in rows, each row shifted by ½.
  t[10] = make_tiling({1, 0}, {0.5, 1}, 1, {{0, rect(0, 0, 1, 1)}});
  // 11: unit squares (kind 0) each ringed by two horizontal (kind 1) and two upright
  // (kind 2) 2 × 1 bricks, in a 3 × 3 period.
  t[11] = make_tiling({3, 0}, {0, 3}, 3,
                      {{0, rect(1, 1, 2, 2)},
                       {1, rect(1, 0, 3, 1)},
                       {1, rect(0, 2, 2, 3)},
                       {2, rect(2, 1, 3, 3)},
                       {2, rect(0, 0, 1, 2)}});
  // 12: unit squares (kind 0) on a 3 × 3 grid; between them 2 × 4 blocks of four
  // upright bricks (kind 2) and 4 × 2 blocks of four horizontal ones (kind 1), alternating.
  t[12] = make_tiling({3, 3}, {3, -3}, 3,
                      {{0, rect(1, 1, 2, 2)},
                       {0, rect(1, -2, 2, -1)},
                       {2, rect(-1, 0, 0, 2)},
                       {2, rect(-1, -2, 0, 0)},
                       {2, rect(0, 0, 1, 2)},
                       {2, rect(0, -2, 1, 0)},
                       {1, rect(1, 0, 3, 1)},
                       {1, rect(1, -1, 3, 0)},
                       {1, rect(3, 0, 5, 1)},
                       {1, rect(3, -1, 5, 0)}});
  // 13: squares of side √2 (kind 0) on a 2√2 grid; between them isosceles trapezoids of
  // height √2/2 with 45° ends, in pairs back to back: the pairs between squares side by side
  // (kind 2) upright, the others (kind 1) lying, four trapezoid corners meeting at each
  // point of the grid (i, j)·2√2. The lying ones come first: on a diagonal edge, where an
  // upright and a lying trapezoid meet, POV-Ray's value is more often the lying one's (its
  // choice there follows rounding; a render's pixels exactly on those edges still differ).
  // 14: the same, each trapezoid of a pair its own kind: upright left 0 and right 1, lying
  // upper 2 and lower 3; the squares are kind 4.
  {
    const double r = std::numbers::sqrt2 / 2, period = 4 * r;
    for (int n : {13, 14}) {
      const bool five = n == 14;
      t[n] = make_tiling({period, 0}, {0, period}, five ? 5 : 3,
                         {{five ? 4 : 0, rect(r, r, 3 * r, 3 * r)},
                          {five ? 2 : 1, {{0, 0}, {r, r}, {3 * r, r}, {period, 0}}},
                          {five ? 3 : 1, {{0, 0}, {period, 0}, {3 * r, -r}, {r, -r}}},
                          {five ? 0 : 2, {{0, 0}, {0, period}, {-r, 3 * r}, {-r, r}}},
                          {five ? 1 : 2, {{0, 0}, {r, r}, {r, 3 * r}, {0, period}}}});
    }
  }
  // 15: unit squares (kind 0) and 2 × 2 squares (kind 1), the Pythagorean tiling.
  t[15] = make_tiling({2, 1}, {-1, 2}, 2, {{0, rect(0, 0, 1, 1)}, {1, rect(-2, 0, 0, 2)}});
  // 16: hexagons (kind 2, two corners on the x axis, one about (−1, 0)), a unit square on
  // each hexagon edge (kind 0) and triangles (kind 1) between the squares: 3.4.6.4.
  // 17: the same with the squares' kind by direction (their outward normal from the hexagon
  // at 90° or 270°: 0, 30° or 210°: 1, 150° or 330°: 2), the triangles' by direction (a
  // corner towards the hexagon at 60°, 180° or 300°: 3; at 0°, 120° or 240°: 4), hexagons 5.
  {
    const double period = 1 + s3;
    for (int n : {16, 17}) {
      const bool six = n == 17;
      std::vector<TileSpec> tiles = {{six ? 5 : 2, regular(6, -1, 0, 1, 0)}};
      for (auto [degrees, kind] : {std::pair{30, 1}, {90, 0}, {150, 2}}) {
        const double a = degrees * pi / 180, d = h + 0.5;
        tiles.push_back({six ? kind : 0, regular(4, -1 + d * std::cos(a), d * std::sin(a), std::numbers::sqrt2 / 2, a + pi / 4)});
      }
      for (auto [degrees, kind] : {std::pair{0, 4}, {60, 3}}) {
        const double a = degrees * pi / 180, r = 1 / s3;  // the triangle's circumradius
        const double vx = -1 + std::cos(a), vz = std::sin(a);  // the hexagon corner it touches
        tiles.push_back({six ? kind : 1, regular(3, vx + r * std::cos(a), vz + r * std::sin(a), r, a + pi)});
      }
      t[n] = make_tiling({period * h, period / 2}, {0, period}, six ? 6 : 3, tiles);
    }
  }
  // 18: basket weave: 2 × 2 blocks of two bricks, upright (kind 1) where ⌊x/2⌋ + ⌊z/2⌋ is
  // even, lying (kind 0) where it is odd.
  t[18] = make_tiling({2, 2}, {2, -2}, 2,
                      {{1, rect(0, 0, 1, 2)}, {1, rect(1, 0, 2, 2)}, {0, rect(2, 0, 4, 1)}, {0, rect(2, 1, 4, 2)}});
  // 19, 20: the two mirror images of the snub hexagonal tiling 3.3.3.3.6: hexagons (kind 2)
  // at (−1, 0) (19) or (½, −h) (20) plus periods of length √7, all other triangles of
  // triangle 3's lattice pointing up (kind 0) or down (kind 1).
  for (int n : {19, 20}) {
    const Point2 a = n == 19 ? Point2{2, s3} : Point2{2, -s3}, b = n == 19 ? Point2{2.5, -h} : Point2{0.5, 3 * h};
    const Point2 centre = n == 19 ? Point2{-1, 0} : Point2{0.5, -h};
    std::vector<TileSpec> tiles = {{2, regular(6, centre.x, centre.z, 1, 0)}};
    for (TileSpec& tri : lattice_triangles_outside(a, b, centre, 0, 1)) tiles.push_back(tri);
    t[n] = make_tiling(a, b, 3, tiles);
  }
  // 21: the snub square tiling 3.3.4.3.4: about the origin two triangles back to back on the
  // edge x = 0, |z| ≤ ½, pointing +x (kind 0) and −x (kind 2); above and below them triangles
  // pointing down (kind 1) and up (kind 3); squares to the upper right (kind 4) and upper
  // left (kind 5).
  {
    const double p = (1 + s3) / 2;
    t[21] = make_tiling({p, p}, {p, -p}, 6,
                        {{0, {{0, -0.5}, {0, 0.5}, {h, 0}}},
                         {2, {{0, -0.5}, {0, 0.5}, {-h, 0}}},
                         {1, {{0, 0.5}, {0.5, 0.5 + h}, {-0.5, 0.5 + h}}},
                         {3, {{0, -0.5}, {0.5, -0.5 - h}, {-0.5, -0.5 - h}}},
                         {4, {{0, 0.5}, {h, 0}, {h + 0.5, h}, {0.5, 0.5 + h}}},
                         {5, {{0, 0.5}, {-0.5, 0.5 + h}, {-0.5 - h, h}, {-h, 0}}}});
  }
  // 22: the truncated hexagonal tiling 3.12.12: dodecagons (kind 2, edges facing ±x and ±z)
  // about (0, ½ − (2 + √3)/2) plus periods of 2 + √3, triangles pointing up (kind 0) and
  // down (kind 1) between them. POV-Ray bevels the dodecagon's edges facing +x, −x and −z
  // over 1/3 instead of the triangles' inradius (measured; not symmetric, as its renders are
  // not).
  {
    const double period = 2 + s3, apothem = period / 2, r = 1 / s3;
    t[22] = make_tiling({period, 0}, {period / 2, period * h}, 3,
                        {{2, regular(12, 0, 0.5 - apothem, apothem / std::cos(pi / 12), pi / 12), {{0, 1.0 / 3}, {180, 1.0 / 3}, {270, 1.0 / 3}}},
                         {0, regular(3, 0, 0.5 + r / 2, r, pi / 2)},
                         {1, regular(3, period / 2, -r / 2, r, -pi / 2)}});
  }
  // 23: the truncated trihexagonal tiling 4.6.12: dodecagons (kind 2, edges facing ±x and
  // ±z) about (0, ½ − (2 + √3)/2), hexagons (kind 0, corners on the x axis) across their
  // edges facing 90° and 30° (and the periods' copies), unit squares (kind 1) across those
  // facing 0°, 60° and 120°.
  // 24: the same with the squares' kind by direction (0°: 1, 60°: 2, 120°: 3), dodecagons 4.
  for (int n : {23, 24}) {
    const bool five = n == 24;
    const double apothem = 1 + h, period = 2 * (apothem + 0.5), cz = 0.5 - apothem;
    auto at = [&](int degrees, double r) {
      return Point2{r * std::cos(degrees * pi / 180), cz + r * std::sin(degrees * pi / 180)};
    };
    std::vector<TileSpec> tiles = {{five ? 4 : 2, regular(12, 0, cz, apothem / std::cos(pi / 12), pi / 12)}};
    for (int degrees : {90, 30}) {
      const Point2 c = at(degrees, apothem + h);
      tiles.push_back({0, regular(6, c.x, c.z, 1, 0)});
    }
    for (auto [degrees, kind] : {std::pair{0, 1}, {60, 2}, {120, 3}}) {
      const Point2 c = at(degrees, apothem + 0.5);
      tiles.push_back({five ? kind : 1, regular(4, c.x, c.z, std::numbers::sqrt2 / 2, degrees * pi / 180 + pi / 4)});
    }
    t[n] = make_tiling({period, 0}, {period / 2, period * h}, five ? 5 : 3, tiles);
  }
  return t;
}

// Built on first use (1.7 million instructions, which a scene without tilings should not pay
// at start-up); after that each use costs one check of the guard.
const std::array<Tiling, 28>& tilings() {
  static const std::array<Tiling, 28> t = make_tilings();
  return t;
}

// The pavements drawn so far, by number of sides and of tiles: one kind, the value
// 1 − min(1, d/w) (measured as the tilings were). Single cells: triangles as tiling 3's (w
// their inradius 1/(2√3)), unit squares as tiling 1's (w = ½), hexagons of side 1 with two
// corners on the x axis about (1, 0) plus tiling 2's periods, bevelled over 1/(2√3) too (not
// their inradius h: a flat 0 inside). Two cells: 60° rhombs (0, 0), (1, 0), (½, h), (−½, h)
// bevelled over 1/(2√3), upright 1 × 2 dominoes [0, 1] × [0, 2] in columns over ½.
std::array<std::array<Tiling, 3>, 7> make_pavements() {
  std::array<std::array<Tiling, 3>, 7> t{};
  t[3][1] = make_tiling({1, 0}, {0.5, h}, 1, {{0, {{0, 0}, {0.5, h}, {-0.5, h}}}, {0, {{-0.5, h}, {0.5, h}, {0, s3}}}});
  t[4][1] = make_tiling({1, 0}, {0, 1}, 1, {{0, rect(0, 0, 1, 1)}});
  t[6][1] = make_tiling({1.5, h}, {0, s3}, 1, {{0, regular(6, 1, 0, 1, 0)}}, 1 / (2 * s3));
  t[3][2] = make_tiling({1, 0}, {0.5, h}, 1, {{0, {{0, 0}, {1, 0}, {0.5, h}, {-0.5, h}}}}, 1 / (2 * s3));
  t[4][2] = make_tiling({1, 0}, {0, 2}, 1, {{0, rect(0, 0, 1, 2)}});
  return t;
}

const std::array<std::array<Tiling, 3>, 7>& pavements() {
  static const std::array<std::array<Tiling, 3>, 7> t = make_pavements();
  return t;
}

// The value of tiling t at p: find the tile that holds the point, then its bevel ramp.
double value_in(const Tiling& t, const Vec3& p);

}  // namespace

bool tiling_supported(int n) { return n >= 1 && n <= 27 && tilings()[n].drawn; }

double tiling_value(int n, const Vec3& p) { return tiling_supported(n) ? value_in(tilings()[n], p) : 0.5; }

bool pavement_supported(int sides, int tiles) {
  return (sides == 3 || sides == 4 || sides == 6) && tiles >= 1 && tiles <= 2 && pavements()[sides][tiles].drawn;
}

double pavement_value(int sides, int tiles, const Vec3& p) {
  return pavement_supported(sides, tiles) ? value_in(pavements()[sides][tiles], p) : 0.5;
}

namespace {

double value_in(const Tiling& t, const Vec3& p) {
  // The point's cell and its position q inside it (lattice coordinates in [0, 1)²), so that
  // far from the origin the distances keep their precision.
  const double u = t.inv_u.x * p.x + t.inv_u.z * p.z, w = t.inv_w.x * p.x + t.inv_w.z * p.z;
  const double fu = std::floor(u), fw = std::floor(w);
  const double qx = p.x - fu * t.a.x - fw * t.b.x, qz = p.z - fu * t.a.z - fw * t.b.z;
  const double qu = u - fu, qw = w - fw;
  // The holding tile is one whose copy, moved by a whole period (du, dw) with the tile's
  // reach on each side of its centre, can contain q; the copy whose smallest distance to an
  // edge line is largest (positive inside) wins, which also settles points on an edge.
  double best = -1e300;
  int kind = 0;
  for (int i = 0; i < t.count; ++i) {
    const Tile& tile = t.tiles[i];
    const int u0 = static_cast<int>(std::ceil(qu - tile.cu - tile.eu)), u1 = static_cast<int>(std::floor(qu - tile.cu + tile.eu));
    const int w0 = static_cast<int>(std::ceil(qw - tile.cw - tile.ew)), w1 = static_cast<int>(std::floor(qw - tile.cw + tile.ew));
    for (int du = u0; du <= u1; ++du) {
      for (int dw = w0; dw <= w1; ++dw) {
        const double x = qx - du * t.a.x - dw * t.b.x, z = qz - du * t.a.z - dw * t.b.z;
        double d = 1e300;
        for (int e = 0; e < tile.edges; ++e) d = std::min(d, (tile.c[e] - (tile.nx[e] * x + tile.nz[e] * z)) * tile.scale[e]);
        if (d > best) {
          best = d;
          kind = tile.kind;
        }
      }
    }
    if (best > 0) break;  // inside: tiles do not overlap
  }
  const double ramp = std::min(1.0, std::max(0.0, best));
  return (kind + 1 - ramp) / t.kinds;
}

}  // namespace

int tiling_tiles_holding(int n, double x, double z, double margin) {
  if (!tiling_supported(n)) return 0;
  const Tiling& t = tilings()[n];
  const double u = t.inv_u.x * x + t.inv_u.z * z, w = t.inv_w.x * x + t.inv_w.z * z;
  const double fu = std::floor(u), fw = std::floor(w);
  int holding = 0;
  for (int i = 0; i < t.count; ++i) {
    const Tile& tile = t.tiles[i];
    for (double du = fu - 4; du <= fu + 4; ++du) {
      for (double dw = fw - 4; dw <= fw + 4; ++dw) {
        const double qx = x - du * t.a.x - dw * t.b.x, qz = z - du * t.a.z - dw * t.b.z;
        double d = 1e300;
        for (int e = 0; e < tile.edges; ++e) d = std::min(d, tile.c[e] - (tile.nx[e] * qx + tile.nz[e] * qz));
        if (d > margin) ++holding;
      }
    }
  }
  return holding;
}

}  // namespace solidray
