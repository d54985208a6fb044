#include "geometry/julia_fractal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "geometry/bounds_properties.hpp"
#include "geometry/shape_properties.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
using Settings = JuliaFractal::Settings;

Settings settings(JuliaFractal::Vec4 p, int iterations, JuliaFractal::Algebra algebra = JuliaFractal::Algebra::quaternion,
                  JuliaFractal::Function function = JuliaFractal::Function::sqr) {
  Settings s;
  s.parameter = p;
  s.max_iteration = iterations;
  s.algebra = algebra;
  s.function = function;
  return s;
}

// `boundary` is where POV-Ray 3.7's inside() changes along the segment from `from` (inside)
// towards it (50 bisections of inside() in POV-Ray): just before it is inside, just after
// it is outside. (POV-Ray's boundaries are ~10⁻⁷ from the exact ones: it keeps some of the
// numbers in single precision, it seems.)
void expect_boundary(const JuliaFractal& j, const Vec3& from, const Vec3& boundary) {
  const Vec3 d = boundary - from;
  EXPECT_TRUE(j.contains(from + d * (1 - 1e-6))) << boundary.x << " " << boundary.y << " " << boundary.z;
  EXPECT_FALSE(j.contains(from + d * (1 + 1e-6))) << boundary.x << " " << boundary.y << " " << boundary.z;
}

const JuliaFractal::Vec4 p1{-0.083, 0.0, -0.83, -0.025};  // objects/fractal1.pov's first

TEST(JuliaFractal, QuaternionOrbitsAsPovRay) {
  const JuliaFractal j(settings(p1, 8));
  expect_boundary(j, {0, 0.3, 0.1}, {0.466795288283, 0.3, 0.1});
  expect_boundary(j, {0, 0.3, 0.1}, {-0.494185325686, 0.3, 0.1});
  expect_boundary(j, {0, 0, 0}, {0, 0.815644775102, 0});
  expect_boundary(j, {0, 0, 0}, {0.586150359842, 0.586150359842, 0.586150359842});
  expect_boundary(j, {0, 0, 0}, {-0.732764867483, 0.366382433741, -0.512935407238});
  // The escape radius is 1 + |p| and h₀ itself is tested: with one iteration the fractal is
  // the ball of radius 1 + |p| (1.834514 for p1); the y axis for 1 … 9 iterations.
  const double y_axis[] = {1.834514357, 1.246123316, 1.136806991, 1.099713494, 1.040469270,
                           1.000875815, 0.981042350, 0.815644775, 0.481726549};
  for (int n = 1; n <= 9; ++n) {
    const JuliaFractal jn(settings(p1, n));
    EXPECT_TRUE(jn.contains({0, y_axis[n - 1] - 1e-6, 0})) << n;
    EXPECT_FALSE(jn.contains({0, y_axis[n - 1] + 1e-6, 0})) << n;
  }
}

TEST(JuliaFractal, CubesSlicesAndHypercomplexNumbersAsPovRay) {
  using A = JuliaFractal::Algebra;
  using F = JuliaFractal::Function;
  const Vec3 o{0, 0, 0}, o2{0.01, 0.02, 0.03};
  expect_boundary(JuliaFractal(settings(p1, 6, A::quaternion, F::cube)), o, {0.0993244175, 0.6952709222, -0.3972976698});
  expect_boundary(JuliaFractal(settings(p1, 6, A::quaternion, F::cube)), o2, {-0.6101257437, 0.0985679675, 0.0777019803});
  // Hypercomplex: N − 1 steps tested against |h|² ≤ 16; `cube` is POV-Ray's `sqr`.
  for (const F f : {F::sqr, F::cube}) {
    expect_boundary(JuliaFractal(settings(p1, 6, A::hypercomplex, f)), o, {0.0867402934, 0.6071820540, -0.3469611737});
    expect_boundary(JuliaFractal(settings(p1, 6, A::hypercomplex, f)), o2, {-0.4707338156, 0.0809074517, 0.0669795243});
  }
  // Slices: the normal made unit, w solved from n̂·h = d.
  Settings s = settings(p1, 6);
  s.slice_normal = {0, 0, 0, 2};
  s.slice_distance = 0.5;
  expect_boundary(JuliaFractal(s), o, {0.1046502037, 0.7325514258, -0.4186008148});
  s.slice_normal = {0, 1, 0, 1};
  s.slice_distance = 0.3;
  expect_boundary(JuliaFractal(s), o2, {-0.5242440172, 0.0876870248, 0.0710956936});
  s.slice_normal = {1, 2, 3, 4};
  s.slice_distance = -0.2;
  expect_boundary(JuliaFractal(s), o, {0.0821056307, 0.5747394147, -0.3284225227});
}

// POV-Ray's trace() of the same rays: the point and the normal.
TEST(JuliaFractal, HitsAndNormalsAsPovRaysTrace) {
  struct Case {
    Ray ray;
    Vec3 point, normal;
  };
  const JuliaFractal q(settings(p1, 8));
  const Case quaternion[] = {
      {{{-3, 0.3, 0.1}, {1, 0, 0}}, {-0.494185292, 0.3, 0.1}, {-0.906364, -0.347299, 0.240598}},
      {{{0.1, -3, 0.2}, {0, 1, 0}}, {0.1, -0.962490081, 0.2}, {-0.047446, -0.980486, 0.190776}},
      {{{0.1, 0.2, -3}, {0, 0, 1}}, {0.1, 0.2, -0.341339571}, {0.854708, 0.141788, -0.499371}},
      {{{3, 2, -3}, {-3, -2, 3.3}}, {0.416980293, 0.277986862, -0.158678322}, {0.830882, -0.123785, -0.542505}},
  };
  for (const Case& c : quaternion) {
    const auto hit = q.intersect(c.ray, 0, inf);
    ASSERT_TRUE(hit);
    const Vec3 p = c.ray.at(hit->t);
    EXPECT_NEAR(length(p - c.point), 0, 1e-7);
    EXPECT_NEAR(length(q.normal(c.ray, *hit) - c.normal), 0, 2e-6);
  }
  const JuliaFractal h(settings({-.745, 0, .113, .05}, 9, JuliaFractal::Algebra::hypercomplex));  // objects/fractal4.pov
  const Case hypercomplex[] = {
      {{{-3, 0.3, 0.1}, {1, 0, 0}}, {-1.046689045, 0.3, 0.1}, {-0.860540, 0.358989, -0.361383}},
      {{{0.1, -3, 0.2}, {0, 1, 0}}, {0.1, -0.507764895, 0.2}, {0.784170, -0.438792, 0.438792}},
      {{{3, 2, -3}, {-3, -2, 3.3}}, {0.469292245, 0.312861497, -0.216221470}, {0.555638, 0.587910, -0.587902}},
  };
  for (const Case& c : hypercomplex) {
    const auto hit = h.intersect(c.ray, 0, inf);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(length(c.ray.at(hit->t) - c.point), 0, 1e-7);
    EXPECT_NEAR(length(h.normal(c.ray, *hit) - c.normal), 0, 2e-6);
  }
}

TEST(JuliaFractal, PrecisionIsTheStepAlongTheRay) {
  // POV-Ray steps 1/precision from the bounding sphere: with precision 2 this ray steps over
  // the thin parts before y = −0.4937 (POV-Ray's trace() finds −0.493652086 there).
  Settings s = settings(p1, 8);
  const Ray ray{{0.1, -3, 0.2}, {0, 1, 0}};
  s.precision = 2;
  const auto coarse = JuliaFractal(s).intersect(ray, 0, inf);
  ASSERT_TRUE(coarse);
  EXPECT_NEAR(ray.at(coarse->t).y, -0.493652086, 1e-7);
  s.precision = 0.1;  // below 1: 1
  EXPECT_TRUE(JuliaFractal(s).intersect(ray, 0, inf));
  s.precision = 200;
  EXPECT_NEAR(ray.at(JuliaFractal(s).intersect(ray, 0, inf)->t).y, -0.962490089, 1e-7);
}

TEST(JuliaFractal, OutsideAQuaternionFractalRaysStepByPovRaysDistanceEstimate) {
  // From a point outside, POV-Ray 3.7 steps by its distance estimate where that is longer
  // than 1/precision, and so it steps over thin parts a walk in steps of 1/precision finds.
  // POV-Ray's trace() on these rays; uniform steps hit 0.19 to 0.44 away from each.
  struct Case {
    double precision;
    Ray ray;
    Vec3 point;
  };
  const Case cases[] = {
      {10, {{-0.958987, -2.676500, 0.957440}, {1.285282, 2.632165, -1.035683}}, {-0.032718507, -0.779568816, 0.211050856}},
      {10, {{-2.841777, 0.477000, 0.834729}, {2.482478, -0.347544, -0.443447}}, {-0.352355605, 0.128483933, 0.390041696}},
      {3, {{0.556170, -1.767681, -2.359232}, {-0.184765, 1.477138, 2.074714}}, {0.373800777, -0.309696482, -0.311420021}},
      {3, {{-2.841777, 0.477000, 0.834729}, {2.482478, -0.347544, -0.443447}}, {-0.35235563, 0.128483936, 0.3900417}},
  };
  for (const Case& c : cases) {
    Settings s = settings(p1, 8);
    s.precision = c.precision;
    const auto hit = JuliaFractal(s).intersect(c.ray, 0, inf);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(length(c.ray.at(hit->t) - c.point), 0, 1e-7) << c.point.x;
  }
}

TEST(JuliaFractal, SpansInsideAndBounds) {
  const Transform t = Transform::scale({1, 2, 1}).then(Transform::rotate_degrees({135, -30, 0})).then(
      Transform::translate({0.5, -1, 2}));
  for (const JuliaFractal::Algebra algebra : {JuliaFractal::Algebra::quaternion, JuliaFractal::Algebra::hypercomplex}) {
    Settings s = settings(algebra == JuliaFractal::Algebra::quaternion ? p1 : JuliaFractal::Vec4{-.745, 0, .113, .05}, 8,
                          algebra);
    s.precision = 50;
    const JuliaFractal j(s, t);
    EXPECT_GT(testing::check_bounds_hold_the_solid(j, j.bounds(), 3, 20000), 30);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0, 1);
    SpanList spans;
    int crossings = 0;
    for (int i = 0; i < 300; ++i) {
      const Vec3 origin = Vec3(0.5, -1, 2) + testing::random_unit(rng) * 12;
      const Ray ray{origin, (Vec3(0.5, -1, 2) + testing::random_unit(rng) * 0.7 - origin) * (0.5 + u(rng))};
      spans.clear();
      j.spans(ray, spans);
      // From outside the bounding sphere both walk the same samples: the nearest hit is the
      // first span's entry.
      const auto hit = j.intersect(ray, 0, inf);
      ASSERT_EQ(bool(hit), !spans.empty()) << i;
      if (!hit) continue;
      EXPECT_DOUBLE_EQ(hit->t, spans.front().enter.t);
      for (std::size_t k = 0; k < spans.size(); ++k) {
        ++crossings;
        EXPECT_LT(spans[k].enter.t, spans[k].exit.t);
        if (k + 1 < spans.size()) { EXPECT_LE(spans[k].exit.t, spans[k + 1].enter.t); }
        // Each span end is a change of inside() (the ends are bisected to ~10⁻¹¹).
        const double eps = 1e-8;
        EXPECT_TRUE(j.inside(ray.at(spans[k].enter.t + eps)));
        EXPECT_TRUE(j.inside(ray.at(spans[k].exit.t - eps)));
        if (spans[k].exit.part == 0) { EXPECT_FALSE(j.inside(ray.at(spans[k].exit.t + eps))); }
      }
    }
    EXPECT_GT(crossings, 100);
  }
}

TEST(JuliaFractal, BadSettingsAreErrors) {
  Settings s = settings(p1, 8);
  s.function = JuliaFractal::Function::exp;
  EXPECT_THROW(JuliaFractal{s}, std::invalid_argument);  // quaternions: sqr or cube only
  s = settings(p1, 8);
  s.slice_normal = {1, 0, 0, 0};
  EXPECT_THROW(JuliaFractal{s}, std::invalid_argument);
  s.slice_normal = {0, 0, 0, 0};
  EXPECT_THROW(JuliaFractal{s}, std::invalid_argument);
  s = settings(p1, 0);
  EXPECT_THROW(JuliaFractal{s}, std::invalid_argument);
  // A hypercomplex function that overflows or divides by zero just escapes.
  s = settings({0.3, -0.4, 0.2, 0.1}, 5, JuliaFractal::Algebra::hypercomplex, JuliaFractal::Function::reciprocal);
  const JuliaFractal r(s);
  EXPECT_TRUE(r.intersect({{-9, 0.01, 0.02}, {1, 0, 0}}, 0, inf));
}

}  // namespace
}  // namespace solidray
