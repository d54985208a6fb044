// Parsing of global_settings { radiosity { … } }, rad_def.inc's Rad_Settings, and the object
// modifiers no_radiosity and radiosity { importance }.
#include <gtest/gtest.h>

#include <string>

#include "scene/parser.hpp"
#include "scene/parser_test_support.hpp"
#include "scene/scene.hpp"

namespace solidray {
namespace {

TEST(RadiositySettings, AbsentIsOffAnEmptyBlockHasPovRaysDefaults) {
  EXPECT_FALSE(parse("global_settings { assumed_gamma 1 }").radiosity);
  const auto d = parse("global_settings { radiosity { } }");
  ASSERT_TRUE(d.radiosity);
  const RadiositySettings& r = *d.radiosity;
  EXPECT_EQ(r.adc_bailout, 0.01);
  EXPECT_FALSE(r.always_sample);
  EXPECT_EQ(r.brightness, 1.0);
  EXPECT_EQ(r.count, 35);
  EXPECT_EQ(r.error_bound, 1.8);
  EXPECT_EQ(r.gray_threshold, 0.0);
  EXPECT_EQ(r.low_error_factor, 0.5);
  EXPECT_LE(r.max_sample, 0.0);
  EXPECT_EQ(r.maximum_reuse, 0.2);
  EXPECT_EQ(r.minimum_reuse, 0.015);
  EXPECT_EQ(r.nearest_count, 5);
  EXPECT_FALSE(r.normal);
  EXPECT_FALSE(r.media);
  EXPECT_EQ(r.pretrace_start, 0.08);
  EXPECT_EQ(r.pretrace_end, 0.04);
  EXPECT_EQ(r.recursion_limit, 2);
  EXPECT_FALSE(r.subsurface);
  EXPECT_TRUE(d.warnings.empty());
}

TEST(RadiositySettings, EveryItem) {
  const auto d = parse(
      "global_settings { radiosity {\n"
      "  adc_bailout 0.005 always_sample off brightness 1.5 count 120, 4000 error_bound 0.3\n"
      "  gray_threshold 0.25 low_error_factor 0.8 max_sample 2 maximum_reuse 0.3 minimum_reuse 0.01\n"
      "  nearest_count 7, 12 normal on media off pretrace_start 0.1 pretrace_end 0.01 recursion_limit 3\n"
      "  subsurface off\n"
      "} }\n"
      "global_settings { radiosity { count 99 } }\n");  // a second block changes the first
  ASSERT_TRUE(d.radiosity);
  const RadiositySettings& r = *d.radiosity;
  EXPECT_EQ(r.adc_bailout, 0.005);
  EXPECT_EQ(r.brightness, 1.5);
  EXPECT_EQ(r.count, 99);
  EXPECT_EQ(r.count_pool, 4000);
  EXPECT_EQ(r.error_bound, 0.3);
  EXPECT_EQ(r.gray_threshold, 0.25);
  EXPECT_EQ(r.low_error_factor, 0.8);
  EXPECT_EQ(r.max_sample, 2);
  EXPECT_EQ(r.maximum_reuse, 0.3);
  EXPECT_EQ(r.minimum_reuse, 0.01);
  EXPECT_EQ(r.nearest_count, 7);
  EXPECT_EQ(r.nearest_count_max, 12);
  EXPECT_TRUE(r.normal);
  EXPECT_EQ(r.pretrace_start, 0.1);
  EXPECT_EQ(r.pretrace_end, 0.01);
  EXPECT_EQ(r.recursion_limit, 3);
  // What is read but not used warns once each: adc_bailout, count's pool, nearest_count's maximum.
  EXPECT_EQ(warnings_with(d, "radiosity 'adc_bailout' is read but not used"), 1u);
  EXPECT_EQ(warnings_with(d, "radiosity 'count' is read but not used"), 1u);
  EXPECT_EQ(warnings_with(d, "radiosity 'nearest_count' is read but not used"), 1u);
  EXPECT_EQ(d.warnings.size(), 3u);
}

TEST(RadiositySettings, RadDefIncludeAndItsMacro) {
  const auto d = parse(
      "#include \"rad_def.inc\"\n"
      "global_settings { radiosity { Rad_Settings(Radiosity_Normal, on, off) } }\n");
  ASSERT_TRUE(d.radiosity);
  EXPECT_EQ(d.radiosity->count, 200);
  EXPECT_EQ(d.radiosity->nearest_count, 7);
  EXPECT_EQ(d.radiosity->error_bound, 0.3);
  EXPECT_EQ(d.radiosity->recursion_limit, 1);
  EXPECT_EQ(d.radiosity->low_error_factor, 0.75);
  EXPECT_EQ(d.radiosity->pretrace_end, 0.01);
  EXPECT_EQ(d.radiosity->minimum_reuse, 0.017);
  EXPECT_TRUE(d.radiosity->normal);
}

TEST(RadiositySettings, ReuseBoundsFollowPovRaysRules) {
  const auto one = parse("global_settings { radiosity { minimum_reuse 0.15 } }");
  EXPECT_EQ(one.radiosity->maximum_reuse, 0.3);  // raised to twice the minimum
  EXPECT_EQ(warnings_with(one, "more than half maximum_reuse"), 1u);
  const auto other = parse("global_settings { radiosity { maximum_reuse 0.02 } }");
  EXPECT_EQ(other.radiosity->minimum_reuse, 0.01);  // lowered to half the maximum
  const auto both = parse("global_settings { radiosity { minimum_reuse 0.15 maximum_reuse 0.2 } }");
  EXPECT_EQ(both.radiosity->minimum_reuse, 0.15);  // both given: warned, kept
  EXPECT_EQ(both.radiosity->maximum_reuse, 0.2);
  EXPECT_EQ(warnings_with(both, "more than half maximum_reuse"), 1u);
  const InputError crossed = parse_error("global_settings { radiosity { minimum_reuse 0.3 maximum_reuse 0.2 } }");
  EXPECT_TRUE(contains(crossed.what(), "minimum_reuse (0.3) must be below maximum_reuse (0.2)")) << crossed.what();
}

TEST(RadiositySettings, BadValuesAreErrorsAtTheValue) {
  const InputError count = parse_error("global_settings {\n  radiosity { count 0 } }");
  EXPECT_EQ(count.loc().line, 2u);
  EXPECT_EQ(count.loc().column, 21u);
  EXPECT_TRUE(contains(count.what(), "radiosity count must be 1 to 10000, not 0")) << count.what();
  EXPECT_TRUE(contains(parse_error("global_settings { radiosity { recursion_limit 21 } }").what(),
                       "radiosity recursion_limit must be 1 to 20, not 21"));
  EXPECT_TRUE(contains(parse_error("global_settings { radiosity { nearest_count 0 } }").what(),
                       "radiosity nearest_count must be 1 to 20"));
  EXPECT_TRUE(contains(parse_error("global_settings { radiosity { error_bound -1 } }").what(),
                       "radiosity error_bound must be positive"));
  EXPECT_TRUE(contains(parse_error("global_settings { radiosity { gray_threshold 2 } }").what(),
                       "radiosity gray_threshold must be in [0, 1]"));
  EXPECT_TRUE(contains(parse_error("global_settings { radiosity { pretrace_end 0 } }").what(),
                       "radiosity pretrace_end must be in (0, 1]"));
  EXPECT_TRUE(contains(parse_error("global_settings { radiosity { sphere { 0, 1 } } }").what(), "expected '}'"));
  EXPECT_TRUE(contains(parse_error("global_settings { radiosity { cuont 3 } }").what(), "cuont"));
  EXPECT_TRUE(contains(parse_error("global_settings { radiosity { count 3 ").what(), "expected"));
}

TEST(RadiositySettings, ObjectModifiers) {
  const auto d = parse(
      "sphere { 0, 1 no_radiosity }\n"
      "sphere { 0, 1 radiosity { importance 0.5 } }\n"
      "sphere { 0, 1 radiosity { importance 0.25 } }\n"
      "union { sphere { 0, 1 } sphere { x, 1 } no_radiosity }\n");
  ASSERT_EQ(d.objects.size(), 4u);
  EXPECT_TRUE(d.objects[0].no_radiosity);
  EXPECT_FALSE(d.objects[1].no_radiosity);
  EXPECT_TRUE(d.objects[3].no_radiosity);
  EXPECT_EQ(warnings_with(d, "radiosity 'importance' is read but not used"), 1u);
  EXPECT_EQ(d.warnings.size(), 1u);
  EXPECT_TRUE(contains(parse_error("sphere { 0, 1 radiosity { importance 0 } }").what(),
                       "radiosity importance must be in (0, 1]"));
  EXPECT_TRUE(contains(parse_error("sphere { 0, 1 radiosity { count 3 } }").what(), "'importance'"));

  // The builder: no_radiosity reaches every shape under the object.
  const Scene scene = build_scene(d);
  int unseen = 0;
  for (const auto& shape : scene.shapes) unseen += !shape->attributes.seen_by_radiosity;
  EXPECT_GE(unseen, 2);
}

}  // namespace
}  // namespace solidray
