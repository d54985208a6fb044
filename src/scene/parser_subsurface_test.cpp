// Parsing of POV-Ray 3.7's subsurface light transport blocks: global_settings { mm_per_unit
// subsurface { samples radiosity } } and a finish's subsurface { translucency anisotropy }.
// They are read and checked; one warning per scene says what of the transport is not drawn.
#include <gtest/gtest.h>

#include <string>

#include "scene/parser.hpp"
#include "scene/parser_test_support.hpp"

namespace solidray {
namespace {

TEST(SubsurfaceSettings, DefaultsAndEveryItem) {
  const SceneDescription none = parse("global_settings { assumed_gamma 1 }");
  EXPECT_EQ(none.subsurface.mm_per_unit, 10);
  EXPECT_EQ(none.subsurface.diffuse_samples, 50);
  EXPECT_EQ(none.subsurface.single_samples, 50);
  EXPECT_FALSE(none.subsurface.radiosity);
  const SceneDescription d = parse("global_settings { mm_per_unit 40 subsurface { samples 400, 40.7 radiosity } }");
  EXPECT_EQ(d.subsurface.mm_per_unit, 40);
  EXPECT_EQ(d.subsurface.diffuse_samples, 400);
  EXPECT_EQ(d.subsurface.single_samples, 40);
  EXPECT_TRUE(d.subsurface.radiosity);
  EXPECT_TRUE(d.warnings.empty());  // settings alone draw nothing different: no warning
  EXPECT_FALSE(parse("global_settings { subsurface { radiosity off } }").subsurface.radiosity);
}

TEST(SubsurfaceSettings, BadValuesAreDiagnosed) {
  // POV-Ray requires both counts ("samples 400" alone does not parse).
  const InputError one = parse_error("global_settings {\n  subsurface { samples 400 } }");
  EXPECT_EQ(one.loc().line, 2u);
  EXPECT_TRUE(contains(one.what(), "','")) << one.what();
  EXPECT_TRUE(contains(parse_error("global_settings { subsurface { samples -1, 4 } }").what(), "0 to 1000000"));
  EXPECT_TRUE(contains(parse_error("global_settings { subsurface { count 4 } }").what(), "'samples'"));
  // A length scale that is not positive is warned about and the default kept.
  const SceneDescription d = parse("global_settings { mm_per_unit -1 }");
  EXPECT_EQ(d.subsurface.mm_per_unit, 10);
  EXPECT_EQ(warnings_with(d, "mm_per_unit must be positive"), 1u);
}

TEST(SubsurfaceFinish, TranslucencyAndAnisotropyAreReadWithOneWarning) {
  const SceneDescription d = parse(R"(
    sphere { 0, 1 finish { diffuse 0.6 subsurface { translucency <5, 3, 1> anisotropy 0.25 } } }
    sphere { 0, 1 finish { subsurface { translucency 2 } } }
    sphere { 0, 1 finish { subsurface { } } }
    sphere { 0, 1 })");
  ASSERT_EQ(d.objects.size(), 4u);
  const Finish& f0 = d.objects[0].texture->finish;
  EXPECT_TRUE(f0.subsurface);
  EXPECT_EQ(f0.translucency, Color(5, 3, 1));
  EXPECT_EQ(f0.anisotropy, Color(0.25));
  EXPECT_EQ(f0.diffuse, 0.6);
  EXPECT_EQ(d.objects[1].texture->finish.translucency, Color(2));
  EXPECT_TRUE(d.objects[2].texture->finish.subsurface);
  EXPECT_FALSE(d.objects[3].texture);  // no finish at all
  EXPECT_EQ(warnings_with(d, "subsurface light transport is drawn as its diffusion term only"), 1u);
  EXPECT_EQ(d.warnings.size(), 1u);
}

TEST(SubsurfaceFinish, BadItemsAreDiagnosed) {
  const InputError g = parse_error("sphere { 0, 1 finish { subsurface {\n  anisotropy 1 } } }");
  EXPECT_EQ(g.loc().line, 2u);
  EXPECT_EQ(g.loc().column, 14u);
  EXPECT_TRUE(contains(g.what(), "between -1 and 1")) << g.what();
  EXPECT_TRUE(contains(parse_error("sphere { 0, 1 finish { subsurface { samples 4 } } }").what(), "'translucency'"));
}

}  // namespace
}  // namespace solidray
