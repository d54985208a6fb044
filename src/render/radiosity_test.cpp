#include "render/radiosity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>

#include "render/radiosity_pretrace.hpp"
#include "render/render_test_support.hpp"
#include "render/renderer.hpp"
#include "scene/parser.hpp"

namespace solidray {
namespace {

Scene scene_from(const std::string& text) {
  return build_scene(parse_scene_text("test.pov", text, ParseOptions{}));
}

TEST(Radiosity, CosineDirectionsAreUnitCosineWeightedAndEven) {
  const std::vector<Vec3> d = cosine_directions(400);
  ASSERT_EQ(d.size(), 400u);
  double mean_cos = 0, mean_x = 0, mean_y = 0;
  for (const Vec3& v : d) {
    EXPECT_NEAR(length(v), 1.0, 1e-12);
    EXPECT_GT(v.z, 0);
    mean_cos += v.z / 400;
    mean_x += v.x / 400;
    mean_y += v.y / 400;
  }
  // Under a cosine-weighted distribution the mean of cos θ is 2/3, and the set is centred.
  EXPECT_NEAR(mean_cos, 2.0 / 3.0, 2e-3);
  EXPECT_NEAR(mean_x, 0, 5e-3);
  EXPECT_NEAR(mean_y, 0, 5e-3);
}

TEST(Radiosity, HemisphereDirectionKeepsTheAngleToTheNormal) {
  const std::vector<Vec3> d = cosine_directions(16);
  for (const Vec3 n : {Vec3{0, 1, 0}, Vec3{0, 0, -1}, normalize(Vec3{1, -2, 0.5})}) {
    for (const Vec3& v : d) {
      const Vec3 w = hemisphere_direction(v, n, 1.234);
      EXPECT_NEAR(length(w), 1.0, 1e-12);
      EXPECT_NEAR(dot(w, n), v.z, 1e-12);
    }
  }
}

TEST(Radiosity, SampleRotationDependsOnThePoint) {
  const double a = sample_rotation({1, 2, 3}, 0);
  EXPECT_EQ(a, sample_rotation({1, 2, 3}, 0));
  EXPECT_NE(a, sample_rotation({1, 2, 3.0000001}, 0));
  EXPECT_NE(a, sample_rotation({1, 2, 3}, 1));
  EXPECT_GE(a, 0);
  EXPECT_LT(a, 2 * M_PI);
}

TEST(Radiosity, ReuseErrorAndWeights) {
  const IrradianceSample s{{0, 0, 0}, {0, 1, 0}, Color(1, 0.5, 0.25), 2.0, 0};
  const Vec3 up{0, 1, 0};
  EXPECT_DOUBLE_EQ(reuse_error(s, {1, 0, 0}, up), 0.5);  // |Δp|/R
  const Vec3 tilted = normalize(Vec3{0.6, 0.8, 0});
  EXPECT_NEAR(reuse_error(s, {0, 0, 0}, tilted), std::sqrt(0.2), 1e-12);  // √(1 − n·nᵢ)
  EXPECT_TRUE(std::isinf(reuse_error(s, {0, 0, 0}, -up)));                // faces away
  EXPECT_TRUE(std::isinf(reuse_error(s, {0, -0.5, 0}, up)));              // the sample is in front
  EXPECT_FALSE(std::isinf(reuse_error(s, {0, -0.05, 0}, up)));            // within 0.05 R: kept

  IrradianceEstimate e;
  e.add(s, 0.5, 1.0);  // w = 1/0.5 − 1 = 1
  IrradianceSample t = s;
  t.e = Color(0.0);
  e.add(t, 0.25, 1.0);  // w = 3
  e.add(t, 1.0, 1.0);   // at the bound: not used
  EXPECT_EQ(e.count, 2);
  EXPECT_DOUBLE_EQ(e.weight, 4.0);
  EXPECT_DOUBLE_EQ(e.mean().r, 0.25);
  EXPECT_DOUBLE_EQ(e.mean().g, 0.125);
}

// The cache's tree finds exactly the samples a search of all of them finds.
TEST(Radiosity, CacheLookupMatchesBruteForce) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-5, 5), r(0.01, 3);
  std::vector<IrradianceSample> samples;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 n = normalize(Vec3{u(rng), u(rng), u(rng)});
    samples.push_back({{u(rng), u(rng), u(rng)}, n, Color(u(rng) + 5, 1, 1), r(rng), i % 2});
  }
  const double bound = 1.5;
  IrradianceCache cache(bound);
  cache.add(std::span(samples).first(700));
  cache.add(std::span(samples).subspan(700));
  ASSERT_EQ(cache.size(), samples.size());
  for (int q = 0; q < 500; ++q) {
    const Vec3 p{u(rng), u(rng), u(rng)};
    const Vec3 n = normalize(Vec3{u(rng), u(rng), u(rng)});
    for (const double eb : {bound, 0.7}) {
      IrradianceEstimate brute;
      for (const IrradianceSample& s : samples)
        if (s.depth == 1) brute.add(s, reuse_error(s, p, n), eb);
      const IrradianceEstimate found = cache.lookup(p, n, 1, eb);
      ASSERT_EQ(found.count, brute.count);
      EXPECT_NEAR(found.weight, brute.weight, 1e-9 * (1 + brute.weight));
    }
  }
}

TEST(Radiosity, GrayThresholdAndMaxSample) {
  const Color red(1, 0, 0);
  EXPECT_DOUBLE_EQ(grayed(red, 0).r, 1);
  EXPECT_DOUBLE_EQ(grayed(red, 1).g, 0.297);  // POV-Ray's grey of red
  EXPECT_DOUBLE_EQ(grayed(red, 0.5).r, 0.5 + 0.5 * 0.297);
  const Color c = capped_sample(Color(4, 2, 1), 2);
  EXPECT_DOUBLE_EQ(c.r, 2);
  EXPECT_DOUBLE_EQ(c.g, 1);
  EXPECT_DOUBLE_EQ(capped_sample(Color(4, 2, 1), 0).r, 4);
}

// Inside a closed sphere of albedo a that glows with emission E, the radiance every ray
// sees after L bounces is E·(1 + a + … + a^L): each bounce's gathering sees the same
// radiance in every direction, so the cache's interpolation is exact.
TEST(Radiosity, FurnaceConvergesToTheTruncatedSeries) {
  for (const int limit : {1, 2, 3}) {
    const std::string text =
        "#version 3.7;\n"
        "global_settings { assumed_gamma 1 radiosity { count 20 error_bound 0.5 recursion_limit " +
        std::to_string(limit) +
        " } }\n"
        "camera { location 0 look_at z }\n"
        "sphere { 0, 3 pigment { rgb 1 } finish { ambient 0.7 diffuse 0.5 emission 0.2 } }\n";
    const Scene scene = scene_from(text);
    const Film film = render(scene, RenderOptions{24, 18}).film;
    double expected = 0, term = 0.2;
    for (int k = 0; k <= limit; ++k, term *= 0.5) expected += term;
    for (const Color& c : film.pixels) ASSERT_NEAR(c.r, expected, 1e-9) << "recursion_limit " << limit;
  }
}

// brightness scales the gathered light; ambient plays no part in 3.7 (POV-Ray: a floor
// under a uniform sky of 0.5 is 0.5 × diffuse × brightness, whatever its ambient).
TEST(Radiosity, UniformSkyGivesDiffuseTimesSkyTimesBrightness) {
  for (const double brightness : {1.0, 1.5}) {
    const Scene scene = scene_from(
        "#version 3.7;\n"
        "global_settings { assumed_gamma 1 ambient_light 3 radiosity { count 50 brightness " +
        std::to_string(brightness) +
        " } }\n"
        "camera { location <0, 1, -3> look_at 0 }\n"
        "background { rgb 0.5 }\n"
        "plane { y, 0 pigment { rgb <1, 0.5, 1> } finish { ambient 0.4 diffuse 0.8 } }\n");
    const Film film = render(scene, RenderOptions{20, 16}).film;
    const Color c = film.pixels[15 * 20 + 10];  // on the floor
    EXPECT_NEAR(c.r, 0.5 * 0.8 * brightness, 1e-9);
    EXPECT_NEAR(c.g, 0.5 * 0.8 * 0.5 * brightness, 1e-9);
  }
}

// Gathering rays light what they hit with an area light as with a point light at its
// centre: one shadow ray, not the grid's (POV-Ray's shadow-ray counts show the same; the
// grid made radiosity scenes with area lights 4-16 times slower). The camera sees only a
// floor lit from below (no shadow rays there), so every shadow ray is a gathering ray's,
// towards the ceiling the floor's gathering rays reach.
TEST(Radiosity, GatheringRaysSeeAnAreaLightAsAPointLight) {
  auto shadow_rays = [](const std::string& light) {
    const Scene scene = scene_from(
        "#version 3.7;\n"
        "global_settings { assumed_gamma 1 radiosity { count 20 recursion_limit 1 } }\n"
        "camera { location <0, 2, -1> look_at <0, 0, 1> }\n"
        "plane { y, 0 pigment { rgb 0.8 } finish { diffuse 0.8 } }\n"
        "plane { -y, -5 pigment { rgb 0.8 } finish { diffuse 0.8 } }\n"
        "light_source { <0, -1, 2>, rgb 1 " + light + " }\n");
    return render(scene, RenderOptions{16, 12}).rays;
  };
  const RayCounters point = shadow_rays("");
  const RayCounters area = shadow_rays("area_light x, z, 4, 4");
  EXPECT_GT(point.radiosity, 0u);
  EXPECT_EQ(area.radiosity, point.radiosity);
  EXPECT_GT(point.shadow, 0u);
  EXPECT_EQ(area.shadow, point.shadow);
}

TEST(Radiosity, PretraceFillsTheCacheAndImagesDoNotDependOnThreads) {
  const Scene scene = scene_from(
      "#version 3.7;\n"
      "global_settings { assumed_gamma 1 radiosity { count 30 error_bound 0.5 recursion_limit 2 nearest_count 3 "
      "pretrace_start 0.1 pretrace_end 0.02 } }\n"
      "camera { location <0, 1.5, -3.5> look_at <0, 1.2, 0> angle 70 }\n"
      "box { <-2, 0, -4>, <2, 3, 2> pigment { rgb 0.8 } finish { ambient 0 diffuse 0.8 } }\n"
      "sphere { <0.6, 0.5, 0>, 0.5 pigment { rgb <1, 0.2, 0.2> } finish { ambient 0 diffuse 0.8 } }\n"
      "light_source { <0, 2.9, -1>, rgb 1 }\n");
  RayCounters counters;
  const RadiosityRender radiosity(scene, 48, 36, counters);
  EXPECT_EQ(radiosity.passes(), 3);  // blocks of 0.1, 0.05, 0.025 of the image
  EXPECT_GT(radiosity.cache().size(), 20u);
  bool deeper = false;
  for (const IrradianceSample& s : radiosity.cache().samples()) deeper |= s.depth == 1;
  EXPECT_TRUE(deeper);

  const RenderOptions options{48, 36};
  const Film::Pixels one = render_same_on_one_and_two_threads(scene, options).pixels;
  // In the shadowed corner under the sphere there is light only from the walls.
  double lit = 0;
  for (const Color& c : one) lit += c.r;
  EXPECT_GT(lit / double(one.size()), 0.2);
}

}  // namespace
}  // namespace solidray
