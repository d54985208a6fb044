#include "geometry/csg.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/span_algebra.hpp"
#include "geometry/bounds_properties.hpp"
#include "geometry/box.hpp"
#include "geometry/cone.hpp"
#include "geometry/cylinder.hpp"
#include "geometry/disc.hpp"
#include "geometry/plane.hpp"
#include "geometry/quadric.hpp"
#include "geometry/csg_test_support.hpp"
#include "geometry/shape_properties.hpp"
#include "geometry/sphere.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double pi = std::numbers::pi;

using Children = testing::Shapes;
using testing::all_hits;

std::unique_ptr<Sphere> sphere(const Vec3& c, double r, bool inverted = false) {
  return std::make_unique<Sphere>(c, r, Transform{}, inverted);
}

// An axis-aligned box as the intersection of six half-spaces (n·p < d).
std::unique_ptr<Csg> box(const Vec3& lo, const Vec3& hi) {
  Children c;
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 n(0);
    n[axis] = 1;
    c.push_back(std::make_unique<Plane>(n, hi[axis]));
    c.push_back(std::make_unique<Plane>(-n, -lo[axis]));
  }
  return std::make_unique<Csg>(CsgOperation::intersection, std::move(c));
}

double sphere_volume(double r) { return 4.0 / 3.0 * pi * r * r * r; }

// The volume of the lens where two spheres (radii r1, r2, centres d apart) overlap.
double lens_volume(double r1, double r2, double d) {
  if (d >= r1 + r2) return 0;
  return pi * (r1 + r2 - d) * (r1 + r2 - d) *
         (d * d + 2 * d * r2 - 3 * r2 * r2 + 2 * d * r1 + 6 * r1 * r2 - 3 * r1 * r1) / (12 * d);
}

// The volume of a solid by ray integration: an n×n grid of parallel rays along `axis`
// through the square [-extent, extent]² of the other two axes; the span lengths times the
// cell area.
double integrated_volume(const Shape& shape, int axis, double extent, int n) {
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  const double cell = 2 * extent / n;
  double sum = 0;
  SpanList spans;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      Vec3 origin(0), direction(0);
      origin[u] = -extent + (i + 0.5) * cell;
      origin[v] = -extent + (j + 0.5) * cell;
      origin[axis] = -10;
      direction[axis] = 1;
      spans.clear();
      shape.spans({origin, direction}, spans);
      for (const Span& s : spans) sum += std::min(s.exit.t, 20.0) - std::max(s.enter.t, 0.0);
    }
  return sum * cell * cell;
}

void expect_volume(const Shape& shape, double expected, double extent = 1.05) {
  for (int axis : {0, 2}) {
    const double v = integrated_volume(shape, axis, extent, 400);
    EXPECT_NEAR(v / expected, 1.0, 0.005) << "axis " << axis << ": " << v << " vs " << expected;
  }
}

TEST(CsgVolume, SphereIntersectBoxSlab) {
  // |z| < 0.5 cuts a band out of the unit sphere; the other four faces lie outside it.
  Csg band(CsgOperation::intersection, testing::owned(sphere({0, 0, 0}, 1), box({-2, -2, -0.5}, {2, 2, 0.5})));
  const double a = 0.5;
  expect_volume(band, pi * (2 * a - 2 * a * a * a / 3));
}

TEST(CsgVolume, SphereIntersectBoxCap) {
  const double c = 0.3, h = 1 - c;
  Csg cap(CsgOperation::intersection, testing::owned(box({c, -2, -2}, {2, 2, 2}), sphere({0, 0, 0}, 1)));
  expect_volume(cap, pi * h * h * (3 - h) / 3);
}

TEST(CsgVolume, SphereMinusSphere) {
  Csg bitten(CsgOperation::difference, testing::owned(sphere({0, 0, 0}, 1), sphere({0.8, 0.1, 0}, 0.5)));
  expect_volume(bitten, sphere_volume(1) - lens_volume(1, 0.5, std::hypot(0.8, 0.1)));
}

TEST(CsgVolume, Lens) {
  Csg lens(CsgOperation::intersection, testing::owned(sphere({-0.3, 0, 0}, 0.8), sphere({0.4, 0, 0}, 0.7)));
  expect_volume(lens, lens_volume(0.8, 0.7, 0.7));
}

TEST(CsgVolume, InfiniteCylinderCutByTwoPlanes) {
  // The notes' finite cylinder: the quadric x² + z² − r² ≤ 0 between the planes y = −0.4 and
  // y = 0.7, so the volume is πr²h.
  const double r = 0.6;
  Csg cylinder(CsgOperation::intersection,
               testing::owned(std::make_unique<Quadric>(Vec3(1, 0, 1), Vec3(0), Vec3(0), -r * r),
                        std::make_unique<Plane>(Vec3(0, 1, 0), 0.7), std::make_unique<Plane>(Vec3(0, -1, 0), 0.4)));
  expect_volume(cylinder, pi * r * r * 1.1);
}

TEST(CsgVolume, CylinderPrimitiveMinusBox) {
  // A capped cylinder (radius 0.8, height 1.6) with a box cut out of its top half:
  // the box spans x ∈ [0, 2], so it removes the half of the top 0.6 with x > 0.
  Csg notched(CsgOperation::difference,
              testing::owned(std::make_unique<Cylinder>(Vec3(0, -0.8, 0), Vec3(0, 0.8, 0), 0.8),
                       std::make_unique<Box>(Vec3(0, 0.2, -2), Vec3(2, 2, 2))));
  expect_volume(notched, pi * 0.64 * 1.6 - 0.5 * pi * 0.64 * 0.6);
}

TEST(CsgVolume, MergeAndUnionHaveTheSameSolid) {
  const double expected = sphere_volume(0.8) + sphere_volume(0.7) - lens_volume(0.8, 0.7, 0.7);
  for (CsgOperation op : {CsgOperation::merge, CsgOperation::union_}) {
    Csg blob(op, testing::owned(sphere({-0.3, 0, 0}, 0.8), sphere({0.4, 0, 0}, 0.7)));
    expect_volume(blob, expected, 1.2);
  }
}

// Points spread evenly on the unit sphere (a Fibonacci lattice).
std::vector<Vec3> fibonacci_sphere(int n) {
  std::vector<Vec3> points;
  const double golden = pi * (3 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double y = 1 - (i + 0.5) * 2.0 / n, r = std::sqrt(1 - y * y);
    points.emplace_back(r * std::cos(golden * i), y, r * std::sin(golden * i));
  }
  return points;
}

// A golf ball: the unit sphere minus n dimples of radius r centred at 1 + r/2.
std::unique_ptr<Csg> golf_ball(int n, double r) {
  Children c;
  c.push_back(sphere({0, 0, 0}, 1));
  for (const Vec3& p : fibonacci_sphere(n)) c.push_back(sphere(p * (1 + 0.5 * r), r));
  return std::make_unique<Csg>(CsgOperation::difference, std::move(c));
}

TEST(CsgVolume, GolfBallWithSeparateDimples) {
  const int n = 60;
  const double r = 0.15;
  const auto ball = golf_ball(n, r);
  expect_volume(*ball, sphere_volume(1) - n * lens_volume(1, r, 1 + 0.5 * r));
}

TEST(CsgVolume, NestedDifferences) {
  // A − (B − C) with concentric spheres of radii 2, 1.5, 1: a ball inside a shell.
  Csg inner(
      CsgOperation::difference,
      testing::owned(sphere({0, 0, 0}, 2), std::make_unique<Csg>(CsgOperation::difference,
                                                           testing::owned(sphere({0, 0, 0}, 1.5), sphere({0, 0, 0}, 1)))));
  expect_volume(inner, sphere_volume(2) - sphere_volume(1.5) + sphere_volume(1), 2.05);

  SpanList spans;
  inner.spans({{0, 0, -5}, {0, 0, 1}}, spans);
  ASSERT_EQ(spans.size(), 3u);
  EXPECT_DOUBLE_EQ(spans[0].enter.t, 3);
  EXPECT_DOUBLE_EQ(spans[0].exit.t, 3.5);
  EXPECT_DOUBLE_EQ(spans[1].enter.t, 4);
  EXPECT_DOUBLE_EQ(spans[1].exit.t, 6);
  EXPECT_DOUBLE_EQ(spans[2].enter.t, 6.5);
  EXPECT_DOUBLE_EQ(spans[2].exit.t, 7);
  // B's surface is cut out once (flipped); C's twice (not flipped).
  EXPECT_FALSE(spans[0].enter.flip);
  EXPECT_TRUE(spans[0].exit.flip);
  EXPECT_FALSE(spans[1].enter.flip);
  const Ray ray{{0, 0, -5}, {0, 0, 1}};
  auto hit = inner.intersect(ray, 3.2, inf);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 3.5);
  EXPECT_NEAR(inner.normal(ray, *hit).z, 1, 1e-12);  // the shell's inner wall faces the gap
  hit = inner.intersect(ray, 3.7, inf);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 4);
  EXPECT_NEAR(inner.normal(ray, *hit).z, -1, 1e-12);  // the inner ball's outside
}

TEST(Csg, HoleWallNormalPointsOutOfTheRemainingSolid) {
  auto cutter = sphere({0, 0, 0}, 1);
  const Shape* cutter_surface = cutter.get();
  Csg shell(CsgOperation::difference, testing::owned(sphere({0, 0, 0}, 2), std::move(cutter)));
  const Ray ray{{0, 0, -5}, {0, 0, 1}};
  auto hit = shell.intersect(ray, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 3);
  EXPECT_FALSE(hit->flip);
  EXPECT_NEAR(surface_normal(ray, *hit).z, -1, 1e-12);

  hit = shell.intersect(ray, 3 + 1e-9, inf);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 4);
  EXPECT_EQ(hit->shape, cutter_surface);  // the primitive hit, for its material
  EXPECT_TRUE(hit->flip);
  // At (0,0,-1) the remaining shell's outward normal points into the hole: +z.
  EXPECT_NEAR(surface_normal(ray, *hit).z, 1, 1e-12);
  EXPECT_NEAR(shell.normal(ray, *hit).z, 1, 1e-12);
  EXPECT_NEAR(hit->shape->normal(ray, *hit).z, -1, 1e-12);  // the cutter's own normal
}

TEST(Csg, RaysFromInside) {
  Csg shell(CsgOperation::difference, testing::owned(sphere({0, 0, 0}, 2), sphere({0, 0, 0}, 1)));
  // From inside the shell material: the hole's wall ahead, leaving the solid.
  Ray ray{{0, 0, -1.5}, {0, 0, 1}};
  auto hit = shell.intersect(ray, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 0.5);
  EXPECT_NEAR(surface_normal(ray, *hit).z, 1, 1e-12);
  EXPECT_TRUE(shell.inside(ray.origin));
  // From the centre of the hole: the far wall, whose outward normal faces the centre.
  ray = {{0, 0, 0}, {0, 0, 2}};
  hit = shell.intersect(ray, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 0.5);
  EXPECT_NEAR(surface_normal(ray, *hit).z, -1, 1e-12);
  EXPECT_FALSE(shell.inside(ray.origin));
  SpanList spans;
  shell.spans(ray, spans);
  ASSERT_EQ(spans.size(), 2u);
  EXPECT_DOUBLE_EQ(spans[0].enter.t, -1);
  EXPECT_DOUBLE_EQ(spans[1].enter.t, 0.5);

  // A half-space: the ray starts inside and the spans reach −∞.
  Csg ground(CsgOperation::difference, testing::owned(std::make_unique<Plane>(Vec3(0, 1, 0), 0), sphere({0, -1, 0}, 0.5)));
  ray = {{0, -3, 0}, {0, 1, 0}};
  spans.clear();
  ground.spans(ray, spans);
  ASSERT_EQ(spans.size(), 2u);
  EXPECT_EQ(spans[0].enter.t, -inf);
  EXPECT_DOUBLE_EQ(spans[0].exit.t, 1.5);
  EXPECT_DOUBLE_EQ(spans[1].enter.t, 2.5);
  EXPECT_DOUBLE_EQ(spans[1].exit.t, 3);
  hit = ground.intersect(ray, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 1.5);
}

TEST(Csg, UnionKeepsInnerSurfacesMergeDoesNot) {
  const Ray ray{{-5, 0, 0}, {1, 0, 0}};
  // Spheres over [-1, 1] and [0, 2] along x.
  Csg u(CsgOperation::union_, testing::owned(sphere({0, 0, 0}, 1), sphere({1, 0, 0}, 1)));
  Csg m(CsgOperation::merge, testing::owned(sphere({0, 0, 0}, 1), sphere({1, 0, 0}, 1)));
  EXPECT_EQ(all_hits(u, ray), (std::vector<double>{4, 5, 6, 7}));
  EXPECT_EQ(all_hits(m, ray), (std::vector<double>{4, 7}));
  SpanList a, b;
  u.spans(ray, a);
  m.spans(ray, b);
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_DOUBLE_EQ(a[0].exit.t, 7);
  EXPECT_TRUE(u.inside({1.5, 0, 0}));
  EXPECT_FALSE(u.inside({2.5, 0, 0}));
}

TEST(Csg, InverseIsDeMorgan) {
  // inverse union {A B} = intersection {inverse A, inverse B}, and the reverse.
  Csg inverted_union(CsgOperation::union_, testing::owned(sphere({0, 0, 0}, 1), sphere({1, 0, 0}, 1)), true);
  Csg intersection_of_inverses(CsgOperation::intersection,
                               testing::owned(sphere({0, 0, 0}, 1, true), sphere({1, 0, 0}, 1, true)));
  Csg inverted_intersection(CsgOperation::intersection, testing::owned(sphere({0, 0, 0}, 1), sphere({1, 0, 0}, 1)), true);
  Csg merge_of_inverses(CsgOperation::merge, testing::owned(sphere({0, 0, 0}, 1, true), sphere({1, 0, 0}, 1, true)));
  EXPECT_EQ(inverted_union.bounds().lo.x, -inf);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int i = 0; i < 500; ++i) {
    const Ray ray{{u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}};
    for (auto [x, y] : {std::pair<const Shape*, const Shape*>{&inverted_union, &intersection_of_inverses},
                        {&inverted_intersection, &merge_of_inverses}}) {
      SpanList sx, sy;
      x->spans(ray, sx);
      y->spans(ray, sy);
      ASSERT_EQ(sx.size(), sy.size());
      for (std::size_t k = 0; k < sx.size(); ++k) {
        EXPECT_EQ(sx[k].enter.t, sy[k].enter.t);
        EXPECT_EQ(sx[k].exit.t, sy[k].exit.t);
      }
      const auto hx = x->intersect(ray, 0, inf), hy = y->intersect(ray, 0, inf);
      ASSERT_EQ(hx.has_value(), hy.has_value());
      if (hx) {
        EXPECT_EQ(hx->t, hy->t);
        EXPECT_NEAR(dot(x->normal(ray, *hx), y->normal(ray, *hy)), 1, 1e-12);
      }
      EXPECT_EQ(x->inside(ray.origin), y->inside(ray.origin));
    }
  }
}

TEST(Csg, Bounds) {
  Csg u(CsgOperation::union_, testing::owned(sphere({0, 0, 0}, 1), sphere({3, 0, 0}, 1)));
  EXPECT_NEAR(u.bounds().lo.x, -1, 1e-12);
  EXPECT_NEAR(u.bounds().hi.x, 4, 1e-12);
  Csg i(CsgOperation::intersection, testing::owned(sphere({0, 0, 0}, 1), sphere({1.5, 0, 0}, 1)));
  EXPECT_NEAR(i.bounds().lo.x, 0.5, 1e-12);
  EXPECT_NEAR(i.bounds().hi.x, 1, 1e-12);
  Csg d(CsgOperation::difference, testing::owned(sphere({0, 0, 0}, 1), sphere({1, 0, 0}, 5)));
  EXPECT_NEAR(d.bounds().hi.x, 1, 1e-12);
  Csg apart(CsgOperation::intersection, testing::owned(sphere({0, 0, 0}, 1), sphere({5, 0, 0}, 1)));
  EXPECT_TRUE(apart.bounds().empty());
  EXPECT_FALSE(apart.intersect({{0, 0, -5}, {0, 0, 1}}, 0, inf));
  EXPECT_THROW(Csg(CsgOperation::union_, {}), std::invalid_argument);
}

// The golf tee's stem (bench/scenes/golfball.pov): an infinite cylinder along y between two
// half-spaces. Each child is unbounded, but the cylinder bounds x and z and the planes bound
// y from either side, so their overlap is a finite box that Embree can cull by.
std::unique_ptr<Csg> tee_stem() {
  return std::make_unique<Csg>(
      CsgOperation::intersection,
      testing::owned(std::make_unique<Quadric>(Vec3(1, 0, 1), Vec3(0), Vec3(0), -0.09 * 0.09),
                     std::make_unique<Plane>(Vec3(0, 1, 0), 0.75), std::make_unique<Plane>(Vec3(0, -1, 0), -0.25)));
}

TEST(Csg, GolfTeeGetsFiniteBounds) {
  const auto stem = tee_stem();
  const Bounds3 b = stem->bounds();
  ASSERT_TRUE(b.is_finite());
  EXPECT_NEAR(b.lo.x, -0.09, 1e-9);
  EXPECT_NEAR(b.hi.z, 0.09, 1e-9);
  EXPECT_EQ(b.lo.y, 0.25);
  EXPECT_EQ(b.hi.y, 0.75);
  EXPECT_GT(testing::check_bounds_hold_the_solid(*stem, {Vec3(-0.3, 0, -0.3), Vec3(0.3, 1, 0.3)}, 11), 500);
  testing::check_shape_properties(
      *stem,
      [](const Vec3& p) { return std::max({p.x * p.x + p.z * p.z - 0.09 * 0.09, p.y - 0.75, 0.25 - p.y}); },
      {.aim = {Vec3(-0.12, 0.2, -0.12), Vec3(0.12, 0.8, 0.12)}, .rays = 5000, .seed = 12});

  // The whole tee, turned and moved as an object would be: still finite.
  Children parts;
  parts.push_back(tee_stem());
  parts.push_back(std::make_unique<Cone>(Vec3(0, 0.75, 0), 0.09, Vec3(0, 0.9, 0), 0.24));
  parts.push_back(std::make_unique<Cone>(Vec3(0, 0.25, 0), 0.09, Vec3(0, 0, 0), 0.01));
  const Csg tee(CsgOperation::union_, std::move(parts));
  EXPECT_TRUE(tee.bounds().is_finite());
  EXPECT_GT(testing::check_bounds_hold_the_solid(tee, {Vec3(-0.3, -0.1, -0.3), Vec3(0.3, 1, 0.3)}, 13), 500);

  // A box made of six planes is bounded by them; an intersection that leaves one axis
  // open (a cylinder along y cut by a tilted plane) is not.
  const auto six = box({-1, -2, -3}, {1, 2, 3});
  EXPECT_EQ(six->bounds().lo.z, -3);
  EXPECT_EQ(six->bounds().hi.y, 2);
  const Csg open(CsgOperation::intersection,
                 testing::owned(std::make_unique<Quadric>(Vec3(1, 0, 1), Vec3(0), Vec3(0), -1),
                                std::make_unique<Plane>(Vec3(0, 1, 1), 0)));
  EXPECT_FALSE(open.bounds().is_finite());
  EXPECT_EQ(open.bounds().hi.y, inf);
  EXPECT_GT(testing::check_bounds_hold_the_solid(open, {Vec3(-2), Vec3(2)}, 14), 500);
}

// A hyperboloid, cone or paraboloid (shapes.inc's, unbounded) between two planes is finite
// across them: chess2.pov's pawn neck gets POV-Ray 3.7's box (min_extent/max_extent ±1.346
// from y = 2.5 to 5.5), holds its solid and keeps its hits (culling by the new boxes cuts
// nothing off).
TEST(Csg, QuadricsBetweenPlanesGetFiniteBounds) {
  auto between = [](std::unique_ptr<Shape> quadric) {
    return std::make_unique<Csg>(CsgOperation::intersection,
                                 testing::owned(std::make_unique<Plane>(Vec3(0, 1, 0), 5.5), std::move(quadric),
                                                std::make_unique<Plane>(Vec3(0, -1, 0), -2.5)));
  };
  const Transform neck = Transform::translate({0, 5, 0}).then(Transform::scale({0.5, 1, 0.5}));
  const auto pawn = between(std::make_unique<Quadric>(Vec3(1, -1, 1), Vec3(0), Vec3(0), -1, neck));
  const Bounds3 b = pawn->bounds();
  ASSERT_TRUE(b.is_finite());
  EXPECT_NEAR(b.hi.x, 1.346291, 1e-6);
  EXPECT_NEAR(b.lo.z, -1.346291, 1e-6);
  EXPECT_EQ(b.lo.y, 2.5);
  EXPECT_EQ(b.hi.y, 5.5);
  const Bounds3 sample{Vec3(-3, 2, -3), Vec3(3, 6, 3)};
  EXPECT_GT(testing::check_bounds_hold_the_solid(*pawn, sample, 31), 500);
  testing::check_shape_properties(
      *pawn,
      [](const Vec3& p) {
        const double x = p.x / 0.5, y = p.y - 5, z = p.z / 0.5;
        return std::max({x * x - y * y + z * z - 1, p.y - 5.5, 2.5 - p.y});
      },
      {.aim = {Vec3(-1.5, 2.3, -1.5), Vec3(1.5, 5.7, 1.5)}, .rays = 5000, .seed = 32});
  // A cone about x (y² + z² ≤ x², both nappes) and a paraboloid (y² + z² ≤ x) between
  // planes across x: finite, and they hold their solids.
  for (const auto& [abc, ghi] : {std::pair{Vec3(-1, 1, 1), Vec3(0)}, std::pair{Vec3(0, 1, 1), Vec3(-1, 0, 0)}}) {
    const Csg cut(CsgOperation::intersection,
                  testing::owned(std::make_unique<Quadric>(abc, Vec3(0), ghi, 0),
                                 std::make_unique<Plane>(Vec3(1, 0, 0), 2), std::make_unique<Plane>(Vec3(-1, 0, 0), 1)));
    EXPECT_TRUE(cut.bounds().is_finite());
    EXPECT_GT(testing::check_bounds_hold_the_solid(cut, {Vec3(-3), Vec3(3)}, 33), 500);
  }
}

// Partly bounded children inside other nodes: every kind of node over half-spaces, slabs
// and cylinders, inverted or not, keeps its solid and surface inside its box, and its hits
// agree with its spans (the property tests), so that no culling by the new boxes cuts
// anything off.
TEST(Csg, PartlyBoundedChildrenInEveryKindOfNode) {
  auto cylinder_y = [] { return std::make_unique<Quadric>(Vec3(1, 0, 1), Vec3(0), Vec3(0), -0.5); };
  auto slab_z = [] { return std::make_unique<Quadric>(Vec3(0, 0, 1), Vec3(0), Vec3(0, 0, -0.2), -0.6); };
  auto below = [](double d) { return std::make_unique<Plane>(Vec3(0, 1, 0), d); };
  const Bounds3 sample{Vec3(-2), Vec3(2)};
  unsigned seed = 20;
  for (const bool inverted : {false, true}) {
    const Csg capsule(CsgOperation::intersection, testing::owned(cylinder_y(), slab_z(), below(0.8), std::make_unique<Plane>(Vec3(0, -1, 0), 0.9)), inverted);
    EXPECT_EQ(capsule.bounds().is_finite(), !inverted);
    EXPECT_GT(testing::check_bounds_hold_the_solid(capsule, sample, ++seed), 100);
    for (const CsgOperation op : {CsgOperation::union_, CsgOperation::merge, CsgOperation::difference}) {
      Children c;
      c.push_back(sphere({0.2, 0, 0}, 0.9));
      c.push_back(std::make_unique<Csg>(CsgOperation::intersection,
                                        testing::owned(cylinder_y(), below(0.3), std::make_unique<Plane>(Vec3(0, -1, 0), 0.5))));
      c.push_back(std::make_unique<Csg>(CsgOperation::intersection, testing::owned(slab_z(), below(-0.4))));
      const Csg node(op, std::move(c), inverted);
      EXPECT_GT(testing::check_bounds_hold_the_solid(node, sample, ++seed), 100);
      // Hits are span ends past t_min, whatever culled what.
      std::mt19937_64 rng(++seed);
      std::uniform_real_distribution<double> u(-2, 2);
      SpanList spans;
      for (int i = 0; i < 3000; ++i) {
        const Ray ray{{u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}};
        spans.clear();
        node.spans(ray, spans);
        const double t_min = 0.01 * u(rng);
        const SpanEnd* first = first_surface_end(spans, t_min, inf);
        const auto hit = node.intersect(ray, t_min, inf);
        if (op == CsgOperation::union_ && !inverted) continue;  // its inner surfaces are hits too
        ASSERT_EQ(hit.has_value(), first != nullptr) << "ray " << i;
        if (hit) {
          EXPECT_NEAR(hit->t, first->t, 1e-9 * (1 + std::abs(first->t))) << "ray " << i;
        }
      }
    }
  }
}

TEST(Csg, OpenCapsOfAPrimitiveAreNeverHit) {
  // An open cylinder bounds its solid at the missing caps (negative part) without a
  // surface there: inside a big sphere, a ray along the axis sees nothing.
  const Ray axis{{0, 0, -20}, {0, 0, 1}};
  Csg tube(CsgOperation::intersection,
           testing::owned(sphere({0, 0, 0}, 10), std::make_unique<Cylinder>(Vec3(0, 0, -5), Vec3(0, 0, 5), 1, true)));
  SpanList spans;
  tube.spans(axis, spans);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_DOUBLE_EQ(spans[0].enter.t, 15);
  EXPECT_FALSE(tube.intersect(axis, 0, inf));
  // Cut short by a smaller sphere, the sphere's surface is what the ray meets.
  Csg capped(CsgOperation::intersection,
             testing::owned(sphere({0, 0, 0}, 2), std::make_unique<Cylinder>(Vec3(0, 0, -5), Vec3(0, 0, 5), 1, true)));
  const auto hit = capped.intersect(axis, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 18);
}

// A disc's inside is the whole half-space behind it (POV-Ray's), so a subtracted disc cuts
// its base along the whole plane, also far outside the disc's own small box. (The disc was
// culled by that box, leaving the sphere whole.)
TEST(Csg, SubtractedDiscCutsAlongTheWholePlane) {
  auto node = [](CsgOperation op) {
    return Csg(op, testing::owned(sphere({0, 0, 0}, 1), std::make_unique<Disc>(Vec3(0, 0, 0), Vec3(0, 1, 0), 0.3)));
  };
  const Csg cut = node(CsgOperation::difference);
  // Straight up at x = 0.6: the lower half of the sphere is gone, and the plane has no
  // surface outside the disc, so the ray first meets the upper half from inside.
  const Ray up{{0.6, -5, 0}, {0, 1, 0}};
  const auto hit = cut.intersect(up, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 5 + 0.8, 1e-12);
  EXPECT_FALSE(cut.inside({0.6, -0.5, 0}));
  EXPECT_TRUE(cut.inside({0.6, 0.5, 0}));
  EXPECT_TRUE(std::isinf(cut.solid_bounds().lo.x) || cut.solid_bounds().lo.x <= -1);
  // Through the disc itself, the ray meets the disc's surface at the cut.
  const auto centre = cut.intersect(Ray{{0.1, -5, 0}, {0, 1, 0}}, 0, inf);
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->t, 5, 1e-12);
  // The same solid from the inverted disc in an intersection, and a disc in a union that
  // is itself subtracted.
  const Csg twice(CsgOperation::difference,
                  testing::owned(sphere({0, 0, 0}, 1),
                                 std::make_unique<Csg>(CsgOperation::union_,
                                                       testing::owned(std::make_unique<Disc>(Vec3(0, 0, 0), Vec3(0, 1, 0), 0.3),
                                                                      sphere({5, 5, 5}, 0.1)))));
  const auto through_union = twice.intersect(up, 0, inf);
  ASSERT_TRUE(through_union);
  EXPECT_NEAR(through_union->t, 5 + 0.8, 1e-12);
  EXPECT_FALSE(twice.inside({-0.6, -0.5, 0.2}));
}

// The brute-force reference for a node with many children: every child's spans, combined
// by the algebra without any culling.
SpanList brute_force_spans(const Csg& node, const Ray& ray) {
  SpanList all, out;
  const auto& c = node.children();
  const std::size_t begin = node.operation() == CsgOperation::difference ? 1 : 0;
  for (std::size_t k = begin; k < c.size(); ++k) c[k]->spans(ray, all);
  unite_in_place(all);
  if (node.operation() != CsgOperation::difference) return all;
  SpanList base;
  c[0]->spans(ray, base);
  subtract_spans(base, all, out);
  return out;
}

std::optional<double> brute_force_hit(const Csg& node, const Ray& ray) {
  if (node.operation() == CsgOperation::union_) {
    std::optional<double> best;
    for (const auto& c : node.children())
      if (auto h = c->intersect(ray, 0, inf); h && (!best || h->t < *best)) best = h->t;
    return best;
  }
  const SpanList s = brute_force_spans(node, ray);
  if (const SpanEnd* e = first_surface_end(s, 0, inf)) return e->t;
  return std::nullopt;
}

TEST(Csg, ManyChildrenMatchBruteForce) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1), radius(0.02, 0.3);
  // Overlapping random cutters on a sphere's surface, and random blobs for union / merge.
  Children cutters, blobs_u, blobs_m;
  cutters.push_back(sphere({0, 0, 0}, 1));
  for (int i = 0; i < 600; ++i) cutters.push_back(sphere(normalize(Vec3(u(rng), u(rng), u(rng))) * 1.05, radius(rng)));
  for (int i = 0; i < 400; ++i) {
    const Vec3 c(2 * u(rng), 2 * u(rng), 2 * u(rng));
    const double r = radius(rng);
    blobs_u.push_back(sphere(c, r));
    blobs_m.push_back(sphere(c, r));
  }
  blobs_u.push_back(std::make_unique<Plane>(Vec3(0, 1, 0), -1.9));  // unbounded children too
  blobs_m.push_back(std::make_unique<Plane>(Vec3(0, 1, 0), -1.9));
  const Csg ball(CsgOperation::difference, std::move(cutters));
  const Csg u_node(CsgOperation::union_, std::move(blobs_u));
  const Csg m_node(CsgOperation::merge, std::move(blobs_m));
  int hits = 0;
  for (int i = 0; i < 3000; ++i) {
    // Rays from outside aimed at the solids, and rays from inside them.
    const Vec3 origin = (i % 2) ? Vec3(u(rng), u(rng), u(rng)) * 0.9 : normalize(Vec3(u(rng), u(rng), u(rng))) * 5;
    const Ray ray{origin, Vec3(u(rng), u(rng), u(rng)) * 1.1 - origin * (i % 2 ? 0 : 0.2)};
    for (const Csg* node : {&ball, &u_node, &m_node}) {
      SpanList fast;
      node->spans(ray, fast);
      const SpanList slow = brute_force_spans(*node, ray);
      ASSERT_EQ(fast.size(), slow.size()) << "ray " << i;
      for (std::size_t k = 0; k < fast.size(); ++k) {
        EXPECT_EQ(fast[k].enter.t, slow[k].enter.t);
        EXPECT_EQ(fast[k].exit.t, slow[k].exit.t);
      }
      const auto hit = node->intersect(ray, 0, inf);
      const auto expected = brute_force_hit(*node, ray);
      ASSERT_EQ(hit.has_value(), expected.has_value()) << "ray " << i;
      if (hit) {
        EXPECT_EQ(hit->t, *expected) << "ray " << i;
        ++hits;
      }
      const Vec3 p = ray.at(0.37);
      bool in = false;
      for (const Span& s : slow) in |= s.enter.t < 0.37 && 0.37 < s.exit.t;
      EXPECT_EQ(node->inside(p), in) << "ray " << i;
    }
    if (HasFailure()) break;
  }
  EXPECT_GT(hits, 2000);
}

// Implicit functions (f < 0 inside) for the property tests, combined by min / max.
testing::ImplicitFunction sphere_f(const Vec3& c, double r) {
  return [=](const Vec3& p) { return length_squared(p - c) - r * r; };
}

TEST(CsgProperties, Merge) {
  Csg m(CsgOperation::merge, testing::owned(sphere({-0.3, 0, 0}, 0.8), sphere({0.4, 0.1, 0}, 0.7)));
  auto f1 = sphere_f({-0.3, 0, 0}, 0.8), f2 = sphere_f({0.4, 0.1, 0}, 0.7);
  testing::check_shape_properties(m, [&](const Vec3& p) { return std::min(f1(p), f2(p)); },
                                  {.aim = {Vec3(-1.2), Vec3(1.2)}, .rays = 5000});
}

// A union's nearest hit is a child's nearest hit, which is the first span boundary only
// when the children do not overlap: the property test takes disjoint children.
TEST(CsgProperties, UnionOfDisjointChildren) {
  Csg u(CsgOperation::union_, testing::owned(sphere({-0.6, 0, 0}, 0.5), sphere({0.6, 0.1, 0}, 0.5)));
  auto f1 = sphere_f({-0.6, 0, 0}, 0.5), f2 = sphere_f({0.6, 0.1, 0}, 0.5);
  testing::check_shape_properties(u, [&](const Vec3& p) { return std::min(f1(p), f2(p)); },
                                  {.aim = {Vec3(-1.2), Vec3(1.2)}, .rays = 5000});
}

TEST(CsgProperties, LensIntersection) {
  Csg lens(CsgOperation::intersection, testing::owned(sphere({-0.3, 0, 0}, 0.8), sphere({0.4, 0, 0}, 0.7)));
  auto f1 = sphere_f({-0.3, 0, 0}, 0.8), f2 = sphere_f({0.4, 0, 0}, 0.7);
  testing::check_shape_properties(lens, [&](const Vec3& p) { return std::max(f1(p), f2(p)); },
                                  {.aim = {Vec3(-1), Vec3(1)}, .rays = 5000});
}

TEST(CsgProperties, Difference) {
  Csg d(CsgOperation::difference, testing::owned(sphere({0, 0, 0}, 1), sphere({0.8, 0.1, 0}, 0.5)));
  auto f1 = sphere_f({0, 0, 0}, 1), f2 = sphere_f({0.8, 0.1, 0}, 0.5);
  testing::check_shape_properties(d, [&](const Vec3& p) { return std::max(f1(p), -f2(p)); },
                                  {.aim = {Vec3(-1.2), Vec3(1.2)}, .rays = 5000});
}

TEST(CsgProperties, GolfBall) {
  const auto ball = golf_ball(40, 0.2);
  std::vector<testing::ImplicitFunction> dimples;
  for (const Vec3& c : fibonacci_sphere(40)) dimples.push_back(sphere_f(c * 1.1, 0.2));
  const auto ball_f = sphere_f({0, 0, 0}, 1);
  testing::check_shape_properties(*ball,
                                  [&](const Vec3& p) {
                                    double cut = inf;
                                    for (const auto& d : dimples) cut = std::min(cut, d(p));
                                    return std::max(ball_f(p), -cut);
                                  },
                                  {.aim = {Vec3(-1.2), Vec3(1.2)}, .rays = 5000});
}

TEST(CsgProperties, InvertedNestedTree) {
  // inverse (box − sphere): everything outside a box, plus the sphere's inside.
  Csg node(CsgOperation::difference, testing::owned(box({-1, -1, -1}, {1, 1, 1}), sphere({0.5, 0, 0}, 0.7)), true);
  const auto s = sphere_f({0.5, 0, 0}, 0.7);
  testing::check_shape_properties(node,
                                  [&](const Vec3& p) {
                                    const double b = max_component(abs(p)) - 1;
                                    return -std::max(b, -s(p));
                                  },
                                  {.aim = {Vec3(-1.5), Vec3(1.5)}, .rays = 5000});
}

}  // namespace
}  // namespace solidray
