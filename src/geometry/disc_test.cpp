#include "geometry/disc.hpp"

#include <gtest/gtest.h>

#include "geometry/open_surface_properties.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

TEST(Disc, HitInsideTheAnnulusOnly) {
  const Disc d({0, 0, 5}, {0, 0, -1}, 2, 0.5);
  const Ray ray{{1, 0, 0}, {0, 0, 1}};
  const auto hit = d.intersect(ray, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 5);
  EXPECT_EQ(d.normal(ray, *hit), Vec3(0, 0, -1));
  EXPECT_FALSE(d.intersect({{0.2, 0, 0}, {0, 0, 1}}, 0, inf));  // through the hole
  EXPECT_FALSE(d.intersect({{2.5, 0, 0}, {0, 0, 1}}, 0, inf));  // beyond the rim
  EXPECT_TRUE(d.intersect({{2, 0, 0}, {0, 0, 1}}, 0, inf));     // on the rim counts
  EXPECT_TRUE(d.intersect({{0.5, 0, 0}, {0, 0, 1}}, 0, inf));   // on the hole's edge counts
}

TEST(Disc, BothSidesBehindAndParallel) {
  const Disc d({0, 0, 0}, {0, 1, 0}, 1);
  EXPECT_TRUE(d.intersect({{0, 1, 0}, {0, -1, 0}}, 0, inf));
  EXPECT_TRUE(d.intersect({{0, -1, 0}, {0, 1, 0}}, 0, inf));
  EXPECT_FALSE(d.intersect({{0, 1, 0}, {0, 1, 0}}, 0, inf));   // behind the eye
  EXPECT_FALSE(d.intersect({{-2, 0, 0}, {1, 0, 0}}, 0, inf));  // in the plane
  EXPECT_FALSE(d.intersect({{-2, 1, 0}, {1, 0, 0}}, 0, inf));  // parallel above
}

TEST(Disc, InsideIsTheHalfSpaceBehindThePlane) {
  // POV-Ray: the inside of a disc is the half-space on the far side from its normal,
  // also beyond the rim.
  const Disc d({0, 1, 0}, {0, 2, 0}, 1);
  EXPECT_TRUE(d.inside({0, 0, 0}));
  EXPECT_TRUE(d.inside({50, 0, 50}));
  EXPECT_FALSE(d.inside({0, 2, 0}));
  SpanList spans;
  d.spans({{0, 3, 0}, {0, -1, 0}}, spans);  // through the disc: enters the half-space at t = 2
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_DOUBLE_EQ(spans[0].enter.t, 2);
  EXPECT_EQ(spans[0].enter.part, Disc::kSurface);
  EXPECT_EQ(spans[0].exit.t, inf);
  spans.clear();
  d.spans({{5, 3, 0}, {0, -1, 0}}, spans);  // beside the disc: the boundary is no surface
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_DOUBLE_EQ(spans[0].enter.t, 2);
  EXPECT_EQ(spans[0].enter.part, Disc::kPlaneOnly);
  spans.clear();
  d.spans({{5, 0, 0}, {1, 0, 0}}, spans);  // parallel, behind: inside all along
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_EQ(spans[0].enter.t, -inf);
}

TEST(Disc, BoundsHoldTheAnnulus) {
  const Disc d({1, 2, 3}, {0, 1, 0}, 2);
  const Bounds3 b = d.bounds();
  EXPECT_NEAR(b.lo.x, -1, 1e-15);
  EXPECT_NEAR(b.hi.z, 5, 1e-15);
  EXPECT_NEAR(b.lo.y, 2, 1e-15);
  EXPECT_NEAR(b.hi.y, 2, 1e-15);
}

TEST(Disc, InvertedFlipsTheNormalAndTheHalfSpace) {
  const Disc d({0, 0, 0}, {0, 1, 0}, 1, 0, {}, true);
  EXPECT_TRUE(d.inside({0, 1, 0}));
  const Ray ray{{0, 1, 0}, {0, -1, 0}};
  const auto hit = d.intersect(ray, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_EQ(d.normal(ray, *hit), Vec3(0, -1, 0));
}

// A disc is not a solid: its span boundaries include plane crossings beside the disc
// (part kPlaneOnly), so the shared check's "nearest hit = first span boundary" cannot hold.
// The open-surface variant checks every other property and "nearest hit = first span end
// on the surface (part ≥ 0)".
TEST(Disc, OpenSurfaceProperties) {
  const Vec3 c{0.5, -0.25, 1}, n = normalize(Vec3(1, 2, -1));
  const Disc d(c, n, 1.5, 0.4);
  testing::check_open_surface_properties(d, [&](const Vec3& p) { return dot(n, p - c); },
                                         {{c - Vec3(1.5), c + Vec3(1.5)}, 10, 20000, 1e-9, 21});
}

TEST(Disc, OpenSurfacePropertiesWhenTransformed) {
  const Transform t = Transform::scale({2, 1, 0.5})
                          .then(Transform::rotate_degrees({25, 50, -20}))
                          .then(Transform::translate({-1, 2, 0.5}));
  const Disc d({0, 0, 0}, {0, 1, 0}, 1, 0.25, t);
  // In world space the surface function is the transformed plane y = 0, with the normal
  // direction the inverse transpose gives.
  testing::check_open_surface_properties(d, [&](const Vec3& p) { return t.inverse_point(p).y; },
                                         {d.bounds(), 10, 20000, 1e-9, 22});
}

TEST(Disc, HitPointsLieOnTheAnnulus) {
  const Vec3 c{0, 0, 0}, n{0, 0, 1};
  const Disc d(c, n, 2, 1);
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(-3, 3);
  int hits = 0;
  for (int i = 0; i < 20000; ++i) {
    const Ray ray{{u(rng), u(rng), -5}, {u(rng) * 0.1, u(rng) * 0.1, 1}};
    const auto hit = d.intersect(ray, 0, inf);
    const Vec3 at_plane = ray.at(-ray.origin.z / ray.direction.z);
    const double r = length(at_plane);
    if (hit) {
      ++hits;
      EXPECT_NEAR(ray.at(hit->t).z, 0, 1e-14);
      EXPECT_LE(r, 2 + 1e-12);
      EXPECT_GE(r, 1 - 1e-12);
    } else if (r < 2 - 1e-12 && r > 1 + 1e-12) {
      ADD_FAILURE() << "missed the annulus at r = " << r;
    }
  }
  EXPECT_GT(hits, 1000);
}

}  // namespace
}  // namespace solidray
