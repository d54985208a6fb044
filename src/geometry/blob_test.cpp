#include "geometry/blob.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "geometry/shape_properties.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

Blob::Component sphere(const Vec3& c, double r, double s, const Transform& placement = {}) {
  Blob::Component k;
  k.a = c;
  k.radius = r;
  k.strength = s;
  k.placement = placement;
  return k;
}

Blob::Component cylinder(const Vec3& a, const Vec3& b, double r, double s) {
  Blob::Component k;
  k.cylinder = true;
  k.a = a;
  k.b = b;
  k.radius = r;
  k.strength = s;
  return k;
}

// The points where POV-Ray 3.7's trace() met these blobs (#debug, 6 digits).
TEST(Blob, MeetsPovRaysTracePoints) {
  const Ray along_x{{-5, 0, 0}, {1, 0, 0}}, along_y{{0, -5, 0}, {0, 1, 0}};
  auto at = [](const Blob& b, const Ray& r) {
    const auto h = b.intersect(r, 0, inf);
    return h ? r.at(h->t) : Vec3(0.0);
  };
  EXPECT_NEAR(at(Blob({sphere({0, 0, 0}, 1, 1)}, 0.5, false), along_x).x, -0.541196, 1e-6);
  const Blob two({sphere({-0.4, 0, 0}, 1, 1), sphere({0.4, 0, 0}, 1, 1)}, 0.6, false);
  EXPECT_NEAR(at(two, along_y).y, -0.540627, 1e-6);
  const Ray off{{-5, 0.1, 0}, {1, 0, 0}};
  EXPECT_NEAR(at(two, off).x, -0.864116, 1e-6);
  const auto h = two.intersect(off, 0, inf);
  EXPECT_NEAR(length(two.normal(off, *h) - Vec3(-0.977566, 0.210630, 0)), 0, 2e-6);
  const Blob capsule({cylinder({-1, 0, 0}, {1, 0, 0}, 0.5, 1)}, 0.3, false);
  EXPECT_NEAR(at(capsule, along_y).y, -0.336258, 1e-6);
  EXPECT_NEAR(at(capsule, along_x).x, -1.336258, 1e-6);
  EXPECT_NEAR(at(Blob({sphere({0, 0, 0}, 1, 1, Transform::scale({2, 1, 1}))}, 0.3, false), along_x).x, -1.345032, 1e-6);
  const Blob carved({sphere({0, 0, 0}, 1, 1), sphere({0.5, 0, 0}, 0.6, -0.5)}, 0.3, false);
  EXPECT_NEAR(at(carved, Ray{{5, 0, 0}, {-1, 0, 0}}).x, 0.365325, 1e-6);
  EXPECT_TRUE(carved.inside({0, 0, 0}));
  EXPECT_FALSE(carved.inside({0.45, 0, 0}));
  EXPECT_THROW(Blob({sphere({0, 0, 0}, 1, 1)}, 0, false), InputError);
  EXPECT_THROW(Blob({cylinder({1, 0, 0}, {1, 0, 0}, 1, 1)}, 0.5, false), InputError);
}

TEST(Blob, Properties) {
  const Transform turn = Transform::rotate_degrees({30, 10, 50}).then(Transform::scale({1, 1.5, 0.7}));
  const std::vector<Blob::Component> parts = {sphere({-0.5, 0, 0}, 0.9, 1), sphere({0.5, 0.2, 0}, 0.8, 1.2),
                                              sphere({0, 0.6, 0.3}, 0.5, -0.6, turn),
                                              cylinder({-0.6, -0.5, 0}, {0.6, -0.7, 0.4}, 0.45, 0.9)};
  for (bool sturm : {false, true}) {
    SCOPED_TRACE(sturm ? "sturm" : "closed form");
    const Blob blob(parts, 0.35, sturm);
    testing::check_shape_properties(blob, [&](const Vec3& p) {
      double f = 0;
      for (const auto& c : parts) {
        const Vec3 q = c.placement.inverse_point(p);
        Vec3 w = q - c.a;
        if (c.cylinder) {
          const Vec3 e = normalize(c.b - c.a);
          w -= e * std::clamp(dot(w, e), 0.0, length(c.b - c.a));
        }
        const double u = 1 - dot(w, w) / (c.radius * c.radius);
        if (u > 0) f += c.strength * u * u;
      }
      return 0.35 - f;
    }, {{Vec3(-1.6), Vec3(1.6)}, 6, 4000});
  }
}

}  // namespace
}  // namespace solidray
