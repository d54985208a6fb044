#include "geometry/polygon.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.hpp"
#include "geometry/shape_properties.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

std::vector<Vec3> square(double half) { return {{-half, -half, 0}, {half, -half, 0}, {half, half, 0}, {-half, half, 0}}; }

TEST(Polygon, AFrameIsTwoSquaresByTheEvenOddRule) {
  const Polygon frame({square(2), square(1)});
  const Ray ray{{1.5, 0.5, -2}, {0, 0, 2}};
  const auto hit = frame.intersect(ray, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 1);
  EXPECT_EQ(frame.normal(ray, *hit), Vec3(0, 0, 1));  // counter-clockwise seen from +z
  EXPECT_FALSE(frame.intersect({{0.5, 0.5, -2}, {0, 0, 1}}, 0, inf));  // the hole
  EXPECT_FALSE(frame.intersect({{2.5, 0.5, -2}, {0, 0, 1}}, 0, inf));
  EXPECT_TRUE(frame.intersect({{1.5, 0.5, 2}, {0, 0, -1}}, 0, inf));   // from behind
  EXPECT_FALSE(frame.intersect({{1.5, 0.5, 2}, {0, 0, 1}}, 0, inf));   // behind the eye
  EXPECT_FALSE(frame.intersect({{-5, 0.5, 0}, {1, 0, 0}}, 0, inf));    // in its plane
  EXPECT_FALSE(frame.intersect(ray, 0, 0.5));
  // The winding of a hole does not matter, nor the order of the loops.
  auto reversed = square(1);
  std::reverse(reversed.begin(), reversed.end());
  const Polygon other({reversed, square(2)});
  EXPECT_FALSE(other.intersect({{0.5, 0.5, -2}, {0, 0, 1}}, 0, inf));
  EXPECT_TRUE(other.intersect({{1.5, 0.5, -2}, {0, 0, 1}}, 0, inf));
}

// Two polygons sharing an edge: every ray through the edge meets exactly one of them.
TEST(Polygon, ASharedEdgeNeverLeaks) {
  const Polygon left({{{-1, -1, 0}, {0, -1, 0}, {0.3, 1, 0}, {-1, 1, 0}}});
  const Polygon right({{{0, -1, 0}, {1, -1, 0}, {1, 1, 0}, {0.3, 1, 0}}});
  for (int i = 0; i <= 100; ++i) {
    const double y = -0.99 + 1.98 * i / 100;
    const double x = 0.3 * (y + 1) / 2;  // on the shared edge (exactly representable or not)
    const Ray ray{{x, y, -1}, {0, 0, 1}};
    const int count = (left.intersect(ray, 0, inf) ? 1 : 0) + (right.intersect(ray, 0, inf) ? 1 : 0);
    EXPECT_EQ(count, 1) << "y = " << y;
  }
}

TEST(Polygon, IsNotASolid) {
  const Polygon p({square(1)});
  EXPECT_FALSE(p.inside({0, 0, 0}));
  SpanList spans;
  p.spans({{0, 0, -2}, {0, 0, 1}}, spans);
  EXPECT_TRUE(spans.empty());
  const Polygon inverted({square(1)}, {}, true);
  EXPECT_TRUE(inverted.inside({5, 5, 5}));
}

TEST(Polygon, CollinearIsDegenerateAndNonCoplanarThrows) {
  const Polygon line({{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}});
  EXPECT_TRUE(line.degenerate());
  EXPECT_FALSE(line.intersect({{1, 0, -1}, {0, 0, 1}}, 0, inf));
  EXPECT_THROW(Polygon({{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 1e-6}}}), InputError);
  // Rounding noise of a rotated polygon is no error.
  const Transform turn = Transform::rotate_degrees({31, 17, 5});
  std::vector<Vec3> turned;
  for (const Vec3& p : square(3)) turned.push_back(turn.point(p));
  EXPECT_NO_THROW(Polygon({turned}));
}

// Seeded random rays at a concave polygon with a hole, rotated and moved: the hit is the
// plane crossing whenever the crossing lies clearly inside (by a direct winding-number
// reference), there is none when it lies clearly outside, the normal is the plane's, and a
// re-shot ray finds nothing.
TEST(Polygon, Properties) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0, 1);
  const Transform placed = Transform::rotate_degrees({30, 40, 50}).then(Transform::translate({1, 2, 3}));
  // An L (concave) with a square hole in its long arm, in the plane z = 0.5.
  const std::vector<Vec3> ell = {{0, 0, 0.5}, {4, 0, 0.5}, {4, 1, 0.5}, {1, 1, 0.5}, {1, 3, 0.5}, {0, 3, 0.5}};
  const std::vector<Vec3> hole = {{2, 0.25, 0.5}, {3, 0.25, 0.5}, {3, 0.75, 0.5}, {2, 0.75, 0.5}};
  const Polygon p({ell, hole}, placed);
  // Distance-signed reference in the polygon's own plane: > 0 inside, < 0 outside.
  auto box = [](double x, double y, double x0, double y0, double x1, double y1) {
    return std::min({x - x0, x1 - x, y - y0, y1 - y});
  };
  auto depth = [&](double x, double y) {
    const double l = std::max(box(x, y, 0, 0, 4, 1), box(x, y, 0, 0, 1, 3));
    return std::min(l, -box(x, y, 2, 0.25, 3, 0.75));
  };
  const Vec3 n = normalize(placed.normal({0, 0, 1}));
  const Vec3 on_plane = placed.point({0, 0, 0.5});
  int hits = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 target = placed.point({-0.5 + 5 * u(rng), -0.5 + 4 * u(rng), 0.5});
    const Vec3 origin = target + (i % 2 ? 10 : 0.5) * testing::random_unit(rng);
    const Ray ray{origin, (target - origin) * (0.25 + 2 * u(rng))};
    const double tp = dot(n, on_plane - ray.origin) / dot(n, ray.direction);
    const Vec3 local = placed.inverse_point(ray.at(tp));
    const double d = depth(local.x, local.y);
    const auto hit = p.intersect(ray, 0, inf);
    EXPECT_FALSE(p.inside(ray.at(tp)));
    if (tp > 1e-9 && d > 1e-9) {
      ASSERT_TRUE(hit) << "missed ray " << i;
      ++hits;
      ASSERT_NEAR(hit->t, tp, 1e-9 * (1 + tp));
      ASSERT_NEAR(std::abs(dot(p.normal(ray, *hit), n)), 1, 1e-12);
      ASSERT_FALSE(p.intersect(ray, hit->t + 1e-7 / length(ray.direction), inf)) << "re-shot ray hit again " << i;
    } else if (tp < -1e-9 || d < -1e-9) {
      ASSERT_FALSE(hit) << "hit outside the polygon on ray " << i;
    }
  }
  EXPECT_GT(hits, 3000);
  // The bounds hold every corner.
  const Bounds3 b = p.bounds();
  for (const auto* loop : {&ell, &hole})
    for (const Vec3& c : *loop) {
      const Vec3 w = placed.point(c);
      EXPECT_TRUE(w.x >= b.lo.x - 1e-12 && w.x <= b.hi.x + 1e-12 && w.y >= b.lo.y - 1e-12 && w.y <= b.hi.y + 1e-12 &&
                  w.z >= b.lo.z - 1e-12 && w.z <= b.hi.z + 1e-12);
    }
}

}  // namespace
}  // namespace solidray

namespace solidray {
namespace {

TEST(Polygon, OutsideIsWhereItsNormalPointsWhateverInverseOrAMirror) {
  const std::vector<std::vector<Vec3>> square{{{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {-1, -1, 0}}};
  const Ray ray{{0.01, 0.02, -5}, {0, 0, 1}};
  for (const bool inverted : {false, true})
    for (const Transform& t : {Transform{}, Transform::scale({-1, 1, 1})}) {
      const Polygon polygon(square, t, inverted);
      const auto hit = polygon.intersect(ray, 0, 100);
      ASSERT_TRUE(hit.has_value());
      EXPECT_TRUE(seen_from_inside(ray, *hit));  // the normal is +z: the ray runs along it
    }
}

}  // namespace
}  // namespace solidray
