#include "geometry/poly.hpp"

#include <gtest/gtest.h>

#include <random>
#include <tuple>

#include "core/error.hpp"
#include "geometry/shape_properties.hpp"
#include "geometry/sphere.hpp"
#include "geometry/torus.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

struct Monomial {
  int i, j, k;
  double c;
};

std::vector<double> coefficients(int order, std::initializer_list<Monomial> terms) {
  std::vector<double> c(static_cast<std::size_t>(Poly::term_count(order)), 0.0);
  for (const Monomial& m : terms) c[static_cast<std::size_t>(Poly::povray_term_index(order, m.i, m.j, m.k))] += m.c;
  return c;
}

// The unit sphere and POV-Ray's torus written as polynomials.
std::vector<double> sphere_poly(double r) {
  return coefficients(2, {{2, 0, 0, 1}, {0, 2, 0, 1}, {0, 0, 2, 1}, {0, 0, 0, -r * r}});
}
std::vector<double> torus_poly(double R, double r) {
  const double k = R * R - r * r;
  return coefficients(4, {{4, 0, 0, 1},
                          {0, 4, 0, 1},
                          {0, 0, 4, 1},
                          {2, 2, 0, 2},
                          {2, 0, 2, 2},
                          {0, 2, 2, 2},
                          {2, 0, 0, 2 * k - 4 * R * R},
                          {0, 2, 0, 2 * k},
                          {0, 0, 2, 2 * k - 4 * R * R},
                          {0, 0, 0, k * k}});
}

TEST(Poly, PovrayCoefficientOrder) {
  // Order 2: x², xy, xz, x, y², yz, y, z², z, 1.
  const std::tuple<int, int, int> order2[] = {{2, 0, 0}, {1, 1, 0}, {1, 0, 1}, {1, 0, 0}, {0, 2, 0},
                                              {0, 1, 1}, {0, 1, 0}, {0, 0, 2}, {0, 0, 1}, {0, 0, 0}};
  for (int n = 0; n < 10; ++n) {
    const auto [i, j, k] = order2[n];
    EXPECT_EQ(Poly::povray_term_index(2, i, j, k), n);
  }
  // Order 4 begins x⁴, x³y, x³z, x³, x²y², x²yz, x²y, x²z², x²z, x², xy³ and ends z⁴, z³, z², z, 1.
  EXPECT_EQ(Poly::povray_term_index(4, 4, 0, 0), 0);
  EXPECT_EQ(Poly::povray_term_index(4, 3, 1, 0), 1);
  EXPECT_EQ(Poly::povray_term_index(4, 3, 0, 0), 3);
  EXPECT_EQ(Poly::povray_term_index(4, 2, 2, 0), 4);
  EXPECT_EQ(Poly::povray_term_index(4, 2, 0, 0), 9);
  EXPECT_EQ(Poly::povray_term_index(4, 1, 3, 0), 10);
  EXPECT_EQ(Poly::povray_term_index(4, 0, 0, 4), 30);
  EXPECT_EQ(Poly::povray_term_index(4, 0, 0, 0), 34);
  EXPECT_EQ(Poly::term_count(3), 20);
  EXPECT_EQ(Poly::term_count(4), 35);
  EXPECT_EQ(Poly::term_count(7), 120);
  // Every position is used exactly once.
  for (int order = 2; order <= 7; ++order) {
    std::vector<int> seen(static_cast<std::size_t>(Poly::term_count(order)), 0);
    for (int i = 0; i <= order; ++i)
      for (int j = 0; i + j <= order; ++j)
        for (int k = 0; i + j + k <= order; ++k)
          ++seen[static_cast<std::size_t>(Poly::povray_term_index(order, i, j, k))];
    for (int s : seen) EXPECT_EQ(s, 1);
  }
}

TEST(Poly, SphereAsPoly) {
  const Poly p(2, sphere_poly(2));
  EXPECT_TRUE(p.inside({0, 0, 0}));
  EXPECT_FALSE(p.inside({0, 2.1, 0}));
  EXPECT_FALSE(p.bounds().is_finite());
  const Ray ray{{-10, 0, 0}, {2, 0, 0}};
  const auto hit = p.intersect(ray, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 4, 1e-13);
  EXPECT_NEAR(p.normal(ray, *hit).x, -1, 1e-13);
  SpanList spans;
  p.spans(ray, spans);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_NEAR(spans[0].exit.t, 6, 1e-13);
  EXPECT_FALSE(p.intersect({{-10, 2.01, 0}, {1, 0, 0}}, 0, inf));
}

TEST(Poly, UnboundedSolidsHaveInfiniteSpans) {
  // The paraboloid y − x² − z² = 0: inside (f < 0) is below... f = x² + z² − y < 0 above it.
  const Poly p(2, coefficients(2, {{2, 0, 0, 1}, {0, 0, 2, 1}, {0, 1, 0, -1}}));
  SpanList spans;
  p.spans({{0, -5, 0}, {0, 1, 0}}, spans);  // straight up the axis: the leading term vanishes
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_NEAR(spans[0].enter.t, 5, 1e-12);
  EXPECT_EQ(spans[0].exit.t, inf);
  const auto hit = p.intersect({{0, 5, 0}, {0, -1, 0}}, 0, inf);  // from inside, down
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 5, 1e-12);
  // A cubic: x³ − y = 0 (an extruded curve), crossed by a horizontal line three times when
  // y is small... here y = 0: one root at x = 0.
  const Poly cubic(3, coefficients(3, {{3, 0, 0, 1}, {0, 1, 0, -1}}));
  spans.clear();
  cubic.spans({{-3, 0.1, 0}, {1, 0, 0}}, spans);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_EQ(spans[0].enter.t, -inf);
  EXPECT_NEAR(spans[0].exit.t, 3 + std::cbrt(0.1), 1e-12);
}

// Polys that are shapes solidray already has must give the same hits on random rays.
void compare_with(const Shape& poly, const Shape& reference, double radius, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  int hits = 0;
  for (int n = 0; n < 20000; ++n) {
    const Vec3 origin = 6 * radius * testing::random_unit(rng);
    const Vec3 target(radius * u(rng), radius * u(rng), radius * u(rng));
    const Ray ray{origin, (target - origin) * (0.5 + u(rng) * 0.4)};
    const auto a = poly.intersect(ray, 0, inf);
    const auto b = reference.intersect(ray, 0, inf);
    ASSERT_EQ(a.has_value(), b.has_value()) << "ray " << n;
    if (!a) continue;
    ++hits;
    ASSERT_NEAR(a->t, b->t, 1e-9 * (1 + b->t)) << "ray " << n;
    const Vec3 na = poly.normal(ray, *a), nb = reference.normal(ray, *b);
    ASSERT_GT(dot(na, nb), 1 - 1e-9) << "ray " << n;
  }
  EXPECT_GT(hits, 1000);
}

TEST(Poly, SameHitsAsSphereAndTorus) {
  const Transform placed = Transform::scale({1, 2, 0.5})
                               .then(Transform::rotate_degrees({20, 30, 40}))
                               .then(Transform::translate({1, -2, 3}));
  compare_with(Poly(2, sphere_poly(1.5), false, placed), Sphere({0, 0, 0}, 1.5, placed), 3, 1);
  compare_with(Poly(4, torus_poly(1.5, 0.4), false, placed), Torus(1.5, 0.4, false, placed), 3, 2);
  compare_with(Poly(4, torus_poly(1.5, 0.4), true, placed), Torus(1.5, 0.4, true, placed), 3, 3);
}

TEST(Poly, Properties) {
  const Poly sphere(2, sphere_poly(1));
  testing::check_shape_properties(sphere, [&](const Vec3& p) { return sphere.evaluate(p); },
                                  {Bounds3{Vec3(-1), Vec3(1)}, 10, 20000, 1e-9, 71});
  const Poly torus(4, torus_poly(1.5, 0.4));
  testing::check_shape_properties(torus, [&](const Vec3& p) { return torus.evaluate(p); },
                                  {Bounds3{Vec3(-2, -0.5, -2), Vec3(2, 0.5, 2)}, 10, 20000, 1e-9, 72});
  const Poly torus_sturm(4, torus_poly(1.5, 0.4), true);
  testing::check_shape_properties(torus_sturm, [&](const Vec3& p) { return torus_sturm.evaluate(p); },
                                  {Bounds3{Vec3(-2, -0.5, -2), Vec3(2, 0.5, 2)}, 10, 20000, 1e-9, 73});
  // A sextic blob-like surface x⁶ + y⁶ + z⁶ − 1 (a rounded cube), through Sturm sequences.
  const Poly rounded(6, coefficients(6, {{6, 0, 0, 1}, {0, 6, 0, 1}, {0, 0, 6, 1}, {0, 0, 0, -1}}));
  testing::check_shape_properties(rounded, [&](const Vec3& p) { return rounded.evaluate(p); },
                                  {Bounds3{Vec3(-1.1), Vec3(1.1)}, 10, 20000, 1e-9, 74});
  // Unbounded: the hyperbolic paraboloid x² − z² − y = 0, transformed.
  const Poly saddle(2, coefficients(2, {{2, 0, 0, 1}, {0, 0, 2, -1}, {0, 1, 0, -1}}), false,
                    Transform::rotate_degrees({10, 20, 0}));
  testing::check_shape_properties(
      saddle, [&](const Vec3& p) { return saddle.evaluate(saddle.world_from_object().inverse_point(p)); },
      {Bounds3{Vec3(-2), Vec3(2)}, 10, 20000, 1e-9, 75});
}

TEST(Poly, InverseAndErrors) {
  const Poly p(2, sphere_poly(1), false, {}, true);
  EXPECT_FALSE(p.inside({0, 0, 0}));
  EXPECT_TRUE(p.inside({0, 3, 0}));
  EXPECT_THROW(Poly(1, std::vector<double>(4, 1.0)), InputError);
  EXPECT_THROW(Poly(2, std::vector<double>(9, 1.0)), InputError);
  EXPECT_THROW(Poly(2, std::vector<double>(10, 0.0)), InputError);
  EXPECT_THROW(Poly(13, std::vector<double>(static_cast<std::size_t>(Poly::term_count(13)), 1.0)), InputError);
}

}  // namespace
}  // namespace solidray
