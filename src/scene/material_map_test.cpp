// material_map: the rule that turns a pixel's number into a texture, the pixel a point
// finds, and parsing (textures among the image's modifiers, transformations, bad input).
#include "scene/material_map.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>

#include "core/error.hpp"
#include "image/image.hpp"
#include "scene/parser.hpp"
#include "scene/parser_test_support.hpp"

namespace solidray {
namespace {

// POV-Ray 3.7's rule, measured with 3 and 4 textures: above the count, modulo; equal to it,
// the last.
TEST(MaterialMap, NumbersAboveTheCountWrapAndTheCountItselfPicksTheLast) {
  EXPECT_EQ(material_index_of(0, 4), 0);
  EXPECT_EQ(material_index_of(3, 4), 3);
  EXPECT_EQ(material_index_of(4, 4), 3);
  EXPECT_EQ(material_index_of(5, 4), 1);
  EXPECT_EQ(material_index_of(11, 4), 3);
  EXPECT_EQ(material_index_of(255, 4), 3);
  EXPECT_EQ(material_index_of(3, 3), 2);
  EXPECT_EQ(material_index_of(6, 3), 0);
  EXPECT_EQ(material_index_of(7, 1), 0);
}

// A 2×2 image, row 0 at the bottom: the pixel holding the point, repeating every unit, or
// with `once` the first texture outside; red samples as numbers without a palette.
TEST(MaterialMap, ThePixelHoldingThePointChooses) {
  auto pixels = std::make_shared<ImageMapPixels>();
  pixels->width = 2;
  pixels->height = 2;
  pixels->rgb = {Color(1.0 / 255, 0, 0), Color(2.0 / 255, 0.5, 0), Color(3.0 / 255, 0, 1), Color(0, 0, 0)};
  ImageMap map;
  map.pixels = pixels;
  EXPECT_EQ(material_map_index(map, {0.25, 0.25, 0}, 4), 1);
  EXPECT_EQ(material_map_index(map, {0.75, 0.25, 0}, 4), 2);
  EXPECT_EQ(material_map_index(map, {0.25, 0.75, 0}, 4), 3);
  EXPECT_EQ(material_map_index(map, {0.75, 0.75, 7}, 4), 0);  // z does not matter (planar)
  EXPECT_EQ(material_map_index(map, {-0.75, 1.25, 0}, 4), 1);  // repeats
  map.once = true;
  EXPECT_EQ(material_map_index(map, {-0.75, 1.25, 0}, 4), 0);
  EXPECT_EQ(material_map_index(map, {1.0, 0.25, 0}, 4), 2);  // the right edge: the last pixel
  // A palette image: its indices, not its colours.
  pixels->palette_index = {9, 4, 0, 1};
  map.once = false;
  EXPECT_EQ(material_map_index(map, {0.25, 0.25, 0}, 4), 1);
  EXPECT_EQ(material_map_index(map, {0.75, 0.25, 0}, 4), 3);
}

class MaterialMapParser : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = std::filesystem::temp_directory_path() / ("solidray_material_map_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    Image image;  // 2×1: red samples 1 and 6
    image.width = 2;
    image.height = 1;
    image.samples = {1, 200, 0, 6, 0, 90};
    write_image(image, dir / "two.png", ImageFormat::png);
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  SceneDescription parse(const std::string& text) {
    std::ofstream(dir / "scene.pov") << text;
    return parse_scene_file(dir / "scene.pov", {});
  }
  std::string error_of(const std::string& text) {
    try {
      parse(text);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return "";
  }
  std::filesystem::path dir;
};

// The textures and transformations come among the image's modifiers; the transformations
// move the image and the textures; the pigment that shadows see picks the same entry.
TEST_F(MaterialMapParser, TexturesAndTransformationsInsideTheBlock) {
  const auto d = parse(
      "plane { z, 0 texture { material_map { png \"two.png\" once\n"
      "  texture { pigment { rgb <1, 0, 0> } finish { phong 0.8 } } texture { pigment { rgb <0, 1, 0> } }\n"
      "  texture { pigment { rgb <0, 0, 1> } } scale 2 translate x } } }");
  ASSERT_EQ(d.objects.size(), 1u);
  EXPECT_TRUE(d.warnings.empty());
  const Texture& t = *d.objects[0].texture;
  ASSERT_TRUE(t.mapped());
  EXPECT_EQ(t.map_pattern.kind, PatternKind::material_map);
  EXPECT_EQ(t.map_pattern.material_count, 3);
  ASSERT_EQ(t.map_textures.size(), 3u);
  EXPECT_EQ(t.map_textures[0].finish.phong, 0.8);
  // The image spans x ∈ [1, 3): red 1 picks texture 1, red 6 (above 3) 6 mod 3 = 0; outside
  // the `once` image texture 0.
  EXPECT_EQ(t.blend_at({1.5, 1, 0}).first, &t.map_textures[1]);
  EXPECT_EQ(t.blend_at({2.5, 1, 0}).first, &t.map_textures[0]);
  EXPECT_EQ(t.blend_at({0.5, 1, 0}).first, &t.map_textures[0]);
  EXPECT_EQ(t.pigment.at({1.5, 1, 0}).rgb, Color(0, 1, 0));
}

TEST_F(MaterialMapParser, BadInputIsAnError) {
  EXPECT_TRUE(contains(error_of("plane { z, 0 texture { material_map { png \"nope.png\" texture { } } } }"), "nope.png"));
  EXPECT_TRUE(contains(error_of("plane { z, 0 texture { material_map { png \"two.png\" } } }"), "at least one texture"));
  EXPECT_TRUE(contains(error_of("plane { z, 0 texture { material_map { png \"two.png\" texture { } sphere } } }"),
                       "a texture, a transformation or"));
}

}  // namespace
}  // namespace solidray
