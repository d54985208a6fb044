// The photon map's kd-tree against a brute-force search, its density estimate on uniform
// fields, and photon shooting: what lands where (a glass ball's focus, no photons from
// direct light), independent of threads.
#include "render/photon_map.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <string>

#include "render/photon_shooting.hpp"
#include "render/render_test_support.hpp"
#include "render/renderer.hpp"
#include "scene/parser.hpp"

namespace solidray {
namespace {

Scene scene_from(const std::string& text) { return build_scene(parse_scene_text("test.pov", text, ParseOptions{})); }

Photon photon_at(const Vec3& p, const Vec3& dir = Vec3(0, -1, 0), double power = 1) {
  Photon ph;
  ph.position[0] = float(p.x), ph.position[1] = float(p.y), ph.position[2] = float(p.z);
  ph.direction[0] = float(dir.x), ph.direction[1] = float(dir.y), ph.direction[2] = float(dir.z);
  ph.power[0] = ph.power[1] = ph.power[2] = float(power);
  return ph;
}

Vec3 position_of(const Photon& ph) { return Vec3(ph.position[0], ph.position[1], ph.position[2]); }

TEST(PhotonMap, NearestAgreesWithBruteForce) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Photon> photons;
  for (int i = 0; i < 3000; ++i) photons.push_back(photon_at(Vec3(u(rng), 0.3 * u(rng), u(rng))));
  // Some photons on exactly the same spot: ties must not confuse the tree.
  for (int i = 0; i < 20; ++i) photons.push_back(photon_at(Vec3(0.25, 0, 0.25)));
  const PhotonMap map(photons);
  ASSERT_EQ(map.size(), photons.size());
  PhotonMap::Neighbours found;
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 p(u(rng), 0.3 * u(rng), u(rng));
    const double radius = 0.05 + 0.2 * (u(rng) + 1);
    const int count = 1 + trial % 150;
    double farthest2 = 0;
    const int n = map.nearest(p, radius, count, found, farthest2);
    // Brute force: every distance within the radius, sorted.
    std::vector<double> d2;
    for (const Photon& ph : map.photons())
      if (length_squared(position_of(ph) - p) < radius * radius) d2.push_back(length_squared(position_of(ph) - p));
    std::sort(d2.begin(), d2.end());
    ASSERT_EQ(n, std::min<int>(count, int(d2.size()))) << trial;
    std::vector<double> got;
    for (int i = 0; i < n; ++i)
      got.push_back(length_squared(position_of(map.photons()[found[std::size_t(i)].index]) - p));
    std::sort(got.begin(), got.end());
    for (int i = 0; i < n; ++i) EXPECT_NEAR(got[std::size_t(i)], d2[std::size_t(i)], 1e-6) << trial;
    if (n > 0) { EXPECT_NEAR(farthest2, got.back(), 1e-6); }
    // within() is the brute-force list.
    EXPECT_EQ(map.within(p, radius).size(), d2.size());
  }
}

TEST(PhotonMap, EmptyAndSingleMaps) {
  PhotonMap::Neighbours found;
  double farthest2 = 1;
  EXPECT_EQ(PhotonMap().nearest(Vec3(0, 0, 0), 1, 10, found, farthest2), 0);
  EXPECT_EQ(farthest2, 0);
  const PhotonMap one({photon_at(Vec3(0.5, 0, 0))});
  EXPECT_EQ(one.nearest(Vec3(0, 0, 0), 1, 10, found, farthest2), 1);
  EXPECT_NEAR(farthest2, 0.25, 1e-7);
  EXPECT_EQ(one.nearest(Vec3(0, 0, 0), 0.4, 10, found, farthest2), 0);
  EXPECT_EQ(photon_irradiance(PhotonMap(), PhotonGather{}, Vec3(0, 0, 0), Vec3(0, 1, 0), 1).r, 0.0);
}

// A square grid of photons `s` apart, each with power s² (the patch it stands for): the
// estimate is the light's colour, 1, times cos^brilliance of the photons' direction.
PhotonMap uniform_field(double s, const Vec3& dir) {
  std::vector<Photon> photons;
  for (int i = -100; i <= 100; ++i)
    for (int j = -100; j <= 100; ++j) photons.push_back(photon_at(Vec3(i * s, 0, j * s), dir, s * s));
  return PhotonMap(std::move(photons));
}

TEST(PhotonMap, UniformFieldGivesTheLightsColour) {
  const double s = 0.01;
  const PhotonMap straight = uniform_field(s, Vec3(0, -1, 0));
  PhotonGather gather;
  gather.radius = 10.5 * s;  // about 350 photons: the lattice's edge effects stay near 1 %
  gather.gather_max = 1000;
  for (const Vec3 p : {Vec3(0, 0, 0), Vec3(0.123, 0, -0.31), Vec3(0.5, 0, 0.5)}) {
    const Color e = photon_irradiance(straight, gather, p, Vec3(0, 1, 0), 1);
    EXPECT_NEAR(e.r, 1.0, 0.03) << p.x << " " << p.z;
  }
  // Tilted photons: cos θ per photon, cos^b with brilliance b. The grid's power is per
  // patch, the field's cos would be in the patch; here only the gather's factor counts.
  const double c = std::cos(0.5);
  const PhotonMap tilted = uniform_field(s, Vec3(std::sin(0.5), -c, 0));
  const Color e1 = photon_irradiance(tilted, gather, Vec3(0, 0, 0), Vec3(0, 1, 0), 1);
  const Color e3 = photon_irradiance(tilted, gather, Vec3(0, 0, 0), Vec3(0, 1, 0), 3);
  EXPECT_NEAR(e3.r / e1.r, c * c, 1e-4);
  // Photons that arrive from behind the surface add nothing.
  EXPECT_EQ(photon_irradiance(straight, gather, Vec3(0, 0, 0), Vec3(0, -1, 0), 1).r, 0.0);
  // Far from every photon: nothing, even after expanding the radius.
  EXPECT_EQ(photon_irradiance(straight, gather, Vec3(5, 0, 5), Vec3(0, 1, 0), 1).r, 0.0);
}

TEST(PhotonMap, TooFewPhotonsExpandTheRadius) {
  // A sparse field (spacing 0.1) gathered with a radius that holds about 3 photons: the
  // estimate looks wider until gather_min are found and still measures the field.
  const PhotonMap sparse = uniform_field(0.1, Vec3(0, -1, 0));
  PhotonGather gather;
  gather.radius = 0.1;
  gather.gather_min = 10;
  gather.expand_min = 1000;  // always keep the wider search
  EXPECT_NEAR(photon_irradiance(sparse, gather, Vec3(0.01, 0, 0.02), Vec3(0, 1, 0), 1).r, 1.0, 0.15);
}

// A glass ball (ior 1.5, radius 1 at y = 2) under a far light, behind an opaque screen at
// y = 3.5 with a hole of radius 0.25 over the ball's centre: the paraxial focus of a ball
// lens lies n·R / (2(n − 1)) = 1.5 from its centre, at y = 0.5 (the hole keeps the rays
// paraxial: the ball's spherical aberration brings its rim's rays to the axis much nearer).
std::string glass_ball(double floor_y, const std::string& extra = "") {
  return "global_settings { photons { spacing 0.006 jitter 0 } }\n"
         "camera { location <0, 6, -6> look_at 0 }\n"
         "light_source { <0, 1000, 0> rgb 1 }\n"
         "difference { box { <-3, 3.5, -3>, <3, 3.6, 3> } cylinder { <0, 3, 0>, <0, 4, 0>, 0.25 } pigment { rgb 1 } }\n"
         "sphere { <0, 2, 0>, 1 pigment { rgbf 1 } finish { ambient 0 diffuse 0 } interior { ior 1.5 }\n"
         "  photons { target refraction on reflection off collect off } " +
         extra +
         "}\n"
         "plane { y, " +
         std::to_string(floor_y) + " pigment { rgb 1 } }\n";
}

// The root-mean-square distance from the axis of the photons stored on the floor.
double rms_spread(const PhotonLighting& lighting) {
  double sum = 0;
  for (const Photon& ph : lighting.map.photons())
    sum += ph.position[0] * ph.position[0] + ph.position[2] * ph.position[2];
  return std::sqrt(sum / double(lighting.map.size()));
}

TEST(PhotonShooting, GlassBallFocusesNearItsFocalPoint) {
  const double floors[] = {1.0, 0.8, 0.6, 0.5, 0.4, 0.2, 0.0};
  std::vector<double> spread;
  for (const double y : floors) {
    const Scene scene = scene_from(glass_ball(y));
    const PhotonLighting lighting = shoot_photons(scene);
    ASSERT_GT(lighting.map.size(), 1000u);
    for (const Photon& ph : lighting.map.photons()) ASSERT_NEAR(ph.position[1], y, 1e-4);
    spread.push_back(rms_spread(lighting));
  }
  // The tightest spot is at the focus, y = 0.5 (the next floors are 0.1 away).
  const std::size_t tightest = std::size_t(std::min_element(spread.begin(), spread.end()) - spread.begin());
  EXPECT_EQ(floors[tightest], 0.5) << spread[tightest];
  EXPECT_LT(spread[3], 0.01);
  // A thin lens at the ball's centre: the beam through the hole (rms radius 0.25/√2) narrows
  // linearly to the focus 1.5 below and widens past it.
  for (std::size_t i = 0; i < spread.size(); ++i)
    EXPECT_NEAR(spread[i], 0.25 / std::sqrt(2.0) * std::abs(floors[i] - 0.5) / 1.5, 0.01) << floors[i];
}

// Two clear balls one behind the other from the light: `upper` and `lower` say which are
// targets (the other still refracts the photons that reach it).
std::string stacked_balls(bool upper, bool lower) {
  auto ball = [](const char* centre, bool target) {
    return std::string("sphere { ") + centre +
           ", 0.5 pigment { rgbf 1 } interior { ior 1.5 } photons { " + (target ? "target " : "") +
           "refraction on collect off } }\n";
  };
  return "global_settings { photons { spacing 0.02 } }\n"
         "light_source { <0, 10, 0> rgb 1 }\n" +
         ball("<0, 4, 0>", upper) + ball("<0, 2.5, 0>", lower) + "plane { y, 0 pigment { rgb 1 } }\n";
}

double stored_power(const PhotonLighting& lighting) {
  double sum = 0;
  for (const Photon& ph : lighting.map.photons()) sum += ph.power[0];
  return sum;
}

// A photon aimed at a target goes on only where it meets that target first (POV-Ray's rule):
// the lower ball's directions all meet the upper ball first, so shooting at both stores the
// same photons as shooting at the upper one alone (it stored both sets before: the shared
// directions carried twice the light), and shooting at the lower one alone stores none.
TEST(PhotonShooting, PhotonsAimedAtATargetBehindAnotherObjectAreDropped) {
  const PhotonLighting both = shoot_photons(scene_from(stacked_balls(true, true)));
  const PhotonLighting upper = shoot_photons(scene_from(stacked_balls(true, false)));
  const PhotonLighting lower = shoot_photons(scene_from(stacked_balls(false, true)));
  ASSERT_GT(upper.map.size(), 1000u);
  EXPECT_EQ(both.map.size(), upper.map.size());
  EXPECT_DOUBLE_EQ(stored_power(both), stored_power(upper));
  EXPECT_EQ(lower.map.size(), 0u);
}

// A dispersive ball splits every photon into its bands, each tinted by its colour: N times
// the photons with (about) the same power, violet bands focused above the nominal focus and
// red ones below it, so the floor at the nominal focus has its tightest spot in green.
TEST(PhotonShooting, DispersiveBallSplitsPhotonsIntoBands) {
  const PhotonLighting plain = shoot_photons(scene_from(glass_ball(0.5)));
  std::string text = glass_ball(0.5);
  text.replace(text.find("ior 1.5 }"), 9, "ior 1.5 dispersion 1.3 dispersion_samples 5 }");
  const PhotonLighting dispersed = shoot_photons(scene_from(text));
  ASSERT_GT(plain.map.size(), 1000u);
  EXPECT_EQ(dispersed.map.size(), 5 * plain.map.size());
  auto total = [](const PhotonLighting& l, int c) {
    double sum = 0;
    for (const Photon& ph : l.map.photons()) sum += ph.power[c];
    return sum;
  };
  const double whites[] = {0.9938, 1.0, 0.9962};  // the bands' tints sum to this
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(total(dispersed, c) / total(plain, c), whites[c], 0.01) << c;
  auto spread = [](const PhotonLighting& l, int c) {
    double sum = 0, weight = 0;
    for (const Photon& ph : l.map.photons()) {
      sum += ph.power[c] * (ph.position[0] * ph.position[0] + ph.position[2] * ph.position[2]);
      weight += ph.power[c];
    }
    return std::sqrt(sum / weight);
  };
  EXPECT_LT(spread(dispersed, 1), 0.7 * spread(dispersed, 0));
  EXPECT_LT(spread(dispersed, 1), 0.7 * spread(dispersed, 2));
  EXPECT_GT(spread(dispersed, 1), rms_spread(plain));
}

TEST(PhotonShooting, DirectLightStoresNoPhotons) {
  // A target that neither reflects nor refracts photons: they end at its surface, and the
  // floor gets none (its direct light is the shadow rays' business).
  const Scene scene = scene_from(
      "global_settings { photons { spacing 0.05 } }\n"
      "light_source { <0, 10, 0> rgb 1 }\n"
      "sphere { <0, 2, 0>, 1 pigment { rgb 1 } photons { target } }\n"
      "plane { y, 0 pigment { rgb 1 } }\n");
  const PhotonLighting lighting = shoot_photons(scene);
  EXPECT_GT(lighting.shot, 100u);
  EXPECT_EQ(lighting.map.size(), 0u);
}

TEST(PhotonShooting, LightSwitchesAndCollectOffStorePhotonsOnlyWhereAsked) {
  const std::string ball = glass_ball(0.5, "");
  EXPECT_GT(shoot_photons(scene_from(ball)).map.size(), 0u);
  // The light refracts no photons.
  std::string no_refraction = ball;
  no_refraction.replace(no_refraction.find("rgb 1 }"), 7, "rgb 1 photons { refraction off } }");
  EXPECT_EQ(shoot_photons(scene_from(no_refraction)).map.size(), 0u);
  // The floor collects none.
  std::string no_collect = ball;
  no_collect.replace(no_collect.rfind("pigment"), 7, "photons { collect off } pigment");
  EXPECT_EQ(shoot_photons(scene_from(no_collect)).map.size(), 0u);
}

TEST(PhotonShooting, CountChoosesTheSpacing) {
  std::string ball = glass_ball(0.5);
  ball.replace(ball.find("spacing 0.006"), 13, "count 5000");
  const PhotonLighting lighting = shoot_photons(scene_from(ball));
  EXPECT_GT(lighting.shot, 4000u);
  EXPECT_LT(lighting.shot, 6000u);
}

TEST(PhotonShooting, ATinySpacingIsBounded) {
  // A spacing that would shoot 10¹³ photons: raised so that at most 5 million leave. (The
  // target is no_image, which photons do not meet: they all fly off, cheaply.)
  const PhotonLighting lighting = shoot_photons(scene_from(
      "global_settings { photons { spacing 1e-6 } }\n"
      "light_source { <0, 10, 0> rgb 1 }\n"
      "sphere { 0, 1 pigment { rgbf 1 } interior { ior 1.5 } photons { target refraction on } no_image }\n"));
  EXPECT_LE(lighting.shot, 5'100'000u);
  EXPECT_GT(lighting.shot, 4'000'000u);
  EXPECT_EQ(lighting.map.size(), 0u);
}

TEST(PhotonShooting, MapAndImageDoNotDependOnThreads) {
  const Scene scene = scene_from(
      "global_settings { photons { count 20000 } }\n"
      "camera { location <0, 6, -6> look_at 0 }\n"
      "light_source { <2, 10, 1> rgb 1 }\n"
      "sphere { <0, 2, 0>, 1 pigment { rgbf 1 } finish { reflection 0.1 } interior { ior 1.5 }\n"
      "  photons { target refraction on reflection on collect off } }\n"
      "plane { y, 0 pigment { checker rgb 1 rgb 0.5 } }\n");
  RenderOptions options;
  options.width = 64;
  options.height = 48;
  const Film film = render_same_on_one_and_two_threads(scene, options);
  // The caustic is there: under the ball the floor is brighter than where the ball's full
  // shadow would leave it.
  double brightest = 0;
  for (const auto& c : film.pixels) brightest = std::max(brightest, double(c.r));
  EXPECT_GT(brightest, 1.0);
}

}  // namespace
}  // namespace solidray
