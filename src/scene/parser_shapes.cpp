// The leading parameters of each object kind (sphere { <c>, r … }, box { <a>, <b> … }, CSG
// children, clipped_by) — what comes before the common object modifiers.

#include <fmt/format.h>

#include "scene/parser_construction.hpp"
#include "scene/parser_impl.hpp"

namespace solidray {

bool is_shape_keyword(std::string_view w) {
  return w == "sphere" || w == "plane" || w == "box" || w == "cylinder" || w == "cone" || w == "disc" ||
         w == "quadric" || w == "torus" || is_csg_keyword(w);
}

bool is_csg_keyword(std::string_view w) {
  return w == "union" || w == "merge" || w == "intersection" || w == "difference";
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

}  // namespace

void Parser::parse_shape_parameters(TokenRef keyword, ObjectDesc& o) {
  const std::string& w = keyword->text;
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
  } else if (is_csg_keyword(w)) {
    CsgDesc c;
    c.kind = w == "union"          ? CsgDesc::Kind::union_
             : w == "merge"        ? CsgDesc::Kind::merge
             : w == "intersection" ? CsgDesc::Kind::intersection
                                   : CsgDesc::Kind::difference;
    o.primitive = std::move(c);  // the children are read with the modifiers
  }
}

// A child object inside a CSG or clipped_by block. It is stored relative to its parent's
// space; transforms the parent has already received are undone on it, so that (as in
// POV-Ray) a parent's transform moves only what was attached before it.
std::optional<ObjectDesc> Parser::parse_child_object(TokenRef keyword, const ObjectDesc& parent) {
  auto child = parse_object(keyword);
  if (!child) return std::nullopt;
  if (auto* light = std::get_if<LightDesc>(&*child)) {
    warn_once("light in CSG", keyword.where(),
              "a light_source inside an object is not supported yet; it is added to the scene where it stands");
    scene_.lights.push_back(*light);
    return std::nullopt;
  }
  ObjectDesc object = std::move(std::get<ObjectDesc>(*child));
  if (!parent.world_from_object.is_identity()) transform_object(object, parent.world_from_object.inverse());
  return object;
}

void Parser::parse_object_list(TokenRef keyword, ObjectDesc& object, std::vector<ObjectDesc>* into) {
  expect("{", keyword->text);
  while (true) {
    const TokenRef t = next();
    if (t->is_symbol("}")) break;
    if (t->kind == TokenKind::identifier && (is_object_keyword(t->text) || is_unsupported_object(t->text))) {
      if (auto clip = parse_child_object(t, object); clip && into) into->push_back(std::move(*clip));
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
