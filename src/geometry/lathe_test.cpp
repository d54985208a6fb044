#include "geometry/lathe.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "geometry/shape_properties.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

std::vector<PlaneCurve> cubic(const std::vector<std::array<double, 2>>& p) {
  std::vector<PlaneCurve> out;
  for (std::size_t i = 1; i + 2 < p.size(); ++i) out.push_back(PlaneCurve::catmull_rom({p[i - 1], p[i], p[i + 1], p[i + 2]}));
  return out;
}

// The radii POV-Ray 3.7's trace() found on a cubic_spline lathe (horizontal rays from −x).
TEST(Lathe, CubicSplineMeetsPovRaysTracePoints) {
  const Lathe lathe(cubic({{0.2, -0.5}, {0.6, 0}, {0.9, 0.5}, {0.4, 1.1}, {0.7, 1.6}, {0.3, 2.5}}));
  const std::pair<double, double> cases[] = {{0.05, 0.63801595}, {0.3, 0.84716205}, {0.55, 0.88219346}, {0.8, 0.65},
                                             {1.05, 0.41780654}, {1.3, 0.50900966}, {1.55, 0.69789082}};
  for (const auto& [y, r] : cases) {
    SCOPED_TRACE(y);
    const Ray ray{{-5, y, 0}, {1, 0, 0}};
    const auto hit = lathe.intersect(ray, 0, inf);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(-ray.at(hit->t).x, r, 1e-7);
  }
}

// Every cubic piece has Bézier control points (prisms take their quadratic and cubic
// spline pieces that way): bezier(bezier_points(c)) is c again, and POV-Ray's quadratic
// piece starts along (p2 − p0)/2 and ends at p2.
TEST(PlaneCurve, BezierPointsGiveTheSameCurve) {
  const PlaneCurve pieces[] = {PlaneCurve::catmull_rom({{{0.2, -0.5}, {0.6, 0}, {0.9, 0.5}, {0.4, 1.1}}}),
                               PlaneCurve::quadratic_spline({{{1, 0}, {1.5, 1}, {1, 2}}}), PlaneCurve::line(0, 1, 2, 3)};
  for (const PlaneCurve& c : pieces) {
    const PlaneCurve again = PlaneCurve::bezier(c.bezier_points());
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR(again.u[k], c.u[k], 1e-14);
      EXPECT_NEAR(again.v[k], c.v[k], 1e-14);
    }
  }
  const PlaneCurve q = PlaneCurve::quadratic_spline({{{1, 0}, {1.5, 1}, {1, 2}}});
  EXPECT_DOUBLE_EQ(PlaneCurve::at(q.u, 0), 1.5);
  EXPECT_DOUBLE_EQ(PlaneCurve::at(q.v, 1), 2);
  EXPECT_DOUBLE_EQ(PlaneCurve::slope(q.u, 0), 0);  // (1 − 1)/2
  EXPECT_DOUBLE_EQ(PlaneCurve::slope(q.v, 0), 1);  // (2 − 0)/2
  EXPECT_EQ(q.u[0], 0);                            // a parabola
}

// A linear lathe from the axis back to the axis: a cone on a cylinder, checked as a solid.
TEST(Lathe, Properties) {
  std::vector<PlaneCurve> profile = {PlaneCurve::line(0, 0, 1, 0), PlaneCurve::line(1, 0, 1, 1),
                                     PlaneCurve::line(1, 1, 0, 2)};
  const Transform t = Transform::rotate_degrees({25, 10, 40}).then(Transform::translate({0.3, -0.2, 0.1}));
  const Lathe lathe(profile, t);
  testing::check_shape_properties(lathe, [&](const Vec3& world) {
    const Vec3 p = t.inverse_point(world);
    const double r = std::sqrt(p.x * p.x + p.z * p.z);
    // The cylinder r ≤ 1 for 0 ≤ y ≤ 1, the cone r ≤ 2 − y above: the distance-like max.
    const double cone = (r + p.y - 2) / std::sqrt(2.0);
    return std::max({-p.y, r - 1, cone});
  }, {lathe.bounds(), 6, 4000});
  // A Bézier profile from the axis back to it: r(s) = 3s(1 − s), y(s) = s²(3 − 2s). A ray up
  // at r = 0.5 meets it where 3s(1 − s) = 0.5.
  const Lathe pod({PlaneCurve::bezier({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}})});
  const auto up = pod.intersect(Ray{{0.5, -3, 0}, {0, 1, 0}}, 0, inf);
  ASSERT_TRUE(up);
  const double s = (3 - std::sqrt(3.0)) / 6;  // the smaller root of 3s² − 3s + 0.5
  EXPECT_NEAR(up->t, 3 + s * s * (3 - 2 * s), 1e-9);
  EXPECT_TRUE(pod.inside({0.2, 0.5, 0.1}));
  EXPECT_FALSE(pod.inside({0.9, 0.05, 0}));
}

// A Catmull–Rom piece whose cubic term cancels to rounding noise (−2·10⁻¹⁶ here) is a
// quadratic: solved as a cubic it lost its roots, and the middle of this vase was missing.
TEST(Lathe, CancelledCubicTermsKeepTheRoots) {
  const Lathe vase(cubic({{0, -1.2}, {0, -1}, {0.7, -0.9}, {0.9, 0}, {0.4, 0.8}, {0.6, 1.5}, {0.5, 1.6}, {0.4, 1.7}}));
  for (double y : {0.0, 0.2, 0.5}) EXPECT_TRUE(vase.inside({0.1, y, 0})) << y;
  for (double dy : {0.0, -0.05, -0.3}) {
    SpanList spans;
    vase.spans(Ray{{0, 0.2 - 5 * dy, -5}, {0, dy, 1}}, spans);
    EXPECT_EQ(spans.size(), 1u) << dy;
  }
}

// A profile that ends off the axis is open there: a ray down through the mouth of this cup
// (the axis to r = 1 at the bottom, up to r = 1 at y = 1) meets no surface at the mouth and
// the inner wall... of the solid it is then in: the floor, from inside.
TEST(Lathe, AnOpenEndIsNoSurface) {
  const Lathe cup({PlaneCurve::line(0, 0, 1, 0), PlaneCurve::line(1, 0, 1, 1)});
  const Ray down{{0.5, 3, 0}, {0, -1, 0}};
  const auto hit = cup.intersect(down, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 3, 1e-12);  // the bottom at y = 0, not the mouth at y = 1
  SpanList spans;
  cup.spans(down, spans);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_NEAR(spans[0].enter.t, 2, 1e-12);
  EXPECT_LT(spans[0].enter.part, 0);  // the mouth bounds the solid, no surface
}

}  // namespace
}  // namespace solidray
