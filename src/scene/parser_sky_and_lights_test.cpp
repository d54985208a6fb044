// Parsing of sky_sphere, light-source extras (cylinder, looks_like) and the finish items
// that belong to light transport (conserve_energy, crand, irid).
#include <gtest/gtest.h>

#include <cmath>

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
  EXPECT_DOUBLE_EQ(f.diffuse, 0.4);  // read after the irid block
  EXPECT_DOUBLE_EQ(f.irid, 0.35);
  EXPECT_DOUBLE_EQ(f.irid_thickness, 0.5);
  EXPECT_DOUBLE_EQ(f.irid_turbulence, 0.5);
  EXPECT_FALSE(d.objects.at(1).texture->finish.conserve_energy);
  EXPECT_EQ(d.objects.at(1).texture->finish.irid, 0.0);
  EXPECT_TRUE(d.warnings.empty());
  EXPECT_EQ(d.irid_wavelength, Color(0.70, 0.52, 0.48));  // POV-Ray 3.7's default
}

TEST(FinishItems, IridAndItsWavelengths) {
  const auto d = parse(
      "global_settings { irid_wavelength rgbf <0.6, 0.5, 0.4, 0.9> }\n"
      "sphere { 0, 1 finish { irid { 0.2 } } }\n"
      "sphere { 0, 1 finish { irid { 0.3, thickness 0.1 } irid { 0.4 turbulence 2 } } }");
  EXPECT_EQ(d.irid_wavelength, Color(0.6, 0.5, 0.4));  // the filter is ignored
  const Finish& a = d.objects.at(0).texture->finish;
  EXPECT_DOUBLE_EQ(a.irid, 0.2);
  EXPECT_EQ(a.irid_thickness, 0.0);  // POV-Ray's default thickness
  const Finish& b = d.objects.at(1).texture->finish;
  EXPECT_DOUBLE_EQ(b.irid, 0.4);  // a later irid sets what it names
  EXPECT_DOUBLE_EQ(b.irid_thickness, 0.1);
  EXPECT_DOUBLE_EQ(b.irid_turbulence, 2.0);
  try {
    parse("sphere { 0, 1 finish { irid { 0.3 thikness 0.1 } } }");
    FAIL() << "a misspelt irid item is an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("thickness, turbulence or '}' in irid { }"), std::string::npos) << e.what();
    EXPECT_EQ(e.loc().column, 35u);
  }
  EXPECT_THROW(parse("sphere { 0, 1 finish { irid 0.3 } }"), InputError);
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

// projected_through takes a declared or a written object, is not drawn, stays where it is
// written (unlike looks_like) and moves with the light's later transformations.
TEST(Lights, ProjectedThroughKeepsItsObjectOutOfTheScene) {
  const auto d = parse(
      "#declare Window = sphere { <0, 5, 0>, 1 pigment { rgb 1 } }\n"
      "light_source { <0, 10, 0> rgb 1 projected_through { Window } translate <2, 0, 0> }\n"
      "light_source { <0, 10, 0> rgb 1 projected_through { box { -1, 1 } } }");
  ASSERT_EQ(d.lights.size(), 2u);
  EXPECT_TRUE(d.objects.empty());
  ASSERT_EQ(d.lights[0].projected_through.size(), 1u);
  const Vec3 centre = d.lights[0].projected_through[0].world_from_object.point({0, 5, 0});
  EXPECT_DOUBLE_EQ(centre.x, 2);
  EXPECT_DOUBLE_EQ(centre.y, 5);
  EXPECT_TRUE(std::holds_alternative<BoxDesc>(d.lights[1].projected_through[0].primitive));
  EXPECT_TRUE(d.warnings.empty());
  EXPECT_THROW(parse("light_source { 0, 1 projected_through { Nothing } }"), InputError);
  EXPECT_THROW(parse("light_source { 0, 1 projected_through { 3 } }"), InputError);
  EXPECT_THROW(parse("light_source { 0, 1 projected_through sphere { 0, 1 } }"), InputError);
}

void expect_near(const Vec3& a, const Vec3& b) {
  EXPECT_NEAR(a.x, b.x, 1e-12);
  EXPECT_NEAR(a.y, b.y, 1e-12);
  EXPECT_NEAR(a.z, b.z, 1e-12);
}

// A light in a CSG block is attached to the object: every transformation of the object after
// it moves the light — its position, point_at and area axes — and each copy of a declared
// object that reaches the scene adds its own lights (POV-Ray: a declared union with a light
// used twice lights twice, one never used not at all). Transformations the CSG received
// before the light (solidray reads objects after them too) do not move it, as they do not
// move objects written after them.
TEST(Lights, LightsInsideObjectsFollowTheObjectsTransformations) {
  const auto d = parse(
      "#declare Lamp = union {\n"
      "  sphere { 0, 0.1 }\n"
      "  light_source { <0, 2, 0>, rgb 1 spotlight point_at <1, 0, 0> area_light 2*x, z, 2, 2 }\n"
      "}\n"
      "#declare Unused = union { sphere { 0, 1 } light_source { <0, 9, 0>, rgb 1 } }\n"
      "object { Lamp rotate 90*y }\n"
      "object { Lamp scale 2 translate <10, 0, 0> }\n"
      "union { sphere { 0, 1 } translate 5*x light_source { <0, 3, 0>, rgb 1 } translate z }\n");
  ASSERT_EQ(d.lights.size(), 3u);
  ASSERT_EQ(d.objects.size(), 3u);
  // rotate 90*y (left-handed: +x turns to −z).
  expect_near(d.lights[0].position, {0, 2, 0});
  expect_near(d.lights[0].point_at, {0, 0, -1});
  ASSERT_TRUE(d.lights[0].area);
  expect_near(d.lights[0].area->axis1, {0, 0, -2});
  expect_near(d.lights[0].area->axis2, {1, 0, 0});
  EXPECT_EQ(d.lights[0].kind, LightKind::spotlight);
  // scale 2 translate 10x.
  expect_near(d.lights[1].position, {10, 4, 0});
  expect_near(d.lights[1].point_at, {12, 0, 0});
  expect_near(d.lights[1].area->axis1, {4, 0, 0});
  // Written after `translate 5*x`: only the later `translate z` moves it.
  expect_near(d.lights[2].position, {0, 3, 1});
  EXPECT_FALSE(any_warning_contains(d, "light_source"));
  EXPECT_FALSE(any_warning_contains(d, "single object"));  // the lights make them more than that
}

// Lights in nested CSG are attached to the outermost object through every level between;
// a union of nothing but lights is valid (interior/media/media2.pov's spotlights) and adds
// no object; a light's looks_like shape moves with it.
TEST(Lights, LightsInNestedCsgAndUnionsOfOnlyLights) {
  const auto d = parse(
      "#declare Spot = light_source { 0, rgb 1 spotlight point_at -y }\n"
      "#declare Spots = union { object { Spot rotate 30*z } object { Spot rotate -30*z } }\n"
      "object { Spots translate 4*y }\n"
      "difference {\n"
      "  box { -1, 1 }\n"
      "  union { sphere { 0, 0.5 } light_source { <0, 2, 0>, rgb 1 looks_like { sphere { 0, 0.1 } } } scale 2 }\n"
      "  translate <0, 0, 7>\n"
      "}\n");
  ASSERT_EQ(d.lights.size(), 3u);
  expect_near(d.lights[0].position, {0, 4, 0});
  expect_near(d.lights[0].point_at, {std::sin(M_PI / 6), 4 - std::cos(M_PI / 6), 0});
  expect_near(d.lights[1].point_at, {-std::sin(M_PI / 6), 4 - std::cos(M_PI / 6), 0});
  expect_near(d.lights[2].position, {0, 4, 7});
  // The difference, and the looks_like bulb at the light.
  ASSERT_EQ(d.objects.size(), 2u);
  const auto* csg = std::get_if<CsgDesc>(&d.objects[1].primitive);
  ASSERT_TRUE(csg);
  EXPECT_EQ(csg->children.size(), 2u);
  EXPECT_TRUE(csg->lights.empty());
  expect_near(d.objects[0].world_from_object.point({0, 0, 0}), {0, 4, 7});
  EXPECT_TRUE(d.objects[0].no_shadow);
  EXPECT_TRUE(d.warnings.empty()) << d.warnings.front();
}

// light_group: each block's lights and objects share a bit; an inner group's objects take
// the outer bit too and keep the scene's lights only if every group around them has
// global_lights on; a global light and an object in no group are untouched.
TEST(Lights, LightGroupsMarkTheirLightsAndObjects) {
  const auto d = parse(
      "light_source { <0, 9, 0>, rgb 1 }\n"
      "#declare Inner = light_group { light_source { <1, 0, 0>, rgb 1 } sphere { 0, 1 } global_lights on }\n"
      "light_group { light_source { <2, 0, 0>, rgb 1 } box { -1, 1 } object { Inner } translate y }\n"
      "light_group { light_source { <3, 0, 0>, rgb 1 } sphere { 0, 1 } global_lights }\n"
      "sphere { 0, 1 }\n");
  ASSERT_EQ(d.lights.size(), 4u);
  EXPECT_EQ(d.lights[0].light_group, 0u);
  // The outer group's lights in the order written: its own, then Inner's (moved with it).
  expect_near(d.lights[1].position, {2, 1, 0});
  expect_near(d.lights[2].position, {1, 1, 0});
  const std::uint64_t outer = d.lights[1].light_group, inner = d.lights[2].light_group;
  EXPECT_NE(inner, 0u);
  EXPECT_NE(outer, 0u);
  EXPECT_NE(inner, outer);
  ASSERT_EQ(d.objects.size(), 3u);
  const auto& group = std::get<CsgDesc>(d.objects[0].primitive);
  ASSERT_EQ(group.children.size(), 2u);
  EXPECT_EQ(group.children[0].light_groups, outer);  // the box
  EXPECT_FALSE(group.children[0].global_lights);
  const auto& inner_group = std::get<CsgDesc>(group.children[1].primitive);  // object { Inner }
  ASSERT_EQ(inner_group.children.size(), 1u);
  EXPECT_EQ(inner_group.children[0].light_groups, inner | outer);  // Inner's sphere
  EXPECT_FALSE(inner_group.children[0].global_lights);  // its `on`, but the outer group's off
  const auto& third = std::get<CsgDesc>(d.objects[1].primitive);
  EXPECT_TRUE(third.children[0].global_lights);
  EXPECT_EQ(third.children[0].light_groups, d.lights[3].light_group);
  EXPECT_EQ(d.objects[2].light_groups, 0u);
  EXPECT_TRUE(d.objects[2].global_lights);
}

// Two copies of a declared light_group (a lamp placed twice) are two groups: each copy's
// light lights only that copy's objects, as in POV-Ray; a copy of an object without groups
// is untouched.
TEST(Lights, CopiesOfALightGroupAreGroupsOfTheirOwn) {
  const auto d = parse(
      "#declare Lamp = light_group { light_source { <0, 1, 0>, rgb 1 } sphere { 0, 0.5 } }\n"
      "#declare Ball = sphere { 0, 1 }\n"
      "object { Lamp translate -2*x }\n"
      "object { Lamp translate 2*x }\n"
      "object { Ball }\n");
  ASSERT_EQ(d.lights.size(), 2u);
  ASSERT_EQ(d.objects.size(), 3u);
  const std::uint64_t a = d.lights[0].light_group, b = d.lights[1].light_group;
  EXPECT_NE(a, 0u);
  EXPECT_NE(b, 0u);
  EXPECT_NE(a, b);
  EXPECT_EQ(std::get<CsgDesc>(d.objects[0].primitive).children[0].light_groups, a);
  EXPECT_EQ(std::get<CsgDesc>(d.objects[1].primitive).children[0].light_groups, b);
  EXPECT_EQ(d.objects[2].light_groups, 0u);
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

// POV-Ray 3.7 refuses a light in clipped_by or bounded_by ("Illegal texture or patch in
// clip, bound or object pattern"), written there, in a CSG there or named by `object`; so
// does solidray, at the object that holds it.
TEST(Lights, ALightInClippedByOrBoundedByIsAnError) {
  for (const char* text : {
           "sphere { 0, 1\n  clipped_by { light_source { <0, 5, 0> rgb 1 } } }",
           "sphere { 0, 1\n  bounded_by { box { -2, 2 } light_source { <0, 5, 0> rgb 1 } } }",
           "sphere { 0, 1\n  clipped_by { union { box { -2, 2 } light_source { <0, 5, 0> rgb 1 } } } }",
           "#declare L = light_source { <0, 5, 0> rgb 1 }\nsphere { 0, 1 bounded_by { object { L } } }",
       }) {
    try {
      parse(text);
      ADD_FAILURE() << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.loc().line, 2u) << text;
      EXPECT_NE(std::string(e.what()).find("not allowed in clipped_by or bounded_by"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace solidray
