#include "geometry/isosurface.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "geometry/program_builder_test_support.hpp"
#include "geometry/shape_properties.hpp"
#include "geometry/sphere.hpp"
#include "geometry/torus.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
using Op = FunctionProgram::Op;

// |p| − r
std::shared_ptr<const FunctionProgram> ball(double r) {
  ProgramBuilder b;
  return b.done(b.op(Op::sub, b.radius(), b.constant(r)));
}

// The torus of radii R, r in the x-z plane: √((√(x² + z²) − R)² + y²) − r
std::shared_ptr<const FunctionProgram> torus(double major, double minor) {
  ProgramBuilder b;
  const auto ring = b.op(Op::sub, b.unary(FunctionProgram::Unary::sqrt, b.op(Op::add, b.square(b.var(0)), b.square(b.var(2)))),
                         b.constant(major));
  return b.done(b.op(Op::sub, b.unary(FunctionProgram::Unary::sqrt, b.op(Op::add, b.square(ring), b.square(b.var(1)))),
                     b.constant(minor)));
}

TEST(FunctionProgram, EvaluatesItsTree) {
  const auto f = ball(0.5);
  EXPECT_DOUBLE_EQ((*f)(3, 4, 0), 4.5);
  EXPECT_DOUBLE_EQ((*f)(0, 0, 0), -0.5);
  const auto t = torus(1, 0.25);
  EXPECT_NEAR((*t)(1, 0, 0), -0.25, 1e-15);
  EXPECT_NEAR((*t)(0, 0, 1.5), 0.25, 1e-15);
}

TEST(Isosurface, ABallIsTheSphere) {
  Isosurface::Settings s;
  s.function = ball(0.7);
  const Isosurface iso(s);
  const Sphere sphere({0, 0, 0}, 0.7);
  std::mt19937_64 rng(5);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 origin = testing::random_unit(rng) * 4;
    const Ray aimed{origin, testing::random_unit(rng) * 0.9 - origin};
    const auto a = iso.intersect(aimed, 0, inf), b = sphere.intersect(aimed, 0, inf);
    // A ray grazing the sphere within `accuracy` may go either way.
    if (a.has_value() != b.has_value()) {
      const Vec3 o = aimed.origin, d = normalize(aimed.direction);
      const double miss = length(o - dot(o, d) * d);
      EXPECT_NEAR(miss, 0.7, 2e-3) << i;
      continue;
    }
    if (!a) continue;
    ++hits;
    EXPECT_NEAR(a->t, b->t, 1e-9 * (1 + b->t));
    EXPECT_NEAR(length(iso.normal(aimed, *a) - sphere.normal(aimed, *b)), 0, 1e-6);
  }
  EXPECT_GT(hits, 600);
}

TEST(Isosurface, Properties) {
  Isosurface::Settings s;
  s.function = torus(0.6, 0.25);
  s.max_gradient = 1.01;
  testing::check_shape_properties(Isosurface(s), [](const Vec3& p) {
    const double ring = std::sqrt(p.x * p.x + p.z * p.z) - 0.6;
    return std::sqrt(ring * ring + p.y * p.y) - 0.25;
  }, {{Vec3(-1), Vec3(1)}, 6, 3000});
  // Turned and scaled: t is shared with world space.
  const Transform t = Transform::scale({2, 1, 0.5}).then(Transform::rotate_degrees({20, 35, -10})).then(
      Transform::translate({1, 2, 3}));
  const Isosurface turned(s, t);
  const Torus exact(0.6, 0.25, false, t);
  std::mt19937_64 rng(9);
  int hits = 0;
  for (int i = 0; i < 1000; ++i) {
    const Vec3 origin = Vec3(1, 2, 3) + testing::random_unit(rng) * 6;
    const Ray aimed{origin, Vec3(1, 2, 3) + testing::random_unit(rng) * 0.8 - origin};
    const auto a = turned.intersect(aimed, 0, inf), b = exact.intersect(aimed, 0, inf);
    if (!a || !b) continue;  // grazing rays may differ (`accuracy`); hits must agree
    ++hits;
    EXPECT_NEAR(a->t, b->t, 1e-8 * (1 + b->t)) << i;
  }
  EXPECT_GT(hits, 200);
}

TEST(Isosurface, TheContainerClosesTheSolid) {
  // A ball of radius 1.3 in the box ±1: the box's faces are the surface where it cuts.
  Isosurface::Settings s;
  s.function = ball(1.3);
  const Isosurface cut(s);
  const auto face = cut.intersect(Ray{{0, 0, -5}, {0, 0, 1}}, 0, inf);
  ASSERT_TRUE(face);
  EXPECT_DOUBLE_EQ(face->t, 4);
  EXPECT_NEAR(length(cut.normal(Ray{{0, 0, -5}, {0, 0, 1}}, *face) - Vec3(0, 0, -1)), 0, 1e-12);
  // Through a corner region the ball is the surface.
  const Ray diagonal{{3, 3, 3}, {-1, -1, -1}};
  const auto corner = cut.intersect(diagonal, 0, inf);
  ASSERT_TRUE(corner);
  EXPECT_NEAR(corner->t, 3 - 1.3 / std::sqrt(3.0), 1e-9);
  EXPECT_TRUE(cut.inside({0.9, 0.9, 0}));
  EXPECT_FALSE(cut.inside({0.95, 0.95, 0.95}));
  testing::check_shape_properties(cut, [](const Vec3& p) { return std::max(max_component(abs(p)) - 1, length(p) - 1.3); },
                                  {{Vec3(-1.2), Vec3(1.2)}, 6, 3000});
  // Open: the faces bound the solid but are no surface; the ray finds the ball's inner side.
  s.open = true;
  const Isosurface open(s);
  EXPECT_FALSE(open.intersect(Ray{{0, 0, -5}, {0, 0, 1}}, 0, inf));
  SpanList spans;
  open.spans(Ray{{0, 0, -5}, {0, 0, 1}}, spans);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_LT(spans[0].enter.part, 0);
  // A sphere container.
  s.open = false;
  s.sphere_container = true;
  s.radius = 0.5;
  const Isosurface in_ball(s);
  const auto hit = in_ball.intersect(Ray{{0, 0, -5}, {0, 0, 1}}, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 4.5, 1e-12);
}

// A function that is 0 nowhere and nearly 0 everywhere, in a huge container: each ray's
// walk is bounded (10⁵ steps), so this finishes at once rather than in hours.
TEST(Isosurface, AWalkIsBounded) {
  ProgramBuilder b;
  Isosurface::Settings s;
  s.function = b.done(b.op(Op::add, b.op(Op::mul, b.var(0), b.constant(0)), b.constant(1e-12)));
  s.box_lo = Vec3(-1e12);
  s.box_hi = Vec3(1e12);
  const Isosurface iso(s);
  for (int i = 0; i < 20; ++i) EXPECT_FALSE(iso.intersect(Ray{{0, 0, -5e12}, {0.01 * i, 0.3, 1}}, 0, inf));
}

TEST(Isosurface, ThresholdMovesTheSurface) {
  Isosurface::Settings s;
  s.function = ball(0);
  s.threshold = 0.4;
  const Isosurface iso(s);
  const auto hit = iso.intersect(Ray{{0, -3, 0}, {0, 1, 0}}, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 2.6, 1e-9);
  // A ray that starts inside finds the way out.
  const auto out = iso.intersect(Ray{{0, 0, 0}, {1, 0, 0}}, 0, inf);
  ASSERT_TRUE(out);
  EXPECT_NEAR(out->t, 0.4, 1e-9);
}

}  // namespace
}  // namespace solidray
