#include "accel/embree_scene.hpp"

#include <gtest/gtest.h>

#include <array>
#include <random>
#include <span>

#include "geometry/box.hpp"
#include "geometry/csg.hpp"
#include "geometry/mesh.hpp"
#include "geometry/plane.hpp"
#include "geometry/quadric.hpp"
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

// A finite cylinder built as an infinite cylinder between two half-spaces (the golf tee's
// stem) has a finite box, so it goes into Embree's BVH instead of being tested by every ray;
// Embree's culling by that box must find what the shape itself finds.
TEST(EmbreeScene, CylinderBetweenPlanesIsCulledByItsBoxAndStillHit) {
  std::vector<std::unique_ptr<Shape>> parts;
  parts.push_back(std::make_unique<Quadric>(Vec3(1, 0, 1), Vec3(0), Vec3(0), -0.09 * 0.09));
  parts.push_back(std::make_unique<Plane>(Vec3(0, 1, 0), 0.75));
  parts.push_back(std::make_unique<Plane>(Vec3(0, -1, 0), -0.25));
  const Csg stem(CsgOperation::intersection, std::move(parts));
  const EmbreeScene scene({&stem});
  ASSERT_FALSE(scene.finite_bounds().empty());  // the box of the bounded shapes: the stem's
  EXPECT_NEAR(scene.finite_bounds().hi.y, 0.75, 1e-5);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1, 1);
  int hits = 0;
  for (int i = 0; i < 4000; ++i) {
    const Vec3 origin = 3.0 * normalize(Vec3(u(rng), u(rng), u(rng)));
    const Vec3 target{0.1 * u(rng), 0.5 + 0.3 * u(rng), 0.1 * u(rng)};
    const Ray ray{origin, target - origin};
    const auto expected = stem.intersect(ray, 0, inf);
    const auto got = scene.closest_hit(ray, 0, inf);
    ASSERT_EQ(got.has_value(), expected.has_value()) << "ray " << i;
    if (got) {
      ++hits;
      EXPECT_EQ(got->t, expected->t);
      EXPECT_EQ(got->shape, expected->shape);
    }
    EXPECT_EQ(scene.occluded(ray, 0, 1), stem.intersect(ray, 0, 1).has_value()) << "ray " << i;
  }
  EXPECT_GT(hits, 1000);
}

// no_image and no_reflection: a hidden shape is passed by the rays it is hidden from —
// single rays and packets, bounded shapes and planes — and still blocks shadow rays.
TEST(EmbreeScene, HiddenShapesArePassedByTheirRaysOnly) {
  Sphere no_image({0, 0, 5}, 1), no_reflection({0, 0, 10}, 1), behind({0, 0, 15}, 1);
  Plane wall({0, 0, -1}, -20);  // z = 20, hidden from both
  no_image.attributes.hidden_from = 1;
  no_reflection.attributes.hidden_from = 2;
  wall.attributes.hidden_from = 3;
  const EmbreeScene scene({&no_image, &no_reflection, &behind, &wall});
  const Ray ray{{0, 0, 0}, {0, 0, 1}};
  EXPECT_EQ(scene.closest_hit(ray, 0, inf)->shape, &no_image);  // shadow and other rays see all
  EXPECT_EQ(scene.closest_hit(ray, 0, inf, EmbreeScene::HitFilter::all, EmbreeScene::camera_rays)->shape,
            &no_reflection);
  EXPECT_EQ(scene.closest_hit(ray, 0, inf, EmbreeScene::HitFilter::all, EmbreeScene::reflected_rays)->shape,
            &no_image);
  EXPECT_FALSE(scene.closest_hit({{0, 0, 16}, {0, 0, 1}}, 0, inf, EmbreeScene::HitFilter::all,
                                 EmbreeScene::camera_rays));  // the wall is hidden from both
  EXPECT_TRUE(scene.closest_hit({{0, 0, 16}, {0, 0, 1}}, 0, inf));
  EXPECT_TRUE(scene.occluded(ray, 0, 1e3));
  std::array<Ray, 3> rays = {ray, ray, Ray{{0, 0, 16}, {0, 0, 1}}};
  std::array<std::optional<Hit>, 3> hits;
  scene.closest_hits(rays, 0, hits, EmbreeScene::camera_rays);
  EXPECT_EQ(hits[0]->shape, &no_reflection);
  EXPECT_EQ(hits[1]->shape, &no_reflection);
  EXPECT_FALSE(hits[2]);
  scene.closest_hits(rays, 0, hits, EmbreeScene::reflected_rays);
  EXPECT_EQ(hits[0]->shape, &no_image);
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
namespace {

std::shared_ptr<MeshData> bumpy_sphere_mesh(int n) {
  auto m = std::make_shared<MeshData>();
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j < 2 * n; ++j) {
      const double th = M_PI * i / n, ph = M_PI * j / n;
      const double r = 1 + 0.1 * std::sin(5 * th) * std::cos(3 * ph);
      m->add_vertex({r * std::sin(th) * std::cos(ph), r * std::cos(th), r * std::sin(th) * std::sin(ph)});
    }
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>(i * 2 * n + (j % (2 * n))); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 2 * n; ++j) {
      m->indices.insert(m->indices.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m->indices.insert(m->indices.end(), {id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  m->finish();
  return m;
}

}  // namespace

// The native Embree triangles and the mesh's own BVH find the same hits (t exactly, the
// same triangle), for two instances of one shared buffer under different transforms.
TEST(EmbreeScene, NativeMeshAgreesWithTheMeshShapesOwnBvh) {
  auto data = bumpy_sphere_mesh(60);
  const Mesh a(data, Transform::rotate_degrees({10, 20, 30}).then(Transform::translate({-1.2, 0, 0})));
  const Mesh b(data, Transform::scale({0.7, 1.3, 0.9}).then(Transform::translate({1.3, 0.2, 0.5})));
  const Sphere s({0, 2, 0}, 0.5);
  const EmbreeScene scene({&a, &b, &s});
  EXPECT_EQ(scene.native_mesh_count(), 1u);  // one buffer, one Embree mesh scene
  EXPECT_EQ(scene.native_instance_count(), 2u);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  int hits = 0, mesh_hits = 0, same_part = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 o(u(rng), u(rng), -8 + u(rng));
    const Ray ray{o, (Vec3(u(rng), u(rng) * 0.6, u(rng) * 0.6) - o) * 0.5};
    std::optional<Hit> expected;
    for (const Shape* sh : {static_cast<const Shape*>(&a), static_cast<const Shape*>(&b), static_cast<const Shape*>(&s)})
      if (auto h = sh->intersect(ray, 0, expected ? expected->t : inf)) expected = h;
    const auto hit = scene.closest_hit(ray, 0, inf);
    ASSERT_EQ(hit.has_value(), expected.has_value()) << "ray " << i;
    EXPECT_EQ(scene.occluded(ray, 0, inf), expected.has_value());
    if (!hit) continue;
    ++hits;
    EXPECT_EQ(hit->shape, expected->shape);
    EXPECT_NEAR(hit->t, expected->t, 1e-12 * (1 + expected->t));
    if (hit->shape != &s) {
      ++mesh_hits;
      same_part += hit->part == expected->part;
      EXPECT_NEAR(dot(surface_normal(ray, *hit), surface_normal(ray, *expected)), 1, 1e-6);
    }
    // Occlusion honours the exact interval: nothing between the origin and just before the hit.
    EXPECT_FALSE(scene.occluded(ray, 0, hit->t * (1 - 1e-9)));
  }
  EXPECT_GT(mesh_hits, 5000);
  EXPECT_GE(same_part, mesh_hits - 2);  // only exact ties on a shared edge may differ
  EXPECT_GT(hits, mesh_hits);
}

// Packets: closest_hits must give each lane exactly what closest_hit gives that ray alone,
// whatever the packet's other rays do — coherent camera-like packets, packets whose rays
// scatter, far eyes (the re-centred float ray per lane), partial packets, and a plane (the
// unbounded shapes are tested per lane before Embree).
TEST(EmbreeScene, PacketsAgreeWithSingleRays) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-10, 10);
  std::vector<std::unique_ptr<Sphere>> spheres;
  std::vector<const Shape*> shapes;
  for (int i = 0; i < 400; ++i) {
    spheres.push_back(std::make_unique<Sphere>(Vec3(u(rng), u(rng), u(rng)), 0.2 + 0.05 * std::abs(u(rng))));
    shapes.push_back(spheres.back().get());
  }
  const Box box({-3, -3, -3}, {-1, 2, 1});
  const Plane floor({0, 1, 0}, -9);
  shapes.push_back(&box);
  shapes.push_back(&floor);
  const EmbreeScene scene(shapes);
  int hits = 0, lanes = 0;
  for (int packet = 0; packet < 600; ++packet) {
    const std::size_t n = 1 + packet % EmbreeScene::packet_size;
    const bool coherent = packet % 3 != 0;
    const Vec3 eye = (packet % 5 == 0 ? 1e4 : 18.0) * normalize(Vec3(u(rng), u(rng), u(rng)));
    const Vec3 aim(u(rng) * 0.5, u(rng) * 0.5, u(rng) * 0.5);
    std::array<Ray, EmbreeScene::packet_size> rays;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 spread = coherent ? Vec3(0.01 * double(i % 4), 0.01 * double(i / 4), 0) : Vec3(u(rng), u(rng), u(rng));
      rays[i] = Ray{coherent ? eye : eye + Vec3(u(rng), u(rng), u(rng)), aim + spread - eye};
    }
    std::array<std::optional<Hit>, EmbreeScene::packet_size> found;
    found.fill(Hit{-1, nullptr, 0, false});  // stale values must be replaced, hit or miss
    scene.closest_hits(std::span<const Ray>(rays.data(), n), 0, std::span(found.data(), n));
    for (std::size_t i = 0; i < n; ++i, ++lanes) {
      const auto single = scene.closest_hit(rays[i], 0, inf);
      ASSERT_EQ(bool(single), bool(found[i])) << "packet " << packet << " lane " << i;
      if (!single) continue;
      ++hits;
      EXPECT_EQ(single->shape, found[i]->shape);
      EXPECT_EQ(single->t, found[i]->t);
      EXPECT_EQ(single->part, found[i]->part);
    }
  }
  EXPECT_GT(hits, lanes / 4);
  EXPECT_LT(hits, lanes);
}

// occluded_lanes answers each lane of its mask as occluded() answers that ray alone, and
// nothing outside the mask: coherent shadow rays from a patch of floor towards a light and
// scattered ones, lanes dropped at random, hints that block, that do not, or none; spheres in
// a BVH, a CSG, a plane (tested outside Embree), a shape that casts no shadow and one that
// lets light through (neither may block).
TEST(EmbreeScene, PacketOcclusionAgreesWithSingleRays) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-10, 10);
  std::vector<std::unique_ptr<Sphere>> spheres;
  std::vector<const Shape*> shapes;
  for (int i = 0; i < 300; ++i) {
    spheres.push_back(std::make_unique<Sphere>(Vec3(u(rng), 0.5 * u(rng) + 6, u(rng)), 0.3 + 0.04 * std::abs(u(rng))));
    shapes.push_back(spheres.back().get());
  }
  spheres[7]->attributes.casts_shadow = false;
  spheres[8]->attributes.transmits_light = true;
  std::vector<std::unique_ptr<Shape>> cutters;
  cutters.push_back(std::make_unique<Sphere>(Vec3(0, 3, 0), 1.0));
  cutters.push_back(std::make_unique<Sphere>(Vec3(0.8, 3.6, 0), 0.6));
  const Csg csg(CsgOperation::difference, std::move(cutters));
  const Plane wall({1, 0, 0}, 12);  // x = 12: blocks rays towards lights beyond it
  shapes.push_back(&csg);
  shapes.push_back(&wall);
  const EmbreeScene scene(shapes);
  const std::array<const Shape*, 5> hints{nullptr, &csg, &wall, spheres[3].get(), spheres[7].get()};
  int blocked = 0, lanes_tested = 0;
  for (int packet = 0; packet < 2000; ++packet) {
    const bool coherent = packet % 4 != 0;
    const Vec3 light = packet % 7 == 0 ? Vec3(20, 3, 0) : Vec3(u(rng), 14, u(rng));
    const Vec3 corner(u(rng), 0, u(rng));
    std::array<Ray, EmbreeScene::packet_size> rays;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const Vec3 from = coherent ? corner + Vec3(0.05 * double(i % 4), 0, 0.05 * double(i / 4))
                                 : Vec3(u(rng), 0.1 * std::abs(u(rng)), u(rng));
      rays[i] = Ray{from, light - from};
    }
    const std::uint32_t mask = packet % 3 == 0 ? std::uint32_t(rng() & 0xFFu) : 0xFFu;
    const Shape* hint = hints[packet % hints.size()];
    // Each lane its own interval: the whole ray, or one that leaves out some of either end.
    std::array<double, EmbreeScene::packet_size> t_min{}, t_max{};
    for (std::size_t i = 0; i < rays.size(); ++i) {
      t_min[i] = packet % 2 ? 0.0 : 0.2 * std::abs(u(rng)) / 10;
      t_max[i] = packet % 2 ? 1.0 : 1.0 - 0.2 * std::abs(u(rng)) / 10;
    }
    const std::uint32_t answers = scene.occluded_lanes(rays, mask, t_min, t_max, hint);
    EXPECT_EQ(answers & ~mask, 0u) << "packet " << packet;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      if (!(mask >> i & 1u)) continue;
      ++lanes_tested;
      const bool alone = scene.occluded(rays[i], t_min[i], t_max[i]);
      EXPECT_EQ(alone, bool(answers >> i & 1u)) << "packet " << packet << " lane " << i;
      blocked += alone;
    }
  }
  EXPECT_GT(blocked, lanes_tested / 10);
  EXPECT_LT(blocked, lanes_tested * 9 / 10);
}

// Rays Embree cannot take — a coordinate beyond ±1.8·10¹⁸ in float, or NaN — miss every
// bounded shape and are counted, instead of reaching Embree, whose build asserts on them
// and aborts (a camera with `right 0` and an `angle` made every camera ray NaN; found by
// the render fuzzer). Rays beside them in a packet are answered as alone.
TEST(EmbreeScene, RaysEmbreeCannotTraceMissAndAreCounted) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Sphere ball({0, 0, 5}, 1), other({3, 0, 5}, 1);
  const EmbreeScene scene({&ball, &other});
  const Ray good{{0, 0, 0}, {0, 0, 1}};
  // (Some are refused before the float ray is made, by the scene box's clip, which no NaN
  // passes; the count is of those that reached the float ray.)
  const std::array<Ray, 4> bad{Ray{{0, 0, 0}, {0, 0, 1e300}}, Ray{{0, 0, 0}, {nan, 0, 1}},
                               Ray{{nan, 0, 0}, {0, 0, 1}}, Ray{{0, 0, 0}, {0, 0, 1e39}}};
  EXPECT_EQ(scene.untraceable_rays(), 0u);
  for (const Ray& r : bad) {
    EXPECT_FALSE(scene.closest_hit(r, 0, inf));
    EXPECT_FALSE(scene.occluded(r, 0, 10));
  }
  EXPECT_FALSE(scene.closest_hit(good, 0, nan));  // an interval that is not one
  const std::uint64_t alone = scene.untraceable_rays();
  EXPECT_GE(alone, 4u);  // the two directions beyond float's range, for both queries

  std::array<Ray, EmbreeScene::packet_size> rays;
  for (std::size_t i = 0; i < rays.size(); ++i) rays[i] = i % 2 ? bad[i / 2] : good;
  std::array<std::optional<Hit>, EmbreeScene::packet_size> hits;
  scene.closest_hits(rays, 0, hits);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    ASSERT_EQ(bool(hits[i]), i % 2 == 0) << "lane " << i;
    if (hits[i]) {
      EXPECT_DOUBLE_EQ(hits[i]->t, 4) << "lane " << i;
    }
  }
  std::array<double, EmbreeScene::packet_size> t_min{}, t_max;
  t_max.fill(10.0);
  const Shape* hint = nullptr;
  EXPECT_EQ(scene.occluded_lanes(rays, 0xFFu, t_min, t_max, hint), 0x55u);
  EXPECT_GE(scene.untraceable_rays(), alone + 4);
}

TEST(EmbreeScene, PacketsOfAMeshSceneTakeTheSingleRayPath) {
  auto data = bumpy_sphere_mesh(20);
  const Mesh mesh(data, Transform::translate({0, 0, 5}));
  const Sphere s({2, 0, 5}, 0.5);
  const EmbreeScene scene({&mesh, &s});
  std::array<Ray, 3> rays{Ray{{0, 0, 0}, {0, 0, 1}}, Ray{{0, 0, 0}, {2, 0, 5}}, Ray{{0, 0, 0}, {0, 5, 1}}};
  std::array<std::optional<Hit>, 3> found;
  scene.closest_hits(rays, 0, found);
  ASSERT_TRUE(found[0] && found[1]);
  EXPECT_EQ(found[0]->shape, &mesh);
  EXPECT_EQ(found[1]->shape, &s);
  EXPECT_FALSE(found[2]);
}

// The recorder sees every query while set — single rays of each kind and each lane of a
// packet, with its interval — and nothing once it is cleared.
TEST(EmbreeScene, RecordsEveryQueryWhileARecorderIsSet) {
  struct Log final : QueryRecorder {
    std::vector<RecordedQuery> queries;
    void record(const RecordedQuery& q) override { queries.push_back(q); }
  } log;
  const Sphere a({0, 0, 5}, 1), b({3, 0, 5}, 1);
  EmbreeScene scene({&a, &b});
  const Ray r1{{0, 0, 0}, {0, 0, 1}}, r2{{0, 0, 0}, {3, 0, 5}};
  scene.closest_hit(r1, 0, inf);
  scene.record_queries(&log);
  scene.closest_hit(r1, 0.5, 9);
  scene.closest_hit(r2, 0, inf, EmbreeScene::HitFilter::transmitting_shadow_casters);
  scene.occluded(r2, 0, 1);
  std::array<Ray, 2> rays{r1, r2};
  std::array<std::optional<Hit>, 2> hits;
  scene.closest_hits(rays, 0, hits);
  const Shape* hint = nullptr;
  const std::array<double, 2> t_min{0, 0.25}, t_max{1, 0.75};
  scene.occluded_lanes(rays, 0b10u, t_min, t_max, hint);
  scene.record_queries(nullptr);
  scene.occluded(r1, 0, 1);
  using K = RecordedQuery::Kind;
  ASSERT_EQ(log.queries.size(), 6u);
  EXPECT_EQ(log.queries[0].kind, K::closest);
  EXPECT_EQ(log.queries[0].t_min, 0.5);
  EXPECT_EQ(log.queries[0].t_max, 9);
  EXPECT_EQ(log.queries[1].kind, K::closest_transmitting);
  EXPECT_EQ(log.queries[2].kind, K::occluded);
  EXPECT_EQ(log.queries[2].ray.direction, r2.direction);
  EXPECT_EQ(log.queries[3].kind, K::packet_lane);
  EXPECT_EQ(log.queries[3].lane, 0);
  EXPECT_EQ(log.queries[4].lane, 1);
  EXPECT_EQ(log.queries[4].ray.direction, r2.direction);
  EXPECT_EQ(log.queries[5].kind, K::occluded_lane);  // only the lane in the mask
  EXPECT_EQ(log.queries[5].lane, 1);
  EXPECT_TRUE(log.queries[5].first_of_packet);
  EXPECT_EQ(log.queries[5].ray.direction, r2.direction);
  EXPECT_EQ(log.queries[5].t_min, 0.25);  // the lane's own interval
  EXPECT_EQ(log.queries[5].t_max, 0.75);
  ASSERT_TRUE(hits[0] && hits[1]);
  EXPECT_EQ(hits[1]->shape, &b);
}

TEST(EmbreeScene, NativeMeshHonoursShadowAttributes) {
  auto data = bumpy_sphere_mesh(20);
  Mesh glass(data);
  glass.attributes.transmits_light = true;
  Mesh hidden(data, Transform::translate({0, 0, 3}));
  hidden.attributes.casts_shadow = false;
  const EmbreeScene scene({&glass, &hidden});
  const Ray ray{{0, 0, -5}, {0, 0, 1}};
  EXPECT_FALSE(scene.occluded(ray, 0, inf));
  int crossings = 0;
  scene.for_each_transmitting_hit(ray, 0, inf, [&](const Hit& h) {
    EXPECT_EQ(h.shape, &glass);
    ++crossings;
    return true;
  });
  EXPECT_EQ(crossings, 2);
  const auto hit = scene.closest_hit(ray, 0, inf);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->shape, &glass);
}

namespace {

// The exact answers the native-sphere path must reproduce: every shape's own double test.
std::optional<Hit> brute_closest(const std::vector<const Shape*>& shapes, const Ray& ray, double t_min, double t_max,
                                 bool transmitting_only = false) {
  std::optional<Hit> best;
  for (const Shape* s : shapes) {
    if (transmitting_only && !(s->attributes.casts_shadow && s->attributes.transmits_light)) continue;
    if (auto h = s->intersect(ray, t_min, best ? best->t : t_max)) best = h;
  }
  return best;
}
bool brute_occluded(const std::vector<const Shape*>& shapes, const Ray& ray, double t_min, double t_max) {
  for (const Shape* s : shapes)
    if (s->attributes.casts_shadow && !s->attributes.transmits_light && s->intersect(ray, t_min, t_max)) return true;
  return false;
}

}  // namespace

// The query answers exactly what each shape's own double test answers (the same shape, the
// same t bits, the same part), whatever Embree's float traversal does: for camera-like
// rays, for rays that start on a
// sphere offset by 1e-9·|p| along the normal (shadow and secondary rays, both ways), for
// rays grazing a sphere's silhouette to within 1e-7 of its radius, and among overlapping
// spheres, a rotated (user-geometry) sphere and boxes.
TEST(EmbreeScene, NativeSpheresAgreeExactlyWithTheDoubleTest) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<std::unique_ptr<Shape>> owned;
  std::vector<std::pair<Vec3, double>> balls;  // centre and radius of each sphere
  std::vector<const Sphere*> spheres;
  std::vector<const Shape*> shapes;
  for (int i = 0; i < 600; ++i) {
    // Radii from 0.002 to 2 in a box of ±20: small spheres next to big ones, many overlaps.
    const double r = 0.002 * std::pow(1000.0, 0.5 * (u(rng) + 1));
    const Vec3 c(20 * u(rng), 20 * u(rng), 20 * u(rng));
    balls.emplace_back(c, r);
    auto s = std::make_unique<Sphere>(c, r);
    if (i % 7 == 0) s->attributes.transmits_light = true;
    if (i % 11 == 0) s->attributes.casts_shadow = false;
    spheres.push_back(s.get());
    shapes.push_back(s.get());
    owned.push_back(std::move(s));
  }
  owned.push_back(std::make_unique<Sphere>(Vec3(0, 0, 0), 1.5,
                                           Transform::scale({1, 2, 1}).then(Transform::rotate_degrees({30, 0, 10}))));
  shapes.push_back(owned.back().get());
  owned.push_back(std::make_unique<Box>(Vec3(-3, -3, -3), Vec3(2, 1, 0.5)));
  shapes.push_back(owned.back().get());
  owned.push_back(std::make_unique<Box>(Vec3(5, -20, 5), Vec3(6, 20, 6)));
  shapes.push_back(owned.back().get());
  const EmbreeScene scene(shapes);

  int hits = 0, surface_rays = 0, grazing_hits = 0, hinted_blocks = 0;
  const Shape* carried = nullptr;  // the blocker of the last blocked ray, as a render's hint
  auto check = [&](const Ray& ray, double t_min, double t_max, const char* kind, int i) {
    // With a hint — the last blocker, any shape (also one casting no shadow or letting light
    // through), none — the answer is the brute-force one, and a reported blocker blocks.
    const bool blocked = brute_occluded(shapes, ray, t_min, t_max);
    for (const Shape* hint : {carried, shapes[std::size_t(i) % shapes.size()], static_cast<const Shape*>(nullptr)}) {
      const Shape* blocker = hint;
      EXPECT_EQ(blocked, scene.occluded(ray, t_min, t_max, blocker)) << kind << " hinted ray " << i;
      if (!blocked) {
        EXPECT_EQ(blocker, nullptr) << kind << " hinted ray " << i;
      }
      if (blocker) {
        EXPECT_TRUE(blocker->attributes.casts_shadow && !blocker->attributes.transmits_light &&
                    blocker->intersect(ray, t_min, t_max))
            << kind << " hinted ray " << i;
        hinted_blocks += blocker == hint;
      }
      if (hint == carried && blocked) carried = blocker;
    }
    const auto expected = brute_closest(shapes, ray, t_min, t_max);
    const auto got = scene.closest_hit(ray, t_min, t_max);
    ASSERT_EQ(bool(expected), bool(got)) << kind << " ray " << i;
    if (expected) {
      ++hits;
      EXPECT_EQ(expected->shape, got->shape) << kind << " ray " << i;
      EXPECT_EQ(expected->t, got->t) << kind << " ray " << i;
      EXPECT_EQ(expected->part, got->part) << kind << " ray " << i;
    }
    EXPECT_EQ(brute_occluded(shapes, ray, t_min, t_max), scene.occluded(ray, t_min, t_max)) << kind << " ray " << i;
    const auto et = brute_closest(shapes, ray, t_min, t_max, true);
    const auto gt = scene.closest_hit(ray, t_min, t_max, EmbreeScene::HitFilter::transmitting_shadow_casters);
    ASSERT_EQ(bool(et), bool(gt)) << kind << " transmitting ray " << i;
    if (et) {
      EXPECT_EQ(et->t, gt->t) << kind << " transmitting ray " << i;
    }
  };
  for (int i = 0; i < 4000; ++i) {
    // Camera-like rays from outside the scene box and from far away.
    const Vec3 eye = (i % 3 == 0 ? 1e4 : 40.0) * normalize(Vec3(u(rng), u(rng), u(rng)));
    const Ray ray{eye, Vec3(15 * u(rng), 15 * u(rng), 15 * u(rng)) - eye};
    check(ray, 0, inf, "camera", i);
    if (const auto hit = scene.closest_hit(ray, 0, inf)) {
      // A secondary ray from the hit point, offset as the shader does, in a random
      // direction on either side of the surface, to a light or to infinity.
      const Vec3 p = ray.at(hit->t);
      const Vec3 n = surface_normal(ray, *hit);
      const double side = i % 2 ? 1 : -1;
      const Vec3 start = p + side * 1e-9 * std::max(1.0, max_component(abs(p))) * n;
      Vec3 dir(u(rng), u(rng), u(rng));
      if (dot(dir, n) * side < 0) dir = dir - 2 * dot(dir, n) * n;
      ++surface_rays;
      check({start, dir}, 0, i % 4 < 2 ? inf : 1.0 + 30 * std::abs(u(rng)), "surface", i);
    }
  }
  for (int i = 0; i < 4000; ++i) {
    // Grazing rays: tangent to a sphere's silhouette, moved in or out by up to 1e-7·r.
    const Sphere& s = *spheres[i % spheres.size()];
    const auto [c, r] = balls[i % spheres.size()];
    const Vec3 dir = normalize(Vec3(u(rng), u(rng), u(rng)));
    Vec3 side = cross(dir, Vec3(u(rng), u(rng), u(rng)));
    side = normalize(side);
    const double miss = r * (1 + 1e-7 * u(rng));
    const Vec3 eye = c + miss * side - 50 * dir;
    const auto expected = brute_closest(shapes, {eye, dir}, 0, inf);
    grazing_hits += expected && expected->shape == &s;
    check({eye, dir}, 0, inf, "grazing", i);
  }
  EXPECT_GT(hits, 3000);
  EXPECT_GT(surface_rays, 1000);
  EXPECT_GT(grazing_hits, 500);  // the silhouette cases were really exercised
  EXPECT_GT(hinted_blocks, 100);  // and hints that did block
}

}  // namespace solidray
