#include "render/shading.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace solidray {
namespace {

// A red-orange sphere of radius 1 at z = 5 seen by the default camera; its nearest point
// is (0, 0, 4) with normal (0, 0, −1), hit by the centre ray.
SceneDescription one_sphere(const Finish& finish, const Vec3& light) {
  SceneDescription d;
  ObjectDesc sphere{SphereDesc{{0, 0, 5}, 1}};
  sphere.texture = Texture{};
  sphere.texture->pigment.colors = {ColorFT{Color(1, 0.5, 0.25)}};
  sphere.texture->finish = finish;
  d.objects.push_back(sphere);
  d.lights.push_back({light, Color(1, 1, 1), false});
  d.assumed_gamma = 1.0;
  return d;
}

const Ray centre_ray{{0, 0, 0}, {0, 0, 1}};

TEST(Shading, AmbientPlusDiffuseHeadOn) {
  const Scene s = build_scene(one_sphere(Finish{}, {0, 0, 0}));
  RayCounters counters;
  const Color c = trace(s, centre_ray, counters);
  // ambient 0.1 + diffuse 0.6·(N·L = 1), times the pigment.
  EXPECT_NEAR(c.r, 0.7, 1e-12);
  EXPECT_NEAR(c.g, 0.35, 1e-12);
  EXPECT_NEAR(c.b, 0.175, 1e-12);
  EXPECT_EQ(counters.camera, 1u);
  EXPECT_EQ(counters.shadow, 1u);
}

TEST(Shading, DiffusePhongAndSpecularAt45Degrees) {
  Finish f;
  f.ambient = Color(0);
  f.phong = 0.5;
  f.phong_size = 10;
  f.specular = 0.25;
  f.roughness = 0.1;
  f.brilliance = 2;
  const Scene s = build_scene(one_sphere(f, {0, 4, 0}));  // L = (0, 1, −1)/√2 from the hit
  RayCounters counters;
  const Color c = trace(s, centre_ray, counters);
  const double n_dot_l = std::sqrt(0.5);
  const double diffuse = 0.6 * std::pow(n_dot_l, 2);
  const double phong = 0.5 * std::pow(n_dot_l, 10);  // R = (0, 0, −1), R·L = √½
  const double specular = 0.25 * std::pow(std::cos(M_PI / 8), 10);  // H is 22.5° off N
  EXPECT_NEAR(c.r, diffuse * 1 + phong + specular, 1e-12);
  EXPECT_NEAR(c.b, diffuse * 0.25 + phong + specular, 1e-12);
}

TEST(Shading, ShadowLeavesAmbientOnlyAndShadowlessLightsIgnoreIt) {
  SceneDescription d = one_sphere(Finish{}, {0, 0, 0});
  d.lights[0].position = {0, 0, -10};
  ObjectDesc blocker{SphereDesc{{0, 0, -5}, 0.5}};  // behind the eye, between hit and light
  d.objects.push_back(blocker);
  RayCounters counters;
  Color c = trace(build_scene(d), centre_ray, counters);
  EXPECT_NEAR(c.r, 0.1, 1e-12);
  d.lights[0].shadowless = true;
  Finish f;
  f.phong = 1;  // a fill light makes no highlight
  d.objects[0].texture->finish = f;
  c = trace(build_scene(d), centre_ray, counters);
  EXPECT_NEAR(c.r, 0.7, 1e-12);
}

TEST(Shading, LightBehindTheSurfaceAddsNothing) {
  const Scene s = build_scene(one_sphere(Finish{}, {0, 0, 20}));
  RayCounters counters;
  EXPECT_NEAR(trace(s, centre_ray, counters).r, 0.1, 1e-12);
  EXPECT_EQ(counters.shadow, 0u);  // no shadow ray for a light the surface faces away from
}

TEST(Shading, MissShowsTheBackground) {
  SceneDescription d = one_sphere(Finish{}, {0, 0, 0});
  d.background.rgb = Color(0.2, 0.3, 0.4);
  RayCounters counters;
  EXPECT_EQ(trace(build_scene(d), {{0, 0, 0}, {0, 1, 0}}, counters), Color(0.2, 0.3, 0.4));
}

TEST(Shading, NoAcneOnALitFloor) {
  // A floor lit at a grazing angle from far away: every point must see the light.
  SceneDescription d;
  ObjectDesc floor{PlaneDesc{{0, 1, 0}, 0}};
  floor.texture = Texture{};
  floor.texture->pigment.colors = {ColorFT{Color(1)}};
  floor.texture->finish.ambient = Color(0);
  d.objects.push_back(floor);
  d.lights.push_back({{1e4, 50, 1e3}, Color(1), false});
  const Scene s = build_scene(d);
  RayCounters counters;
  for (int i = 0; i < 2000; ++i) {
    const Ray r{{0.37 * i, 10, -3}, normalize(Vec3(0.001 * i, -1, 0.3 + 0.01 * i))};
    EXPECT_GT(trace(s, r, counters).r, 0.0) << "ray " << i;
  }
}

}  // namespace
}  // namespace solidray
