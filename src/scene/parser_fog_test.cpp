// Parsing of the fog statement, declared fogs, and how the builder turns them into the
// scene's fogs (hollow objects, a camera inside an object).
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "scene/parser.hpp"
#include "scene/parser_test_support.hpp"
#include "scene/scene.hpp"

namespace solidray {
namespace {

TEST(FogStatement, EveryItemWithPovRaysDefaults) {
  const auto d = parse("fog { distance 10 colour rgb 1 }");
  ASSERT_EQ(d.fogs.size(), 1u);
  const FogDesc& f = d.fogs[0];
  EXPECT_EQ(f.type, 1);
  EXPECT_EQ(f.distance, 10);
  EXPECT_EQ(f.colour, (ColorFT{Color(1.0), 0, 0}));
  EXPECT_EQ(f.turb_depth, 0.5);
  EXPECT_EQ(f.turbulence.params, (TurbulenceParams{6, 0.5, 2.0}));
  EXPECT_FALSE(f.turbulence.active());
  EXPECT_EQ(f.offset, 0);
  EXPECT_EQ(f.alt, 0);
  EXPECT_EQ(f.up, Vec3(0, 1, 0));
  EXPECT_EQ(f.loc.line, 1u);
  EXPECT_TRUE(d.warnings.empty());

  const auto g = parse(
      "#include \"colors.inc\"\n"
      "fog { fog_type 2 distance 1.5 color rgbft <0.7, 0.7, 0.7, 0.1, 0.25> fog_offset 0.2 fog_alt 0.5\n"
      "      turbulence <0.15, 0.2, 0.25> turb_depth 0.3 omega 0.35 lambda 1.25 octaves 5 up z rotate 90*x }\n"
      "fog { Gray50 distance 3 turbulence 0.8 }");
  ASSERT_EQ(g.fogs.size(), 2u);
  const FogDesc& a = g.fogs[0];
  EXPECT_EQ(a.type, 2);
  EXPECT_EQ(a.distance, 1.5);
  EXPECT_EQ(a.colour, (ColorFT{Color(0.7), 0.1, 0.25}));
  EXPECT_EQ(a.offset, 0.2);
  EXPECT_EQ(a.alt, 0.5);
  EXPECT_EQ(a.turbulence.amount, Vec3(0.15, 0.2, 0.25));
  EXPECT_EQ(a.turb_depth, 0.3);
  EXPECT_EQ(a.turbulence.params, (TurbulenceParams{5, 0.35, 1.25}));
  EXPECT_EQ(a.up, Vec3(0, 0, 1));
  const Vec3 turned = a.world_from_fog.vector(a.up);  // rotate 90*x turns +z to −y
  EXPECT_NEAR(turned.y, -1, 1e-12);
  EXPECT_EQ(g.fogs[1].colour.rgb, Color(0.5));  // a colour identifier alone
  EXPECT_EQ(g.fogs[1].turbulence.amount, Vec3(0.8, 0.8, 0.8));
  EXPECT_EQ(g.fogs[1].loc.line, 4u);
}

TEST(FogStatement, ADeclaredFogIsCopiedAndChanged) {
  const auto d = parse(
      "#declare F = fog { distance 10 colour rgb <1, 0, 0> fog_offset 2 }\n"
      "fog { F fog_type 2 fog_alt 1 }\n"
      "fog { F }");
  ASSERT_EQ(d.fogs.size(), 2u);
  EXPECT_EQ(d.fogs[0].type, 2);
  EXPECT_EQ(d.fogs[0].distance, 10);
  EXPECT_EQ(d.fogs[0].offset, 2);
  EXPECT_EQ(d.fogs[0].alt, 1);
  EXPECT_EQ(d.fogs[0].colour.rgb, Color(1, 0, 0));
  EXPECT_EQ(d.fogs[0].loc.line, 2u);  // errors point at the statement, not the declaration
  EXPECT_EQ(d.fogs[1].type, 1);       // the declaration itself is unchanged
  // A declaration alone adds no fog.
  EXPECT_TRUE(parse("#declare F = fog { distance 10 colour rgb 1 }").fogs.empty());
}

TEST(FogStatement, DistanceZeroIsOffWithAWarning) {
  // POV-Ray renders no fog for distance 0, the default; solidray says so.
  for (const char* text : {"fog { colour rgb 1 }", "fog { distance 0 colour rgb 1 }"}) {
    const auto d = parse(text);
    EXPECT_TRUE(d.fogs.empty()) << text;
    ASSERT_EQ(d.warnings.size(), 1u) << text;
    EXPECT_TRUE(contains(d.warnings[0], "test.pov:1:1: warning: fog without a distance")) << d.warnings[0];
  }
}

TEST(FogStatement, BadValuesAreErrorsAtTheValue) {
  // POV-Ray renders a negative distance (exp(+d/D) brightens the scene) and any fog_type
  // other than 2 as constant fog; solidray refuses both, where they are written.
  const InputError negative = parse_error("fog {\n  distance -10 colour rgb 1 }");
  EXPECT_EQ(negative.loc().line, 2u);
  EXPECT_EQ(negative.loc().column, 12u);
  EXPECT_TRUE(contains(negative.what(), "fog distance must be positive, not -10")) << negative.what();
  const InputError type = parse_error("fog { fog_type 3 distance 10 }");
  EXPECT_EQ(type.loc().column, 16u);
  EXPECT_TRUE(contains(type.what(), "fog_type must be 1 (constant fog) or 2 (ground fog), not 3")) << type.what();
  const InputError alt = parse_error("fog { fog_type 2 distance 10 fog_alt -1 }");
  EXPECT_EQ(alt.loc().column, 38u);
  EXPECT_TRUE(contains(alt.what(), "fog_alt must not be negative")) << alt.what();
  EXPECT_TRUE(contains(parse_error("fog { distance 10 up 0 }").what(), "fog up must not be the zero vector"));
  EXPECT_TRUE(contains(parse_error("fog { distance 10 sphere { 0, 1 } }").what(), "expected '}'"));
  EXPECT_TRUE(contains(parse_error("fog { distance 10 Nothing }").what(), "Nothing"));
  EXPECT_THROW(parse("fog { distance 10"), InputError);
  // A fog belongs to the scene: inside an object it means a missing '}'.
  EXPECT_TRUE(contains(parse_error("sphere { 0, 1 fog { distance 10 } }").what(), "expected '}'"));
  EXPECT_THROW(parse("#declare S = sphere { 0, 1 } fog { S distance 10 }"), InputError);  // not a colour
}

TEST(FogStatement, TheBuilderNormalisesUpAndKeepsHollowPerInterior) {
  const auto d = parse(
      "fog { fog_type 2 distance 10 colour rgbt <1, 1, 1, 0.3> up 2*y rotate 90*z translate 5 }\n"
      "sphere { 0, 1 hollow }\n"
      "union { sphere { 0, 1 } sphere { x, 1 } hollow }\n"
      "sphere { 5*x, 1 }\n");  // (the camera, at the origin, is inside the hollow ones)
  const Scene s = build_scene(d);
  ASSERT_EQ(s.fogs.size(), 1u);
  EXPECT_TRUE(s.fogs[0].ground);
  EXPECT_NEAR(s.fogs[0].up.x, -1, 1e-12);  // turned by the rotation, unit, not translated
  EXPECT_NEAR(s.fogs[0].up.y, 0, 1e-12);
  EXPECT_EQ(s.fogs[0].colour.transmit, 0.3);
  ASSERT_EQ(s.interior_hollow.size(), s.interiors.size());
  ASSERT_EQ(s.interiors.size(), 3u);  // the union's children share its interior
  EXPECT_EQ(s.interior_hollow[0], 1);
  EXPECT_EQ(s.interior_hollow[1], 1);
  EXPECT_EQ(s.interior_hollow[2], 0);
}

TEST(FogStatement, ACameraInsideANonHollowObjectSeesNoFog) {
  // POV-Ray shows no fog at all then (the default camera sits at the origin).
  const Scene inside = build_scene(parse("fog { distance 10 colour rgb 1 }\nplane { z, 5 }"));
  EXPECT_TRUE(inside.fogs.empty());
  ASSERT_EQ(inside.warnings.size(), 1u);
  EXPECT_TRUE(contains(inside.warnings[0], "test.pov:2:1: warning: the camera is inside this object"))
      << inside.warnings[0];
  EXPECT_EQ(build_scene(parse("fog { distance 10 colour rgb 1 }\nplane { z, 5 hollow }")).fogs.size(), 1u);
  EXPECT_EQ(build_scene(parse("fog { distance 10 colour rgb 1 }\nplane { -z, -5 }")).fogs.size(), 1u);
}

}  // namespace
}  // namespace solidray
