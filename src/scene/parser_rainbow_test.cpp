// Parsing of the rainbow statement, declared rainbows, and how the builder turns them into
// the scene's rainbows.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "scene/parser.hpp"
#include "scene/parser_test_support.hpp"
#include "scene/scene.hpp"

namespace solidray {
namespace {

constexpr const char* map = "color_map { [0 rgb 1] [1 rgbt <1, 0, 0, 0.5>] }";

TEST(RainbowStatement, EveryItemWithPovRaysDefaults) {
  const auto d = parse(std::string("rainbow { direction <0, 0, 2> angle 42.5 width 5 ") + map + " }");
  ASSERT_EQ(d.rainbows.size(), 1u);
  const RainbowDesc& r = d.rainbows[0];
  EXPECT_EQ(r.direction, Vec3(0, 0, 2));
  EXPECT_EQ(r.angle, 42.5);
  EXPECT_EQ(r.width, 5);
  EXPECT_EQ(r.distance, 1e7);
  EXPECT_EQ(r.jitter, 0);
  EXPECT_EQ(r.up, Vec3(0, 1, 0));
  EXPECT_EQ(r.arc_angle, 360);  // a whole circle: POV-Ray's renders, whatever its manual says
  EXPECT_EQ(r.falloff_angle, 360);
  ASSERT_EQ(r.colours.entries.size(), 2u);
  EXPECT_EQ(r.colours.entries[1].color.transmit, 0.5);
  EXPECT_TRUE(d.warnings.empty());

  const auto all = parse(std::string("rainbow { direction -y angle 40 width 4 distance 1000 jitter 0.01 up x ") +
                         "arc_angle 120 falloff_angle 30 " + map + " }");
  const RainbowDesc& a = all.rainbows.at(0);
  EXPECT_EQ(a.distance, 1000);
  EXPECT_EQ(a.jitter, 0.01);
  EXPECT_EQ(a.up, Vec3(1, 0, 0));
  EXPECT_EQ(a.arc_angle, 120);
  EXPECT_EQ(a.falloff_angle, 30);
}

TEST(RainbowStatement, ADeclaredRainbowIsCopiedAndChanged) {
  // POV-Ray 3.7.0 mis-draws a declared rainbow named in a rainbow statement (a thin dark
  // line) and fails freeing memory at exit; solidray copies it, as it does a declared fog.
  const auto d = parse(std::string("#declare R = rainbow { direction z angle 40 width 4 ") + map +
                       " }\nrainbow { R }\nrainbow { R angle 50 }");
  ASSERT_EQ(d.rainbows.size(), 2u);
  EXPECT_EQ(d.rainbows[0].angle, 40);
  EXPECT_EQ(d.rainbows[1].angle, 50);
  EXPECT_EQ(d.rainbows[1].width, 4);
  EXPECT_EQ(d.rainbows[1].loc.line, 3u);
}

TEST(RainbowStatement, PovRaysErrorsAndWhatShowsNothing) {
  const InputError no_direction = parse_error(std::string("rainbow { angle 20 width 5 ") + map + " }");
  EXPECT_EQ(no_direction.loc().column, 9u);  // at the block
  EXPECT_TRUE(contains(no_direction.what(), "rainbow needs a direction")) << no_direction.what();
  EXPECT_TRUE(contains(parse_error(std::string("rainbow { direction 0 angle 20 width 5 ") + map + " }").what(),
                       "rainbow needs a direction"));
  const InputError arc = parse_error("rainbow { direction z width 5\n  arc_angle 400 }");
  EXPECT_EQ(arc.loc().line, 2u);
  EXPECT_EQ(arc.loc().column, 13u);
  EXPECT_TRUE(contains(arc.what(), "rainbow arc_angle must be from 0 to 360 degrees, not 400")) << arc.what();
  EXPECT_TRUE(contains(parse_error("rainbow { direction z falloff_angle -1 }").what(), "falloff_angle must be from 0"));
  EXPECT_TRUE(contains(parse_error("rainbow { direction z arc_angle 90 falloff_angle 120 }").what(),
                       "rainbow arc_angle 90 is smaller than its falloff_angle 120"));
  EXPECT_TRUE(contains(parse_error("rainbow { direction z distance 0 }").what(), "rainbow distance must be positive"));
  EXPECT_TRUE(contains(parse_error("rainbow { direction z up 0 }").what(), "rainbow up must not be the zero vector"));
  EXPECT_TRUE(contains(parse_error("rainbow { direction z sphere { 0, 1 } }").what(), "expected '}'"));
  EXPECT_TRUE(contains(parse_error("rainbow { direction z colour rgb 1 }").what(), "expected a rainbow item"));
  EXPECT_TRUE(contains(parse_error("#declare S = sphere { 0, 1 }\nrainbow { S }").what(),
                       "expected a rainbow identifier but 'S' is a"));
  EXPECT_THROW(parse("rainbow { direction z"), InputError);
  // A rainbow belongs to the scene: inside an object it means a missing '}'.
  EXPECT_TRUE(contains(parse_error("sphere { 0, 1 rainbow { direction z } }").what(), "expected '}'"));

  // POV-Ray draws nothing without a colour map or with no width: warned, left out.
  const auto no_map = parse("rainbow { direction z angle 20 width 5 }");
  EXPECT_TRUE(no_map.rainbows.empty());
  ASSERT_EQ(no_map.warnings.size(), 1u);
  EXPECT_TRUE(contains(no_map.warnings[0], "rainbow without a color_map shows nothing")) << no_map.warnings[0];
  const auto no_width = parse(std::string("rainbow { direction z angle 20 ") + map + " }");
  EXPECT_TRUE(no_width.rainbows.empty());
  ASSERT_EQ(no_width.warnings.size(), 1u);
  EXPECT_TRUE(contains(no_width.warnings[0], "width of 0 or less")) << no_width.warnings[0];
}

TEST(RainbowStatement, TheBuilderNormalisesAndTakesUpAcrossTheDirection) {
  const Scene s = build_scene(parse(std::string("rainbow { direction <0, 0, 2> angle 42 width 6 up <0, 1, 1> ") +
                                    "arc_angle 100 falloff_angle 40 " + map + " }\nrainbow { direction z angle 30 width 2 " +
                                    map + " }"));
  ASSERT_EQ(s.rainbows.size(), 2u);
  EXPECT_TRUE(s.fog_or_rainbow);
  const Rainbow& r = s.rainbows[0];
  EXPECT_EQ(r.direction, Vec3(0, 0, 1));
  EXPECT_EQ(r.start, 39);
  EXPECT_EQ(r.width, 6);
  EXPECT_NEAR(r.up.y, 1, 1e-15);  // <0, 1, 1> less its part along the direction, unit
  EXPECT_NEAR(r.up.z, 0, 1e-15);
  EXPECT_EQ(r.half_arc, 50);
  EXPECT_EQ(r.half_falloff, 20);
  EXPECT_EQ(s.rainbows[1].half_arc, 180);
  // An up along the direction places no arc: an error only where an arc is asked for.
  EXPECT_NO_THROW(build_scene(parse(std::string("rainbow { direction z angle 30 width 2 up z ") + map + " }")));
  EXPECT_THROW(build_scene(parse(std::string("rainbow { direction z angle 30 width 2 up z arc_angle 90 ") + map + " }")),
               InputError);
  EXPECT_FALSE(build_scene(parse("sphere { 0, 1 }")).fog_or_rainbow);
}

TEST(RainbowStatement, ACameraInsideANonHollowObjectSeesNoRainbow) {
  const Scene inside = build_scene(parse(std::string("rainbow { direction z angle 30 width 2 ") + map + " }\nplane { z, 5 }"));
  EXPECT_TRUE(inside.rainbows.empty());
  EXPECT_FALSE(inside.fog_or_rainbow);
  ASSERT_EQ(inside.warnings.size(), 1u);
  EXPECT_TRUE(contains(inside.warnings[0], "test.pov:2:1: warning: the camera is inside this object")) << inside.warnings[0];
  EXPECT_EQ(build_scene(parse(std::string("rainbow { direction z angle 30 width 2 ") + map + " }\nplane { z, 5 hollow }"))
                .rainbows.size(),
            1u);
}

}  // namespace
}  // namespace solidray
