// Photons stored in media (photons { media M, F }): where they are deposited, what they
// carry, and the light they scatter (render/photon_shooting.hpp, photon_map.hpp).

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "render/render_test_support.hpp"
#include "render/media.hpp"
#include "render/photon_map.hpp"
#include "render/photon_shooting.hpp"
#include "render/renderer.hpp"
#include "scene/parser.hpp"

namespace solidray {
namespace {

Scene scene_from(const std::string& text) { return build_scene(parse_scene_text("test.pov", text, ParseOptions{})); }

// A light above a mirror turned 45° about z, which sends its photons along +x through a
// hollow box of scattering media (x from 3 to 6, 1 across) whose surface lets them in.
std::string beam_scene(const std::string& light, const std::string& photons, const std::string& medium) {
  return "global_settings { photons { " + photons + " } }\n" + light +
         "box { <-2, -0.01, -2>, <2, 0, 2> rotate z*-45 pigment { rgb 0 } finish { diffuse 0 reflection 1 }\n"
         "  photons { target reflection on } }\n"
         "box { <3, -0.5, -0.5>, <6, 0.5, 0.5> hollow pigment { rgbt 1 } photons { refraction on }\n"
         "  interior { media { " + medium + " } } }\n";
}

const std::string parallel_light = "light_source { <0, 10, 0> rgb 1 parallel point_at 0 }\n";
const std::string isotropic = "scattering { 1, rgb 0.5 extinction 0 }";

Color light_at(const PhotonLighting& lighting, const Vec3& p, const Vec3& dir = Vec3(0, 0, 1)) {
  return media_photon_light(lighting.media_map, lighting.media_gather, p, dir, [](double) { return 1.0; });
}

double total_power(const PhotonMap& map) {
  double sum = 0;
  for (const Photon& ph : map.photons()) sum += ph.power[0];
  return sum;
}

TEST(MediaPhotons, AUniformFieldGivesTheLightsColour) {
  // A lattice of photons h apart, each carrying h³ (the slice of beam it stands for): the
  // density estimate in a sphere gives back 1, times the phase of the photons' direction.
  const double h = 0.02;
  std::vector<Photon> photons;
  for (int i = -20; i <= 20; ++i)
    for (int j = -20; j <= 20; ++j)
      for (int k = -20; k <= 20; ++k) {
        Photon ph;
        ph.position[0] = float(i * h), ph.position[1] = float(j * h), ph.position[2] = float(k * h);
        ph.direction[0] = 0, ph.direction[1] = -1, ph.direction[2] = 0;
        ph.power[0] = ph.power[1] = ph.power[2] = float(h * h * h);
        photons.push_back(ph);
      }
  const PhotonMap map(std::move(photons));
  PhotonGather gather;
  gather.radius = 8 * h;
  gather.gather_max = 1024;  // the flat filter: ~2100 in the sphere, so r is the farthest's
  const Color flat = media_photon_light(map, gather, Vec3(0.003, -0.011, 0.007), Vec3(0, 1, 0), [](double) { return 1.0; });
  EXPECT_NEAR(flat.r, 1.0, 0.05);
  // The phase sees cos θ between the photons' travel and the way to the eye: the ray looks
  // up (+y), so photons travelling down come straight at the eye (cos θ = 1).
  double seen = 0;
  media_photon_light(map, gather, Vec3(0, 0, 0), Vec3(0, 1, 0), [&seen](double c) {
    seen = c;
    return 1.0;
  });
  EXPECT_NEAR(seen, 1.0, 1e-6);
  const Color forward = media_photon_light(map, gather, Vec3(0, 0, 0), Vec3(0, 1, 0),
                                           [](double c) { return media_phase(ScatteringType::henyey_greenstein, 0.5, c); });
  const Color plain = media_photon_light(map, gather, Vec3(0, 0, 0), Vec3(0, 1, 0), [](double) { return 1.0; });
  EXPECT_NEAR(forward.r / plain.r, media_phase(ScatteringType::henyey_greenstein, 0.5, 1.0), 1e-4);
  // Far from every photon: nothing.
  EXPECT_EQ(media_photon_light(map, gather, Vec3(5, 5, 5), Vec3(0, 1, 0), [](double) { return 1.0; }).r, 0.0);
}

TEST(MediaPhotons, AParallelBeamStoresItsColourAlongThePath) {
  const PhotonLighting lighting = shoot_photons(scene_from(beam_scene(parallel_light, "spacing 0.05 media 100", isotropic)));
  ASSERT_GT(lighting.media_map.size(), 10000u);
  // All inside the box.
  for (const Photon& ph : lighting.media_map.photons()) {
    EXPECT_GE(ph.position[0], 3 - 1e-4);
    EXPECT_LE(ph.position[0], 6 + 1e-4);
    EXPECT_LE(std::abs(ph.position[1]), 0.5 + 1e-4);
  }
  // The beam's light, as the light would give it directly.
  for (const Vec3 p : {Vec3(3.6, 0, 0), Vec3(4.5, 0.1, -0.2), Vec3(5.4, -0.2, 0.1)})
    EXPECT_NEAR(light_at(lighting, p).r, 1.0, 0.05) << p.x;
  // What the photons carry sums to colour × cross-section × length (1 × 1 × 3).
  EXPECT_NEAR(total_power(lighting.media_map), 3.0, 0.1);
}

TEST(MediaPhotons, MaxStepsLimitsThePhotonsPerSegmentButNotTheirPower) {
  const PhotonLighting many = shoot_photons(scene_from(beam_scene(parallel_light, "spacing 0.05 media 100", isotropic)));
  const PhotonLighting few = shoot_photons(scene_from(beam_scene(parallel_light, "spacing 0.05 media 3", isotropic)));
  // About 400 photons enter the box (1 × 1 at 0.05 apart): 60 steps of 0.05 each, or 3.
  EXPECT_NEAR(double(many.media_map.size()) / double(few.media_map.size()), 20.0, 1.0);
  EXPECT_NEAR(total_power(few.media_map), total_power(many.media_map), 0.02 * total_power(many.media_map));
  // A factor of 2 spaces them twice as far apart: half as many.
  const PhotonLighting sparse =
      shoot_photons(scene_from(beam_scene(parallel_light, "spacing 0.05 media 100, 2", isotropic)));
  EXPECT_NEAR(double(many.media_map.size()) / double(sparse.media_map.size()), 2.0, 0.1);
}

TEST(MediaPhotons, ExtinctionDoesNotDimTheBeamAlongItsPath) {
  // POV-Ray's rule (photon_shooting.cpp): the camera's rays see the extinction, the photons not.
  const PhotonLighting clear = shoot_photons(scene_from(beam_scene(parallel_light, "spacing 0.05 media 100", isotropic)));
  const PhotonLighting dim = shoot_photons(
      scene_from(beam_scene(parallel_light, "spacing 0.05 media 100", "scattering { 1, rgb 0.5 }")));  // σ = 0.5
  for (const double x : {3.5, 4.5, 5.5})
    EXPECT_NEAR(light_at(dim, Vec3(x, 0, 0)).r / light_at(clear, Vec3(x, 0, 0)).r, 1.0, 1e-6) << x;
}

TEST(MediaPhotons, APointLightsBeamBrightensAlongTheSegment) {
  // POV-Ray's measured rule (photon_shooting.cpp): the light × path / the path where the
  // segment through the media began (the box's face, about 10 + 3 from the light).
  const PhotonLighting lighting =
      shoot_photons(scene_from(beam_scene("light_source { <0, 10, 0> rgb 1 }\n", "spacing 0.05 media 100", isotropic)));
  // Averaged over a few points across the beam (a single estimate of 100 photons is off by
  // up to about 5 %).
  for (const double x : {3.6, 4.5, 5.4}) {
    double sum = 0;
    int n = 0;
    for (double y = -0.2; y <= 0.21; y += 0.1)
      for (double z = -0.2; z <= 0.21; z += 0.1, ++n) sum += light_at(lighting, Vec3(x, y, z)).r;
    EXPECT_NEAR(sum / n, (10 + x) / 13, 0.04) << x;
  }
}

TEST(MediaPhotons, OnlyBouncedPhotonsInScatteringMediaAreStored) {
  // Without `media`, none.
  EXPECT_EQ(shoot_photons(scene_from(beam_scene(parallel_light, "spacing 0.05", isotropic))).media_map.size(), 0u);
  // A medium that only absorbs: none.
  EXPECT_EQ(shoot_photons(scene_from(beam_scene(parallel_light, "spacing 0.05 media 100", "absorption 0.5")))
                .media_map.size(),
            0u);
  // Straight from the light to a box whose surface does not refract photons: they end there.
  EXPECT_EQ(shoot_photons(scene_from("global_settings { photons { spacing 0.05 media 100 } }\n"
                                     "light_source { <3.5, 10, 0> rgb 1 }\n"
                                     "box { <2, -0.5, -0.5>, <5, 0.5, 0.5> hollow pigment { rgbt 1 }\n"
                                     "  photons { target } interior { media { " +
                                     isotropic + " } } }\n"))
                .media_map.size(),
            0u);
  // Through a surface that refracts them they count as bounced, and are stored.
  EXPECT_GT(shoot_photons(scene_from("global_settings { photons { spacing 0.05 media 100 } }\n"
                                     "light_source { <3.5, 10, 0> rgb 1 }\n"
                                     "box { <2, -0.5, -0.5>, <5, 0.5, 0.5> hollow pigment { rgbt 1 }\n"
                                     "  photons { target refraction on } interior { media { " +
                                     isotropic + " } } }\n"))
                .media_map.size(),
            1000u);
}

TEST(MediaPhotons, ImageDoesNotDependOnThreadsAndShowsTheBeam) {
  const std::string text = "camera { location <4.5, 0, -6> look_at <4.5, 0, 0> angle 45 }\n" +
                           beam_scene("light_source { <0, 10, 0> rgb 1 spotlight point_at 0 radius 5 falloff 5 }\n",
                                      "spacing 0.05 media 100", isotropic);
  const Scene scene = scene_from(text);
  RenderOptions options;
  options.width = 48;
  options.height = 36;
  const Film film = render_same_on_one_and_two_threads(scene, options);
  // The box's middle shows the beam (only the photons light it: the mirror is between).
  const Color centre = film.pixels[std::size_t(18 * 48 + 24)];
  EXPECT_GT(centre.r, 0.1);
}

TEST(MediaPhotons, ARefractingTargetInFogShadowsItOnlyFromInside) {
  // A spotlight through a glass ball (a refracting target) inside a fog box whose photons
  // refraction is off: the fog behind the ball is lit through the ball, filtered, as without
  // photons (POV-Ray's render; before, it was black). With the box's refraction on, the
  // photons aimed at the ball meet the box first and are dropped (photon_shooting.cpp), so
  // no photon is stored and the scene renders as without photons: POV-Ray 3.7's render of
  // this scene is the same in all three cases (0.3275 at this pixel in 16-bit linear; it
  // was black in solidray, whose photons went on through the box).
  auto scene = [](const std::string& global, const std::string& box_photons) {
    return scene_from("global_settings { " + global + " }\n"
                      "camera { location <3.5, 0, -10> look_at <3.5, 0, 0> angle 45 }\n"
                      "light_source { <-10, 0, 0> rgb 1 spotlight point_at 0 radius 3 falloff 3 }\n"
                      "sphere { <2, 0, 0>, 0.7 pigment { rgbf 1 } interior { ior 1.5 }\n"
                      "  photons { target refraction on collect off } }\n"
                      "box { <1, -0.8, -0.8>, <7, 0.8, 0.8> hollow pigment { rgbf 1 } " + box_photons + "\n"
                      "  interior { media { scattering { 1, rgb 0.2 extinction 0 } } } }\n");
  };
  RenderOptions options;
  options.width = 40;
  options.height = 30;
  const std::size_t behind = 15 * 40 + 30;  // the fog at x ≈ 5.5, behind the ball
  const Color with_photons = render(scene("photons { spacing 0.05 }", ""), options).film.pixels[behind];
  const Color without = render(scene("", ""), options).film.pixels[behind];
  EXPECT_GT(without.r, 0.05);
  EXPECT_NEAR(with_photons.r, without.r, 1e-6);
  const Color refracting_box =
      render(scene("photons { spacing 0.05 }", "photons { refraction on }"), options).film.pixels[behind];
  EXPECT_NEAR(refracting_box.r, without.r, 1e-6);
}

}  // namespace
}  // namespace solidray
