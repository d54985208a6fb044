// The leading parameters of each object kind (sphere { <c>, r … }, box { <a>, <b> … }, CSG
// children, clipped_by) — what comes before the common object modifiers.

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <map>

#include "scene/parser_construction.hpp"
#include "scene/parser_impl.hpp"
#include "scene/parser_keywords.hpp"

namespace solidray {

bool is_shape_keyword(std::string_view w) {
  return w == "sphere" || w == "plane" || w == "box" || w == "cylinder" || w == "cone" || w == "disc" ||
         w == "quadric" || w == "torus" || w == "poly" || w == "cubic" || w == "quartic" || w == "polynomial" ||
         w == "triangle" || w == "smooth_triangle" || w == "mesh" || w == "mesh2" || w == "obj_mesh" ||
         w == "bicubic_patch" || w == "nurbs_patch" || w == "superellipsoid" || w == "isosurface" || w == "parametric" || w == "julia_fractal" || w == "blob" || w == "sor" || w == "sphere_sweep" || w == "ovus" || w == "lemon" || w == "prism" || w == "lathe" || w == "text" || w == "polygon" || w == "height_field" ||
         is_csg_keyword(w);
}

bool is_csg_keyword(std::string_view w) {
  return w == "union" || w == "merge" || w == "intersection" || w == "difference" || w == "light_group";
}

namespace {

// POV-Ray's A x² + B y² + C z² + D xy + E xz + F yz + G x + H y + I z + J as the symmetric
// matrix Q of xᵀQx with x = (x, y, z, 1): the mixed terms split evenly across Q's halves.
QuadricDesc quadric_from_povray(const Vec3& abc, const Vec3& def, const Vec3& ghi, double j) {
  QuadricDesc d;
  auto set = [&](int r, int c, double v) { d.q[4 * r + c] = d.q[4 * c + r] = v; };
  set(0, 0, abc.x);
  set(1, 1, abc.y);
  set(2, 2, abc.z);
  set(0, 1, def.x / 2);
  set(0, 2, def.y / 2);
  set(1, 2, def.z / 2);
  set(0, 3, ghi.x / 2);
  set(1, 3, ghi.y / 2);
  set(2, 3, ghi.z / 2);
  set(3, 3, j);
  return d;
}

// The position of x^i y^j z^k in POV-Ray's poly coefficient list (i descending, then j, then
// k; geometry/poly.hpp has the same rule and a test of it).
int poly_term_index(int order, int i, int j, int k) {
  int index = 0;
  for (int a = order; a > i; --a) index += (order - a + 1) * (order - a + 2) / 2;
  const int m = order - i;
  for (int b = m; b > j; --b) index += m - b + 1;
  return index + (m - j) - k;
}

constexpr int kMaxPolyOrder = 12;  // Poly::kMaxOrder: the Sturm solver's limit

}  // namespace

LatheDesc Parser::parse_lathe_parameters() {
  LatheDesc d;
  std::string spline = "linear_spline";
  const Where start = peek().where();
  while (peek()->is_word("linear_spline") || peek()->is_word("quadratic_spline") || peek()->is_word("cubic_spline") ||
         peek()->is_word("bezier_spline"))
    spline = next()->text;
  const Where count_at = peek().where();
  // Read like a vector component, so that `4 <0, 1>` (no comma) is not 4 < 0.
  const double n = scalar_of(parse_additive(), count_at, "a float for the number of points of the lathe");
  const int least = spline == "linear_spline" ? 2 : spline == "quadratic_spline" ? 3 : 4;
  if (n != std::floor(n) || n < least || n > 1e7)
    error(count_at, fmt::format("a {} lathe needs a whole number of points, at least {}", spline, least));
  std::vector<std::array<double, 2>> p;
  for (int i = 0; i < static_cast<int>(n); ++i) {
    accept(",");
    const Where at = peek().where();
    const Numeric v = parse_numeric("a point <r, y> of the lathe");
    if (v.is_scalar()) error(at, "a lathe's points are 2-D vectors <r, y>");
    p.push_back({v.component(0), v.component(1)});
  }
  while (accept_word("sturm"))
    if (starts_expression(peek())) parse_float("sturm");  // Sturm sequences are always used
  if (spline == "linear_spline") {
    for (std::size_t i = 0; i + 1 < p.size(); ++i) d.segments.push_back(PlaneCurve::line(p[i][0], p[i][1], p[i + 1][0], p[i + 1][1]));
  } else if (spline == "cubic_spline") {
    // Between the second point and the one before the last; the ends only set the slopes.
    for (std::size_t i = 1; i + 2 < p.size(); ++i) d.segments.push_back(PlaneCurve::catmull_rom({p[i - 1], p[i], p[i + 1], p[i + 2]}));
  } else if (spline == "bezier_spline") {
    if (p.size() % 4 != 0)
      error(count_at, "a bezier_spline lathe takes 4 points per segment: the count must be a multiple of 4");
    for (std::size_t i = 0; i < p.size(); i += 4) d.segments.push_back(PlaneCurve::bezier({p[i], p[i + 1], p[i + 2], p[i + 3]}));
  } else {
    // quadratic_spline: between the second point and the last; the first sets a slope.
    for (std::size_t i = 1; i + 1 < p.size(); ++i) d.segments.push_back(PlaneCurve::quadratic_spline({p[i - 1], p[i], p[i + 1]}));
  }
  return d;
}

SphereSweepDesc Parser::parse_sphere_sweep_parameters() {
  // sphere_sweep { linear_spline | b_spline | cubic_spline N, <c1>, r1, … [tolerance T] }: the
  // spline kind comes first and is required (as in POV-Ray 3.7).
  SphereSweepDesc d;
  const TokenRef kind = next();
  if (kind->is_word("linear_spline")) {
    d.kind = SphereSweep::Kind::linear_spline;
  } else if (kind->is_word("b_spline")) {
    d.kind = SphereSweep::Kind::b_spline;
  } else if (kind->is_word("cubic_spline")) {
    d.kind = SphereSweep::Kind::cubic_spline;
  } else {
    error_expected("linear_spline, b_spline or cubic_spline", kind);
  }
  const Where count_at = peek().where();
  // Read like a vector component, so that `4 <0, 1, 0>` (no comma) is not 4 < <…>.
  // POV-Ray truncates a fractional count (2.5 reads as 2).
  const double n = std::trunc(
      scalar_of(parse_additive(), count_at, "a float for the number of spheres of the sphere_sweep"));
  const int least = SphereSweep::minimum_spheres(d.kind);
  if (n > 1e7) error(count_at, "too many spheres for a sphere_sweep");
  // POV-Ray's own message for too few: "Too few modeling spheres for interpolation".
  if (n < least)
    error(count_at, fmt::format("too few spheres for a {} sphere_sweep: {} given, at least {} needed", kind->text,
                                static_cast<long long>(n), least));
  for (int i = 0; i < static_cast<int>(n); ++i) {
    accept(",");
    const Vec3 c = parse_vector("the centre of a sphere of the sphere_sweep");
    accept(",");
    const Where r_at = peek().where();
    // The radius too: `1 <2, 0, 0>` is a radius and the next centre, not a comparison.
    const double r = scalar_of(parse_additive(), r_at, "a float for the radius of a sphere of the sphere_sweep");
    // A negative radius is accepted, as by POV-Ray: the ball of radius |r| (the solid is where
    // |x − c(s)|² ≤ r(s)²).
    d.spheres.push_back({c, r});
  }
  // POV-Ray's self-shadowing depth; read (any value, as POV-Ray) and not needed by the exact roots.
  if (accept_word("tolerance")) d.tolerance = parse_float("the sphere_sweep's tolerance");
  return d;
}

PolygonDesc Parser::parse_polygon_parameters() {
  PolygonDesc d;
  const Where count_at = peek().where();
  // Read like a vector component, so that `4 <0, 0>` (no comma) is not 4 < 0.
  const double n = scalar_of(parse_additive(), count_at, "a float for the number of points of the polygon");
  // POV-Ray: "Polygon needs at least three points."
  if (n != std::floor(n) || n < 3 || n > 1e7) error(count_at, "a polygon needs a whole number of points, at least 3");
  std::vector<Vec3> points;
  for (int i = 0; i < static_cast<int>(n); ++i) {
    accept(",");
    points.push_back(parse_vector("a point of the polygon"));  // <x, y> is <x, y, 0>
  }
  // Sub-polygons, as POV-Ray reads them: one closes where its first point comes again (the
  // exact same vector), the next begins after it; the last closes itself with a warning.
  std::size_t first = 0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (i > first && points[i] == points[first]) {
      d.loops.emplace_back(points.begin() + static_cast<std::ptrdiff_t>(first), points.begin() + static_cast<std::ptrdiff_t>(i));
      first = i + 1;
      ++i;  // the point after a closing one starts the next sub-polygon
    }
  }
  if (first < points.size()) {
    warn(count_at, "the polygon is not closed (its last sub-polygon's first point does not come again): closing it");
    d.loops.emplace_back(points.begin() + static_cast<std::ptrdiff_t>(first), points.end());
  }
  return d;
}

PrismDesc Parser::parse_prism_parameters() {
  PrismDesc d;
  std::string spline = "linear_spline";
  const Where start = peek().where();
  while (true) {
    const TokenRef& t = peek();
    if (t->is_word("linear_spline") || t->is_word("quadratic_spline") || t->is_word("cubic_spline") ||
        t->is_word("bezier_spline")) {
      spline = next()->text;
    } else if (t->is_word("linear_sweep") || t->is_word("conic_sweep")) {
      d.conic = next()->is_word("conic_sweep");
    } else {
      break;
    }
  }
  d.height1 = parse_float("the prism's first height");
  accept(",");
  d.height2 = parse_float("the prism's second height");
  accept(",");
  const Where count_at = peek().where();
  // Read like a vector component, so that `4 <-1, 0>` (no comma) is not 4 < −1.
  const double n = scalar_of(parse_additive(), count_at, "a float for the number of points of the prism");
  if (n != std::floor(n) || n < 3 || n > 1e7) error(count_at, "a prism needs a whole number of points, at least 3");
  std::vector<Prism::Point> points;
  for (int i = 0; i < static_cast<int>(n); ++i) {
    accept(",");
    const Where at = peek().where();
    const Numeric v = parse_numeric("a point <x, z> of the prism");
    if (v.is_scalar()) error(at, "a prism's points are 2-D vectors <x, z>");
    points.push_back({v.component(0), v.component(1)});
  }
  while (true) {
    if (accept_word("open")) {
      d.open = true;
    } else if (accept_word("sturm")) {
      if (starts_expression(peek())) parse_float("sturm");  // the cubics are solved in closed form
    } else {
      break;
    }
  }
  if (d.height1 == d.height2) error(start, "a prism's two heights must differ");
  if (spline == "linear_spline") {
    // Sub-polygons: one closes where its first point comes again; the last closes itself.
    auto same = [](const Prism::Point& a, const Prism::Point& b) { return a.x == b.x && a.z == b.z; };
    auto edge = [&](const Prism::Point& a, const Prism::Point& b) {
      if (!same(a, b)) d.segments.push_back({a, b});
    };
    std::size_t first = 0, i = 1;
    while (i < points.size()) {
      edge(points[i - 1], points[i]);
      if (same(points[i], points[first])) {
        first = i + 1;
        i = first + 1;
      } else {
        ++i;
      }
    }
    if (first + 1 < points.size()) {
      warn(count_at, "the prism's last sub-prism is not closed (its first point does not come again): closing it");
      edge(points.back(), points[first]);
    }
    if (d.segments.empty()) error(count_at, "this prism's points enclose nothing");
  } else if (spline == "bezier_spline") {
    // Four points a segment: an end, two controls, the other end.
    if (points.size() % 4 != 0)
      error(count_at, "a bezier_spline prism takes 4 points per segment: the count must be a multiple of 4");
    for (std::size_t i = 0; i < points.size(); i += 4)
      d.segments.push_back({points[i], points[i + 1], points[i + 2], points[i + 3]});
  } else {
    // quadratic_spline: each sub-prism is a control point, then its start, …, its start
    // again; cubic_spline adds an end control point after that. A piece from one point to
    // the next takes its slopes from the points around it (POV-Ray's rules, fitted to
    // trace()); both become Bézier segments.
    const bool cubic = spline == "cubic_spline";
    auto same = [](const Prism::Point& a, const Prism::Point& b) { return a.x == b.x && a.z == b.z; };
    auto xy = [](const Prism::Point& q) { return std::array<double, 2>{q.x, q.z}; };
    auto add = [&](const PlaneCurve& c) {
      const auto b = c.bezier_points();
      d.segments.push_back({{b[0][0], b[0][1]}, {b[1][0], b[1][1]}, {b[2][0], b[2][1]}, {b[3][0], b[3][1]}});
    };
    std::size_t control = 0;  // the sub-prism's first control point
    while (control < points.size()) {
      const std::size_t first = control + 1;
      std::size_t end = first + 1;  // the start's repeat
      while (end < points.size() && !same(points[end], points[first])) ++end;
      if (end >= points.size() || (cubic && end + 1 >= points.size())) {
        // POV-Ray ignores it too ("Prism not closed").
        warn(count_at, fmt::format("the {} prism's sub-prism from point {} does not close (its start must come "
                                   "again{}); ignoring it",
                                   spline, first + 1, cubic ? ", then an end control point" : ""));
        break;
      }
      for (std::size_t i = first; i < end; ++i) {
        if (cubic)
          add(PlaneCurve::catmull_rom({xy(points[i - 1]), xy(points[i]), xy(points[i + 1]), xy(points[i + 2])}));
        else
          add(PlaneCurve::quadratic_spline({xy(points[i - 1]), xy(points[i]), xy(points[i + 1])}));
      }
      control = cubic ? end + 2 : end + 1;
    }
    if (d.segments.empty()) error(count_at, "this prism's points enclose nothing");
  }
  return d;
}

BlobDesc Parser::parse_blob_parameters() {
  BlobDesc d;
  // A component's own block after its leading numbers: transformations and the component's
  // texture, as an object's (a transformation moves the texture written before it; a second
  // `texture` is a layer over the first). Components without one show the blob's texture.
  auto component_modifiers = [&](Blob::Component& c, std::string_view kind) {
    std::optional<Texture> texture;
    bool has_texture_statement = false;
    auto own = [&]() -> Texture& {
      if (!texture) texture = default_texture();
      return *texture;
    };
    while (!accept("}")) {
      const TokenRef t = next();
      if (t->kind == TokenKind::identifier) {
        if (auto tr = parse_transform_item(t)) {
          c.placement = c.placement.then(*tr);
          if (texture) texture->move_with_object(*tr);
          continue;
        }
        const std::string_view w = t->text;
        if (w == "pigment") {
          parse_pigment_body(own().pigment);
          continue;
        }
        if (w == "finish") {
          parse_finish_body(own().finish);
          continue;
        }
        if (w == "normal") {
          parse_normal_body(own().normal);
          continue;
        }
        if (w == "texture") {
          Texture layer = default_texture();
          parse_texture_body(layer);
          if (has_texture_statement && texture) {
            add_texture_layer(*texture, layer);
          } else {
            texture = std::move(layer);
            has_texture_statement = true;
          }
          continue;
        }
      }
      error_expected(fmt::format("a transformation, texture or '}}' in the blob's {}", kind), t);
    }
    if (texture) {
      d.textures.resize(d.components.size());
      d.textures.push_back(std::move(texture));
    }
  };
  auto strength = [&](std::string_view kind) {
    accept(",");
    accept_word("strength");
    return parse_float(fmt::format("the strength of a blob {}", kind));
  };
  auto radius = [&](std::string_view kind) {
    const Where at = peek().where();
    const double r = parse_float(fmt::format("the radius of a blob {}", kind));
    if (!(r > 0)) error(at, fmt::format("the radius of a blob {} must be positive", kind));
    return r;
  };
  while (true) {
    const TokenRef& t = peek();
    if (t->is_word("threshold")) {
      next();
      const Where at = peek().where();
      d.threshold = parse_float("the blob's threshold");
      if (!(d.threshold > 0)) error(at, "the blob's threshold must be positive");
    } else if (t->is_word("sturm")) {
      next();
      d.sturm = starts_expression(peek()) ? parse_float("sturm") != 0 : true;
    } else if (t->is_word("hierarchy")) {
      next();  // POV-Ray's bounding hierarchy of the components: solidray's own is always on
      if (starts_expression(peek())) parse_float("hierarchy");
    } else if (t->is_word("sphere")) {
      next();
      expect("{", "'sphere' in a blob");
      Blob::Component c;
      c.a = parse_vector("the centre of a blob sphere");
      accept(",");
      c.radius = radius("sphere");
      c.strength = strength("sphere");
      component_modifiers(c, "sphere");
      d.components.push_back(std::move(c));
    } else if (t->is_word("cylinder")) {
      next();
      expect("{", "'cylinder' in a blob");
      Blob::Component c;
      c.cylinder = true;
      const Where ends = peek().where();
      c.a = parse_vector("an end of a blob cylinder");
      accept(",");
      c.b = parse_vector("an end of a blob cylinder");
      if (c.a == c.b) error(ends, "a blob cylinder's two ends are the same point");
      accept(",");
      c.radius = radius("cylinder");
      c.strength = strength("cylinder");
      component_modifiers(c, "cylinder");
      d.components.push_back(std::move(c));
    } else if (t->is_word("component")) {
      // POV-Ray 1's `component Strength, Radius, <Centre>`.
      next();
      Blob::Component c;
      c.strength = parse_float("the strength of a blob component");
      accept(",");
      c.radius = radius("component");
      accept(",");
      c.a = parse_vector("the centre of a blob component");
      d.components.push_back(std::move(c));
    } else {
      return d;
    }
  }
}

void Parser::parse_shape_parameters(TokenRef keyword, ObjectDesc& o) {
  const std::string_view w = keyword->text;
  // <c1, c2, …, cn>: exactly `count` numbers (a poly's coefficients).
  auto parse_coefficient_list = [&](int count, const std::string& what) {
    expect("<", what);
    std::vector<double> values;
    values.reserve(static_cast<std::size_t>(count));
    while (true) {
      // Like a vector literal's components: no relational operators, so '>' ends the list.
      const Where loc = peek().where();
      values.push_back(scalar_of(parse_additive(), loc, what));
      if (accept(",")) continue;
      if (peek()->is_symbol(">") || !starts_expression(peek())) break;  // commas are optional
    }
    const Where end = peek().where();
    expect(">", what);
    if (static_cast<int>(values.size()) != count)
      error(end, fmt::format("{} need {} numbers, but {} were given", what, count, values.size()));
    return values;
  };
  auto parse_triangle_parameters = [&](bool smooth) {
    TriangleDesc t;
    t.smooth = smooth;
    const char* name = smooth ? "smooth_triangle" : "triangle";
    t.a = parse_vector(fmt::format("the first {} corner", name));
    accept(",");
    if (smooth) {
      t.na = parse_vector("the first smooth_triangle normal");
      accept(",");
    }
    t.b = parse_vector(fmt::format("the second {} corner", name));
    accept(",");
    if (smooth) {
      t.nb = parse_vector("the second smooth_triangle normal");
      accept(",");
    }
    t.c = parse_vector(fmt::format("the third {} corner", name));
    if (smooth) {
      accept(",");
      t.nc = parse_vector("the third smooth_triangle normal");
    }
    return t;
  };
  if (w == "sphere") {
    SphereDesc s;
    s.centre = parse_vector("the sphere centre");
    accept(",");
    s.radius = parse_float("the sphere radius");
    o.primitive = s;
  } else if (w == "plane") {
    PlaneDesc p;
    p.normal = parse_vector("the plane normal");
    accept(",");
    p.distance = parse_float("the plane distance");
    o.primitive = p;
  } else if (w == "box") {
    BoxDesc b;
    b.corner1 = parse_vector("the first box corner");
    accept(",");
    b.corner2 = parse_vector("the second box corner");
    o.primitive = b;
  } else if (w == "cylinder") {
    CylinderDesc c;
    c.base = parse_vector("the cylinder base point");
    accept(",");
    c.cap = parse_vector("the cylinder cap point");
    accept(",");
    c.radius = parse_float("the cylinder radius");
    o.primitive = c;
  } else if (w == "cone") {
    ConeDesc c;
    c.base = parse_vector("the cone base point");
    accept(",");
    c.base_radius = parse_float("the cone base radius");
    accept(",");
    c.cap = parse_vector("the cone cap point");
    accept(",");
    c.cap_radius = parse_float("the cone cap radius");
    o.primitive = c;
  } else if (w == "disc") {
    DiscDesc d;
    d.centre = parse_vector("the disc centre");
    accept(",");
    d.normal = parse_vector("the disc normal");
    accept(",");
    d.radius = parse_float("the disc radius");
    if (accept(",")) d.hole_radius = parse_float("the disc hole radius");
    o.primitive = d;
  } else if (w == "quadric") {
    if (accept_word("matrix")) {
      // Extension: the notes' symmetric 4×4 matrix, row by row; only its symmetric part
      // matters to xᵀQx, so an asymmetric matrix is symmetrised.
      expect("<", "quadric matrix");
      QuadricDesc d;
      std::array<double, 16> m{};
      for (int i = 0; i < 16; ++i) {
        if (i > 0) expect(",", "a quadric matrix element", "the matrix has 16 elements, row by row");
        // Like a vector literal's components: no relational operators, so '>' ends the list.
        const Where loc = peek().where();
        m[i] = scalar_of(parse_additive(), loc, "a quadric matrix element");
      }
      expect(">", "the 16 quadric matrix elements");
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) d.q[4 * r + c] = 0.5 * (m[4 * r + c] + m[4 * c + r]);
      o.primitive = d;
    } else {
      const Vec3 abc = parse_vector("the quadric's <A, B, C>");
      accept(",");
      const Vec3 def = parse_vector("the quadric's <D, E, F>");
      accept(",");
      const Vec3 ghi = parse_vector("the quadric's <G, H, I>");
      accept(",");
      const double j = parse_float("the quadric's J");
      o.primitive = quadric_from_povray(abc, def, ghi, j);
    }
  } else if (w == "torus") {
    TorusDesc t;
    t.major = parse_float("the torus major radius");
    accept(",");
    t.minor = parse_float("the torus minor radius");
    o.primitive = t;
  } else if (w == "superellipsoid") {
    // superellipsoid { <e, n> }: both exponents positive (POV-Ray's order: e for the x-y
    // cross-sections, n along z).
    const Where at = peek().where();
    const Vec3 en = parse_vector("the superellipsoid's <e, n>");
    if (!(en.x > 0) || !(en.y > 0)) error(at, "the superellipsoid's exponents <e, n> must both be positive");
    o.primitive = SuperellipsoidDesc{en.x, en.y};
  } else if (w == "isosurface") {
    o.primitive = parse_isosurface_parameters();
  } else if (w == "parametric") {
    o.primitive = CopyOnWrite<ParametricDesc>(parse_parametric_parameters());
  } else if (w == "julia_fractal") {
    o.primitive = parse_julia_fractal_parameters();
  } else if (w == "blob") {
    o.primitive = parse_blob_parameters();
  } else if (w == "lathe") {
    o.primitive = parse_lathe_parameters();
  } else if (w == "prism") {
    o.primitive = parse_prism_parameters();
  } else if (w == "text") {
    o.primitive = parse_text_parameters();
  } else if (w == "polygon") {
    o.primitive = parse_polygon_parameters();
  } else if (w == "height_field") {
    o.primitive = parse_height_field_parameters(keyword);
  } else if (w == "lemon") {
    // lemon { <base>, base_radius, <cap>, cap_radius, inner_radius }: POV-Ray 3.7.1's syntax
    // (its `open` and `sturm` come with the object modifiers).
    LemonDesc d;
    d.base = parse_vector("the lemon's base point");
    accept(",");
    d.base_radius = parse_float("the lemon's base radius");
    accept(",");
    d.cap = parse_vector("the lemon's cap point");
    accept(",");
    d.cap_radius = parse_float("the lemon's cap radius");
    accept(",");
    d.inner_radius = parse_float("the lemon's inner radius");
    o.primitive = d;
  } else if (w == "ovus") {
    // ovus { bottom_radius, top_radius }: both positive (POV-Ray says "Ovus radii must be positive"
    // — checked in the builder like the other shapes' sizes).
    OvusDesc d;
    d.bottom_radius = parse_float("the ovus's bottom radius");
    accept(",");
    d.top_radius = parse_float("the ovus's top radius");
    o.primitive = d;
  } else if (w == "sphere_sweep") {
    o.primitive = parse_sphere_sweep_parameters();
  } else if (w == "sor") {
    // sor { n, <r0, y0>, … <r(n−1), y(n−1)> [open] [sturm] }
    SorDesc d;
    const Where at = peek().where();
    // Read like a vector component, so that `5 <0, 1>` (no comma) is not 5 < 0.
    const double n = scalar_of(parse_additive(), at, "a float for the number of points of the sor");
    if (n != std::floor(n) || n < 4 || n > 1e6) error(at, "a sor needs a whole number of points, at least 4");
    double last_y = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < static_cast<int>(n); ++i) {
      accept(",");
      const Where p_at = peek().where();
      const Numeric v = parse_numeric("a point <r, y> of the sor");
      if (v.is_scalar()) error(p_at, "a sor's points are 2-D vectors <r, y>");
      const Sor::Point p{v.component(0), v.component(1)};
      if (!(p.r >= 0)) error(p_at, "a sor's radii must not be negative");
      // POV-Ray's rule: the points the curve passes through (not the first and last) rise.
      if (i >= 2 && i + 1 < static_cast<int>(n) && !(p.y > last_y))
        error(p_at, "a sor's points must rise: each y above the one before (the first and last excepted)");
      last_y = p.y;
      d.points.push_back(p);
    }
    while (true) {
      if (accept_word("open")) {
        d.open = true;
      } else if (accept_word("sturm")) {
        d.sturm = starts_expression(peek()) ? parse_float("sturm") != 0 : true;
      } else {
        break;
      }
    }
    o.primitive = std::move(d);
  } else if (w == "poly" || w == "cubic" || w == "quartic") {
    PolyDesc p;
    if (w == "poly") {
      const Where at = peek().where();
      // Read like a vector component, so that `poly { 4 <…> }` (no comma) is not 4 < <…>.
      const double order = scalar_of(parse_additive(), at, "a float for the poly order");
      if (order != std::floor(order) || order < 2 || order > kMaxPolyOrder)
        error(at, fmt::format("the poly order must be a whole number from 2 to {}", kMaxPolyOrder));
      p.order = static_cast<int>(order);
      accept(",");
    } else {
      p.order = w == "cubic" ? 3 : 4;
    }
    const int count = (p.order + 1) * (p.order + 2) * (p.order + 3) / 6;
    p.coefficients = parse_coefficient_list(count, fmt::format("the {} coefficients", w));
    o.primitive = std::move(p);
  } else if (w == "polynomial") {
    // polynomial { N, xyz(i, j, k): c, … }: coefficients by exponent, the others zero.
    PolyDesc p;
    const Where at = peek().where();
    const double order = parse_float("the polynomial order");
    if (order != std::floor(order) || order < 2 || order > kMaxPolyOrder)
      error(at, fmt::format("the polynomial order must be a whole number from 2 to {}", kMaxPolyOrder));
    p.order = static_cast<int>(order);
    p.coefficients.assign(static_cast<std::size_t>((p.order + 1) * (p.order + 2) * (p.order + 3) / 6), 0.0);
    while (true) {
      accept(",");
      if (!accept_word("xyz")) break;
      expect("(", "xyz");
      const Where exponents = peek().where();
      double e[3];
      for (int n = 0; n < 3; ++n) {
        if (n > 0) expect(",", "an xyz exponent");
        e[n] = parse_float("an xyz exponent");
      }
      expect(")", "the xyz exponents");
      expect(":", "xyz(i, j, k)");
      const double c = parse_float("the xyz coefficient");
      for (double v : e)
        if (v != std::floor(v) || v < 0) error(exponents, "xyz exponents must be whole numbers ≥ 0");
      if (e[0] + e[1] + e[2] > p.order)
        error(exponents, fmt::format("xyz exponents add up to more than the order {}", p.order));
      p.coefficients[static_cast<std::size_t>(
          poly_term_index(p.order, static_cast<int>(e[0]), static_cast<int>(e[1]), static_cast<int>(e[2])))] = c;
    }
    o.primitive = std::move(p);
  } else if (w == "triangle" || w == "smooth_triangle") {
    o.primitive = parse_triangle_parameters(w == "smooth_triangle");
  } else if ((w == "mesh" || w == "mesh2") && peek()->kind == TokenKind::identifier &&
             !is_reserved_word(peek()->text)) {
    // mesh { DeclaredMesh modifiers } or mesh2 { DeclaredMesh modifiers }: a copy of a
    // declared mesh, as object { … } makes one (POV-Ray's mesh cameras name theirs so).
    const TokenRef& first = peek();
    const auto value = symbols_.find(first->text);
    const auto* declared = value ? value_as<SceneObject>(*value) : nullptr;
    const auto* mesh = declared ? std::get_if<ObjectDesc>(declared) : nullptr;
    if (!mesh || !std::holds_alternative<MeshDesc>(mesh->primitive)) {
      if (!value) error_undefined(next());
      error(first.where(), fmt::format("'{}' is not a mesh: 'mesh {{ Name … }}' needs a declared mesh", first->text));
    }
    next();
    const SourceLoc loc = o.loc;
    o = *mesh;
    o.loc = loc;
    return;
  } else if (w == "mesh") {
    // mesh { triangle { … } smooth_triangle { … } … [inside_vector <v>] [hierarchy b] modifiers }
    auto data = std::make_shared<MeshData>();
    bool any_smooth = false;
    std::size_t triangles = 0;
    // Textures of single triangles: one entry per declared texture name (a texture written
    // out in full gets an entry of its own), indexed per corner as a mesh2's texture_list.
    std::vector<Texture> textures;
    std::map<std::string, std::uint32_t> texture_by_name;
    auto triangle_texture = [&]() -> std::uint32_t {
      expect("{", "texture");
      const TokenRef first = peek();
      Texture entry = default_texture();
      if (first->kind == TokenKind::identifier && !is_reserved_word(first->text)) {
        const auto value = symbols_.find(first->text);
        if (const Texture* declared = value ? value_as<Texture>(*value) : nullptr) {
          next();
          if (accept("}")) {
            const auto [it, added] = texture_by_name.try_emplace(first->text, static_cast<std::uint32_t>(textures.size()));
            if (added) textures.push_back(*declared);
            return it->second;
          }
          entry = *declared;
        }
      }
      parse_texture_items(entry, "}");
      next();
      textures.push_back(std::move(entry));
      return static_cast<std::uint32_t>(textures.size() - 1);
    };
    // uv_vectors of single triangles: the triangles before the first one that has them get
    // the uv (0, 0), POV-Ray's for a triangle without.
    std::optional<std::uint32_t> zero_uv;
    bool any_triangle_texture = false, any_triangle_uv = false;
    auto uv_of_zero = [&] {
      if (!zero_uv) {
        zero_uv = static_cast<std::uint32_t>(data->uvs.size() / 2);
        data->uvs.insert(data->uvs.end(), {0.0f, 0.0f});
      }
      return *zero_uv;
    };
    while (peek()->kind == TokenKind::identifier) {
      const std::string& item = peek()->text;
      if (item == "triangle" || item == "smooth_triangle") {
        const TokenRef t = next();
        expect("{", item);
        const TriangleDesc tri = parse_triangle_parameters(t->text == "smooth_triangle");
        const auto base = static_cast<std::uint32_t>(data->vertex_count());
        for (const Vec3& v : {tri.a, tri.b, tri.c}) data->add_vertex(v);
        data->indices.insert(data->indices.end(), {base, base + 1, base + 2});
        if (tri.smooth) {
          const auto nbase = static_cast<std::uint32_t>(data->normals.size() / 3);
          for (const Vec3& n : {tri.na, tri.nb, tri.nc})
            data->normals.insert(data->normals.end(),
                                 {static_cast<float>(n.x), static_cast<float>(n.y), static_cast<float>(n.z)});
          data->normal_indices.insert(data->normal_indices.end(), {nbase, nbase + 1, nbase + 2});
          any_smooth = true;
        } else {
          data->normal_indices.insert(data->normal_indices.end(), {MeshData::flat, MeshData::flat, MeshData::flat});
        }
        ++triangles;
        std::array<std::uint32_t, 3> slots{MeshData::own_texture, MeshData::own_texture, MeshData::own_texture};
        bool has_uv = false;
        while (!accept("}")) {
          const TokenRef mod = next();
          if (mod->kind == TokenKind::identifier && mod->text == "texture") {
            slots.fill(triangle_texture());
          } else if (mod->kind == TokenKind::identifier && mod->text == "texture_list") {
            // texture_list { T1 T2 T3 }: a texture per corner, blended across the triangle.
            expect("{", "texture_list");
            for (std::uint32_t& slot : slots) {
              accept(",");
              const TokenRef name = next();
              const auto value = name->kind == TokenKind::identifier ? symbols_.find(name->text) : nullptr;
              const Texture* declared = value ? value_as<Texture>(*value) : nullptr;
              if (!declared) error_expected("a declared texture (texture_list of a mesh triangle)", name);
              const auto [it, added] = texture_by_name.try_emplace(name->text, static_cast<std::uint32_t>(textures.size()));
              if (added) textures.push_back(*declared);
              slot = it->second;
            }
            accept(",");
            expect("}", "texture_list");
          } else if (mod->kind == TokenKind::identifier && mod->text == "uv_vectors") {
            // uv_vectors <uv1>, <uv2>, <uv3>: the corners' uv coordinates, for uv_mapping.
            if (!has_uv) {
              if (!any_triangle_uv) data->uv_indices.assign(3 * (triangles - 1), uv_of_zero());
              any_triangle_uv = true;
              const auto first = static_cast<std::uint32_t>(data->uvs.size() / 2);
              for (int corner = 0; corner < 3; ++corner) {
                if (corner > 0) expect(",", "a uv vector of uv_vectors");
                const Vec3 uv = parse_vector("a uv vector of uv_vectors");
                data->uvs.insert(data->uvs.end(), {static_cast<float>(uv.x), static_cast<float>(uv.y)});
              }
              data->uv_indices.insert(data->uv_indices.end(), {first, first + 1, first + 2});
              has_uv = true;
            } else {
              for (int corner = 0; corner < 3; ++corner) {  // written twice: the first counts
                if (corner > 0) expect(",", "a uv vector of uv_vectors");
                parse_vector("a uv vector of uv_vectors");
              }
            }
          } else {
            error_expected("'texture', 'texture_list', 'uv_vectors' or '}' in a mesh triangle", mod);
          }
        }
        if (!has_uv && any_triangle_uv) data->uv_indices.insert(data->uv_indices.end(), 3, uv_of_zero());
        if (slots[0] != MeshData::own_texture && !any_triangle_texture) {
          any_triangle_texture = true;  // the triangles before this one keep the mesh's texture
          data->texture_indices.assign(3 * (triangles - 1), MeshData::own_texture);
        }
        if (any_triangle_texture) data->texture_indices.insert(data->texture_indices.end(), slots.begin(), slots.end());
      } else if (item == "inside_vector") {
        next();
        data->inside_vector = parse_vector("inside_vector");
      } else if (item == "hierarchy") {
        next();
        if (starts_expression(peek())) parse_float("hierarchy");
      } else {
        break;
      }
    }
    if (triangles == 0) error(keyword.where(), "a mesh needs at least one triangle");
    if (!any_smooth) data->normal_indices.clear();
    data->texture_count = static_cast<std::uint32_t>(textures.size());
    MeshDesc mesh = finish_mesh(std::move(data), keyword.where());
    if (any_triangle_texture) mesh.textures = std::make_shared<const std::vector<Texture>>(std::move(textures));
    o.primitive = std::move(mesh);
  } else if (w == "mesh2") {
    o.primitive = parse_mesh2_body(keyword);
  } else if (w == "obj_mesh") {
    o.primitive = parse_obj_mesh_body(keyword);
  } else if (w == "bicubic_patch") {
    // bicubic_patch { [type 0|1] [flatness f] [u_steps n] [v_steps m] [accuracy a] [uv_vectors <uv>×4]
    //                 <P1>, … <P16> }
    BicubicPatchDesc b;
    // A setting's value is followed by the first control point's '<': read it without
    // relational operators, as a vector component is, so that `u_steps 4 <0, 0, 0>` is 4.
    auto patch_setting = [&](std::string_view what) {
      const Where loc = peek().where();
      return scalar_of(parse_additive(), loc, what);
    };
    while (peek()->kind == TokenKind::identifier) {
      const std::string& item = peek()->text;
      if (item == "type") {
        next();
        b.type = static_cast<int>(patch_setting("the patch type"));
      } else if (item == "flatness") {
        next();
        b.flatness = patch_setting("flatness");
      } else if (item == "u_steps") {
        next();
        b.u_steps = static_cast<int>(patch_setting("u_steps"));
      } else if (item == "v_steps") {
        next();
        b.v_steps = static_cast<int>(patch_setting("v_steps"));
      } else if (item == "accuracy") {
        next();
        patch_setting("accuracy");
      } else if (item == "uv_vectors") {
        // uv_vectors <uv00> <uv10> <uv11> <uv01>: the corners' uv coordinates, for uv_mapping.
        next();
        for (int corner = 0; corner < 4; ++corner) {
          accept(",");
          const Vec3 uv = parse_vector("a uv vector of uv_vectors");
          b.uv_corners[static_cast<std::size_t>(corner)] = {uv.x, uv.y, 0};
        }
      } else {
        break;  // a declared vector: the first control point
      }
    }
    accept(",");  // `v_steps 4, <…>`
    for (int i = 0; i < 16; ++i) {
      if (i > 0) accept(",");
      if (peek()->is_symbol("}"))
        error(peek().where(), fmt::format("a bicubic_patch needs 16 control points, but has only {} (expected "
                                          "control point {} of 16)",
                                          i, i + 1));
      b.points[static_cast<std::size_t>(i)] =
          parse_vector(fmt::format("control point {} of 16 of the bicubic_patch", i + 1));
    }
    o.primitive = CopyOnWrite<BicubicPatchDesc>(std::move(b));
  } else if (w == "nurbs_patch") {
    o.primitive = parse_nurbs_patch_body(keyword);
  } else if (is_csg_keyword(w)) {
    CsgDesc c;
    c.kind = w == "union" || w == "light_group" ? CsgDesc::Kind::union_  // a light_group is a union
             : w == "merge"                     ? CsgDesc::Kind::merge
             : w == "intersection"              ? CsgDesc::Kind::intersection
                                                : CsgDesc::Kind::difference;
    c.light_group = w == "light_group";
    o.primitive = std::move(c);  // the children are read with the modifiers
  }
}

// A child object inside a CSG or clipped_by block. It is stored relative to its parent's
// space; transforms the parent has already received are undone on it, so that (as in
// POV-Ray) a parent's transform moves only what was attached before it. A light source in a
// CSG block (`csg_lights`, the parent's) is attached to the parent the same way, and so are
// the lights of a CSG child (hoisted: only the outermost CSG holds lights); a child that held
// only lights is then no child at all (nullopt). In clipped_by and bounded_by (no
// `csg_lights`) a light, written there or in a CSG written there, is an error, as in
// POV-Ray 3.7 ("Illegal texture or patch in clip, bound or object pattern", also for a
// declared light named with `object`), and so is a texture (parse_object_list).
namespace {
constexpr const char* light_in_clip_message =
    "a light_source is not allowed in clipped_by or bounded_by (POV-Ray: \"Illegal texture or patch in clip, "
    "bound or object pattern\")";

// Whether the object or any CSG child of it, to any depth, was given a texture (a pigment,
// normal, finish, texture, or a material holding one) or an interior_texture. POV-Ray 3.7
// stops the parse on such an object in clipped_by or bounded_by, declared or written there,
// with "Illegal texture or patch in clip, bound or object pattern"; an interior, photons or
// no_shadow are allowed (measured).
bool has_texture(const ObjectDesc& object) {
  if (object.texture || object.interior_texture) return true;
  if (const auto* csg = std::get_if<CsgDesc>(&object.primitive))
    for (const ObjectDesc& child : csg->children)
      if (has_texture(child)) return true;
  return false;
}
}  // namespace

std::optional<ObjectDesc> Parser::parse_child_object(TokenRef keyword, const ObjectDesc& parent,
                                                     CopyOnWriteVector<LightDesc>* csg_lights) {
  return attach_child(keyword, parse_object(keyword), parent, csg_lights);
}

std::optional<ObjectDesc> Parser::attach_child(TokenRef keyword, std::optional<SceneObject> child,
                                               const ObjectDesc& parent, CopyOnWriteVector<LightDesc>* csg_lights) {
  if (!child) return std::nullopt;
  const bool moved = !parent.world_from_object.is_identity();
  if (auto* light = std::get_if<LightDesc>(&*child)) {
    if (!csg_lights) error(keyword.where(), light_in_clip_message);
    if (moved) transform_light(*light, parent.world_from_object.inverse());
    csg_lights->push_back(std::move(*light));
    return std::nullopt;
  }
  ObjectDesc object = std::move(std::get<ObjectDesc>(*child));
  if (moved) transform_object(object, parent.world_from_object.inverse());
  if (auto* csg = std::get_if<CsgDesc>(&object.primitive); csg && !csg->lights.empty()) {
    for (const LightDesc& inner : csg->lights) {
      LightDesc light = inner;
      transform_light(light, object.world_from_object);  // the child's space → the parent's
      if (!csg_lights) error(keyword.where(), light_in_clip_message);
      csg_lights->push_back(std::move(light));
    }
    csg->lights = {};
    if (csg->children.empty()) return std::nullopt;  // it held only lights
  }
  return object;
}

void Parser::parse_object_list(TokenRef keyword, ObjectDesc& object, std::vector<ObjectDesc>* into) {
  expect("{", keyword->text);
  while (true) {
    const TokenRef t = next();
    if (t->is_symbol("}")) break;
    // A declared object may be named bare here, as POV-Ray 3.7 allows (`clipped_by { B }`;
    // not in a CSG block).
    const auto declared =
        t->kind == TokenKind::identifier && !is_object_keyword(t->text) ? symbols_.find(t->text) : nullptr;
    if ((t->kind == TokenKind::identifier && is_object_keyword(t->text)) ||
        (declared && value_as<SceneObject>(*declared))) {
      std::optional<SceneObject> read;
      if (declared) {
        read = *value_as<SceneObject>(*declared);
        std::visit([&](auto& o) { o.loc = t.loc(); }, *read);
      }
      auto clip = declared ? attach_child(t, std::move(read), object, nullptr) : parse_child_object(t, object, nullptr);
      if (clip && has_texture(*clip))
        error(t.where(), fmt::format("a texture is not allowed on an object in {} (POV-Ray: \"Illegal texture or "
                                     "patch in clip, bound or object pattern\")",
                                     keyword->text));
      if (clip && into) into->push_back(std::move(*clip));
    } else if (t->kind == TokenKind::identifier && t->text == "bounded_by" && keyword->text == "clipped_by") {
      error(t.where(), "clipped_by { bounded_by } is not supported; repeat the clipping objects");
    } else if (keyword->text == "bounded_by" && t->kind == TokenKind::identifier && t->text == "clipped_by") {
      // bounded_by { clipped_by }: use the clip as the bound — nothing to do, bounds are automatic.
    } else {
      error_expected(fmt::format("an object or '}}' in {}", keyword->text), t);
    }
  }
}

}  // namespace solidray
