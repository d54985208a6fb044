// nurbs_patch { … }: solidray's NURBS surface extension (POV-Ray has none). Every check that
// geometry/nurbs_patch.cpp's nurbs_problem() makes is made here first, at the place in the
// scene where the wrong value stands.

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <tuple>

#include "scene/parser_impl.hpp"

namespace solidray {

namespace {

constexpr long long kMaxPoints = 1'000'000;  // far beyond any hand-made net; keeps a runaway loop small

// Clamped uniform knots on [0, 1]: degree + 1 zeros, evenly spaced interior knots, degree + 1
// ones, so that the surface passes through its corner control points.
std::vector<double> clamped_uniform_knots(int degree, int count) {
  std::vector<double> knots;
  const int spans = count - degree;
  for (int i = 0; i < count + degree + 1; ++i)
    knots.push_back(std::clamp(static_cast<double>(i - degree) / spans, 0.0, 1.0));
  return knots;
}

}  // namespace

// nurbs_patch { degree <p, q> size <n, m> [u_knots { k, … }] [v_knots { k, … }]
//               points { <x, y, z[, w]>, … } modifiers }
// degree and size also take one number for both directions; the knots default to clamped
// uniform ones; points come v-row by v-row (n points per row, m rows), a 3-vector has weight 1.
NurbsPatchDesc Parser::parse_nurbs_patch_body(TokenRef keyword) {
  NurbsPatchDesc d;
  NurbsSurface& s = d.surface;
  std::optional<Where> degree_at, size_at, u_knots_at, v_knots_at;
  // `degree <p, q>` or `degree p`: whole numbers.
  auto pair_of = [&](const char* what, int low, int high, std::optional<Where>& at, int& a, int& b) {
    const Where item_at = next().where();
    if (at) error(item_at, fmt::format("the nurbs_patch {} is given twice", what));
    at = peek().where();
    const Numeric n = parse_numeric("the nurbs_patch {} (<u, v> or one number)", what);
    if (!n.is_scalar() && n.size != 2)
      error(*at, fmt::format("the nurbs_patch {} is <u, v>: two numbers, not {}", what, n.size));
    for (int i = 0; i < 2; ++i) {
      const double v = n.component(i);
      if (!(v >= low && v <= high) || v != std::floor(v))
        error(*at, fmt::format("the nurbs_patch {} must be whole numbers from {} to {}, not {}", what, low, high, v));
      (i == 0 ? a : b) = static_cast<int>(v);
    }
  };
  auto knot_list = [&](const char* name, std::optional<Where>& at, std::vector<double>& knots) {
    const Where item_at = next().where();
    if (at) error(item_at, fmt::format("the nurbs_patch {} are given twice", name));
    at = peek().where();
    expect("{", name);
    while (!peek()->is_symbol("}")) {
      const Where loc = peek().where();
      const double k = parse_float(fmt::format("a knot of the {}", name));
      if (!std::isfinite(k)) error(loc, fmt::format("this knot of the {} is not finite", name));
      if (!knots.empty() && k < knots.back())
        error(loc, fmt::format("the {} must not decrease, but knot {} ({}) is less than knot {} ({})", name,
                               knots.size() + 1, k, knots.size(), knots.back()));
      knots.push_back(k);
      if (!accept(",")) break;
    }
    at = peek().where();  // errors about the count point at the closing brace
    expect("}", name);
  };
  std::optional<Where> points_end;
  while (peek()->kind == TokenKind::identifier) {
    const std::string& item = peek()->text;
    if (item == "degree") {
      pair_of("degree", 1, NurbsPatch::kMaxDegree, degree_at, s.u_degree, s.v_degree);
    } else if (item == "size") {
      pair_of("size", 2, 100000, size_at, s.u_count, s.v_count);
      if (static_cast<long long>(s.u_count) * s.v_count > kMaxPoints)
        error(*size_at, fmt::format("a nurbs_patch has at most {} control points, not {} × {}", kMaxPoints, s.u_count,
                                    s.v_count));
    } else if (item == "u_knots") {
      knot_list("u_knots", u_knots_at, s.u_knots);
    } else if (item == "v_knots") {
      knot_list("v_knots", v_knots_at, s.v_knots);
    } else if (item == "points") {
      const Where item_at = next().where();
      if (points_end) error(item_at, "the nurbs_patch points are given twice");
      if (!size_at) error(peek().where(), "the nurbs_patch size <u, v> must come before its points");
      expect("{", "points");
      while (!peek()->is_symbol("}")) {
        const Where loc = peek().where();
        const std::size_t index = s.points.size() + 1;
        if (index > static_cast<std::size_t>(s.u_count) * static_cast<std::size_t>(s.v_count))
          error(loc, fmt::format("a nurbs_patch of size <{}, {}> has {} control points, and this is one more",
                                 s.u_count, s.v_count, index - 1));
        const Numeric n = parse_numeric(fmt::format("control point {} of the nurbs_patch", index));
        if (n.kind != Numeric::Kind::vector || (n.size != 3 && n.size != 4))
          error(loc, fmt::format("control point {} must be <x, y, z> or <x, y, z, weight>", index));
        WeightedPoint p{n.as_vec3(), n.size == 4 ? n.c[3] : 1.0};
        if (!std::isfinite(p.p.x) || !std::isfinite(p.p.y) || !std::isfinite(p.p.z))
          error(loc, fmt::format("control point {} is not finite", index));
        if (!(p.w > 0) || !std::isfinite(p.w))
          error(loc, fmt::format("the weight of control point {} must be positive, not {}", index, p.w));
        if (!std::isfinite(p.w * p.p.x) || !std::isfinite(p.w * p.p.y) || !std::isfinite(p.w * p.p.z))
          error(loc, fmt::format("control point {} times its weight is too large", index));
        s.points.push_back(p);
        if (!accept(",")) break;
      }
      points_end = peek().where();
      expect("}", "points");
    } else {
      break;
    }
  }
  if (!degree_at) error(peek().where(), "a nurbs_patch needs its degree <u, v> (expected 'degree')");
  if (!points_end) error(peek().where(), "a nurbs_patch needs its control points (expected 'points { … }')");
  for (const auto& [degree, count, name] :
       {std::tuple{s.u_degree, s.u_count, "u"}, std::tuple{s.v_degree, s.v_count, "v"}})
    if (count < degree + 1)
      error(*size_at, fmt::format("a degree {} nurbs_patch needs at least {} control points in {}, not {}", degree,
                                  degree + 1, name, count));
  const std::size_t want = static_cast<std::size_t>(s.u_count) * static_cast<std::size_t>(s.v_count);
  if (s.points.size() != want)
    error(*points_end, fmt::format("a nurbs_patch of size <{}, {}> needs {} control points, but has {}", s.u_count,
                                   s.v_count, want, s.points.size()));
  auto check_knots = [&](const char* name, const std::optional<Where>& at, std::vector<double>& knots, int degree,
                         int count) {
    if (!at) {
      knots = clamped_uniform_knots(degree, count);
      return;
    }
    const std::size_t want_knots = static_cast<std::size_t>(count + degree + 1);
    if (knots.size() != want_knots)
      error(*at, fmt::format("the {} need {} knots ({} points + degree {} + 1), but {} were given", name, want_knots,
                             count, degree, knots.size()));
    if (!(knots[static_cast<std::size_t>(degree)] < knots[static_cast<std::size_t>(count)]))
      error(*at, fmt::format("the {} leave an empty parameter range: knot {} and knot {} are both {}", name, degree + 1,
                             count + 1, knots[static_cast<std::size_t>(count)]));
  };
  check_knots("u_knots", u_knots_at, s.u_knots, s.u_degree, s.u_count);
  check_knots("v_knots", v_knots_at, s.v_knots, s.v_degree, s.v_count);
  // What is left (too many Bézier pieces) is checked by the shape's own rule, at the keyword.
  if (const std::string problem = nurbs_problem(s); !problem.empty()) error(keyword.where(), problem);
  return d;
}

}  // namespace solidray
