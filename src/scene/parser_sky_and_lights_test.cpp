// Parsing of sky_sphere, light-source extras (cylinder, looks_like) and the finish items
// that belong to light transport (conserve_energy, crand, irid).
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "scene/parser.hpp"

namespace solidray {
namespace {

SceneDescription parse(const std::string& text) { return parse_scene_text("test.pov", text, {}); }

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

}  // namespace
}  // namespace solidray
