#include "geometry/nurbs_patch.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "core/error.hpp"
#include "geometry/bicubic_patch.hpp"
#include "geometry/mesh.hpp"
#include "geometry/shape_properties.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// The B-spline basis N_i,p(u) by the Cox–de Boor recursion, straight from the definition
// (0/0 = 0), with the half-open convention except at the end of the range: the reference the
// knot-insertion code is checked against.
double basis(const std::vector<double>& U, int i, int p, double u, double u_end) {
  if (p == 0) {
    const double a = U[static_cast<std::size_t>(i)], b = U[static_cast<std::size_t>(i + 1)];
    if (u == u_end) return (a < b && b == u_end) ? 1 : 0;
    return (a <= u && u < b) ? 1 : 0;
  }
  double value = 0;
  const double d1 = U[static_cast<std::size_t>(i + p)] - U[static_cast<std::size_t>(i)];
  const double d2 = U[static_cast<std::size_t>(i + p + 1)] - U[static_cast<std::size_t>(i + 1)];
  if (d1 > 0) value += (u - U[static_cast<std::size_t>(i)]) / d1 * basis(U, i, p - 1, u, u_end);
  if (d2 > 0) value += (U[static_cast<std::size_t>(i + p + 1)] - u) / d2 * basis(U, i + 1, p - 1, u, u_end);
  return value;
}

Vec3 reference_point(const NurbsSurface& s, double u, double v) {
  const double u_end = s.u_knots[static_cast<std::size_t>(s.u_count)];
  const double v_end = s.v_knots[static_cast<std::size_t>(s.v_count)];
  Vec3 sum(0, 0, 0);
  double w = 0;
  for (int j = 0; j < s.v_count; ++j)
    for (int i = 0; i < s.u_count; ++i) {
      const WeightedPoint& c = s.points[static_cast<std::size_t>(j * s.u_count + i)];
      const double b = basis(s.u_knots, i, s.u_degree, u, u_end) * basis(s.v_knots, j, s.v_degree, v, v_end) * c.w;
      sum += b * c.p;
      w += b;
    }
  return sum / w;
}

// A freeform rational surface: cubic in u over an unclamped knot vector with a double interior
// knot, quadratic in v (clamped), folded heights and uneven weights.
NurbsSurface freeform() {
  NurbsSurface s;
  s.u_degree = 3;
  s.v_degree = 2;
  s.u_count = 7;
  s.v_count = 4;
  s.u_knots = {-1, -0.5, 0, 0.5, 1.2, 1.2, 2, 2.5, 3, 3.6, 4};  // range [0.5, 2.5]
  s.v_knots = {0, 0, 0, 0.4, 1, 1, 1};                          // range [0, 1]
  const double h[28] = {0,    1, -1,   0.5, 1,   -0.5, 0.2, 1,   -2, 2.5, 0, -1,  0.5, -0.3,
                        -0.5, 2, -1.5, 1,   0.4, 0,    0.6, 0.3, -1, 1,   0, 1.5, -1,  0.2};
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 7; ++i)
      s.points.push_back({Vec3(i - 3, h[7 * j + i], 1.5 * j - 2.2), 0.5 + 0.3 * ((i * 7 + j * 3) % 5)});
  s.points[8].p.x += 0.6;  // an interior point pulled sideways: the surface folds over in x
  return s;
}

// A full circle of radius 1 about the z axis (quadratic, nine points, weights 1 and √2/2 at
// the square's corners, double interior knots) swept linearly from z = 0 to z = 2: exactly
// the cylinder x² + y² = 1, 0 ≤ z ≤ 2.
NurbsSurface cylinder() {
  NurbsSurface s;
  s.u_degree = 2;
  s.v_degree = 1;
  s.u_count = 9;
  s.v_count = 2;
  s.u_knots = {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1};
  s.v_knots = {0, 0, 1, 1};
  const double r = std::sqrt(0.5);
  const double xy[9][3] = {{1, 0, 1},   {1, 1, r},  {0, 1, 1},  {-1, 1, r}, {-1, 0, 1},
                           {-1, -1, r}, {0, -1, 1}, {1, -1, r}, {1, 0, 1}};
  for (double z : {0.0, 2.0})
    for (const auto& c : xy) s.points.push_back({Vec3(c[0], c[1], z), c[2]});
  return s;
}

std::array<Vec3, 16> wavy_bicubic() {
  const double h[16] = {0, 1, -1, 0.5, 1, -2, 2.5, 0, -0.5, 2, -1.5, 1, 0.3, -1, 1, 0};
  std::array<Vec3, 16> c;
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col)
      c[static_cast<std::size_t>(4 * row + col)] = Vec3(col - 1.5, h[4 * row + col], row - 1.5);
  c[5].x += 0.6;
  c[10].z -= 0.7;
  return c;
}

TEST(NurbsPatch, KnotInsertionReproducesTheDefinition) {
  const NurbsSurface s = freeform();
  const NurbsPatch patch(s);
  EXPECT_EQ(patch.u_min(), 0.5);
  EXPECT_EQ(patch.u_max(), 2.5);
  EXPECT_EQ(patch.piece_count(), 3 * 2);  // spans [0.5, 1.2, 2, 2.5] × [0, 0.4, 1]
  for (int a = 0; a <= 40; ++a)
    for (int b = 0; b <= 40; ++b) {
      const double u = 0.5 + 2 * a / 40.0, v = b / 40.0;
      const Vec3 expected = reference_point(s, u, v), got = patch.point(u, v);
      EXPECT_LT(length(got - expected), 1e-12) << "u=" << u << " v=" << v;
    }
  // The derivatives against central differences of the definition.
  Vec3 p, pu, pv;
  patch.evaluate(0.9, 0.63, p, pu, pv);
  const double h = 1e-6;
  EXPECT_LT(length(pu - (reference_point(s, 0.9 + h, 0.63) - reference_point(s, 0.9 - h, 0.63)) / (2 * h)), 1e-6);
  EXPECT_LT(length(pv - (reference_point(s, 0.9, 0.63 + h) - reference_point(s, 0.9, 0.63 - h)) / (2 * h)), 1e-6);
}

TEST(NurbsPatch, BezierKnotsGiveTheBicubicPatch) {
  NurbsSurface s;
  s.u_count = s.v_count = 4;
  s.u_knots = s.v_knots = {0, 0, 0, 0, 1, 1, 1, 1};
  for (const Vec3& c : wavy_bicubic()) s.points.push_back({c, 1});
  const Transform placed = Transform::rotate_degrees({20, 30, 10}).then(Transform::translate({0.5, -1, 2}));
  const NurbsPatch nurbs(s, placed);
  const BicubicPatch bicubic(wavy_bicubic(), placed);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  const Bounds3 box = bicubic.bounds();
  int hits = 0;
  for (int k = 0; k < 3000; ++k) {
    const Vec3 target(box.lo.x + u(rng) * (box.hi.x - box.lo.x), box.lo.y + u(rng) * (box.hi.y - box.lo.y),
                      box.lo.z + u(rng) * (box.hi.z - box.lo.z));
    const Vec3 origin = box.centre() + 12 * testing::random_unit(rng);
    const Ray ray{origin, target - origin};
    const auto a = nurbs.intersect(ray, 0, inf);
    const auto b = bicubic.intersect(ray, 0, inf);
    ASSERT_EQ(bool(a), bool(b)) << "ray " << k;
    if (!a) continue;
    ++hits;
    EXPECT_NEAR(a->t, b->t, 1e-9) << "ray " << k;
    EXPECT_GT(dot(nurbs.normal(ray, *a), bicubic.normal(ray, *b)), 1 - 1e-9) << "ray " << k;
  }
  EXPECT_GT(hits, 500);
  for (int i = 0; i <= 16; ++i)
    for (int j = 0; j <= 16; ++j) {
      const Vec3 a = NurbsPatch(s).point(i / 16.0, j / 16.0),
                 b = BicubicPatch(wavy_bicubic()).point(i / 16.0, j / 16.0);
      EXPECT_LT(length(a - b), 1e-12);
    }
  EXPECT_NEAR(length(nurbs.bounds().lo - box.lo), 0, 1e-6);
}

// Rational surfaces are exact: every ray that meets the analytic cylinder inside 0 < z < 2
// hits the NURBS there, at the analytic t, with the radial normal; none hits it elsewhere.
// Placed by a transform, so the object-space ray is the one compared.
TEST(NurbsPatch, RationalCircleIsAnExactCylinder) {
  const Transform placed = Transform::rotate_degrees({35, -20, 60}).then(Transform::translate({1, 2, -0.5}));
  const NurbsPatch patch(cylinder(), placed);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0, 1);
  int hits = 0;
  for (int k = 0; k < 5000; ++k) {
    const Vec3 target_local(2.4 * u(rng) - 1.2, 2.4 * u(rng) - 1.2, 2.4 * u(rng) - 0.2);
    const Vec3 origin_local = (k % 3 == 0) ? Vec3(0.3 * u(rng), 0.3 * u(rng), 1)  // from inside the tube
                                           : Vec3(0, 0, 1) + 8 * testing::random_unit(rng);
    const Ray local{origin_local, (target_local - origin_local) * (0.3 + u(rng))};
    const Ray ray{placed.point(local.origin), placed.vector(local.direction)};
    // The analytic nearest root of (ox + t dx)² + (oy + t dy)² = 1 with 0 ≤ z ≤ 2.
    const double a = local.direction.x * local.direction.x + local.direction.y * local.direction.y;
    const double b = 2 * (local.origin.x * local.direction.x + local.origin.y * local.direction.y);
    const double c = local.origin.x * local.origin.x + local.origin.y * local.origin.y - 1;
    const double disc = b * b - 4 * a * c;
    double expected = inf;
    bool near_edge = false;
    if (disc > 0 && a > 0)
      for (double t : {(-b - std::sqrt(disc)) / (2 * a), (-b + std::sqrt(disc)) / (2 * a)}) {
        const double z = local.at(t).z;
        if (t <= 0) continue;
        if (std::abs(z) < 1e-6 || std::abs(z - 2) < 1e-6) near_edge = true;
        if (z >= 0 && z <= 2 && t < expected) expected = t;
      }
    if (disc > 0 && disc < 1e-8 * b * b) near_edge = true;  // grazing
    if (near_edge) continue;
    const auto hit = patch.intersect(ray, 0, inf);
    ASSERT_EQ(bool(hit), std::isfinite(expected)) << "ray " << k;
    if (!hit) continue;
    ++hits;
    const double scale = length(local.direction);
    EXPECT_NEAR(hit->t * scale, expected * scale, 1e-9) << "ray " << k;
    const Vec3 p = local.at(hit->t);
    EXPECT_NEAR(std::hypot(p.x, p.y), 1, 1e-10) << "ray " << k;
    const Vec3 n = patch.normal(ray, *hit);
    const Vec3 radial = normalize(placed.normal(Vec3(p.x, p.y, 0)));
    EXPECT_GT(std::abs(dot(n, radial)), 1 - 1e-9) << "ray " << k;
    // A ray re-shot from just past the hit finds the other wall, not the same root.
    if (auto again = patch.intersect(ray, hit->t + 1e-7 / scale, inf)) {
      EXPECT_GT((again->t - hit->t) * scale, 1e-6) << "ray " << k;
    }
  }
  EXPECT_GT(hits, 1000);
  EXPECT_FALSE(patch.inside(placed.point({0, 0, 1})));
  SpanList spans;
  patch.spans({placed.point({0, 0, 1}), placed.vector({1, 0, 0})}, spans);
  EXPECT_TRUE(spans.empty());
}

// The Done-when check: a 200 × 200 grid of camera rays at the freeform surface and at
// the same surface tessellated into 2·256² triangles agree on hit or miss for all but the rays
// that graze the silhouette (a tiny share: none of the 40,000 when written), and on the depth
// where both hit. Hits lie on the
// surface (the closest surface point is within 1e-9) and the normals match the finite-
// difference tangents of the surface.
TEST(NurbsPatch, SilhouetteMatchesAFineTessellation) {
  const NurbsSurface s = freeform();
  const Transform placed = Transform::rotate_degrees({-50, 25, 0});
  const NurbsPatch patch(s, placed);
  const NurbsPatch local(s);
  constexpr int n = 256;
  auto data = std::make_shared<MeshData>();
  const double u0 = local.u_min(), du = (local.u_max() - u0) / n, v0 = local.v_min(), dv = (local.v_max() - v0) / n;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) data->add_vertex(placed.point(local.point(u0 + i * du, v0 + j * dv)));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const auto a = static_cast<std::uint32_t>(i * (n + 1) + j), b = a + (n + 1), c = b + 1, d = a + 1;
      data->indices.insert(data->indices.end(), {a, b, c, a, c, d});
    }
  data->finish();
  const Mesh mesh(data);

  const Bounds3 box = patch.bounds();
  const Vec3 eye = box.centre() + Vec3(0, 0, -12);
  const double half = 0.55 * max_component(box.hi - box.lo);
  constexpr int grid = 200;
  int hits = 0, disagreements = 0;
  for (int y = 0; y < grid; ++y)
    for (int x = 0; x < grid; ++x) {
      const Vec3 target = box.centre() + Vec3(half * (2 * (x + 0.5) / grid - 1), half * (2 * (y + 0.5) / grid - 1), 0);
      const Ray ray{eye, target - eye};
      const auto exact = patch.intersect(ray, 0, inf);
      const auto tessellated = mesh.intersect(ray, 0, inf);
      if (bool(exact) != bool(tessellated)) {
        ++disagreements;
        continue;
      }
      if (!exact) continue;
      ++hits;
      const double scale = length(ray.direction);
      // Chords of a 256² tessellation lie within ~(cell)²·|S''| of the surface (and the
      // mesh's vertices are floats); a ray near a fold may see another layer, so compare
      // loosely and count the far-off ones.
      if (std::abs(exact->t - tessellated->t) * scale > 2e-2) ++disagreements;
      if (hits % 4 != 0) continue;  // the surface checks below on every fourth hit (they are slow)
      // On the surface: the hit maps back to a surface point (closest grid point, refined).
      const Vec3 p = placed.inverse_point(ray.at(exact->t));
      double best = inf, bu = 0, bv = 0;
      for (int i = 0; i <= 64; ++i)
        for (int j = 0; j <= 64; ++j) {
          const double uu = u0 + i * (local.u_max() - u0) / 64, vv = v0 + j * (local.v_max() - v0) / 64;
          const double d = length_squared(local.point(uu, vv) - p);
          if (d < best) best = d, bu = uu, bv = vv;
        }
      for (int it = 0; it < 30; ++it) {
        Vec3 q, pu, pv;
        local.evaluate(bu, bv, q, pu, pv);
        const Vec3 r = p - q;
        const double a = dot(pu, pu), b = dot(pu, pv), c = dot(pv, pv), det = a * c - b * b;
        bu = std::clamp(bu + (c * dot(pu, r) - b * dot(pv, r)) / det, local.u_min(), local.u_max());
        bv = std::clamp(bv + (a * dot(pv, r) - b * dot(pu, r)) / det, local.v_min(), local.v_max());
      }
      EXPECT_LT(length(local.point(bu, bv) - p), 1e-9) << "hit off the surface at pixel " << x << "," << y;
      const double h = 1e-6;
      const double su = std::clamp(bu, local.u_min() + h, local.u_max() - h);
      const double sv = std::clamp(bv, local.v_min() + h, local.v_max() - h);
      const Vec3 tu = local.point(su + h, sv) - local.point(su - h, sv);
      const Vec3 tv = local.point(su, sv + h) - local.point(su, sv - h);
      const Vec3 expected = normalize(placed.normal(cross(tu, tv)));
      EXPECT_GT(std::abs(dot(patch.normal(ray, *exact), expected)), 1 - 1e-5) << "pixel " << x << "," << y;
    }
  RecordProperty("hits", hits);
  RecordProperty("disagreements", disagreements);
  EXPECT_GT(hits, grid * grid / 5);
  EXPECT_LE(disagreements, grid * grid / 2000) << "hits: " << hits;  // ≤ 0.05 % (0 when written)
}

TEST(NurbsPatch, RejectsInvalidDefinitions) {
  auto problem = [](auto change) {
    NurbsSurface s = freeform();
    change(s);
    return nurbs_problem(s);
  };
  EXPECT_EQ(problem([](NurbsSurface&) {}), "");
  EXPECT_NE(problem([](NurbsSurface& s) { s.u_knots.pop_back(); }).find("needs 11 knots"), std::string::npos);
  EXPECT_NE(problem([](NurbsSurface& s) { s.v_knots[4] = -1; }).find("must not decrease"), std::string::npos);
  EXPECT_NE(problem([](NurbsSurface& s) { s.v_knots = {0, 0, 0, 0, 0, 0, 0}; }).find("is empty"), std::string::npos);
  EXPECT_NE(problem([](NurbsSurface& s) { s.points.pop_back(); }).find("needs 28 control points"), std::string::npos);
  EXPECT_NE(problem([](NurbsSurface& s) { s.points[3].w = 0; }).find("weight of control point 4"), std::string::npos);
  EXPECT_NE(problem([](NurbsSurface& s) { s.points[3].p.y = std::nan(""); }).find("not finite"), std::string::npos);
  EXPECT_NE(problem([](NurbsSurface& s) { s.u_degree = 0; }).find("degree must be 1"), std::string::npos);
  EXPECT_NE(problem([](NurbsSurface& s) { s.v_degree = 5; }).find("at least 6 control points"), std::string::npos);
  EXPECT_NE(problem([](NurbsSurface& s) {
              s.points[2] = {Vec3(1e300, 0, 0), 1e10};
            }).find("too large"),
            std::string::npos);
  NurbsSurface bad = freeform();
  bad.points[0].w = -1;
  EXPECT_THROW(NurbsPatch{bad}, InputError);
}

// Degree 1 both ways over uneven knots: a bilinear sheet (every piece flat or ruled), and a
// degree-7 curve direction, the highest supported: both intersect like their definition.
TEST(NurbsPatch, LowestAndHighestDegrees) {
  NurbsSurface s;
  s.u_degree = 7;
  s.v_degree = 1;
  s.u_count = 8;
  s.v_count = 3;
  s.u_knots = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1};
  s.v_knots = {0, 0, 0.3, 1, 1};
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 8; ++i) s.points.push_back({Vec3(i, std::sin(i + j), j), 1 + 0.1 * i});
  const NurbsPatch patch(s);
  for (int a = 0; a <= 10; ++a)
    for (int b = 0; b <= 10; ++b) {
      const double u = a / 10.0, v = b / 10.0;
      const Vec3 p = reference_point(s, u, v);
      EXPECT_LT(length(patch.point(u, v) - p), 1e-12);
      // A ray straight down onto that point finds it (the surface is a height field over x, z
      // here: x grows with u, z with v).
      const auto hit = patch.intersect({p + Vec3(0, 10, 0), {0, -1, 0}}, 0, inf);
      ASSERT_TRUE(hit) << u << "," << v;
      EXPECT_NEAR(hit->t, 10, 1e-9) << u << "," << v;
    }
}

// A torus as a surface of revolution: the rational circle of radius r about (R, 0) in the
// (ρ, y) plane, swept by the rational circle about the y axis (weights multiplied).
NurbsSurface torus(double R, double r) {
  NurbsSurface s;
  s.u_degree = s.v_degree = 2;
  s.u_count = s.v_count = 9;
  s.u_knots = s.v_knots = {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1};
  const double h = std::sqrt(0.5);
  const double unit[9][3] = {{1, 0, 1},   {1, 1, h},  {0, 1, 1},  {-1, 1, h}, {-1, 0, 1},
                             {-1, -1, h}, {0, -1, 1}, {1, -1, h}, {1, 0, 1}};
  for (const auto& m : unit)      // v: around the y axis
    for (const auto& c : unit) {  // u: around the tube
      const double rho = R + r * c[0], y = r * c[1];
      s.points.push_back({Vec3(rho * m[0], y, rho * m[1]), c[2] * m[2]});
    }
  return s;
}

// A control point far out (a typo: 1e12 for −0.35, as the render fuzzer wrote into
// tests/scenes/nurbs_quadrics.pov's torus) makes the hulls of all the sub-nets near it reach
// it, and every ray through them used to split leaf after leaf to the last level: about 0.9 s
// a ray (8×6 pixels of that scene took 42 s). The split budget bounds a ray's work. The
// torus's own rays, grazing ones included, never reach the budget.
TEST(NurbsPatch, AFarControlPointCostsABoundedNumberOfSplits) {
  const NurbsSurface good = torus(1.25, 0.35);
  NurbsSurface broken = good;
  broken.points[9 * 4 + 6].p.y = 1e12;
  const NurbsPatch exact(good), spiked(broken);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.8, 1.8);
  int hits = 0;
  for (int i = 0; i < 200; ++i) {
    const Ray ray{{u(rng), 4, u(rng)}, {0.3 * u(rng), -4, 0.3 * u(rng)}};
    hits += exact.intersect(ray, 0, inf).has_value();
    (void)spiked.intersect(ray, 0, inf);
  }
  EXPECT_GT(hits, 40);
  EXPECT_EQ(exact.queries_over_budget(), 0u);
  EXPECT_GT(spiked.queries_over_budget(), 0u);
}

}  // namespace
}  // namespace solidray
