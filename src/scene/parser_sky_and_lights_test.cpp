// Parsing of sky_sphere, light-source extras (cylinder, looks_like) and the finish items
// that belong to light transport (conserve_energy, crand, irid).
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "scene/parser.hpp"
#include "scene/parser_test_support.hpp"

namespace solidray {
namespace {

bool any_warning_contains(const SceneDescription& d, const std::string& needle) {
  for (const auto& w : d.warnings)
    if (w.find(needle) != std::string::npos) return true;
  return false;
}

TEST(SkySphere, LayersInOrderWithTheSkysTransformations) {
  const auto d = parse(
      "sky_sphere { pigment { rgb <1, 0, 0> } scale 2 pigment { checker rgb 1, rgbt <0, 0, 1, 0.5> } "
      "translate x }");
  ASSERT_TRUE(d.sky_sphere);
  ASSERT_EQ(d.sky_sphere->pigments.size(), 2u);
  EXPECT_EQ(d.sky_sphere->pigments[0].colors[0], (ColorFT{Color(1, 0, 0), 0, 0}));
  EXPECT_EQ(d.sky_sphere->pigments[1].kind, Pigment::Kind::checker);
  // scale 2 then translate x, for every pigment, wherever written.
  const Vec3 p = d.sky_sphere->world_from_sky.point({1, 1, 1});
  EXPECT_DOUBLE_EQ(p.x, 3);
  EXPECT_DOUBLE_EQ(p.y, 2);
  EXPECT_TRUE(d.warnings.empty());
}

TEST(SkySphere, ALaterOneReplacesAnEarlierOne) {
  const auto d = parse("sky_sphere { pigment { rgb 1 } } sky_sphere { pigment { rgb 0.5 } }");
  ASSERT_TRUE(d.sky_sphere);
  ASSERT_EQ(d.sky_sphere->pigments.size(), 1u);
  EXPECT_EQ(d.sky_sphere->pigments[0].colors[0].rgb, Color(0.5));
}

TEST(SkySphere, ADeclaredSkyIsCopiedAndExtended) {
  // skies.inc's use: #declare S = sky_sphere {…}, then sky_sphere { S … }. The declared
  // pigments come first (the bottom layers), a later pigment goes on top, and every
  // transformation — the declared sky's and the new ones — moves them all.
  const auto d = parse(
      "#declare S = sky_sphere { pigment { rgb <1, 0, 0> } scale 2 }\n"
      "sky_sphere { S pigment { rgbt <0, 0, 1, 0.5> } translate x }");
  ASSERT_TRUE(d.sky_sphere);
  ASSERT_EQ(d.sky_sphere->pigments.size(), 2u);
  EXPECT_EQ(d.sky_sphere->pigments[0].colors[0].rgb, Color(1, 0, 0));
  EXPECT_EQ(d.sky_sphere->pigments[1].colors[0].rgb, Color(0, 0, 1));
  const Vec3 p = d.sky_sphere->world_from_sky.point({1, 1, 1});
  EXPECT_DOUBLE_EQ(p.x, 3);
  EXPECT_DOUBLE_EQ(p.y, 2);
  EXPECT_EQ(d.sky_sphere->loc.line, 2u);  // errors point at the statement, not the declaration
  EXPECT_TRUE(d.warnings.empty()) << d.warnings[0];
  // The declaration itself sets no sky; naming it alone does.
  EXPECT_FALSE(parse("#declare S = sky_sphere { pigment { rgb 1 } }").sky_sphere);
  const auto alone = parse("#declare S = sky_sphere { pigment { rgb 1 } } sky_sphere { S }");
  ASSERT_TRUE(alone.sky_sphere);
  EXPECT_EQ(alone.sky_sphere->pigments.size(), 1u);
}

TEST(SkySphere, AnotherKindOfIdentifierIsAnError) {
  try {
    parse("#declare P = pigment { rgb 1 }\nsky_sphere { P }");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 2u);
    EXPECT_EQ(e.loc().column, 14u);
  }
}

TEST(SkySphere, WithoutAPigmentItIsIgnoredWithAWarning) {
  const auto d = parse("sky_sphere { rotate y * 30 }");
  EXPECT_FALSE(d.sky_sphere);
  EXPECT_TRUE(any_warning_contains(d, "test.pov:1:1: warning: sky_sphere without a pigment"));
}

TEST(SkySphere, BadItemsAreErrorsWithTheirPlace) {
  try {
    parse("sky_sphere {\n  pigment { rgb 1 }\n  Sky_Colour\n}");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 3u);
  }
  EXPECT_THROW(parse("sky_sphere { pigment { rgb 1 } sphere { 0, 1 } }"), InputError);
  EXPECT_THROW(parse("sky_sphere { pigment { rgb 1 }"), InputError);
}

TEST(FinishItems, ConserveEnergyCrandAndIrid) {
  const auto d = parse(
      "sphere { 0, 1 finish { reflection 0.3 conserve_energy crand 0.05 irid { 0.35 thickness 0.5 turbulence 0.5 } "
      "diffuse 0.4 } }\n"
      "sphere { 0, 1 finish { conserve_energy off } }");
  const Finish& f = d.objects.at(0).texture->finish;
  EXPECT_TRUE(f.conserve_energy);
  EXPECT_DOUBLE_EQ(f.crand, 0.05);
  EXPECT_DOUBLE_EQ(f.diffuse, 0.4);  // read after the skipped irid block
  EXPECT_FALSE(d.objects.at(1).texture->finish.conserve_energy);
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_NE(d.warnings[0].find("test.pov:1:66: warning: 'irid' is not supported yet; ignored"), std::string::npos)
      << d.warnings[0];
}

TEST(Lights, CylinderLightsKeepTheirBeamInUnits) {
  const auto d = parse("light_source { <0, 5, 0> rgb 1 cylinder point_at 0 radius 1.5 falloff 2.5 tightness 3 }");
  ASSERT_EQ(d.lights.size(), 1u);
  EXPECT_EQ(d.lights[0].kind, LightKind::cylinder);
  EXPECT_DOUBLE_EQ(d.lights[0].radius, 1.5);
  EXPECT_DOUBLE_EQ(d.lights[0].falloff, 2.5);
  EXPECT_TRUE(d.warnings.empty());
}

// The looks_like shape is moved to the light, then with the light; it becomes an object of
// its own that casts no shadow, and the light itself is unchanged.
TEST(Lights, LooksLikeAddsAShadowlessShapeThatMovesWithTheLight) {
  const auto d = parse(
      "#declare Bulb = sphere { 0, 0.5 pigment { rgb 1 } }\n"
      "light_source { <1, 2, 3> rgb 1 looks_like { Bulb } translate <10, 0, 0> }\n"
      "light_source { 0, rgb 1 looks_like { box { -1, 1 } } }");
  ASSERT_EQ(d.lights.size(), 2u);
  EXPECT_EQ(d.lights[0].position.x, 11);
  ASSERT_EQ(d.objects.size(), 2u);
  const Vec3 centre = d.objects[0].world_from_object.point({0, 0, 0});
  EXPECT_DOUBLE_EQ(centre.x, 11);
  EXPECT_DOUBLE_EQ(centre.y, 2);
  EXPECT_DOUBLE_EQ(centre.z, 3);
  EXPECT_TRUE(d.objects[0].no_shadow);
  EXPECT_TRUE(std::holds_alternative<BoxDesc>(d.objects[1].primitive));
  EXPECT_TRUE(d.warnings.empty());
  EXPECT_THROW(parse("light_source { 0, 1 looks_like { sphere { 0, 1 } } looks_like { sphere { 0, 1 } } }"),
               InputError);
  EXPECT_THROW(parse("light_source { 0, 1 looks_like { Nothing } }"), InputError);
  EXPECT_THROW(parse("light_source { 0, 1 looks_like { 3 } }"), InputError);
}

// Bad area lights are errors at the numbers' place, never a crash or NaN pixels.
TEST(Lights, AreaLightWithoutSamplesIsAnErrorWithItsPosition) {
  for (const char* counts : {"0, 4", "4, 0", "-2, 3"}) {
    try {
      parse(std::string("light_source {\n  <0, 9, 0> rgb 1\n  area_light x, z, ") + counts + "\n}");
      ADD_FAILURE() << counts;
    } catch (const InputError& e) {
      EXPECT_EQ(e.loc().line, 3u);
      EXPECT_EQ(e.loc().column, 20u);  // the first count
      EXPECT_NE(std::string(e.what()).find("at least one sample"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace solidray
