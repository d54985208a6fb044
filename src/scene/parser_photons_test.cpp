// Parsing of the photons blocks: global_settings { photons { … } }, an object's
// photons { target … } (and how the builder turns it into shape flags and targets), and a
// light's photons { … }.
#include <gtest/gtest.h>

#include <string>

#include "scene/parser.hpp"
#include "scene/parser_test_support.hpp"
#include "scene/photon_target_flag.hpp"
#include "scene/scene.hpp"

namespace solidray {
namespace {

TEST(PhotonSettings, DefaultsAndEverySetting) {
  EXPECT_FALSE(parse("global_settings { assumed_gamma 1 }").photons);
  const auto d = parse("global_settings { photons { spacing 0.05 } }");
  ASSERT_TRUE(d.photons);
  const PhotonSettings& p = *d.photons;
  EXPECT_EQ(p.spacing, 0.05);
  EXPECT_EQ(p.count, 0);
  EXPECT_EQ(p.gather_min, 20);
  EXPECT_EQ(p.gather_max, 100);
  EXPECT_EQ(p.jitter, 0.4);
  EXPECT_EQ(p.max_trace_level, -1);
  EXPECT_EQ(p.expand_increase, 0.2);
  EXPECT_EQ(p.expand_min, 40);
  EXPECT_EQ(p.radius, 0.0);
  EXPECT_TRUE(d.warnings.empty());

  const auto all = parse(
      "global_settings { photons { count 20000 gather 10, 50 jitter 0.2 max_trace_level 7 adc_bailout 0.02\n"
      "  expand_thresholds 0.3, 25 radius 0.4, 2 autostop 0.5 media 100, 2 save_file \"x.ph\" } }");
  const PhotonSettings& q = *all.photons;
  EXPECT_EQ(q.count, 20000);
  EXPECT_EQ(q.spacing, 0.0);
  EXPECT_EQ(q.gather_min, 10);
  EXPECT_EQ(q.gather_max, 50);
  EXPECT_EQ(q.jitter, 0.2);
  EXPECT_EQ(q.max_trace_level, 7);
  EXPECT_EQ(q.adc_bailout, 0.02);
  EXPECT_EQ(q.expand_increase, 0.3);
  EXPECT_EQ(q.expand_min, 25);
  EXPECT_EQ(q.radius, 0.4);
  EXPECT_EQ(q.radius_multiplier, 2.0);
  EXPECT_EQ(q.media_steps, 100);
  EXPECT_EQ(q.media_factor, 2.0);
  // autostop and save_file are read and not used: one warning each; media is used.
  EXPECT_EQ(warnings_with(all, "photons 'autostop' is read but not used"), 1u);
  EXPECT_EQ(warnings_with(all, "photons 'media' is read but not used"), 0u);
  EXPECT_EQ(warnings_with(all, "photons 'save_file' is read but not used"), 1u);
  // radius with parts left out.
  EXPECT_EQ(parse("global_settings { photons { count 9 radius , 0.5 } }").photons->radius_multiplier, 0.5);
  const PhotonSettings media = *parse("global_settings { photons { count 9 radius 1, 2, 0.3, 4 media 5 } }").photons;
  EXPECT_EQ(media.media_radius, 0.3);
  EXPECT_EQ(media.media_radius_multiplier, 4.0);
  EXPECT_EQ(media.media_steps, 5);
  EXPECT_EQ(media.media_factor, 1.0);
  EXPECT_EQ(parse("global_settings { photons { count 9 media 0 } }").photons->media_steps, 0);
}

TEST(PhotonSettings, BadValuesAreErrors) {
  EXPECT_TRUE(contains(parse_error("global_settings { photons { gather 20, 100 } }").what(),
                       "global photons need 'spacing' or 'count'"));
  const InputError spacing = parse_error("global_settings {\n  photons { spacing 0 } }");
  EXPECT_EQ(spacing.loc().line, 2u);
  EXPECT_EQ(spacing.loc().column, 21u);
  EXPECT_TRUE(contains(spacing.what(), "photons spacing must be positive, not 0")) << spacing.what();
  EXPECT_TRUE(contains(parse_error("global_settings { photons { count 10 gather 50, 10 } }").what(),
                       "photons gather maximum (10) is below its minimum (50)"));
  EXPECT_TRUE(contains(parse_error("global_settings { photons { count 10 sphere } }").what(), "expected '}'"));
  const InputError factor = parse_error("global_settings {\n  photons { count 10 media 100, 0 } }");
  EXPECT_EQ(factor.loc().line, 2u);
  EXPECT_EQ(factor.loc().column, 33u);
  EXPECT_TRUE(contains(factor.what(), "photons media spacing factor must be positive, not 0")) << factor.what();
  EXPECT_TRUE(contains(parse_error("sphere { 0, 1 photons { target 0 } }").what(),
                       "photons target spacing multiplier must be positive"));
  EXPECT_TRUE(contains(parse_error("sphere { 0, 1 photons { bogus } }").what(), "bogus"));
  EXPECT_TRUE(contains(parse_error("light_source { 0, 1 photons { target } }").what(), "in a light's photons"));
}

TEST(ObjectPhotons, BlockFlagsTargetsAndInheritance) {
  const auto d = parse(
      "sphere { 0, 1 photons { target 0.5 reflection on refraction off collect off } }\n"
      "sphere { 0, 1 photons { target refraction } }\n"
      "sphere { 0, 1 no_shadow }\n"
      "sphere { 0, 1 no_shadow photons { pass_through off } }\n"
      "union { sphere { 0, 1 } sphere { 1, 1 } photons { target refraction on } translate 5*x }\n"
      "light_source { 0, 1 photons { reflection off area_light } }\n");
  ASSERT_EQ(d.objects.size(), 5u);
  const ObjectPhotons& a = *d.objects[0].photons;
  EXPECT_TRUE(a.target);
  EXPECT_EQ(a.spacing_multiplier, 0.5);
  EXPECT_TRUE(a.reflection);
  EXPECT_FALSE(a.refraction);
  EXPECT_FALSE(a.collect);
  EXPECT_TRUE(d.objects[1].photons->refraction);
  ASSERT_EQ(d.lights.size(), 1u);
  EXPECT_FALSE(d.lights[0].photon_reflection);
  EXPECT_TRUE(d.lights[0].photon_refraction);
  EXPECT_EQ(warnings_with(d, "photons 'area_light' is read but not used"), 1u);

  const Scene s = build_scene(d);
  namespace f = photon_flags;
  ASSERT_EQ(s.shapes.size(), 5u);
  EXPECT_EQ(s.shapes[0]->attributes.photons, f::reflection | f::target);
  EXPECT_EQ(s.shapes[1]->attributes.photons, f::collect | f::refraction | f::target);
  EXPECT_EQ(s.shapes[2]->attributes.photons, f::collect | f::pass_through);  // no_shadow: POV-Ray's rule
  EXPECT_EQ(s.shapes[3]->attributes.photons, f::collect);
  // The targets: each object's world bounding sphere, in scene order (a union's around it all).
  ASSERT_EQ(s.photon_targets.size(), 3u);
  EXPECT_EQ(s.photon_targets[0].spacing_multiplier, 0.5);
  EXPECT_NEAR(s.photon_targets[0].radius, std::sqrt(3.0), 1e-6);
  EXPECT_NEAR(s.photon_targets[2].centre.x, 5.5, 1e-6);
  EXPECT_FALSE(s.lights[0].photon_reflection);
}

TEST(ObjectPhotons, CsgChildrenTakeTheirParentsBlock) {
  const Scene s = build_scene(parse("union { sphere { 0, 1 } sphere { 1, 1 } photons { refraction on collect off } }"));
  ASSERT_EQ(s.shapes.size(), 1u);
  EXPECT_EQ(s.shapes[0]->attributes.photons, photon_flags::refraction);
}

TEST(ObjectPhotons, AnInfinitePlaneIsNoTarget) {
  const auto d = parse("plane { y, 0 photons { target reflection on } }");
  const Scene s = build_scene(d);
  EXPECT_TRUE(s.photon_targets.empty());
  bool warned = false;
  for (const std::string& w : s.warnings) warned |= contains(w, "photons are not shot at an infinite object");
  EXPECT_TRUE(warned);
}

}  // namespace
}  // namespace solidray
