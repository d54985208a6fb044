#include "accel/embree_scene.hpp"

#include <gtest/gtest.h>

#include <random>

#include "geometry/plane.hpp"
#include "geometry/sphere.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

TEST(EmbreeScene, OneSphereOneRayTheCallbackRuns) {
  const Sphere s({0, 0, 5}, 1);
  const EmbreeScene scene({&s});
  const auto hit = scene.closest_hit({{0, 0, 0}, {0, 0, 1}}, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->shape, &s);
  EXPECT_DOUBLE_EQ(hit->t, 4);  // the exact double-precision t, not Embree's float
  EXPECT_FALSE(scene.closest_hit({{0, 3, 0}, {0, 0, 1}}, 0, inf));
}

TEST(EmbreeScene, NearestOfSeveralAndPlanes) {
  const Sphere near({0, 0, 5}, 1), far({0, 0, 10}, 1);
  const Plane floor({0, 1, 0}, -1);
  const EmbreeScene scene({&far, &floor, &near});
  EXPECT_EQ(scene.closest_hit({{0, 0, 0}, {0, 0, 1}}, 0, inf)->shape, &near);
  EXPECT_EQ(scene.closest_hit({{0, 0, 0}, {0, -1, 1}}, 0, inf)->shape, &floor);
  EXPECT_EQ(scene.closest_hit({{0, 0, 7}, {0, 0, 1}}, 0, inf)->shape, &far);
}

TEST(EmbreeScene, OcclusionHonoursIntervalAndNoShadow) {
  Sphere blocker({0, 0, 5}, 1);
  const EmbreeScene scene({&blocker});
  EXPECT_TRUE(scene.occluded({{0, 0, 0}, {0, 0, 10}}, 0, 1));
  EXPECT_FALSE(scene.occluded({{0, 0, 0}, {0, 0, 3}}, 0, 1));  // the light is before the sphere
  blocker.attributes.casts_shadow = false;
  EXPECT_FALSE(scene.occluded({{0, 0, 0}, {0, 0, 10}}, 0, 1));
}

TEST(EmbreeScene, AgreesWithBruteForceOnManySpheres) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-10, 10);
  std::vector<std::unique_ptr<Sphere>> spheres;
  std::vector<const Shape*> shapes;
  for (int i = 0; i < 500; ++i) {
    spheres.push_back(std::make_unique<Sphere>(Vec3(u(rng), u(rng), u(rng)), 0.2 + 0.05 * std::abs(u(rng))));
    shapes.push_back(spheres.back().get());
  }
  const EmbreeScene scene(shapes);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    // Eyes far away (1e4) exercise the float ray re-centred on the scene box.
    const Vec3 origin = (i % 2 ? 1e4 : 15.0) * normalize(Vec3(u(rng), u(rng), u(rng)));
    const Ray ray{origin, Vec3(u(rng), u(rng), u(rng)) * 0.5 - origin};
    std::optional<Hit> brute;
    for (const Shape* s : shapes)
      if (auto h = s->intersect(ray, 0, brute ? brute->t : inf)) brute = h;
    const auto fast = scene.closest_hit(ray, 0, inf);
    ASSERT_EQ(bool(brute), bool(fast)) << "ray " << i;
    if (brute) {
      ++hits;
      EXPECT_EQ(brute->shape, fast->shape);
      EXPECT_EQ(brute->t, fast->t);
    }
  }
  EXPECT_GT(hits, 100);
}

}  // namespace
}  // namespace solidray
