#include "geometry/ovus.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "geometry/csg.hpp"
#include "geometry/shape_properties.hpp"
#include "geometry/sphere.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// trace() points and normals POV-Ray 3.7 gave for five ovuses (seeded random rays from 6
// units away aimed into each one's box): radii, origin, direction, hit, point, normal.
struct Traced {
  double bottom, top;
  Vec3 origin, direction;
  bool hit;
  Vec3 point, normal;
};
const Traced traced[] = {
#include "ovus_test_traces.inc"
};

TEST(Ovus, MeetsPovRaysTracePoints) {
  for (const Traced& t : traced) {
    const Ovus ovus(t.bottom, t.top);
    const Ray ray{t.origin, t.direction};
    SCOPED_TRACE(::testing::Message() << t.bottom << " " << t.top << " from " << t.origin.x << "," << t.origin.y << ","
                                      << t.origin.z);
    const auto hit = ovus.intersect(ray, 0, inf);
    ASSERT_EQ(bool(hit), t.hit);
    if (!hit) continue;
    EXPECT_NEAR(length(ray.at(hit->t) - t.point), 0, 2e-7);
    EXPECT_NEAR(length(ovus.normal(ray, *hit) - t.normal), 0, 2e-6);
  }
}

// The solid's signed-distance-like function: the minimum of the two spheres' and the lemon's
// (the lemon's only in its slab; outside it the lemon is cut by planes inside the balls).
double ovus_function(const Ovus& o, double rb, double rt, const Vec3& p) {
  double f = std::min(length(p) - rb, length(p - Vec3(0, rb, 0)) - rt);
  if (rt >= 2 * rb) return length(p - Vec3(0, rb, 0)) - rt;
  const double R = o.lemon_radius(), d = o.lemon_offset(), h = o.lemon_height();
  const double rho = std::sqrt(p.x * p.x + p.z * p.z);
  const double lemon = std::hypot(rho + d, p.y - h) - R;
  // The slab: between the heights where the arc touches the spheres.
  const double y_lo = rb * -h / (R - rb), y_hi = rb + rt * (rb - h) / (R - rt);
  if (p.y >= y_lo && p.y <= y_hi) f = std::min(f, lemon);
  return f;
}

TEST(Ovus, Properties) {
  const Transform t = Transform::rotate_degrees({20, 0, 35}).then(Transform::translate({0.5, -0.2, 0.3}));
  for (auto [rb, rt] : {std::pair{1.0, 0.5}, {1.0, 1.5}, {2.0, 0.7}, {1.0, 1.99}, {1.0, 3.0}}) {
    SCOPED_TRACE(::testing::Message() << rb << " " << rt);
    const Ovus ovus(rb, rt, t);
    const Ovus plain(rb, rt);
    testing::check_shape_properties(
        ovus, [&](const Vec3& world) { return ovus_function(plain, rb, rt, t.inverse_point(world)); },
        {ovus.bounds(), 8, 4000});
  }
}

TEST(Ovus, ShapeAndErrors) {
  const Ovus egg(1, 0.5);
  EXPECT_DOUBLE_EQ(egg.lemon_radius(), 2);
  EXPECT_NEAR(egg.lemon_height(), -0.125, 1e-15);
  EXPECT_TRUE(egg.inside({0, 1.45, 0}));
  EXPECT_TRUE(egg.inside({0.95, 0.3, 0}));
  EXPECT_FALSE(egg.inside({0, 1.55, 0}));
  EXPECT_FALSE(egg.inside({0.8, 1.0, 0}));
  // The top sphere holds the bottom one: a sphere of radius 2.5 about (0, 1, 0).
  const Ovus ball(1, 2.5);
  const auto h = ball.intersect(Ray{{0, -10, 0}, {0, 1, 0}}, 0, inf);
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 10 - 1.5, 1e-12);
  EXPECT_THROW(Ovus(0, 1), InputError);
  EXPECT_THROW(Ovus(1, -1), InputError);
}

TEST(Ovus, WorksInCsg) {
  std::vector<std::unique_ptr<Shape>> children;
  children.push_back(std::make_unique<Ovus>(1, 0.5));
  children.push_back(std::make_unique<Sphere>(Vec3{0, 1.5, 0}, 0.3));
  const Csg d(CsgOperation::difference, std::move(children));
  const auto h = d.intersect(Ray{{0, 5, 0}, {0, -1, 0}}, 0, inf);
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 5 - 1.2, 1e-12);
  EXPECT_TRUE(d.inside({0, 1.1, 0}));
  EXPECT_FALSE(d.inside({0, 1.3, 0}));
}

}  // namespace
}  // namespace solidray
