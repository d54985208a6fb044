#include "geometry/triangle.hpp"

#include <gtest/gtest.h>

#include <random>

#include "geometry/shape_properties.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

TEST(Triangle, HitsInsideAndOnTheEdgesOnly) {
  const Triangle t({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  const Ray ray{{0.25, 0.25, -2}, {0, 0, 2}};
  const auto hit = t.intersect(ray, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 1);
  EXPECT_EQ(t.normal(ray, *hit), Vec3(0, 0, 1));                   // (b − a) × (c − a)
  EXPECT_FALSE(t.intersect({{0.6, 0.6, -2}, {0, 0, 1}}, 0, inf));  // beyond the hypotenuse
  EXPECT_FALSE(t.intersect({{-0.1, 0.5, -2}, {0, 0, 1}}, 0, inf));
  EXPECT_TRUE(t.intersect({{0.5, 0.5, -2}, {0, 0, 1}}, 0, inf));  // on the hypotenuse
  EXPECT_TRUE(t.intersect({{0, 0, -2}, {0, 0, 1}}, 0, inf));      // on a vertex
  EXPECT_TRUE(t.intersect({{0.2, 0.2, 2}, {0, 0, -1}}, 0, inf));  // from behind
  EXPECT_FALSE(t.intersect({{0.2, 0.2, 2}, {0, 0, 1}}, 0, inf));  // behind the eye
  EXPECT_FALSE(t.intersect({{-1, 0.2, 0}, {1, 0, 0}}, 0, inf));   // in its plane
  EXPECT_FALSE(t.intersect(ray, 0, 0.5));
}

TEST(Triangle, IsNotASolid) {
  const Triangle t({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  EXPECT_FALSE(t.inside({0.2, 0.2, 0}));
  SpanList spans;
  t.spans({{0.25, 0.25, -2}, {0, 0, 1}}, spans);
  EXPECT_TRUE(spans.empty());
  const Triangle inverted({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {}, true);
  EXPECT_TRUE(inverted.inside({5, 5, 5}));
  inverted.spans({{0.25, 0.25, -2}, {0, 0, 1}}, spans);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_EQ(spans[0].enter.t, -inf);
  EXPECT_EQ(spans[0].exit.t, inf);
}

TEST(Triangle, DegenerateIsNeverHit) {
  const Triangle t({0, 0, 0}, {1, 1, 1}, {2, 2, 2});
  EXPECT_TRUE(t.degenerate());
  EXPECT_FALSE(t.intersect({{1, 1, -2}, {0, 0, 1}}, 0, inf));
}

// POV-Ray 3.7 drops a smooth_triangle whose vertex normals do not all point strictly to one
// side of its plane ("Degenerate triangle"), and keeps the side of consistent ones.
TEST(Triangle, SmoothWithVertexNormalsOnBothSidesIsDegenerate) {
  const Ray ray{{0.2, 0.2, -1}, {0, 0, 1}};
  const Triangle mixed({0, 0, 0}, {1, 0, -1}, {1, 0, 0}, {1, 0, 1}, {0, 1, 0}, {1, 0, 1});
  EXPECT_TRUE(mixed.degenerate());
  EXPECT_TRUE(mixed.unoriented_normals());
  EXPECT_FALSE(mixed.intersect(ray, 0, inf));
  const Triangle in_plane({0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 1, 0}, {1, 0, 1});
  EXPECT_TRUE(in_plane.degenerate());
  const Triangle zero({0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 1, 0}, {1, 0, 1});
  EXPECT_TRUE(zero.degenerate());
  // All against the winding's normal (+z): kept, and the normal stays on their side.
  const Triangle back({0, 0, 0}, {0, 0, -1}, {1, 0, 0}, {0.5, 0, -1}, {0, 1, 0}, {0.5, 0, -1});
  ASSERT_FALSE(back.degenerate());
  const auto hit = back.intersect(ray, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_LT(back.normal(ray, *hit).z, 0);
}

TEST(Triangle, SmoothNormalsInterpolate) {
  const Vec3 na = normalize(Vec3(-1, 0, 1)), nb = normalize(Vec3(1, 0, 1)), nc = Vec3(0, 1, 1);
  const Triangle t({0, 0, 0}, na, {1, 0, 0}, nb, {0, 1, 0}, nc);
  auto normal_at = [&](double x, double y) {
    const Ray ray{{x, y, -1}, {0, 0, 1}};
    const auto hit = t.intersect(ray, 0, inf);
    EXPECT_TRUE(hit);
    return hit ? t.normal(ray, *hit) : Vec3(0, 0, 0);
  };
  EXPECT_NEAR(dot(normal_at(0, 0), na), 1, 1e-12);
  EXPECT_NEAR(dot(normal_at(1, 0), nb), 1, 1e-12);
  EXPECT_NEAR(dot(normal_at(0, 1), normalize(nc)), 1, 1e-12);
  const Vec3 mid = normalize(na + nb);
  EXPECT_NEAR(dot(normal_at(0.5, 0), mid), 1, 1e-12);
  // Transformed: normals go through the inverse transpose.
  const Triangle scaled({0, 0, 0}, na, {1, 0, 0}, nb, {0, 1, 0}, nc, Transform::scale({2, 1, 1}));
  const Ray ray{{0, 0, -1}, {0, 0, 1}};
  const auto hit = scaled.intersect(ray, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(dot(scaled.normal(ray, *hit), normalize(Vec3(-0.5, 0, 1))), 1, 1e-12);
}

// The seeded property checks adapted to an open surface with no spans: every hit lies on
// the triangle's plane within the triangle, every ray that a direct plane-crossing test says
// crosses the triangle (away from its edges) is hit at the same t, the normal is the plane's,
// re-shooting past a hit finds nothing, and inside() is always false.
TEST(Triangle, Properties) {
  std::mt19937_64 rng(81);
  std::uniform_real_distribution<double> u(0, 1);
  const Transform placed = Transform::rotate_degrees({30, 40, 50}).then(Transform::translate({1, 2, 3}));
  const Vec3 a(-1, -0.5, 0.2), b(1.5, -0.3, -0.1), c(0.1, 1.2, 0.4);
  const Triangle t(a, b, c, placed);
  const Vec3 wa = placed.point(a), wb = placed.point(b), wc = placed.point(c);
  const Vec3 n = normalize(cross(wb - wa, wc - wa));
  int hits = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 target = wa + u(rng) * 1.5 * (wb - wa) + u(rng) * 1.5 * (wc - wa);
    const Vec3 origin = i % 2 ? target + 10 * testing::random_unit(rng) : target + 0.5 * testing::random_unit(rng);
    const Ray ray{origin, (target - origin) * (0.25 + 2 * u(rng))};
    // Reference: the plane crossing, and its barycentric coordinates by areas.
    const double rate = dot(n, ray.direction);
    const double tp = dot(n, wa - ray.origin) / rate;
    const Vec3 p = ray.at(tp);
    const double area = dot(cross(wb - wa, wc - wa), n);
    const double w0 = dot(cross(wb - p, wc - p), n) / area, w1 = dot(cross(wc - p, wa - p), n) / area;
    const double w2 = 1 - w0 - w1;
    const double margin = 1e-9;
    const bool clearly_in = tp > 1e-9 && w0 > margin && w1 > margin && w2 > margin;
    const bool clearly_out = tp < -1e-9 || w0 < -margin || w1 < -margin || w2 < -margin;
    const auto hit = t.intersect(ray, 0, inf);
    EXPECT_FALSE(t.inside(p));
    if (clearly_in) {
      ASSERT_TRUE(hit) << "missed ray " << i;
      ++hits;
      ASSERT_NEAR(hit->t, tp, 1e-9 * (1 + tp));
      ASSERT_NEAR(std::abs(dot(t.normal(ray, *hit), n)), 1, 1e-12);
      const double past = hit->t + 1e-7 / length(ray.direction);
      ASSERT_FALSE(t.intersect(ray, past, inf)) << "re-shot ray hit again " << i;
    } else if (clearly_out) {
      ASSERT_FALSE(hit) << "hit outside the triangle on ray " << i;
    }
  }
  EXPECT_GT(hits, 2000);
}

}  // namespace
}  // namespace solidray

namespace solidray {
namespace {

// Which side of the triangle in the plane z = 0 a ray along +z (from the camera side z < 0)
// meets: true for the inside, where POV-Ray shows the interior_texture.
bool seen_from_inside_along_z(const Shape& shape) {
  const Ray ray{{0.01, 0.02, -5}, {0, 0, 1}};
  const auto hit = shape.intersect(ray, 0, 100);
  EXPECT_TRUE(hit.has_value());
  return hit && seen_from_inside(ray, *hit);
}

TEST(Triangle, OutsideOfAnUntransformedTriangleIsAgainstItsWinding) {
  // POV-Ray 3.7: (b − a) × (c − a) = +z; a ray along +z meets the outside.
  const Triangle ccw({-1, -1, 0}, {1, -1, 0}, {0, 1, 0});
  const Triangle cw({-1, -1, 0}, {0, 1, 0}, {1, -1, 0});
  EXPECT_FALSE(seen_from_inside_along_z(ccw));
  EXPECT_TRUE(seen_from_inside_along_z(cw));
  // `inverse` does not turn a triangle over.
  const Triangle inverted({-1, -1, 0}, {1, -1, 0}, {0, 1, 0}, Transform{}, true);
  EXPECT_FALSE(seen_from_inside_along_z(inverted));
}

TEST(Triangle, ATransformationPutsTheCornersInPovRaysOrderFirst) {
  const Vec3 a{-1, -1, 0}, b{0, 1, 0}, c{1, -1, 0};  // clockwise: n = −z
  const Transform identity;
  // After any transformation both windings have their outside on −z (n's largest
  // component, z, made positive); a mirror then turns it over.
  for (const bool reversed : {false, true}) {
    const Vec3& second = reversed ? c : b;
    const Vec3& third = reversed ? b : c;
    Triangle moved(a, second, third);
    moved.set_outside(pov_triangle_outside_after(a, second, third, identity));
    EXPECT_FALSE(seen_from_inside_along_z(moved));
    const Transform mirror = Transform::scale({-1, 1, 1});
    Triangle mirrored(a, second, third, mirror);
    mirrored.set_outside(pov_triangle_outside_after(a, second, third, mirror));
    EXPECT_TRUE(seen_from_inside_along_z(mirrored));
  }
  // y is the exception: there the largest component is made negative.
  EXPECT_GT(pov_triangle_outside_after({0, 0, -1}, {1, 0, 0}, {0, 0, 1}, identity).y, 0);
  EXPECT_GT(pov_triangle_outside_after({0, 0, -1}, {0, 0, 1}, {1, 0, 0}, identity).y, 0);
  EXPECT_LT(pov_triangle_outside_after({0, -1, 0}, {0, 1, 0}, {0, 0, 1}, identity).x, 0);
  EXPECT_LT(pov_triangle_outside_after({-1, 0, 0}, {0, 1, 0}, {1, 0, 0}, identity).z, 0);
}

TEST(Triangle, SmoothTriangleOutsideFollowsItsVertexNormals) {
  const Vec3 n{0, 0, 1};
  const Triangle towards({-1, -1, 0}, n, {1, -1, 0}, n, {0, 1, 0}, n);
  const Triangle away({-1, -1, 0}, -n, {0, 1, 0}, -n, {1, -1, 0}, -n);
  EXPECT_TRUE(seen_from_inside_along_z(towards));
  EXPECT_FALSE(seen_from_inside_along_z(away));
}

}  // namespace
}  // namespace solidray
