#include "geometry/prism.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "geometry/shape_properties.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

std::vector<Prism::Segment> polygon(const std::vector<Prism::Point>& points) {
  std::vector<Prism::Segment> out;
  for (std::size_t i = 0; i < points.size(); ++i) out.push_back({points[i], points[(i + 1) % points.size()]});
  return out;
}

double box2(double x, double z, double half) { return std::max(std::abs(x), std::abs(z)) - half; }

TEST(Prism, AFrameIsTwoSquaresByTheEvenOddRule) {
  auto segments = polygon({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}});
  for (auto& s : polygon({{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}})) segments.push_back(s);
  const Prism frame(segments, 0, 1, false, false);
  EXPECT_TRUE(frame.inside({0.75, 0.5, 0}));
  EXPECT_FALSE(frame.inside({0, 0.5, 0}));  // the hole
  EXPECT_FALSE(frame.inside({0.75, 1.5, 0}));
  const auto down = frame.intersect(Ray{{0.75, 5, 0}, {0, -1, 0}}, 0, inf);
  ASSERT_TRUE(down);
  EXPECT_DOUBLE_EQ(down->t, 4);  // the top cap
  EXPECT_FALSE(frame.intersect(Ray{{0, 5, 0}, {0, -1, 0}}, 0, inf));  // through the hole
  const auto side = frame.intersect(Ray{{-5, 0.5, 0}, {1, 0, 0}}, 0, inf);
  ASSERT_TRUE(side);
  EXPECT_DOUBLE_EQ(side->t, 4);
  EXPECT_NEAR(length(frame.normal(Ray{{-5, 0.5, 0}, {1, 0, 0}}, *side) - Vec3(-1, 0, 0)), 0, 1e-12);
  // The hole's wall faces into the hole.
  const auto inner = frame.intersect(Ray{{0, 0.5, 0}, {1, 0, 0}}, 0, inf);
  ASSERT_TRUE(inner);
  EXPECT_DOUBLE_EQ(inner->t, 0.5);
  EXPECT_NEAR(length(frame.normal(Ray{{0, 0.5, 0}, {1, 0, 0}}, *inner) - Vec3(-1, 0, 0)), 0, 1e-12);
  testing::check_shape_properties(frame, [](const Vec3& p) {
    return std::max({box2(p.x, p.z, 1), -box2(p.x, p.z, 0.5), std::abs(p.y - 0.5) - 0.5});
  }, {{Vec3(-1.3), Vec3(1.3)}, 6, 4000});
  // Open: the caps are no surface.
  const Prism open(segments, 0, 1, false, true);
  EXPECT_FALSE(open.intersect(Ray{{0.75, 5, 0.1}, {0, -1, 0}}, 0, inf));
  EXPECT_THROW(Prism(segments, 1, 1, false, false), InputError);
}

TEST(Prism, ConicSweepIsAPyramid) {
  // The square |x|, |z| ≤ 1 scaled by y from 0.2 to 1: the pyramid max(|x|, |z|) ≤ y.
  const Prism pyramid(polygon({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}), 0.2, 1, true, false);
  const auto hit = pyramid.intersect(Ray{{-5, 0.5, 0}, {1, 0, 0}}, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 4.5, 1e-12);
  testing::check_shape_properties(pyramid, [](const Vec3& p) {
    return std::max({box2(p.x, p.z, 0) - p.y, p.y - 1, 0.2 - p.y});
  }, {{Vec3(-1.1, 0.1, -1.1), Vec3(1.1, 1.1, 1.1)}, 6, 4000});
}

TEST(Prism, BezierCurvesAreMetExactly) {
  // A circle of radius 1 from four Bézier quarters (k = 0.5523: within 3·10⁻⁴ of the circle).
  const double k = 0.5522847498;
  const std::vector<Prism::Segment> circle = {{{1, 0}, {1, k}, {k, 1}, {0, 1}},
                                              {{0, 1}, {-k, 1}, {-1, k}, {-1, 0}},
                                              {{-1, 0}, {-1, -k}, {-k, -1}, {0, -1}},
                                              {{0, -1}, {k, -1}, {1, -k}, {1, 0}}};
  const Prism disc(circle, -0.5, 0.5, false, false);
  std::mt19937_64 rng(4);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 origin = testing::random_unit(rng) * 4;
    const Ray ray{origin, testing::random_unit(rng) * 0.8 - origin};
    const auto h = disc.intersect(ray, 0, inf);
    if (!h) continue;
    ++hits;
    const Vec3 p = ray.at(h->t);
    if (h->part < 4) {
      EXPECT_NEAR(std::hypot(p.x, p.z), 1, 3e-4);
      const Vec3 n = disc.normal(ray, *h);
      EXPECT_GT(dot(n, normalize(Vec3(p.x, 0, p.z))), 0.999);
    } else {
      EXPECT_NEAR(std::abs(p.y), 0.5, 1e-12);
    }
  }
  EXPECT_GT(hits, 500);
}

}  // namespace
}  // namespace solidray
