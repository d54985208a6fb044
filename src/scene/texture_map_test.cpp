// texture_map and list patterns of textures: parsing, the entries a point selects and their
// weights, and the blended pigment that shadows and the albedo output see.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "scene/parser.hpp"
#include "scene/parser_test_support.hpp"

namespace solidray {
namespace {

const Texture& first_texture(const SceneDescription& d) {
  EXPECT_FALSE(d.objects.empty());
  EXPECT_TRUE(d.objects.at(0).texture);
  return *d.objects.at(0).texture;
}

TEST(TextureMap, EntriesKeepTheirFinishesAndBlendLinearly) {
  const auto d = parse(
      "sphere { 0, 1 texture { gradient x texture_map {\n"
      "  [0.2 pigment { rgb <1, 0, 0> } finish { phong 1 }]\n"
      "  [0.6 pigment { rgb <0, 0, 1> } finish { diffuse 0.2 reflection 0.5 }] } } }");
  const Texture& t = first_texture(d);
  ASSERT_TRUE(t.mapped());
  ASSERT_EQ(t.map_textures.size(), 2u);
  EXPECT_EQ(t.map_values, (std::vector<double>{0.2, 0.6}));
  EXPECT_EQ(t.map_textures[0].finish.phong, 1);
  EXPECT_EQ(t.map_textures[1].finish.diffuse, 0.2);
  EXPECT_TRUE(t.map_textures[1].finish.reflects());
  // x = 0.4: halfway between the entries; below 0.2 and above 0.6 one entry alone.
  Texture::Blend b = t.blend_at({0.4, 0, 0});
  EXPECT_EQ(b.first, &t.map_textures[0]);
  EXPECT_EQ(b.second, &t.map_textures[1]);
  EXPECT_NEAR(b.t, 0.5, 1e-12);
  b = t.blend_at({0.1, 0, 0});
  EXPECT_EQ(b.first, &t.map_textures[0]);
  EXPECT_EQ(b.t, 0);
  b = t.blend_at({0.9, 0, 0});
  EXPECT_EQ(b.first, &t.map_textures[1]);
  EXPECT_EQ(b.t, 0);
  // The texture's pigment is the same blend of the entries' pigments.
  const ColorFT c = t.pigment.at({0.4, 0, 0});
  EXPECT_NEAR(c.rgb.r, 0.5, 1e-12);
  EXPECT_NEAR(c.rgb.b, 0.5, 1e-12);
  EXPECT_TRUE(d.warnings.empty()) << d.warnings[0];
}

TEST(TextureMap, ListPatternsOfTexturesAndTransformations) {
  // checker texture {A} texture {B}, moved by `translate x` written after it and by a
  // declared texture's later transformation; entries are moved with the pattern.
  const auto d = parse(
      "#declare T = texture { checker texture { pigment { rgb 1 } finish { phong 1 } }, "
      "texture { pigment { rgb 0 } } }\n"
      "sphere { 0, 1 texture { T translate x } }");
  const Texture& t = first_texture(d);
  ASSERT_TRUE(t.mapped());
  ASSERT_EQ(t.map_textures.size(), 2u);
  EXPECT_TRUE(t.map_values.empty());
  // Checker at (0.5, 0.5, 0.5) is entry 0; moved one unit along x it is entry 1 there.
  const Texture::Blend b = t.blend_at({0.5, 0.5, 0.5});
  EXPECT_EQ(b.first, &t.map_textures[1]);
  EXPECT_EQ(b.t, 0);
  EXPECT_EQ(t.blend_at({1.5, 0.5, 0.5}).first, &t.map_textures[0]);
  EXPECT_EQ(t.pigment.at({1.5, 0.5, 0.5}).rgb, Color(1));
  EXPECT_EQ(t.pigment.at({0.5, 0.5, 0.5}).rgb, Color(0));
}

TEST(TextureMap, DeclaredEntriesAndPatternModifiers) {
  const auto d = parse(
      "#declare A = texture { pigment { rgb <1, 0, 0> } finish { ambient 0.3 } }\n"
      "#declare B = texture { pigment { rgb <0, 1, 0> } }\n"
      "sphere { 0, 1 texture { onion frequency 2 texture_map { [1 B] [0 A] } } }");
  const Texture& t = first_texture(d);
  ASSERT_TRUE(t.mapped());
  EXPECT_EQ(t.map_pattern.frequency, 2);
  // Unsorted entries are sorted, with a warning.
  EXPECT_EQ(t.map_values, (std::vector<double>{0, 1}));
  EXPECT_EQ(t.map_textures[0].finish.ambient, Color(0.3));
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_NE(d.warnings[0].find("not in increasing order"), std::string::npos);
}

TEST(TextureMap, BadInputIsAnErrorAtItsPlace) {
  // A value pattern without a texture_map, an empty map, a texture_map after a list pattern.
  for (const char* text : {"sphere { 0, 1 texture { gradient y } }", "sphere { 0, 1 texture { bozo texture_map { } } }",
                           "sphere { 0, 1 texture { checker texture_map { [0 pigment { rgb 1 }] } } }"}) {
    try {
      parse(text);
      ADD_FAILURE() << "no error: " << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.loc().line, 1u) << text;
    }
  }
}

TEST(TextureMap, AfterAnUnsupportedPatternItIsIgnoredWithAWarning) {
  // `facets` (a normal only) is skipped with its own warning; the map after it then has no
  // pattern and is skipped too, the texture keeping its pigment.
  const auto d = parse("sphere { 0, 1 texture { pigment { rgb 0.5 } facets texture_map { [0 pigment { rgb 1 }] } } }");
  const Texture& t = first_texture(d);
  EXPECT_FALSE(t.mapped());
  EXPECT_EQ(t.pigment.at({0, 0, 0}).rgb, Color(0.5));
  ASSERT_EQ(d.warnings.size(), 2u);
  EXPECT_NE(d.warnings[1].find("texture_map without a pattern"), std::string::npos) << d.warnings[1];
}

}  // namespace
}  // namespace solidray

namespace solidray {
namespace {

// average texture_map { [w T] … }: the weights kept in their order (optional: 1), entries
// whole textures (declared ones too); the pigment that shadows and the albedo see is the
// average of the entries' pigments. (The renderer lights each entry: shading_test.)
TEST(TextureMap, AverageKeepsWeightsInOrderAndAveragesThePigments) {
  const auto d = parse(
      "#declare T = texture { pigment { rgb <0, 1, 0> } finish { phong 1 } }\n"
      "sphere { 0, 1 texture { average texture_map {\n"
      "  [3 pigment { rgb <1, 0, 0> }] [T] [0.5 texture { pigment { rgb <0, 0, 1> } }] } } }");
  const Texture& t = first_texture(d);
  EXPECT_TRUE(d.warnings.empty());
  ASSERT_TRUE(t.mapped());
  EXPECT_EQ(t.map_pattern.kind, PatternKind::average);
  EXPECT_EQ(t.map_values, (std::vector<double>{3, 1, 0.5}));
  EXPECT_EQ(t.map_textures[1].finish.phong, 1);
  const ColorFT c = t.pigment.at({0.2, 0.3, 0.4});
  EXPECT_NEAR(c.rgb.r, 3 / 4.5, 1e-12);
  EXPECT_NEAR(c.rgb.g, 1 / 4.5, 1e-12);
  EXPECT_NEAR(c.rgb.b, 0.5 / 4.5, 1e-12);
}

}  // namespace
}  // namespace solidray
