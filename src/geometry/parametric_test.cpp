#include "geometry/parametric.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "core/error.hpp"
#include "geometry/program_builder_test_support.hpp"
#include "geometry/torus.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double pi = std::numbers::pi;
using Unary = FunctionProgram::Unary;
using Op = FunctionProgram::Op;

// The torus of radii R and r in the x-z plane, as POV-Ray's torus lies:
// x = (R + r·cos v)·cos u, y = r·sin v, z = (R + r·cos v)·sin u (u = x, v = y in the programs).
Parametric::Settings torus(double R, double r) {
  Parametric::Settings s;
  auto ring = [&](ProgramBuilder& b) {
    return b.op(Op::add, b.constant(R), b.op(Op::mul, b.constant(r), b.unary(Unary::cos, b.var(1))));
  };
  {
    ProgramBuilder b;
    s.functions[0] = b.done(b.op(Op::mul, ring(b), b.unary(Unary::cos, b.var(0))));
  }
  {
    ProgramBuilder b;
    s.functions[1] = b.done(b.op(Op::mul, b.constant(r), b.unary(Unary::sin, b.var(1))));
  }
  {
    ProgramBuilder b;
    s.functions[2] = b.done(b.op(Op::mul, ring(b), b.unary(Unary::sin, b.var(0))));
  }
  s.u1 = s.v1 = 0;
  s.u2 = s.v2 = 2 * pi;
  s.box_lo = Vec3(-2);
  s.box_hi = Vec3(2);
  return s;
}

// Against the exact torus, on seeded random rays through its box: the same hits (t within
// 10⁻⁷), normals along the torus's, misses where it misses — placed by a transformation.
TEST(Parametric, MatchesTheTorusItDescribes) {
  const Transform placed = Transform::rotate_degrees({25, 40, 10}).then(Transform::translate({0.3, -0.5, 1}));
  const Parametric p(torus(1, 0.35), placed);
  const Torus exact(1, 0.35, false, placed);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> in(-1.6, 1.6), dir(-1, 1);
  int hits = 0, misses = 0;
  for (int i = 0; i < 400; ++i) {
    const Vec3 target = placed.point({in(rng), 0.5 * in(rng), in(rng)});
    const Vec3 d = normalize(Vec3(dir(rng), dir(rng), dir(rng)));
    const Ray ray{target - 6.0 * d, d};
    const auto a = p.intersect(ray, 0, inf);
    const auto b = exact.intersect(ray, 0, inf);
    ASSERT_EQ(a.has_value(), b.has_value()) << i;
    if (!a) {
      ++misses;
      continue;
    }
    ++hits;
    EXPECT_NEAR(a->t, b->t, 1e-7) << i;
    const Vec3 na = normalize(p.normal(ray, *a)), nb = normalize(exact.normal(ray, *b));
    EXPECT_NEAR(std::abs(dot(na, nb)), 1, 1e-6) << i;
    // Re-shot from just past the hit, the ray does not find the same point again.
    if (const auto again = p.intersect(ray, a->t + 1e-6, inf)) { EXPECT_GT(again->t, a->t + 1e-6); }
  }
  EXPECT_GT(hits, 100);
  EXPECT_GT(misses, 50);
}

// A shell, not a solid; its bounds hold the surface cut to the container; only the part
// inside the container is drawn.
TEST(Parametric, AShellCutByItsContainer) {
  Parametric::Settings s = torus(1, 0.35);
  s.box_lo = {-2, -2, -2};
  s.box_hi = {2, 2, 0};  // z ≤ 0: the near half of the ring only
  const Parametric p(s);
  EXPECT_FALSE(p.inside({1, 0, 0}));
  SpanList spans;
  p.spans({{0, 0, -5}, {0, 0, 1}}, spans);
  EXPECT_TRUE(spans.empty());
  const Bounds3 b = p.bounds();
  EXPECT_LE(b.hi.z, 0.0);
  EXPECT_LE(b.hi.x, 1.4);
  EXPECT_GE(b.hi.x, 1.35);
  // Down through the tube at z = −1: hits the top of the tube (y = 0.35).
  const auto near_half = p.intersect({{0, 5, -1}, {0, -1, 0}}, 0, inf);
  ASSERT_TRUE(near_half);
  EXPECT_NEAR(near_half->t, 5 - 0.35, 1e-7);
  // At z = +1 the ring is outside the container.
  EXPECT_FALSE(p.intersect({{0, 5, 1}, {0, -1, 0}}, 0, inf));
  // A sphere container of radius 1.1 about (1, 0, 0) keeps the tube near x = 1 only.
  s.sphere_container = true;
  s.centre = {1, 0, 0};
  s.radius = 0.5;
  const Parametric q(s);
  EXPECT_TRUE(q.intersect({{1, 5, 0}, {0, -1, 0}}, 0, inf));
  EXPECT_FALSE(q.intersect({{-1, 5, 0}, {0, -1, 0}}, 0, inf));
}

// The parameters at a hit are POV-Ray's u and v (for uv_mapping), not the normalised ones.
TEST(Parametric, UvAreTheParameters) {
  const Parametric p(torus(1, 0.35));
  const Ray ray{{0, 5, -1}, {0, -1, 0}};  // the top of the tube at u = 3π/2, v = π/2
  const auto hit = p.intersect(ray, 0, inf);
  ASSERT_TRUE(hit);
  const Vec3 uv = p.uv_point(ray, *hit);
  EXPECT_NEAR(uv.x, 1.5 * pi, 1e-6);
  EXPECT_NEAR(uv.y, 0.5 * pi, 1e-6);
}

TEST(Parametric, BadSettingsAreErrors) {
  Parametric::Settings s = torus(1, 0.35);
  s.u2 = s.u1;
  EXPECT_THROW(Parametric{s}, InputError);
  s = torus(1, 0.35);
  s.functions[1] = nullptr;
  EXPECT_THROW(Parametric{s}, InputError);
}

}  // namespace
}  // namespace solidray
