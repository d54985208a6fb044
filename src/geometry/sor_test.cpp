#include "geometry/sor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "geometry/shape_properties.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

const std::vector<Sor::Point> vase = {{0.2, -0.5}, {0.6, 0}, {0.9, 0.5}, {0.4, 1.1}, {0.7, 1.6}, {0.3, 2.5}};

// The radii and normals POV-Ray 3.7's trace() found on this sor (horizontal rays from −x).
TEST(Sor, MeetsPovRaysTracePoints) {
  const Sor sor(vase, false, false);
  struct Case {
    double y, r, nx, ny;
  };
  const Case cases[] = {{0.05, 0.63882136, -0.766409, -0.642353}, {0.2, 0.77109603, -0.764608, -0.644495},
                        {0.35, 0.87367874, -0.902496, -0.430698}, {0.5, 0.9, -0.983870, 0.178885},
                        {0.8, 0.68655927, -0.673554, 0.739138},   {1.1, 0.4, -0.983870, 0.178885},
                        {1.25, 0.47301067, -0.742123, -0.670263}, {1.55, 0.69581280, -0.974852, -0.222852}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.y);
    const Ray ray{{-5, c.y, 0}, {1, 0, 0}};
    const auto hit = sor.intersect(ray, 0, inf);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(-ray.at(hit->t).x, c.r, 1e-7);
    const Vec3 n = sor.normal(ray, *hit);
    EXPECT_NEAR(n.x, c.nx, 2e-6);
    EXPECT_NEAR(n.y, c.ny, 2e-6);
  }
  // The caps at y = 0 and y = 1.6 (POV-Ray: (0.1, 1.6, 0) normal +y; (0.1, 0, 0) normal −y).
  const auto top = sor.intersect(Ray{{0.1, 5, 0}, {0, -1, 0}}, 0, inf);
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->t, 3.4, 1e-12);
  EXPECT_TRUE(sor.inside({0.3, 0.5, 0}));
  EXPECT_TRUE(sor.inside({0.85, 0.5, 0}));
  EXPECT_FALSE(sor.inside({0.3, 1.7, 0}));
  // Open: the caps are no surface; the ray down the middle meets nothing.
  const Sor open(vase, true, false);
  EXPECT_FALSE(open.intersect(Ray{{0.1, 5, 0}, {0, -1, 0}}, 0, inf));
  EXPECT_THROW(Sor({{0, 0}, {1, 1}, {1, 2}}, false, false), InputError);
  EXPECT_THROW(Sor({{0, 0}, {1, 1}, {1, 0.5}, {1, 3}}, false, false), InputError);
}

TEST(Sor, Properties) {
  // x² + z² − h(y), clipped to the caps: the solid's implicit function for the checks.
  for (bool sturm : {false, true}) {
    SCOPED_TRACE(sturm ? "sturm" : "closed form");
    const Transform t = Transform::rotate_degrees({20, 0, 35}).then(Transform::translate({0.5, -0.2, 0.3}));
    const Sor sor(vase, false, sturm, t);
    testing::check_shape_properties(sor, [&](const Vec3& world) {
      const Vec3 p = t.inverse_point(world);
      // The side x² + z² − h(y) with h the Hermite cubic written out again, and the caps' planes.
      const double cap = std::max(0.0 - p.y, p.y - 1.6);
      auto h = [](double y) {
        const double ys[] = {-0.5, 0, 0.5, 1.1, 1.6, 2.5}, rs[] = {0.2, 0.6, 0.9, 0.4, 0.7, 0.3};
        int i = 1;
        while (i < 3 && y > ys[i + 1]) ++i;
        const double h0 = rs[i] * rs[i], h1 = rs[i + 1] * rs[i + 1];
        const double m0 = 2 * rs[i] * (rs[i + 1] - rs[i - 1]) / (ys[i + 1] - ys[i - 1]);
        const double m1 = 2 * rs[i + 1] * (rs[i + 2] - rs[i]) / (ys[i + 2] - ys[i]);
        const double d = ys[i + 1] - ys[i], s = (y - ys[i]) / d;
        return (2 * s * s * s - 3 * s * s + 1) * h0 + (s * s * s - 2 * s * s + s) * d * m0 +
               (-2 * s * s * s + 3 * s * s) * h1 + (s * s * s - s * s) * d * m1;
      };
      const double yc = std::clamp(p.y, 0.0, 1.6);
      return std::max(p.x * p.x + p.z * p.z - h(yc), cap);
    }, {sor.bounds(), 6, 4000});
  }
}

// A ray of almost constant y makes the cubic's leading coefficient tiny, and the closed form
// can then report a root where there is none (here F = 0.17 at it): crossings count only
// where the inside changes (found with this ray, which hit nothing in POV-Ray's terms).
TEST(Sor, AlmostLevelRaysFindNoFalseRoots) {
  const Transform t = Transform::rotate_degrees({20, 0, 35}).then(Transform::translate({0.5, -0.2, 0.3}));
  const Ray ray{{-0.3784002115771834, -0.42899759407595239, 1.177117523843946},
                {-0.26751713960147938, 0.14445895248556018, -0.75396683588616176}};
  for (bool sturm : {false, true}) EXPECT_FALSE(Sor(vase, false, sturm, t).intersect(ray, 0, inf)) << sturm;
}

}  // namespace
}  // namespace solidray
