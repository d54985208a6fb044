// Parsing of media blocks (in interiors, at scene level, declared), densities, the light
// modifiers media_interaction and media_attenuation, and how the builder gathers media.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "scene/parser.hpp"
#include "scene/parser_test_support.hpp"
#include "scene/scene.hpp"

namespace solidray {
namespace {

const Media& interior_media(const SceneDescription& d, std::size_t object = 0, std::size_t i = 0) {
  return *d.objects.at(object).interior->media.at(i);
}

TEST(MediaBlock, EveryItemWithPovRaysDefaults) {
  const auto d = parse("sphere { 0, 1 hollow interior { media { } } }");
  const Media& m = interior_media(d);
  EXPECT_EQ(m.method, 3);
  EXPECT_EQ(m.intervals, 1);
  EXPECT_EQ(m.samples_min, 10);  // POV-Ray's renders' default, not its documentation's 1
  EXPECT_EQ(m.samples_max, 10);
  EXPECT_EQ(m.confidence, 0.9);
  EXPECT_EQ(m.variance, 1.0 / 128);
  EXPECT_EQ(m.ratio, 0.9);
  EXPECT_EQ(m.jitter, 0);
  EXPECT_EQ(m.aa_threshold, 0.1);
  EXPECT_EQ(m.aa_level, 3);
  EXPECT_EQ(m.absorption, Color(0.0));
  EXPECT_EQ(m.emission, Color(0.0));
  EXPECT_EQ(m.scattering_type, ScatteringType::none);
  EXPECT_EQ(m.extinction, 1);
  EXPECT_TRUE(m.densities.empty());
  EXPECT_TRUE(d.warnings.empty());

  const auto e = parse(
      "sphere { 0, 1 hollow interior { ior 1.2 media { method 3 intervals 4 samples 3, 9 confidence 0.8 variance 0.01\n"
      "  ratio 0.7 jitter 0.5 aa_threshold 0.2 aa_level 5 absorption <0.1, 0.2, 0.3> emission 0.75\n"
      "  scattering { 5, rgb <0.1, 0.2, 0.3> eccentricity -0.4 extinction 0.25 } }\n"
      "  media { samples 7 scattering { 2 0.5 } } } }");
  const Media& a = interior_media(e);
  EXPECT_EQ(e.objects[0].interior->ior, 1.2);
  EXPECT_EQ(a.intervals, 4);
  EXPECT_EQ(a.samples_min, 3);
  EXPECT_EQ(a.samples_max, 9);
  EXPECT_EQ(a.confidence, 0.8);
  EXPECT_EQ(a.variance, 0.01);
  EXPECT_EQ(a.ratio, 0.7);
  EXPECT_EQ(a.jitter, 0.5);
  EXPECT_EQ(a.aa_threshold, 0.2);
  EXPECT_EQ(a.aa_level, 5);
  EXPECT_EQ(a.absorption, Color(0.1, 0.2, 0.3));
  EXPECT_EQ(a.emission, Color(0.75));
  EXPECT_EQ(a.scattering_type, ScatteringType::henyey_greenstein);
  EXPECT_EQ(a.scattering, Color(0.1, 0.2, 0.3));
  EXPECT_EQ(a.eccentricity, -0.4);
  EXPECT_EQ(a.extinction, 0.25);
  EXPECT_EQ(a.extinction_coefficient(), Color(0.1 + 0.025, 0.2 + 0.05, 0.3 + 0.075));
  const Media& b = interior_media(e, 0, 1);
  EXPECT_EQ(b.samples_min, 7);
  EXPECT_EQ(b.samples_max, 7);
  EXPECT_EQ(b.scattering_type, ScatteringType::mie_haze);
  EXPECT_TRUE(b.scatters());
}

TEST(MediaBlock, DeclaredMediaAndAtmosphere) {
  const auto d = parse(
      "#declare M = media { emission 0.5 density { spherical } }\n"
      "media { M absorption 0.1 }\n"
      "media { scattering { 1, 0.2 } }\n"
      "box { -1, 1 hollow interior { media { M } } }");
  ASSERT_EQ(d.media.size(), 2u);
  EXPECT_EQ(d.media[0].emission, Color(0.5));
  EXPECT_EQ(d.media[0].absorption, Color(0.1));
  EXPECT_EQ(d.media[0].densities.size(), 1u);
  EXPECT_EQ(d.media[1].scattering_type, ScatteringType::isotropic);
  EXPECT_EQ(interior_media(d).emission, Color(0.5));

  const auto m = parse(
      "#declare DM = density_map { [0 rgb 0] [1 rgb 0.5] }\n"
      "sphere { 0, 1 hollow interior { media { density { spherical density_map { DM } } } } }");
  EXPECT_NEAR(interior_media(m).density_at(Vec3(0.5, 0, 0)).r, 0.25, 1e-12);
}

TEST(MediaBlock, DensitiesArePatternsThroughTheirMaps) {
  const auto d = parse(
      "#declare D = density { gradient x }\n"
      "sphere { 0, 1 hollow interior { media {\n"
      "  density { spherical }\n"                                         // no map: the plain value
      "  density { bozo }\n"                                              // also bozo (its pigment map is colourful)
      "  density { gradient y color_map { [0 rgb 0] [1 rgb <1, 0, 0>] } }\n"
      "  density { planar density_map { [0 rgb 0] [0.5 rgb 0.2] [1 spherical] } }\n"
      "  density { checker density { rgb 0.25 } density { D } }\n"
      "  density { D scale 2 }\n"
      "} } }");
  const Media& m = interior_media(d);
  ASSERT_EQ(m.densities.size(), 6u);
  const Vec3 p(0.3, 0.2, 0.1);
  EXPECT_NEAR(m.densities[0].at(p).rgb.r, 1 - length(p), 1e-12);
  const Color bozo = m.densities[1].at(p).rgb;
  EXPECT_EQ(bozo.r, bozo.g);  // grey
  EXPECT_EQ(m.densities[2].at(p).rgb, Color(0.2, 0, 0));
  // planar at y = 0.2 is 0.8: 60 % of the way from the entry rgb 0.2 to spherical's 1 − |p|.
  EXPECT_NEAR(m.densities[3].at(p).rgb.g, 0.4 * 0.2 + 0.6 * (1 - length(p)), 1e-12);
  EXPECT_NEAR(m.densities[3].at(Vec3(0, 0.75, 0)).rgb.g, 0.1, 1e-12);  // planar 0.25: halfway 0 … 0.2
  // checker: the cell of <0.3, 0.2, 0.1> is the first entry, of <1.3, 0.2, 0.1> the second.
  EXPECT_EQ(m.densities[4].at(p).rgb, Color(0.25));
  EXPECT_NEAR(m.densities[4].at(Vec3(1.3, 0.2, 0.1)).rgb.r, 0.3, 1e-9);
  EXPECT_NEAR(m.densities[5].at(p).rgb.r, 0.15, 1e-12);
  // Several densities multiply.
  double product = 1;
  for (const Pigment& density : m.densities) product *= density.at(p).rgb.r;
  EXPECT_GT(product, 0);
  EXPECT_DOUBLE_EQ(m.density_at(p).r, product);
  EXPECT_EQ(m.density_at(p).g, 0);  // the third's green
}

TEST(MediaBlock, TransformationsMoveTheDensitiesBeforeThemAndMoveWithTheObject) {
  const auto d = parse(
      "sphere { 0, 1 hollow interior { media { density { gradient x } scale 2 density { gradient x } } }\n"
      "  translate <0.5, 0, 0> }");
  const Media& m = interior_media(d);
  // The first density: scaled by 2 then moved by 0.5 with the object; the second only moved.
  EXPECT_NEAR(m.densities[0].at(Vec3(1.1, 0, 0)).rgb.r, 0.3, 1e-12);
  EXPECT_NEAR(m.densities[1].at(Vec3(1.1, 0, 0)).rgb.r, 0.6, 1e-12);
}

TEST(MediaBlock, LightModifiers) {
  const auto d = parse(
      "light_source { 0, 1 }\n"
      "light_source { 0, 1 media_interaction off media_attenuation on }\n"
      "light_source { 0, 1 media_attenuation media_interaction 0 }");
  ASSERT_EQ(d.lights.size(), 3u);
  EXPECT_TRUE(d.lights[0].media_interaction);
  EXPECT_FALSE(d.lights[0].media_attenuation);
  EXPECT_FALSE(d.lights[1].media_interaction);
  EXPECT_TRUE(d.lights[1].media_attenuation);
  EXPECT_FALSE(d.lights[2].media_interaction);
  EXPECT_TRUE(d.lights[2].media_attenuation);
  EXPECT_TRUE(d.warnings.empty());
  const Scene s = build_scene(d);
  EXPECT_FALSE(s.lights[1].media_interaction);
  EXPECT_TRUE(s.lights[1].media_attenuation);
}

TEST(MediaBlock, BadInputIsAnErrorAtItsPlace) {
  const InputError method = parse_error("sphere { 0, 1 interior { media {\n  method 4 } } }");
  EXPECT_EQ(method.loc().line, 2u);
  EXPECT_TRUE(contains(method.what(), "media method must be 1, 2 or 3"));
  EXPECT_TRUE(contains(parse_error("media { scattering { 6, 1 } }").what(), "the scattering type must be"));
  EXPECT_TRUE(contains(parse_error("media { scattering { 5, 1 eccentricity 1 } }").what(), "eccentricity"));
  EXPECT_TRUE(contains(parse_error("media { samples 0 }").what(), "samples must be a whole number"));
  EXPECT_TRUE(contains(parse_error("media { intervals 100000 }").what(), "intervals"));
  EXPECT_TRUE(contains(parse_error("media { sphere { 0, 1 } }").what(), "expected '}'"));
  EXPECT_TRUE(contains(parse_error("media { density { spherical } ").what(), "media"));
  EXPECT_TRUE(contains(parse_error("#declare P = pigment { rgb 1 }\nmedia { P }").what(), "media identifier"));
}

TEST(MediaBlock, TheBuilderShowsMediaOnlyInHollowObjectsAndNotFromInsideSolids) {
  const Scene hollow = build_scene(parse("sphere { 0, 1 pigment { rgbt 1 } hollow interior { media { emission 1 } } }"));
  EXPECT_TRUE(hollow.any_media);
  const Scene solid = build_scene(parse("sphere { 0, 1 pigment { rgbt 1 } interior { media { emission 1 } } }"));
  EXPECT_FALSE(solid.any_media);
  ASSERT_FALSE(solid.warnings.empty());
  EXPECT_TRUE(contains(solid.warnings.back(), "not hollow"));
  const Scene none = build_scene(parse("sphere { 0, 1 }"));
  EXPECT_FALSE(none.any_media);
  // The camera (at the origin) inside a non-hollow plane: no media at all, as in POV-Ray.
  const Scene inside = build_scene(parse("media { emission 0.1 }\nplane { z, 5 }"));
  EXPECT_TRUE(inside.atmosphere.empty());
  EXPECT_FALSE(inside.any_media);
  const Scene outside = build_scene(parse("media { emission 0.1 }\nplane { z, 5 hollow }"));
  EXPECT_EQ(outside.atmosphere.size(), 1u);
  EXPECT_TRUE(outside.any_media);
}

}  // namespace
}  // namespace solidray
