#include "geometry/clipped.hpp"

#include <gtest/gtest.h>

#include "geometry/csg_test_support.hpp"

#include <numbers>
#include <random>

#include "core/span_algebra.hpp"
#include "geometry/bounds_properties.hpp"
#include "geometry/plane.hpp"
#include "geometry/quadric.hpp"
#include "geometry/sphere.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double pi = std::numbers::pi;

using Shapes = testing::Shapes;
using testing::all_hits;

// The unit sphere clipped to the band |z| < a by two planes.
std::unique_ptr<Clipped> banded_sphere(double a) {
  return std::make_unique<Clipped>(
      std::make_unique<Sphere>(Vec3(0), 1),
      testing::owned(std::make_unique<Plane>(Vec3(0, 0, 1), a), std::make_unique<Plane>(Vec3(0, 0, -1), a)));
}

TEST(Clipped, VolumeOfASphereClippedByPlanes) {
  const auto band = banded_sphere(0.5);
  const double expected = pi * (2 * 0.5 - 2 * 0.125 / 3);
  const int n = 400;
  for (int axis : {0, 2}) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const double extent = 1.05, cell = 2 * extent / n;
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
        band->spans({origin, direction}, spans);
        for (const Span& s : spans) sum += s.exit.t - s.enter.t;
      }
    EXPECT_NEAR(sum * cell * cell / expected, 1, 0.005) << "axis " << axis;
  }
}

TEST(Clipped, TheCutStaysOpen) {
  // The lower half of a sphere, seen from above: the ray passes the open cut at z = 0 and
  // hits the inside of the bowl.
  auto ball = std::make_unique<Sphere>(Vec3(0), 1);
  const Shape* surface = ball.get();
  Clipped bowl(std::move(ball), testing::owned(std::make_unique<Plane>(Vec3(0, 0, 1), 0)));
  const Ray down{{0, 0, 5}, {0, 0, -1}};
  const auto hit = bowl.intersect(down, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 6);
  EXPECT_EQ(hit->shape, surface);
  EXPECT_NEAR(bowl.normal(down, *hit).z, -1, 1e-12);
  SpanList spans;
  bowl.spans(down, spans);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_DOUBLE_EQ(spans[0].enter.t, 5);
  EXPECT_EQ(spans[0].enter.shape, nullptr);  // the cut: no surface
  EXPECT_EQ(spans[0].exit.shape, surface);
  EXPECT_TRUE(bowl.inside({0, 0, -0.5}));
  EXPECT_FALSE(bowl.inside({0, 0, 0.5}));
  // From below, the outside of the bowl; from inside the bowl, its floor.
  EXPECT_DOUBLE_EQ(bowl.intersect({{0, 0, -5}, {0, 0, 1}}, 0, inf)->t, 4);
  EXPECT_DOUBLE_EQ(bowl.intersect({{0, 0, -0.5}, {0, 0, 1}}, 0, inf).has_value(), false);
  EXPECT_DOUBLE_EQ(bowl.intersect({{0, 0, -0.5}, {0, 0, -1}}, 0, inf)->t, 0.5);
  // The half-space z ≤ 0 bounds one side of z, so the box is the sphere's lower half.
  EXPECT_EQ(bowl.bounds().hi.z, 0);
  EXPECT_NEAR(bowl.bounds().lo.z, -1, 1e-12);
  EXPECT_NEAR(bowl.bounds().hi.x, 1, 1e-12);
}

TEST(Clipped, ClippedUnionKeepsItsInnerSurfacesInsideTheClip) {
  // Two overlapping spheres over x ∈ [-1, 1] and [0, 2], clipped to x < 1.5.
  auto u = std::make_unique<Csg>(
      CsgOperation::union_, testing::owned(std::make_unique<Sphere>(Vec3(0), 1), std::make_unique<Sphere>(Vec3(1, 0, 0), 1)));
  Clipped c(std::move(u), testing::owned(std::make_unique<Plane>(Vec3(1, 0, 0), 1.5)));
  const Ray ray{{-5, 0, 0}, {1, 0, 0}};
  EXPECT_EQ(all_hits(c, ray), (std::vector<double>{4, 5, 6}));  // the far wall at x = 2 is clipped away
}

TEST(Clipped, AsACsgOperand) {
  // A box (intersection of planes) minus a band-clipped sphere: the cut of the clipped
  // cutter leaves no surface, so a ray along the band's axis passes its ends unseen.
  Shapes faces;
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 n(0);
    n[axis] = 1;
    faces.push_back(std::make_unique<Plane>(n, 2));
    faces.push_back(std::make_unique<Plane>(-n, 2));
  }
  Shapes parts;
  parts.push_back(std::make_unique<Csg>(CsgOperation::intersection, std::move(faces)));
  parts.push_back(banded_sphere(0.5));
  Csg d(CsgOperation::difference, std::move(parts));
  const Ray ray{{0, 0, -5}, {0, 0, 1}};
  SpanList spans;
  d.spans(ray, spans);
  ASSERT_EQ(spans.size(), 2u);
  EXPECT_DOUBLE_EQ(spans[0].exit.t, 4.5);
  EXPECT_EQ(spans[0].exit.shape, nullptr);
  // The hits: the box's face, then (the band's open ends being no surface) the far face.
  auto hit = d.intersect(ray, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 3);
  hit = d.intersect(ray, 3, inf);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 7);
  // Across the band, the cutter's sphere surface is a wall of the hole, flipped.
  const Ray across{{-5, 0, 0}, {1, 0, 0}};
  hit = d.intersect(across, 3, inf);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 4);
  EXPECT_TRUE(hit->flip);
  EXPECT_NEAR(d.normal(across, *hit).x, 1, 1e-12);
}

TEST(Clipped, SpansInsideAndHitsAgreeOnRandomRays) {
  const auto band = banded_sphere(0.4);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  int hits = 0;
  for (int i = 0; i < 5000; ++i) {
    const Ray ray{{u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}};
    SpanList spans;
    band->spans(ray, spans);
    for (std::size_t k = 0; k + 1 < spans.size(); ++k) ASSERT_LE(spans[k].exit.t, spans[k + 1].enter.t);
    for (double t = -3; t < 3; t += 0.1) {
      bool in = false, near = false;
      for (const Span& s : spans) {
        in |= s.enter.t < t && t < s.exit.t;
        near |= std::abs(s.enter.t - t) < 1e-9 || std::abs(s.exit.t - t) < 1e-9;
      }
      if (!near) {
        ASSERT_EQ(band->inside(ray.at(t)), in) << "ray " << i << " t " << t;
      }
    }
    const auto hit = band->intersect(ray, 0, inf);
    const SpanEnd* first = first_surface_end(spans, 0, inf);
    ASSERT_EQ(hit.has_value(), first != nullptr) << "ray " << i;
    if (!hit) continue;
    ++hits;
    EXPECT_EQ(hit->t, first->t);
    const Vec3 p = ray.at(hit->t);
    EXPECT_NEAR(length(p), 1, 1e-12);
    EXPECT_LE(std::abs(p.z), 0.4 + 1e-12);
    EXPECT_NEAR(dot(band->normal(ray, *hit), p), 1, 1e-9);
  }
  EXPECT_GT(hits, 500);
}

// A hyperboloid (unbounded) clipped by two planes is finite across them — its box within
// the planes' slab — and still holds all of its clipped surface.
TEST(Clipped, AHyperboloidBetweenTwoPlanesIsBounded) {
  const Clipped neck(std::make_unique<Quadric>(Vec3(1, -1, 1), Vec3(0), Vec3(0), -1),
                     testing::owned(std::make_unique<Plane>(Vec3(0, 1, 0), 1), std::make_unique<Plane>(Vec3(0, -1, 0), 2)));
  const Bounds3 b = neck.bounds();
  ASSERT_TRUE(b.is_finite());
  EXPECT_NEAR(b.hi.x, std::sqrt(5.0), 1e-8);  // at y = −2
  EXPECT_NEAR(b.lo.z, -std::sqrt(5.0), 1e-8);
  EXPECT_GT(testing::check_bounds_hold_the_solid(neck, {Vec3(-3), Vec3(3)}, 17), 500);
}

}  // namespace
}  // namespace solidray
