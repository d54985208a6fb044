#include "render/shading.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <optional>
#include <span>

#include <fmt/format.h>

#include "render/interior_iors.hpp"
#include "scene/parser.hpp"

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

// The camera rays of the 4×2 packet whose top-left pixel is (bx, by), as a tile sends them.
std::array<Ray, EmbreeScene::packet_size> packet_rays(const Scene& s, int bx, int by, int width, int height) {
  std::array<Ray, EmbreeScene::packet_size> rays;
  for (int i = 0; i < 8; ++i) rays[i] = s.camera.ray_through(bx + i % 4 + 0.5, by + i / 4 + 0.5, width, height).value();
  return rays;
}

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

// double_illuminate: a disc at z = 4 facing the camera, lit from behind by a light at
// (0, 3, 8): from the hit (0, 0, 4), L = (0, 3, 4)/5, so |n·l| = 0.8. Diffuse takes |n·l|;
// phong's mirror ray (the same for ±n) points back at the camera, away from the light; the
// specular highlight keeps the normal the ray sees (POV-Ray's rule, measured): with
// h = normalize(l − d) = (0, 3, −1)/√10, n·h = 1/√10. Without the flag: ambient alone.
TEST(Shading, DoubleIlluminateLightsFromBehind) {
  for (const bool both_sides : {false, true}) {
    SceneDescription d;
    ObjectDesc disc{DiscDesc{{0, 0, 4}, {0, 0, 1}, 2}};
    disc.texture = Texture{};
    disc.texture->pigment.colors = {ColorFT{Color(1, 0.5, 0.25)}};
    disc.texture->finish.phong = 1;
    disc.texture->finish.specular = 1;
    disc.double_illuminate = both_sides;
    d.objects.push_back(disc);
    d.lights.push_back({{0, 3, 8}, Color(1, 1, 1), false});
    d.assumed_gamma = 1.0;
    RayCounters counters;
    const Color c = trace(build_scene(d), centre_ray, counters);
    const double specular = std::pow(1 / std::sqrt(10.0), 1 / 0.05);
    EXPECT_NEAR(c.r, both_sides ? 0.1 + 0.6 * 0.8 + specular : 0.1, 1e-12);
    EXPECT_NEAR(c.b, both_sides ? 0.025 + 0.15 * 0.8 + specular : 0.025, 1e-12);
    EXPECT_EQ(counters.shadow, both_sides ? 1u : 0u);
  }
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

// A mirror sphere facing the eye, with a white emitting sphere behind the eye: the centre
// ray comes back along itself and sees it.
SceneDescription mirror_facing_lamp(double reflection) {
  Finish mirror;
  mirror.ambient = Color(0);
  mirror.diffuse = 0;
  mirror.reflection_min = mirror.reflection_max = Color(reflection);
  SceneDescription d = one_sphere(mirror, {0, 0, 0});
  d.lights.clear();
  ObjectDesc lamp{SphereDesc{{0, 0, -5}, 1}};
  lamp.texture = Texture{};
  lamp.texture->pigment.colors = {ColorFT{Color(0.25, 0.5, 1)}};
  lamp.texture->finish.ambient = Color(1);
  d.objects.push_back(lamp);
  return d;
}

TEST(Shading, ReflectionAddsTheMirrorRayWithoutDimmingTheSurface) {
  SceneDescription d = mirror_facing_lamp(0.5);
  d.objects[0].texture->finish.ambient = Color(0.2);  // the surface keeps its own ambient
  RayCounters counters;
  const Color c = trace(build_scene(d), centre_ray, counters);
  // 0.2·pigment + 0.5·lamp, no (1 − reflection) factor.
  EXPECT_NEAR(c.r, 0.2 * 1 + 0.5 * 0.25, 1e-12);
  EXPECT_NEAR(c.b, 0.2 * 0.25 + 0.5 * 1, 1e-12);
  EXPECT_EQ(counters.reflected, 1u);
}

TEST(Shading, MaxTraceLevelStopsWithBlackAndAdcBailoutWithWeight) {
  SceneDescription d = mirror_facing_lamp(0.5);
  d.max_trace_level = 1;  // only the camera ray
  RayCounters counters;
  EXPECT_EQ(trace(build_scene(d), centre_ray, counters), Color(0));
  EXPECT_EQ(counters.reflected, 0u);
  d.max_trace_level = 5;
  d.adc_bailout = 0.6;  // the mirror ray's weight 0.5 is below it
  EXPECT_EQ(trace(build_scene(d), centre_ray, counters), Color(0));
}

TEST(Shading, TransmitWithoutRefractionKeepsTheTraceLevel) {
  // A transmitting sphere (ior 1) in front of a red wall: the ray passes it twice and still
  // sees the wall with max_trace_level 1, filtered by (rgb·f + t) at both crossings.
  SceneDescription d;
  ObjectDesc glass{SphereDesc{{0, 0, 5}, 1}};
  glass.texture = Texture{};
  glass.texture->pigment.colors = {ColorFT{Color(1, 0.5, 0.5), 0.5, 0.25}};
  glass.texture->finish.ambient = Color(0);
  glass.texture->finish.diffuse = 0;
  d.objects.push_back(glass);
  ObjectDesc wall{PlaneDesc{{0, 0, 1}, 10}};
  wall.texture = Texture{};
  wall.texture->pigment.colors = {ColorFT{Color(1, 0, 0)}};
  wall.texture->finish.ambient = Color(1);
  d.objects.push_back(wall);
  d.max_trace_level = 1;
  RayCounters counters;
  const Color c = trace(build_scene(d), centre_ray, counters);
  const double f = 1 * 0.5 + 0.25;  // red channel of rgb·filter + transmit
  EXPECT_NEAR(c.r, f * f, 1e-12);
  EXPECT_EQ(counters.transmitted, 2u);
}

TEST(Shading, RefractionNeedsATraceLevelAndGlassCastsAColouredShadow) {
  SceneDescription d = one_sphere(Finish{}, {0, 0, -10});
  ObjectDesc filter_sheet{BoxDesc{{-1, -1, -5}, {1, 1, -4.9}}};  // behind the eye
  filter_sheet.texture = Texture{};
  filter_sheet.texture->pigment.colors = {ColorFT{Color(1, 0.5, 0), 1.0, 0}};
  filter_sheet.interior = Interior{1.5};  // shadow rays do not refract
  d.objects.push_back(filter_sheet);
  RayCounters counters;
  const Color c = trace(build_scene(d), centre_ray, counters);
  // ambient 0.1 + diffuse 0.6 × (light × filter colour at two crossings).
  EXPECT_NEAR(c.r, 0.1 + 0.6 * 1, 1e-12);
  EXPECT_NEAR(c.g, (0.1 + 0.6 * 0.25) * 0.5, 1e-12);
  EXPECT_NEAR(c.b, 0.1 * 0.25, 1e-12);
}

// The ior beyond a surface the ray leaves is the one of the interior that is then innermost
// on the ray's stack, wherever the interior it leaves sat on it. Three transmitting spheres
// about one centre: B (radius 1, ior 1.5) inside A (radius 3, ior 1.5) inside C (radius 5,
// ior 1.2); a ray from the centre meets B first. At max_trace_level it may pass only
// straight on (ior ratio 1), so `transmitted` tells whether the ior beyond was A's.
TEST(Shading, LeavingAnInteriorTakesTheIorOfTheInnermostLeft) {
  SceneDescription d;
  for (const auto& [radius, ior] : {std::pair{1.0, 1.5}, {3.0, 1.5}, {5.0, 1.2}}) {
    ObjectDesc glass{SphereDesc{{0, 0, 5}, radius}};
    glass.texture = Texture{};
    glass.texture->pigment.colors = {ColorFT{Color(1), 0, 0.9}};
    glass.interior = Interior{ior, radius};  // fade_distance tells them apart (no fading)
    d.objects.push_back(glass);
  }
  d.max_trace_level = 1;
  const Scene scene = build_scene(d);
  const Ray ray{{0, 0, 5}, {0, 0, 1}};
  const auto hit = scene.accel->closest_hit(ray, 0, 1e9);
  ASSERT_TRUE(hit);
  ASSERT_NEAR(hit->t, 1, 1e-12);  // B's wall
  auto id = [&](double radius) {
    std::uint32_t i = 0;
    while (scene.interiors.at(i).fade_distance != radius) ++i;
    return i;
  };
  const std::uint32_t b = id(1), a = id(3), c = id(5);
  ASSERT_EQ(scene.material_interior[hit->shape->attributes.material], b);
  auto transmitted = [&](std::initializer_list<std::uint32_t> stack) {
    RayState state;
    for (std::uint32_t i : stack) state.interiors.push(i);
    RayCounters counters;
    shade_hit(scene, ray, *hit, counters, state);
    return counters.transmitted;
  };
  EXPECT_EQ(transmitted({c, a, b}), 1u);  // B innermost: A is left
  EXPECT_EQ(transmitted({b, c, a}), 1u);  // B outermost: A stays innermost
  EXPECT_EQ(transmitted({a, c, b}), 0u);  // into C: a bend, not allowed at this level
  EXPECT_EQ(transmitted({b}), 0u);        // into the air: a bend too
}

// At total internal reflection POV-Ray traces one mirror ray, the refraction's, and not
// the finish's reflection as well (its statistics: one reflected ray per refracted one,
// plus one per total internal reflection). A ray inside a mirroring glass box meets its
// +x wall at 43.5° (critical angle 41.8° for ior 1.5): one reflected ray, none refracted.
TEST(Shading, TotalInternalReflectionTracesOneMirrorRay) {
  SceneDescription d;
  ObjectDesc glass{BoxDesc{{-1, -1, -1}, {1, 1, 1}}};
  glass.texture = Texture{};
  glass.texture->pigment.colors = {ColorFT{Color(1), 0, 1}};
  glass.texture->finish.ambient = Color(0.0);
  glass.texture->finish.diffuse = 0;
  for (const bool fresnel : {false, true}) {
    glass.texture->finish.reflection_min = Color(fresnel ? 0.0 : 0.3);
    glass.texture->finish.reflection_max = Color(fresnel ? 1.0 : 0.3);
    glass.texture->finish.reflection_fresnel = fresnel;
    glass.interior = Interior{1.5};
    d.objects = {glass};
    d.max_trace_level = 2;  // the mirror ray is traced, its own secondary rays are not
    const Scene scene = build_scene(d);
    const Ray ray{{0, 0, 0}, {1, 0, 0.95}};
    const auto hit = scene.accel->closest_hit(ray, 0, 1e9);
    ASSERT_TRUE(hit);
    ASSERT_NEAR(hit->t, 1, 1e-12);  // the +x wall
    RayState state;
    state.interiors.push(scene.material_interior[hit->shape->attributes.material]);
    RayCounters counters;
    const Color c = shade_hit(scene, ray, *hit, counters, state);
    EXPECT_EQ(counters.reflected, 1u) << "fresnel " << fresnel;
    EXPECT_EQ(counters.transmitted, 0u);
    EXPECT_TRUE(std::isfinite(c.r));
  }
}

// POV-Ray's Fresnel reflection takes the ior of the interior a ray leaves on both sides
// where that interior is the innermost of two or more (fresnel_ior_ratio): a glass ball B
// (ior 1.5, reflection { 0, 1 fresnel }) inside a clear ball S (ior 1) reflects nothing
// back inside, so no mirror ray is traced; alone, or below S on the stack, it reflects.
TEST(Shading, FresnelLeavingTheInnermostOfNestedInteriorsReflectsNothing) {
  SceneDescription d;
  for (const auto& [radius, ior] : {std::pair{1.0, 1.5}, {3.0, 1.0}}) {
    ObjectDesc ball{SphereDesc{{0, 0, 5}, radius}};
    ball.texture = Texture{};
    ball.texture->pigment.colors = {ColorFT{Color(1), 1, 0}};
    ball.texture->finish.ambient = Color(0.0);
    ball.texture->finish.diffuse = 0;
    ball.texture->finish.reflection_max = Color(1.0);
    ball.texture->finish.reflection_fresnel = true;
    ball.interior = Interior{ior, radius};  // fade_distance tells them apart (no fading)
    d.objects.push_back(ball);
  }
  const Scene scene = build_scene(d);
  const Ray ray{{0, 0, 5}, {0, 0, 1}};
  const auto hit = scene.accel->closest_hit(ray, 0, 1e9);
  ASSERT_TRUE(hit);
  ASSERT_NEAR(hit->t, 1, 1e-12);  // B's wall, met head-on: 4 % reflected where it reflects
  std::uint32_t b = 0;
  while (scene.interiors.at(b).fade_distance != 1) ++b;
  const std::uint32_t s = b == 0 ? 1 : 0;
  auto reflected = [&](std::initializer_list<std::uint32_t> stack) {
    RayState state;
    for (std::uint32_t i : stack) state.interiors.push(i);
    RayCounters counters;
    shade_hit(scene, ray, *hit, counters, state);
    return counters.reflected;
  };
  EXPECT_EQ(reflected({s, b}), 0u);  // B innermost inside S: ratio 1
  EXPECT_EQ(reflected({b}), 1u);     // B alone: into the air
  EXPECT_EQ(reflected({b, s}), 1u);  // B below S: ior(S) / ior(B)
  EXPECT_DOUBLE_EQ(fresnel_ior_ratio(InteriorStack{{s, b}, 2}, b, true, 1.5, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(fresnel_ior_ratio(InteriorStack{{b}, 1}, b, true, 1.5, 1.0), 1.0 / 1.5);
  EXPECT_DOUBLE_EQ(fresnel_ior_ratio(InteriorStack{{s}, 1}, b, false, 1.0, 1.5), 1.5);
}

// A total internal reflection is faded as the light that would have left: the same glass
// box as above (ior 1.5), half filtering and glowing (ambient 1, so each wall shows 0.5 of
// its own), with an exponential fade (fade_distance 2). At max_trace_level 2 the mirror ray
// of the +x wall sees only the next wall's glow: 0.5 + 0.5·exp(−d/2), d = |(1, 0, 0.95)|
// the path inside — not 0.5 + 0.5 (POV-Ray 3.7, tests/scenes/fade_nested.pov).
TEST(Shading, TotalInternalReflectionIsFadedOverThePathInside) {
  SceneDescription d;
  ObjectDesc glass{BoxDesc{{-1, -1, -1}, {1, 1, 1}}};
  glass.texture = Texture{};
  glass.texture->pigment.colors = {ColorFT{Color(1), 0.5, 0}};
  glass.texture->finish.ambient = Color(1.0);
  glass.texture->finish.diffuse = 0;
  Interior interior{1.5, 2.0};
  interior.fade_power = 1001;
  glass.interior = interior;
  d.objects = {glass};
  d.max_trace_level = 2;
  d.assumed_gamma = 1.0;
  const Scene scene = build_scene(d);
  const Ray ray{{0, 0, 0}, {1, 0, 0.95}};
  const auto hit = scene.accel->closest_hit(ray, 0, 1e9);
  ASSERT_TRUE(hit);
  ASSERT_NEAR(hit->t, 1, 1e-12);
  RayState state;
  state.interiors.push(scene.material_interior[hit->shape->attributes.material]);
  RayCounters counters;
  const Color c = shade_hit(scene, ray, *hit, counters, state);
  EXPECT_EQ(counters.reflected, 1u);
  EXPECT_EQ(counters.transmitted, 0u);
  const double expected = 0.5 + 0.5 * std::exp(-std::sqrt(1 + 0.95 * 0.95) / 2);
  EXPECT_NEAR(c.r, expected, 1e-9);
  EXPECT_NEAR(c.g, expected, 1e-9);
  EXPECT_NEAR(c.b, expected, 1e-9);
}

TEST(Shading, SpotlightAndParallelLights) {
  SceneDescription d = one_sphere(Finish{}, {0, 0, 0});
  d.lights[0].kind = LightKind::spotlight;
  d.lights[0].point_at = {0, 0, 4};  // straight at the hit: full light
  RayCounters counters;
  EXPECT_NEAR(trace(build_scene(d), centre_ray, counters).r, 0.7, 1e-12);
  d.lights[0].point_at = {0, 10, 4};  // far outside the cone
  EXPECT_NEAR(trace(build_scene(d), centre_ray, counters).r, 0.1, 1e-12);
  d.lights[0].kind = LightKind::parallel;
  d.lights[0].position = {0, 0, -100};
  d.lights[0].point_at = {0, -100, 0};  // light along (0, −1, 1)/√2: N·L = √½
  EXPECT_NEAR(trace(build_scene(d), centre_ray, counters).r, 0.1 + 0.6 * std::sqrt(0.5), 1e-12);
}

// A layered texture lights each layer with its own finish, as POV-Ray 3.7 does (the values
// measured on the same plane): an opaque bottom layer with phong 1 and reflection 0.5 under
// a top layer filtering half of its colour <1, 0.2, 0.2>. Head on (n·l = r·l = 1):
// diffuse 0.6·(top <0.5, 0.1, 0.1> + bottom 0.5·T), T = <0.5, 0.1, 0.1> what the top lets
// through; the bottom's phong weighted by T; its reflection of the background in full.
// diffuse Front, Back: the same disc lit from behind by the light at (0, 3, 8), |n·l| = 0.8.
// The backside amount takes Back·|n·l|^brilliance of the pigment and no highlight; with
// double_illuminate the front amount alone lights it (POV-Ray 3.7, measured: 0.6 with
// `diffuse 0.6, 0.3`, not 0.9); a light in front sees the front amount only.
TEST(Shading, DiffuseBacksideLightsFromBehindWithoutHighlights) {
  auto render = [](bool double_illuminate, const Vec3& light, double brilliance) {
    SceneDescription d;
    ObjectDesc disc{DiscDesc{{0, 0, 4}, {0, 0, 1}, 2}};
    disc.texture = Texture{};
    disc.texture->pigment.colors = {ColorFT{Color(1, 0.5, 0.25)}};
    disc.texture->finish.ambient = Color(0);
    disc.texture->finish.diffuse_back = 0.3;
    disc.texture->finish.brilliance = brilliance;
    disc.texture->finish.phong = 1;
    disc.texture->finish.specular = 1;
    disc.double_illuminate = double_illuminate;
    d.objects.push_back(disc);
    d.lights.push_back({light, Color(1, 1, 1), false});
    d.assumed_gamma = 1.0;
    RayCounters counters;
    const Color c = trace(build_scene(d), centre_ray, counters);
    EXPECT_EQ(counters.shadow, 1u);
    return c;
  };
  Color c = render(false, {0, 3, 8}, 1);
  EXPECT_NEAR(c.r, 0.3 * 0.8, 1e-12);
  EXPECT_NEAR(c.b, 0.3 * 0.8 * 0.25, 1e-12);
  c = render(false, {0, 3, 8}, 2);
  EXPECT_NEAR(c.g, 0.3 * 0.64 * 0.5, 1e-12);
  const double specular = std::pow(1 / std::sqrt(10.0), 1 / 0.05);
  c = render(true, {0, 3, 8}, 1);
  EXPECT_NEAR(c.r, 0.6 * 0.8 + specular, 1e-12);
  // In front, at (0, 3, 0): n·l = 0.8 again; the front amount and the highlights.
  c = render(false, {0, 3, 0}, 1);
  const double phong = std::pow(0.8, 40);  // R = (0, 0, −1), R·L = 0.8
  const double blinn = std::pow(std::cos(std::atan2(3.0, 4.0) / 2), 1 / 0.05);
  EXPECT_NEAR(c.r, 0.6 * 0.8 + phong + blinn, 1e-12);
}

// A thin box lit from behind: the shadow ray from the face the eye sees crosses the box's
// far face, so the box shadows itself (as in POV-Ray) unless it is no_shadow.
TEST(Shading, DiffuseBacksideOfAThinBoxIsInItsOwnShadow) {
  for (const bool no_shadow : {false, true}) {
    const Scene s = build_scene(parse_scene_text("test.pov", fmt::format(R"(
      global_settings {{ assumed_gamma 1 }}
      light_source {{ <0, 0, 10> color 1 }}
      box {{ <-2, -2, 0>, <2, 2, 0.1> pigment {{ rgb 1 }} finish {{ ambient 0 diffuse 0, 0.5 }} {} }})",
                                                                 no_shadow ? "no_shadow" : ""),
                                                     ParseOptions{}));
    RayCounters counters;
    EXPECT_NEAR(trace(s, Ray{{0, 0, -5}, {0, 0, 1}}, counters).r, no_shadow ? 0.5 : 0.0, 1e-12);
  }
}

TEST(Shading, LayeredTextureLayersKeepTheirOwnFinishes) {
  auto scene_with = [](double top_filter) {
    return build_scene(parse_scene_text("test.pov", fmt::format(R"(
      global_settings {{ ambient_light 0 }}
      background {{ rgb <0.2, 0.4, 0.8> }}
      light_source {{ <0, 0, -20> color 1 }}
      plane {{ -z, 0
        texture {{ pigment {{ rgb 0.5 }} finish {{ ambient 0 diffuse 0.6 phong 1 phong_size 5 reflection 0.5 }} }}
        texture {{ pigment {{ rgbf <1, 0.2, 0.2, {}> }} finish {{ ambient 0 diffuse 0.6 }} }} }})", top_filter),
                                        ParseOptions{}));
  };
  const Ray ray{{0, 0, -5}, {0, 0, 1}};
  RayCounters counters;
  Color c = trace(scene_with(0.5), ray, counters);
  EXPECT_NEAR(c.r, 0.45 + 0.5 + 0.1, 1e-9);
  EXPECT_NEAR(c.g, 0.09 + 0.1 + 0.2, 1e-9);
  EXPECT_NEAR(c.b, 0.09 + 0.1 + 0.4, 1e-9);
  // An opaque top layer hides the bottom one, its highlight and its reflection too.
  c = trace(scene_with(0), ray, counters);
  EXPECT_NEAR(c.r, 0.6, 1e-9);
  EXPECT_NEAR(c.b, 0.12, 1e-9);
  // Filter 0.015: the bottom's mirror ray weighs 0.5·grey(T) < adc_bailout (1/255) and is not
  // traced (POV-Ray draws it from filter 0.02 on).
  c = trace(scene_with(0.015), ray, counters);
  EXPECT_NEAR(c.b, 0.6 * 0.2 * 0.985 + 0.6 * 0.5 * 0.003 + 0.003, 1e-9);
  c = trace(scene_with(0.02), ray, counters);
  EXPECT_NEAR(c.b, 0.6 * 0.2 * 0.98 + 0.6 * 0.5 * 0.004 + 0.004 + 0.4, 1e-9);
}

// Each layer of a layered texture is lit with its own normal, a layer without one with the
// untilted normal, as POV-Ray 3.7 does. The expected values are POV-Ray's 16-bit linear
// renders of the same planes at the same points (to 1/65535), a gradient normal that tilts
// the plane's normal evenly; one layer with it alone gives n·l = 0.52224 at these points
// (0.87288 untilted) and mirrors the eye ray to a sky colour 0.84678 (0.5 untilted).
TEST(Shading, LayeredTextureLayersKeepTheirOwnNormals) {
  auto plane_with = [](const std::string& layers) {
    return build_scene(parse_scene_text("test.pov", R"(
      #version 3.7;
      global_settings { assumed_gamma 1 }
      light_source { <-1, -0.5, -2>*1e6 color 1 }
      sky_sphere { pigment { gradient x color_map { [0 rgb <0, 1, 0>] [1 rgb <1, 1, 0>] } scale 2 translate -x } }
      #declare N1 = normal { gradient x 0.1 scale 1000 }
      #declare F0 = finish { ambient 0 diffuse 1 }
      #declare K0 = finish { ambient 0 diffuse 0 }
      plane { -z, 0 )" + layers + " }",
                                        ParseOptions{}));
  };
  auto at = [](double x, double y) { return Ray{{x, y, -5}, {0, 0, 1}}; };
  RayCounters counters;
  // The bottom red layer tilted, the green top at half transmit not: red 0.5·0.52224,
  // green 0.5·0.87288 (every layer took the bottom's normal before: green 0.26111).
  Color c = trace(plane_with(R"(texture { pigment { rgb <1, 0, 0> } finish { F0 } normal { N1 } }
                                texture { pigment { rgbt <0, 1, 0, 0.5> } finish { F0 } })"),
                  at(4.45, 0.45), counters);
  EXPECT_NEAR(c.r, 0.26111, 3e-5);
  EXPECT_NEAR(c.g, 0.43644, 3e-5);
  // The top tilted: the bottom is lit untilted.
  c = trace(plane_with(R"(texture { pigment { rgb <1, 0, 0> } finish { F0 } }
                          texture { pigment { rgbt <0, 1, 0, 0.5> } finish { F0 } normal { N1 } })"),
            at(5.45, 0.45), counters);
  EXPECT_NEAR(c.r, 0.43644, 3e-5);
  EXPECT_NEAR(c.g, 0.26111, 3e-5);
  // Three layers, the bottom tilted: the middle blue one is lit untilted, not as the bottom.
  c = trace(plane_with(R"(texture { pigment { rgb <1, 0, 0> } finish { F0 } normal { N1 } }
                          texture { pigment { rgbt <0, 0, 1, 0.5> } finish { F0 } }
                          texture { pigment { rgbt <0, 1, 0, 0.5> } finish { F0 } })"),
            at(7.45, 0.45), counters);
  EXPECT_NEAR(c.r, 0.13056, 3e-5);
  EXPECT_NEAR(c.g, 0.43644, 3e-5);
  EXPECT_NEAR(c.b, 0.21822, 3e-5);
  // The bottom's phong (phong_size 1: r·l) under a tilted top: untilted, 0.5·0.87288
  // (0.01794 with the top's normal).
  c = trace(plane_with(R"(texture { pigment { rgb 0 } finish { ambient 0 diffuse 0 phong 1 phong_size 1 } }
                          texture { pigment { rgbt <0, 0, 0, 0.5> } finish { K0 } normal { N1 } })"),
            at(3.45, 1.45), counters);
  EXPECT_NEAR(c.r, 0.43644, 3e-5);
  // The bottom's mirror under a tilted top: the untilted mirror's sky (0.5, 1).
  c = trace(plane_with(R"(texture { pigment { rgb 0 } finish { ambient 0 diffuse 0 reflection 1 } }
                          texture { pigment { rgbt <0, 0, 0, 0.5> } finish { K0 } normal { N1 } })"),
            at(3.45, 2.45), counters);
  EXPECT_NEAR(c.r, 0.50001, 3e-5);
  EXPECT_NEAR(c.g, 1.0, 3e-5);
  // Both layers reflect 0.3, the bottom tilted: two mirror rays, 0.3·0.84678 + 0.3·0.5.
  c = trace(plane_with(R"(texture { pigment { rgb 0 } finish { ambient 0 diffuse 0 reflection 0.3 } normal { N1 } }
                          texture { pigment { rgbt <0, 0, 0, 0.5> } finish { ambient 0 diffuse 0 reflection 0.3 } })"),
            at(0.45, 0.45), counters);
  EXPECT_NEAR(c.r, 0.40403, 3e-5);
  EXPECT_NEAR(c.g, 0.6, 3e-5);
}

// A ray that leaves the scene sees the sky's layers, the last on top, over the background.
TEST(Sky, LayersOverTheBackgroundAtTheRaysDirection) {
  SceneDescription d;
  d.assumed_gamma = 1.0;
  d.background = ColorFT{Color(0, 1, 0)};
  SkySphereDesc sky;
  Pigment bottom;  // a checker in direction space: Forward is in cell 0 (even), Backward in −1
  bottom.kind = Pigment::Kind::checker;
  bottom.colors = {ColorFT{Color(1, 0, 0)}, ColorFT{Color(0, 0, 1), 0, 0.5}};
  Pigment top;
  top.colors = {ColorFT{Color(0.5, 0.5, 0.5), 0.5, 0.25}};  // lets through rgb·0.5 + 0.25
  sky.pigments = {bottom, top};
  d.sky_sphere = sky;
  const Scene s = build_scene(d);
  RayCounters counters;
  // Forward: the top adds 0.5·(1 − 0.75) = 0.125 and passes 0.5; the opaque red below adds 0.5.
  const Vec3 forward{0.1, 0.2, 0.9}, backward{0.1, 0.2, -0.9};
  Color c = trace(s, Ray{{0, 0, 0}, forward * 7}, counters);  // the length does not matter
  EXPECT_NEAR(c.r, 0.625, 1e-12);
  EXPECT_NEAR(c.g, 0.125, 1e-12);
  EXPECT_NEAR(c.b, 0.125, 1e-12);
  // Backward: the bottom is half-transmitting blue, so the green background shows through.
  c = trace(s, Ray{{0, 0, 0}, backward}, counters);
  EXPECT_NEAR(c.r, 0.125, 1e-12);
  EXPECT_NEAR(c.g, 0.125 + 0.5 * 0.5, 1e-12);
  EXPECT_NEAR(c.b, 0.125 + 0.5 * 0.5 * 1, 1e-12);
  // The sky's transformations move the pattern: scaled by ½, the unit forward direction
  // maps to z ≈ 1.96, an odd cell (blue, like backward).
  d.sky_sphere->world_from_sky = Transform::scale({0.5, 0.5, 0.5});
  c = trace(build_scene(d), Ray{{0, 0, 0}, forward}, counters);
  EXPECT_NEAR(c.g, 0.375, 1e-12);
}

// conserve_energy takes the reflected share from the transmitted light (POV-Ray 3.7): a clear
// pane that reflects half then lets half through, so it shows the background unchanged.
TEST(Shading, TextureMapLightsEachEntryAndBlendsTheColours) {
  // Two entries with different pigments and finishes (one with brilliance 3, not linear in
  // the finish): POV-Ray lights each and blends the colours by the pattern's weight, which
  // differs from lighting one blended finish.
  Finish a, b;
  a.brilliance = 3;
  a.phong = 0.8;
  b.ambient = Color(0.4);
  b.diffuse = 0.2;
  const Vec3 light{0, 4, 0};
  const Scene sa = build_scene(one_sphere(a, light));
  const Scene sb = build_scene(one_sphere(b, light));
  SceneDescription d = one_sphere(a, light);
  Texture& t = *d.objects[0].texture;
  t.map_pattern.kind = PatternKind::gradient;
  t.map_pattern.gradient_axis = {0, 0, 1};
  t.map_pattern.world_from_pattern = Transform::translate({0, 0, 3.3});
  t.map_values = {0, 1};
  t.map_textures = {sa.materials[0], sb.materials[0]};
  t.map_textures[1].pigment.colors = {ColorFT{Color(0.2, 0.9, 0.4)}};
  t.update_blended_pigment();
  const double w = t.map_pattern.value({0, 0, 4});
  ASSERT_GT(w, 0.1);
  ASSERT_LT(w, 0.9);
  SceneDescription db = one_sphere(b, light);
  db.objects[0].texture->pigment.colors = {ColorFT{Color(0.2, 0.9, 0.4)}};
  RayCounters counters;
  const Color ca = trace(sa, centre_ray, counters), cb = trace(build_scene(db), centre_ray, counters);
  const Color c = trace(build_scene(d), centre_ray, counters);
  EXPECT_NEAR(c.r, (1 - w) * ca.r + w * cb.r, 1e-12);
  EXPECT_NEAR(c.g, (1 - w) * ca.g + w * cb.g, 1e-12);
  EXPECT_NEAR(c.b, (1 - w) * ca.b + w * cb.b, 1e-12);
  EXPECT_GT(std::abs(ca.g - cb.g), 0.1);  // the entries do differ
}

TEST(Shading, ConserveEnergyDimsTheTransmittedLight) {
  SceneDescription d;
  d.assumed_gamma = 1.0;
  d.background = ColorFT{Color(0.2, 0.4, 0.6)};
  ObjectDesc pane{PlaneDesc{{0, 0, -1}, -5}};  // the plane z = 5, facing the camera
  pane.texture = Texture{};
  pane.texture->pigment.colors = {ColorFT{Color(1, 1, 1), 0, 1}};
  pane.texture->finish.ambient = Color(0);
  pane.texture->finish.diffuse = 0;
  pane.texture->finish.reflection_min = pane.texture->finish.reflection_max = Color(0.5);
  d.objects.push_back(pane);
  RayCounters counters;
  Color c = trace(build_scene(d), centre_ray, counters);
  EXPECT_NEAR(c.g, 0.4 * 1.5, 1e-12);  // reflection added on top of full transmission
  d.objects[0].texture->finish.conserve_energy = true;
  c = trace(build_scene(d), centre_ray, counters);
  EXPECT_NEAR(c.r, 0.2, 1e-12);
  EXPECT_NEAR(c.g, 0.4, 1e-12);
  EXPECT_NEAR(c.b, 0.6, 1e-12);
}

TEST(Shading, ConserveEnergyLeavesOpaqueDiffuseAlone) {
  Finish f;
  f.reflection_min = f.reflection_max = Color(0.5);
  const Scene plain = build_scene(one_sphere(f, {0, 0, 0}));
  f.conserve_energy = true;
  const Scene conserving = build_scene(one_sphere(f, {0, 0, 0}));
  RayCounters counters;
  EXPECT_EQ(trace(plain, centre_ray, counters), trace(conserving, centre_ray, counters));
}

// crand darkens the diffuse light by up to crand, by a hash of the point: the same every
// time, different from point to point, never below the ambient part.
TEST(Shading, CrandIsDeterministicGrain) {
  Finish f;
  f.crand = 0.3;
  const Scene grainy = build_scene(one_sphere(f, {0, 0, 0}));
  const Scene smooth = build_scene(one_sphere(Finish{}, {0, 0, 0}));
  RayCounters counters;
  int different = 0;
  for (int i = 0; i < 50; ++i) {
    const Ray ray{{0, 0, 0}, {0.003 * i, 0.002 * i, 1}};
    const Color a = trace(grainy, ray, counters);
    EXPECT_EQ(a, trace(grainy, ray, counters));
    const Color full = trace(smooth, ray, counters);
    EXPECT_LE(a.r, full.r + 1e-12);
    EXPECT_GE(a.r, full.r - 0.3 - 1e-12);
    EXPECT_GE(a.r, 0.1 - 1e-12);  // ambient 0.1 × red 1
    different += std::abs(a.r - full.r) > 1e-6;
  }
  EXPECT_GT(different, 40);
}

// Iridescence scales each light's diffuse light and highlights, not the ambient term. Head
// on (light at the eye, cos θ_l = cos θ_e = 1) with amount 0.5 and thickness 0.5 POV-Ray 3.7
// renders 0.5495, 1.4427 and 1.4330 times the light in red, green and blue (measured).
TEST(Shading, IridescenceTintsEachLightsContribution) {
  Finish f;
  f.ambient = Color(0.2);
  f.diffuse = 0.5;
  f.phong = 0.4;
  const Scene plain = build_scene(one_sphere(f, {0, 0, 0}));
  f.irid = 0.5;
  f.irid_thickness = 0.5;
  const Scene irid = build_scene(one_sphere(f, {0, 0, 0}));
  RayCounters counters;
  const Color a = trace(plain, centre_ray, counters);
  const Color b = trace(irid, centre_ray, counters);
  const Color pigment(1, 0.5, 0.25);
  const Color ambient = 0.2 * pigment;
  const Color lit_a = a - ambient, lit_b = b - ambient;  // diffuse 0.5·pigment + phong 0.4
  EXPECT_NEAR(lit_a.r, 0.9, 1e-12);
  EXPECT_NEAR(lit_b.r / lit_a.r, 0.5495, 1e-4);
  EXPECT_NEAR(lit_b.g / lit_a.g, 1.4427, 1e-4);
  EXPECT_NEAR(lit_b.b / lit_a.b, 1.4330, 1e-4);
}

// A camera packet traces its hits' shadow rays ahead, one packet per point light; the
// colours and ray counts must be trace_found()'s, bit for bit, whatever the lights and
// textures: point, spot, area and shadowless lights, a bumpy normal (the perturbed normal may
// face a light the surface does not), glass (coloured shadows), a mirror, a texture_map.
// A mesh whose vertex normals turn from facing the camera (x < 0) to facing away (x > 0):
// POV-Ray 3.7 shades the interpolated normal turned to the ray, lights it from a light
// beyond the true surface that this normal faces without the surface shadowing itself, and
// traces the mirror ray on through the surface (values measured with POV-Ray 3.7).
TEST(Shading, SmoothNormalsFacingAwayFromTheTrueSurface) {
  const std::string mesh = R"(
    mesh { smooth_triangle { <-1,-1,0>,<1,0,-1>, <1,-1,0>,<1,0,1>, <1,1,0>,<1,0,1> }
           smooth_triangle { <-1,-1,0>,<1,0,-1>, <1,1,0>,<1,0,1>, <-1,1,0>,<1,0,-1> } )";
  auto colour_at = [&](const std::string& rest, double x) {
    const Scene s = build_scene(parse_scene_text("smooth.pov", "global_settings { assumed_gamma 1 }\n" + mesh + rest, {}));
    RayCounters counters;
    return trace(s, Ray{{x, -0.3, -5}, {0, 0, 1}}, counters);
  };
  const std::string diffuse = " pigment { rgb 1 } finish { ambient 0 diffuse 1 } }\n";
  // A light in front: |N·L| on both halves.
  const std::string front = "light_source { <0,0,-1000> rgb 1 parallel point_at 0 }";
  for (double x : {-0.6, 0.6}) EXPECT_NEAR(colour_at(diffuse + front, x).r, std::abs(x) / std::sqrt(1 + x * x), 1e-9);
  // A light behind the plane, (1, 0, 0.3): lit where N = (1, 0, x) faces it (x < 0).
  const std::string behind = "light_source { <1000,0,300> rgb 1 parallel point_at 0 }";
  const double x = -0.6;
  EXPECT_NEAR(colour_at(diffuse + behind, x).r, (1 + 0.3 * x) / std::sqrt((1 + x * x) * 1.09), 1e-9);
  EXPECT_EQ(colour_at(diffuse + behind, 0.6).r, 0);
  // A mirror: the ray R = (−2x, 0, 1 − x²)/(1 + x²) goes on through the plane to the wall at
  // x = 30 (x = −0.6: it reaches z = 3 first, at x = −0.6 + 3·1.2/0.64 = 5.025).
  const std::string mirror = " pigment { rgb 0 } finish { ambient 0 diffuse 0 reflection 1 } }\n"
                             "plane { z, 3 pigment { gradient x color_map { [0 rgb <1,0,0>] [1 rgb <0,1,0>] } "
                             "scale 20 translate -10*x } finish { ambient 1 diffuse 0 } }";
  EXPECT_NEAR(colour_at(mirror, x).g, (5.025 + 10) / 20, 1e-9);
}

// The red channel a white floor (y = 0, ambient 0, diffuse 1) shows at the origin, lit
// from above by `light` past `blocker` (hidden from the camera, so only its shadow counts):
// the single-ray path, and the camera-packet path (a packet of eight rays about the origin)
// that must agree with it.
double floor_light_past(const std::string& light, const std::string& blocker) {
  const std::string text = "light_source { " + light + " }\n" + blocker +
                           "\nplane { y, 0 pigment { rgb 1 } finish { ambient 0 diffuse 1 } }\n";
  const Scene s = build_scene(parse_scene_text("tolerance.pov", text, {}));
  RayCounters counters;
  const Ray down{{0, 5, 0}, {0, -1, 0}};
  const double single = trace(s, down, counters).r;
  std::array<Ray, EmbreeScene::packet_size> rays;
  for (std::size_t i = 0; i < rays.size(); ++i) rays[i] = Ray{{1e-6 * double(i), 5, 0}, {0, -1, 0}};
  std::array<std::optional<Hit>, EmbreeScene::packet_size> hits;
  s.accel->closest_hits(rays, 0.0, hits);
  std::array<Color, EmbreeScene::packet_size> colours;
  ShadowHints hints;
  trace_found_packet(s, rays, hits, colours, counters, &hints);
  EXPECT_NEAR(colours[0].r, single, 1e-9) << light << " / " << blocker;
  return single;
}

// POV-Ray ignores what a shadow ray meets within 0.001 of either end (render/shadow_ray.hpp):
// opaque and filtering blockers 0.0009 from the light or from the lit point cast no shadow,
// 0.0011 away they do — for point, area and parallel lights, and a light in a ceiling's
// own plane (radiosity/cornell.pov) lights the floor.
TEST(Shading, ShadowRaysIgnoreBlockersWithinAThousandthOfEitherEnd) {
  const std::string point = "<0, 10, 0>, rgb 1";
  const std::string area = "<0, 10, 0>, rgb 1 area_light 4*x, 4*z, 3, 3";
  const std::string parallel = "<0, 10, 0>, rgb 1 parallel point_at 0";
  for (const std::string& light : {point, area, parallel}) {
    auto plane_at = [](const std::string& y, const std::string& pigment) {
      return "plane { y, " + y + " no_image pigment { " + pigment + " } }";
    };
    EXPECT_NEAR(floor_light_past(light, ""), 1.0, 1e-9);
    EXPECT_NEAR(floor_light_past(light, plane_at("10 - 0.0009", "rgb 0")), 1.0, 1e-9) << light;
    EXPECT_NEAR(floor_light_past(light, plane_at("10 - 0.0011", "rgb 0")), 0.0, 1e-9) << light;
    EXPECT_NEAR(floor_light_past(light, plane_at("0.0009", "rgb 0")), 1.0, 1e-9) << light;
    EXPECT_NEAR(floor_light_past(light, plane_at("0.0011", "rgb 0")), 0.0, 1e-9) << light;
    EXPECT_NEAR(floor_light_past(light, plane_at("10 - 0.0009", "rgbf <1, 1, 1, 0.5>")), 1.0, 1e-9) << light;
    EXPECT_NEAR(floor_light_past(light, plane_at("10 - 0.0011", "rgbf <1, 1, 1, 0.5>")), 0.5, 1e-9) << light;
    EXPECT_NEAR(floor_light_past(light, plane_at("0.0011", "rgbf <1, 1, 1, 0.5>")), 0.5, 1e-9) << light;
    // The light in the plane of a ceiling (a box's face and a triangle, as cornell.pov's).
    EXPECT_NEAR(floor_light_past(light, "box { <-20, 10, -20>, <20, 11, 20> no_image }"), 1.0, 1e-9) << light;
    EXPECT_NEAR(floor_light_past(light, "triangle { <-20, 10, -20>, <20, 10, -20>, <0, 10, 30> no_image }"), 1.0, 1e-9)
        << light;
  }
  // A light 0.0015 above the floor: the whole ray is within the two margins.
  EXPECT_GT(floor_light_past("<0, 0.0015, 0>, rgb 1", "plane { y, 0.00075 no_image }"), 0.0);
  // Along an oblique ray the distance counts along the ray: at 45° a plane 0.0007 above
  // the floor lies 0.00099 along it.
  const std::string oblique = "<10, 10, 0>, rgb 1";
  EXPECT_GT(floor_light_past(oblique, "plane { y, 0.0007 no_image }"), 0.7);
  EXPECT_EQ(floor_light_past(oblique, "plane { y, 0.00072 no_image }"), 0.0);
}

// projected_through, as POV-Ray's renders show it: a light above the origin reaches the
// floor only through its window (a thin disc at y = 5), on the segment between the point and
// the light; only blockers between the point and the window shadow it; a shadowless light is
// confined all the same. Both the single-ray and the packet path (floor_light_past).
TEST(Shading, ProjectedThroughLightsOnlyThroughItsObject) {
  const std::string disc = "cylinder { <0, -0.01, 0>, <0, 0.01, 0>, 1 translate <0, ";
  const std::string through = "projected_through { " + disc + "5, 0> } }";
  EXPECT_NEAR(floor_light_past("<0, 10, 0>, rgb 1 " + through, ""), 1, 1e-12);
  for (const char* elsewhere : {"15", "-5"})  // beyond the light, below the floor
    EXPECT_EQ(floor_light_past("<0, 10, 0>, rgb 1 projected_through { " + disc + elsewhere + ", 0> } }", ""), 0);
  EXPECT_EQ(floor_light_past("<3, 10, 0>, rgb 1 " + through, ""), 0);  // the segment misses the disc
  const std::string below = "sphere { <0, 2, 0>, 0.5 no_image }", above = "sphere { <0, 7, 0>, 0.5 no_image }";
  EXPECT_EQ(floor_light_past("<0, 10, 0>, rgb 1 " + through, below), 0);
  EXPECT_NEAR(floor_light_past("<0, 10, 0>, rgb 1 " + through, above), 1, 1e-12);
  // Inside a thick window (between its entry and exit): no shadow.
  EXPECT_NEAR(floor_light_past("<0, 10, 0>, rgb 1 projected_through { box { <-1, 4, -1>, <1, 6, 1> } }",
                               "sphere { <0, 5, 0>, 0.5 no_image }"),
              1, 1e-12);
  EXPECT_EQ(floor_light_past("<3, 10, 0>, rgb 1 shadowless " + through, ""), 0);
  EXPECT_NEAR(floor_light_past("<0, 10, 0>, rgb 1 shadowless " + through, below), 1, 1e-12);
  // A spotlight's cone and an area light's lightlets each pass the same test.
  EXPECT_NEAR(floor_light_past("<0, 10, 0>, rgb 1 spotlight point_at 0 radius 5 falloff 8 " + through, ""), 1, 1e-12);
  const std::string area = "<0, 10, 0>, rgb 1 area_light x, z, 3, 3 ";
  EXPECT_NEAR(floor_light_past(area + through, ""), 1, 1e-12);
  EXPECT_EQ(floor_light_past(area + through, below), 0);
  EXPECT_NEAR(floor_light_past(area + through, above), 1, 1e-12);
}

// The light a white floor (ambient 0, diffuse 1, plus `finish`) sends straight up at
// (x, 0, z) under `light`, past `blocker` (hidden from the camera).
double floor_light_at(double x, double z, const std::string& light, const std::string& blocker = "",
                      const std::string& finish = "") {
  const std::string text = "light_source { " + light + " }\n" + blocker +
                           "\nplane { y, 0 pigment { rgb 1 } finish { ambient 0 diffuse 1 " + finish + " } }\n";
  const Scene s = build_scene(parse_scene_text("area_illumination.pov", text, {}));
  RayCounters counters;
  return trace(s, Ray{{x, 5, z}, {0, -1, 0}}, counters).r;
}

// The mean over a 5 × 5 grid spanning 4 × 4 units at height 1 above the origin of what each
// lightlet gives the floor point (x, 0, z), `term(l, d)` of its unit direction and distance:
// POV-Ray's area_illumination, equally weighted (measured: its renders match this to the
// last 16-bit step, whatever `adaptive` is).
template <class Term>
double lightlet_mean(double x, double z, Term term) {
  double sum = 0;
  for (int u = 0; u < 5; ++u)
    for (int v = 0; v < 5; ++v) {
      const Vec3 to = Vec3(u - 2.0, 1, v - 2.0) - Vec3(x, 0, z);
      sum += term(to / length(to), length(to));
    }
  return sum / 25;
}

TEST(Shading, AreaIlluminationLightsFromEachLightlet) {
  const std::string grid = "<0, 1, 0>, rgb 1 area_light <4, 0, 0>, <0, 0, 4>, 5, 5 ";
  auto cosine = [](const Vec3& l, double) { return l.y; };
  // Seeded points over and beyond the light: the mean of the lightlets' cosines, against
  // the centre's cosine without the flag (and with it on a point light).
  std::uint64_t seed = 12345;
  auto next = [&] {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    return double(seed >> 11) * 0x1.0p-53 * 8 - 4;
  };
  for (int k = 0; k < 12; ++k) {
    const double x = next(), z = next();
    const double centre = 1 / std::sqrt(x * x + 1 + z * z);
    EXPECT_NEAR(floor_light_at(x, z, grid + "area_illumination on"), lightlet_mean(x, z, cosine), 1e-12) << x << ", " << z;
    EXPECT_NEAR(floor_light_at(x, z, grid + "area_illumination"), lightlet_mean(x, z, cosine), 1e-12);
    EXPECT_NEAR(floor_light_at(x, z, grid + "area_illumination on adaptive 0"), lightlet_mean(x, z, cosine), 1e-12);
    EXPECT_NEAR(floor_light_at(x, z, grid + "area_illumination off"), centre, 1e-12);
    EXPECT_NEAR(floor_light_at(x, z, grid), centre, 1e-12);
    EXPECT_NEAR(floor_light_at(x, z, "<0, 1, 0>, rgb 1 area_illumination on"), centre, 1e-12);
  }
  // The difference is real: directly below, 0.50 instead of 1.
  EXPECT_NEAR(floor_light_at(0, 0, grid + "area_illumination on"), 0.50105, 1e-5);

  // Each lightlet fades with its own distance, and its highlights are its own.
  EXPECT_NEAR(floor_light_at(0.3, -0.2, grid + "area_illumination on fade_distance 1 fade_power 2"),
              lightlet_mean(0.3, -0.2, [](const Vec3& l, double d) { return l.y * 2 / (1 + d * d); }), 1e-12);
  EXPECT_NEAR(floor_light_at(0.3, -0.2, grid + "area_illumination on", "", "diffuse 0 phong 1 phong_size 10"),
              lightlet_mean(0.3, -0.2, [](const Vec3& l, double) { return std::pow(l.y, 10); }), 1e-12);

  // Shadows: the grid's adaptive share times the unshadowed mean. A ball over the centre
  // lightlet hides 1/16 of the grid's weight (it counts in all four quadrants); with
  // adaptive 0 only the corners are tested and it casts no shadow.
  const std::string ball = "sphere { <0, 0.5, 0>, 0.1 no_image }";
  EXPECT_NEAR(floor_light_at(0, 0, grid + "area_illumination on adaptive 1", ball),
              (1 - 1.0 / 16) * lightlet_mean(0, 0, cosine), 1e-12);
  EXPECT_NEAR(floor_light_at(0, 0, grid + "area_illumination on adaptive 0", ball), lightlet_mean(0, 0, cosine), 1e-12);

  // A grid tilted through the floor: lightlets below it add nothing, and those above still
  // light points that the centre (0.2 below the floor) is behind.
  const std::string tilted = "<0, -0.2, 0>, rgb 1 area_light <4, -2, 0>, <0, 0, 4>, 5, 5 area_illumination on";
  for (const double x : {-2.5, -1.0, 0.0, 1.5}) {
    double sum = 0;
    for (int u = 0; u < 5; ++u)
      for (int v = 0; v < 5; ++v) {
        const Vec3 to = Vec3(u - 2.0, -0.2 - 0.5 * (u - 2.0), v - 2.0) - Vec3(x, 0, 0);
        sum += std::max(0.0, to.y / length(to));
      }
    EXPECT_NEAR(floor_light_at(x, 0, tilted), sum / 25, 1e-12) << x;
  }

  // `orient` makes the light circular and both its turned axes as long as the first (as
  // POV-Ray 3.7 says and renders): the second axis's length and `circular` change nothing.
  const std::string oriented = "<1, 1, 0>, rgb 1 area_illumination on orient area_light <4, 0, 0>, ";
  for (const double x : {-2.0, 0.5, 3.0}) {
    const double expected = floor_light_at(x, 0, oriented + "<0, 0, 4>, 5, 3 circular");
    EXPECT_EQ(floor_light_at(x, 0, oriented + "<0, 0, 2>, 5, 3"), expected) << x;
    EXPECT_NE(floor_light_at(x, 0, "<1, 1, 0>, rgb 1 area_illumination on area_light <4, 0, 0>, <0, 0, 2>, 5, 3"),
              expected);
  }
}

TEST(Shading, CameraPacketsGiveTheSingleRaysColours) {
  const std::string text = R"(
    camera { location <0, 4, -9> look_at <0, 0.5, 0> }
    light_source { <-6, 9, -5> color rgb <1, 0.9, 0.8> }
    light_source { <5, 6, -7> color rgb 0.4 }
    light_source { <2, 8, 3> color rgb 0.3 spotlight point_at <0, 0, 0> radius 15 falloff 25 }
    light_source { <0, 10, 0> color rgb 0.2 area_light x, z, 3, 3 }
    light_source { <7, 2, -2> color rgb 0.3 shadowless }
    plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.2 } normal { bumps 0.8 scale 0.3 } }
    sphere { <-1.5, 1, 0>, 1 pigment { color rgb <0.9, 0.3, 0.2> } finish { phong 0.6 reflection 0.3 } }
    sphere { <1.2, 0.8, -0.5>, 0.8 pigment { color rgbf <0.6, 0.9, 0.6, 0.8> } interior { ior 1.4 } }
    difference {
      box { <-0.5, 0, 1.5>, <0.5, 1.5, 2.5> }
      sphere { <0, 1.5, 1.5>, 0.6 }
      texture { checker texture { pigment { color rgb 1 } } texture { pigment { color rgb <0, 0, 1> } } scale 0.4 }
    }
  )";
  const Scene s = build_scene(parse_scene_text("packets.pov", text, {}));
  constexpr int width = 48, height = 36;
  int lit_lanes = 0;
  for (int by = 0; by < height; by += 2)
    for (int bx = 0; bx < width; bx += 4) {
      const std::array<Ray, EmbreeScene::packet_size> rays = packet_rays(s, bx, by, width, height);
      std::array<std::optional<Hit>, EmbreeScene::packet_size> hits;
      s.accel->closest_hits(rays, 0.0, hits);
      std::array<Color, EmbreeScene::packet_size> colours;
      RayCounters packet_counts, single_counts;
      ShadowHints packet_hints, single_hints;
      trace_found_packet(s, rays, hits, colours, packet_counts, &packet_hints);
      for (int i = 0; i < 8; ++i) {
        const Color single = trace_found(s, rays[i], hits[i], single_counts, &single_hints);
        EXPECT_EQ(single.r, colours[i].r) << "pixel " << bx + i % 4 << ", " << by + i / 4;
        EXPECT_EQ(single.g, colours[i].g);
        EXPECT_EQ(single.b, colours[i].b);
        lit_lanes += hits[i].has_value();
      }
      EXPECT_EQ(single_counts.camera, packet_counts.camera);
      EXPECT_EQ(single_counts.shadow, packet_counts.shadow);
      EXPECT_EQ(single_counts.reflected, packet_counts.reflected);
      EXPECT_EQ(single_counts.transmitted, packet_counts.transmitted);
    }
  EXPECT_GT(lit_lanes, width * height / 2);
}

}  // namespace
}  // namespace solidray

namespace solidray {
namespace {

// average texture_map: each entry lit with its own finish, the colours weighted. The
// sphere's nearest point, lit head on: entry 1 (weight 1) ambient 0 diffuse 1 → the pigment;
// entry 2 (weight 3) ambient 1 diffuse 0 → its pigment too, but another colour.
TEST(Shading, AverageTextureLightsEachEntryOnItsOwn) {
  SceneDescription d = one_sphere(Finish{}, {0, 0, 0});
  Texture a, b, avg;
  a.pigment.colors = {ColorFT{Color(1, 0, 0)}};
  a.finish.ambient = Color(0);
  a.finish.diffuse = 1;
  a.finish.phong = 1;  // R·L = 1 head on: adds 1 to every channel
  b.pigment.colors = {ColorFT{Color(0, 0.5, 1)}};
  b.finish.ambient = Color(1);
  b.finish.diffuse = 0;
  avg.map_pattern.kind = PatternKind::average;
  avg.map_values = {1, 3};
  avg.map_textures = {a, b};
  avg.update_blended_pigment();
  d.objects[0].texture = avg;
  RayCounters counters;
  const Color c = trace(build_scene(d), centre_ray, counters);
  EXPECT_NEAR(c.r, (1 * 2.0 + 3 * 0.0) / 4, 1e-12);
  EXPECT_NEAR(c.g, (1 * 1.0 + 3 * 0.5) / 4, 1e-12);
  EXPECT_NEAR(c.b, (1 * 1.0 + 3 * 1.0) / 4, 1e-12);
}

// Renders a 64×48 frame of `plain` packet by packet and ray by ray, and of the same scene
// with plain_lighting off (the general path), expecting the same colours bit for bit and the
// same ray counts; returns how many rays hit something.
int expect_plain_matches_general(const Scene& plain, Scene& general) {
  general.plain_lighting = false;
  constexpr int width = 64, height = 48;
  int lit = 0;
  for (int by = 0; by < height; by += 2)
    for (int bx = 0; bx < width; bx += 4) {
      const std::array<Ray, EmbreeScene::packet_size> rays = packet_rays(plain, bx, by, width, height);
      std::array<std::optional<Hit>, EmbreeScene::packet_size> hits, general_hits;
      plain.accel->closest_hits(rays, 0.0, hits);
      general.accel->closest_hits(rays, 0.0, general_hits);
      std::array<Color, EmbreeScene::packet_size> colours, general_colours;
      RayCounters plain_counts, general_counts;
      trace_found_packet(plain, rays, hits, colours, plain_counts, nullptr);
      trace_found_packet(general, rays, general_hits, general_colours, general_counts, nullptr);
      for (int i = 0; i < 8; ++i) {
        EXPECT_EQ(colours[i].r, general_colours[i].r) << "pixel " << bx + i % 4 << ", " << by + i / 4;
        EXPECT_EQ(colours[i].g, general_colours[i].g);
        EXPECT_EQ(colours[i].b, general_colours[i].b);
        RayCounters single;
        const Color c = trace(plain, rays[i], single);
        const Color g = trace(general, rays[i], single);
        EXPECT_EQ(c.r, g.r);
        EXPECT_EQ(c.g, g.g);
        EXPECT_EQ(c.b, g.b);
        lit += hits[i].has_value();
      }
      EXPECT_EQ(plain_counts.shadow, general_counts.shadow);
      EXPECT_EQ(plain_counts.reflected, general_counts.reflected);
      EXPECT_EQ(plain_counts.transmitted, general_counts.transmitted);
    }
  return lit;
}

// The plain path (Scene::plain_lighting, Scene::plain_materials) compiles features out of
// the shading code: it must give the general path's colours bit for bit, also where a plain
// material's pigment transmits at some points (there it hands over to the general path).
TEST(Shading, PlainPathGivesTheGeneralPathsColours) {
  const std::string text = R"(
    camera { location <0, 4, -9> look_at <0, 0.5, 0> }
    light_source { <-6, 9, -5> color rgb <1, 0.9, 0.8> }
    light_source { <2, 8, 3> color rgb 0.3 spotlight point_at <0, 0, 0> radius 15 falloff 25 }
    light_source { <0, 10, 0> color rgb 0.2 area_light x, z, 3, 3 }
    light_source { <7, 2, -2> color rgb 0.3 shadowless fade_distance 4 fade_power 2 }
    light_source { <1, 1, -1> color rgb 0.2 parallel point_at 0 }
    plane { y, 0 pigment { checker color rgb 0.9 color rgbt <0.2, 0.3, 0.4, 0.5> } normal { bumps 0.8 scale 0.3 } }
    plane { y, -1 pigment { color rgb <0.3, 0.6, 0.2> } }
    sphere { <-1.5, 1, 0>, 1 pigment { color rgb <0.9, 0.3, 0.2> }
             finish { phong 0.6 specular 0.3 roughness 0.05 brilliance 1.5 metallic 0.4 crand 0.1 } }
    disc { <1.2, 0.8, -0.5>, <1, 1, -1>, 0.9 pigment { color rgb <0.4, 0.5, 0.9> } double_illuminate
           finish { diffuse 0.5, 0.3 } }
    sphere { <0, 1, 2>, 0.8 pigment { color rgb 1 } finish { reflection 0.4 } }
  )";
  const Scene plain = build_scene(parse_scene_text("plain.pov", text, {}));
  Scene general = build_scene(parse_scene_text("plain.pov", text, {}));
  ASSERT_TRUE(plain.plain_lighting);
  EXPECT_FALSE(plain.point_lights_only);
  // The reflecting sphere's material is not plain; the others are.
  int plain_count = 0;
  for (const std::uint8_t p : plain.plain_materials) plain_count += p != 0;
  EXPECT_EQ(plain_count, int(plain.materials.size()) - 1);
  EXPECT_GT(expect_plain_matches_general(plain, general), 64 * 48 / 2);
}

// Under point lights alone, plain materials with a simple finish take the kSimple
// instantiation (no light kinds, fading, area grids, crand, metallic or brilliance), the
// others the plain one: both give the general path's colours bit for bit — with highlights,
// a shadowless light, light from behind (double_illuminate, diffuse's back amount), a
// perturbed normal and a pigment that transmits at some points.
TEST(Shading, SimplePathGivesTheGeneralPathsColours) {
  const std::string text = R"(
    camera { location <0, 4, -9> look_at <0, 0.5, 0> }
    light_source { <-6, 9, -5> color rgb <1, 0.9, 0.8> }
    light_source { <2, 8, 3> color rgb 0.4 }
    light_source { <7, 2, -2> color rgb 0.3 shadowless }
    plane { y, 0 pigment { checker color rgb 0.9 color rgbt <0.2, 0.3, 0.4, 0.5> } normal { bumps 0.8 scale 0.3 } }
    plane { y, -1 pigment { color rgb <0.3, 0.6, 0.2> } }
    sphere { <-1.5, 1, 0>, 1 pigment { color rgb <0.9, 0.3, 0.2> } finish { phong 0.6 specular 0.3 roughness 0.05 } }
    sphere { <1.6, 0.7, 1>, 0.7 pigment { color rgb <0.8, 0.7, 0.2> } finish { brilliance 1.5 metallic 0.4 } }
    disc { <1.2, 0.8, -0.5>, <1, 1, -1>, 0.9 pigment { color rgb <0.4, 0.5, 0.9> } double_illuminate
           finish { diffuse 0.5, 0.3 } }
    disc { <-0.5, 1.5, -2>, <-1, 0.2, -1>, 0.6 pigment { color rgb <0.9, 0.5, 0.4> } finish { diffuse 0.6, 0.4 } }
  )";
  const Scene plain = build_scene(parse_scene_text("simple.pov", text, {}));
  Scene general = build_scene(parse_scene_text("simple.pov", text, {}));
  ASSERT_TRUE(plain.plain_lighting);
  ASSERT_TRUE(plain.point_lights_only);
  int simple = 0, plain_only = 0;
  for (const std::uint8_t p : plain.plain_materials) {
    simple += p == Scene::plain_simple;
    plain_only += p == Scene::plain;
  }
  EXPECT_EQ(plain_only, 1);  // the brilliant metallic sphere
  EXPECT_EQ(simple, int(plain.materials.size()) - 1);
  EXPECT_GT(expect_plain_matches_general(plain, general), 64 * 48 / 2);
}

// A white sphere seen from −5, with `extra` (its lights) added, built.
Scene sphere_lit_by(const std::string& extra) {
  const std::string text = "camera { location -5 look_at 0 }\nsphere { 0, 1 pigment { color rgb 1 } }\n" + extra;
  return build_scene(parse_scene_text("lights.pov", text, {}));
}

// Which lights keep a scene's simple finishes off the kSimple path.
TEST(Shading, PointLightsOnlyMeansPlainPointLights) {
  auto point_lights_only = [](const std::string& extra) { return sphere_lit_by(extra).point_lights_only; };
  EXPECT_TRUE(point_lights_only("light_source { <2, 3, -4> color rgb 1 }"));
  EXPECT_TRUE(point_lights_only("light_source { <2, 3, -4> color rgb 1 shadowless }"));
  EXPECT_FALSE(point_lights_only("light_source { <2, 3, -4> color rgb 1 spotlight point_at 0 }"));
  EXPECT_FALSE(point_lights_only("light_source { <2, 3, -4> color rgb 1 cylinder point_at 0 }"));
  EXPECT_FALSE(point_lights_only("light_source { <2, 3, -4> color rgb 1 parallel point_at 0 }"));
  EXPECT_FALSE(point_lights_only("light_source { <2, 3, -4> color rgb 1 fade_distance 2 fade_power 1 }"));
  EXPECT_FALSE(point_lights_only("light_source { <2, 3, -4> color rgb 1 area_light x, z, 2, 2 }"));
  EXPECT_FALSE(point_lights_only(
      "light_source { <2, 3, -4> color rgb 1 projected_through { sphere { <1, 1.5, -2>, 0.5 } } }"));
}

// What keeps a scene off the plain path: light groups, area_illumination, a negative bailout.
TEST(Shading, PlainLightingNeedsPlainLightsAndBailout) {
  auto plain_lighting = [](const std::string& extra) { return sphere_lit_by(extra).plain_lighting; };
  EXPECT_TRUE(plain_lighting("light_source { <2, 3, -4> color rgb 1 }"));
  EXPECT_FALSE(plain_lighting("light_group { light_source { <2, 3, -4> color rgb 1 } sphere { 2, 0.5 } }"));
  EXPECT_FALSE(plain_lighting("light_source { <2, 3, -4> color rgb 1 area_light x, z, 2, 2 area_illumination on }"));
  EXPECT_FALSE(plain_lighting("global_settings { adc_bailout -1 }\nlight_source { <2, 3, -4> color rgb 1 }"));
}

}  // namespace
}  // namespace solidray
