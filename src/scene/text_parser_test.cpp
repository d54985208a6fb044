// text { … } in the scene language: the layout POV-Ray 3.7 gives a string (first glyph at the
// origin, advances, kerning, the offset), built-in fonts, and the errors and warnings of
// missing, corrupt and empty fonts and texts.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "scene/parser.hpp"
#include "scene/parser_test_support.hpp"

namespace solidray {
namespace {

double min_x(const Text::Glyph& g) {
  double x = 1e300;
  for (const Text::Piece& p : g) x = std::min({x, p.x0, p.x2});
  return x;
}
double min_y(const Text::Glyph& g) {
  double y = 1e300;
  for (const Text::Piece& p : g) y = std::min({y, p.y0, p.y2});
  return y;
}

const TextDesc& text_of(const SceneDescription& scene, std::size_t i) {
  return std::get<TextDesc>(scene.objects.at(i).primitive);
}

std::string all_warnings(const SceneDescription& scene) {
  std::string all;
  for (const auto& w : scene.warnings) all += w + "\n";
  return all;
}

TEST(ParserText, LaysOutAStringAsPovRay) {
  const auto scene = parse(
      "text { ttf \"timrom.ttf\" \"AV\" 0.5, 0 }\n"
      "text { ttf \"timrom.ttf\", \"A A\", 1, <0.1, 0.2> }\n"
      "text { internal 1 concat(\"A\", \"V\") -2 0 }\n"
      "text { internal 7 \"P\" 1, 0 }\n"
      "text { ttf \"cyrvetic\" \"\\u0041\" 1, 0.5 translate x }\n");
  ASSERT_EQ(scene.objects.size(), 5u) << all_warnings(scene);
  EXPECT_TRUE(scene.warnings.empty()) << all_warnings(scene);
  // A's points start at x = 6 of 1000 units: the string moves left by its first glyph's
  // x_min. V follows after A's advance of 750 and the pair's kerning of −187 (trace() in
  // POV-Ray meets V's walls at the same places).
  const TextDesc& av = text_of(scene, 0);
  ASSERT_EQ(av.glyphs.size(), 2u);
  EXPECT_DOUBLE_EQ(av.thickness, 0.5);
  EXPECT_NEAR(min_x(av.glyphs[0]), 0, 1e-12);
  EXPECT_NEAR(min_x(av.glyphs[1]), 0.750 - 0.187 - 0.006, 1e-12);
  EXPECT_NEAR(min_y(av.glyphs[1]), -0.016, 1e-12);
  // The offset is added after each character, the space's advance (254) too.
  const TextDesc& spaced = text_of(scene, 1);
  ASSERT_EQ(spaced.glyphs.size(), 3u);
  // The space: one point, where it stands (it marks its place in the text's box).
  ASSERT_EQ(spaced.glyphs[1].size(), 1u);
  EXPECT_NEAR(spaced.glyphs[1][0].x0, 0.750 + 0.1 - 0.006, 1e-12);
  EXPECT_NEAR(spaced.glyphs[1][0].y0, 0.2, 1e-12);
  EXPECT_NEAR(min_x(spaced.glyphs[2]), 0.750 + 0.254 + 2 * 0.1, 1e-12);
  EXPECT_NEAR(min_y(spaced.glyphs[2]), 2 * 0.2, 1e-12);
  // internal 1 is timrom; a negative thickness is kept (z from it to 0).
  const TextDesc& internal = text_of(scene, 2);
  EXPECT_DOUBLE_EQ(internal.thickness, -2);
  EXPECT_NEAR(min_x(internal.glyphs[1]), min_x(av.glyphs[1]), 1e-12);
  // An unknown built-in font number is font 0, povlogo, whose em is 512 units: its logo
  // spans 343 of them.
  const TextDesc& logo = text_of(scene, 3);
  ASSERT_EQ(logo.glyphs.size(), 1u);
  double max_x = -1e300;
  for (const Text::Piece& p : logo.glyphs[0]) max_x = std::max({max_x, p.x0, p.x2});
  EXPECT_NEAR(max_x - min_x(logo.glyphs[0]), 343.0 / 512, 1e-12);
  // "cyrvetic" gets .ttf; \u0041 is 'A'.
  EXPECT_EQ(text_of(scene, 4).glyphs.size(), 1u);
}

TEST(ParserText, EmptyAndFlatTextsAreLeftOutWithAWarning) {
  const auto scene = parse(
      "text { ttf \"timrom.ttf\" \"   \" 1, 0 }\n"
      "text { ttf \"timrom.ttf\" \"A\" 0, 0 }\n"
      "union { text { ttf \"timrom.ttf\" \"\" 1, 0 } sphere { 0, 1 } }\n");
  const std::string all = all_warnings(scene);
  EXPECT_TRUE(contains(all, "this text has no visible characters; this text is left out")) << all;
  EXPECT_TRUE(contains(all, "a text of thickness 0 is flat; this text is left out")) << all;
  ASSERT_EQ(scene.objects.size(), 1u);
  // A macro that makes one many times warns once for its place.
  const auto repeated = parse("#macro Blank() text { ttf \"timrom.ttf\" \" \" 1, 0 } #end\n"
                              "#for (I, 1, 5) object { Blank() } #end\nsphere { 0, 1 }");
  EXPECT_EQ(repeated.warnings.size(), 1u) << all_warnings(repeated);
}

TEST(ParserText, BadFontsAndTextsAreErrorsAtTheStatement) {
  const InputError missing = parse_error("text { ttf \"no-such-font.ttf\" \"A\" 1, 0 }");
  EXPECT_TRUE(contains(missing.what(), "cannot find the font file \"no-such-font.ttf\"")) << missing.what();
  EXPECT_EQ(missing.loc().line, 1u);
  EXPECT_EQ(missing.loc().column, 12u);
  EXPECT_TRUE(contains(parse_error("text { \"timrom.ttf\" \"A\" 1, 0 }").what(), "'ttf \"font.ttf\"' or 'internal N'"));
  EXPECT_TRUE(
      contains(parse_error("text { ttf \"timrom.ttf\" \"A\" 1 }").what(), "expected an expression"));  // no offset

  // A corrupt font in the scene's folder: the error names the file and is placed at the
  // font's name.
  const auto dir = std::filesystem::temp_directory_path() / ("solidray_text_parser_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "broken.ttf", std::ios::binary) << std::string("\x00\x01\x00\x00\x00\x09", 6);
  std::ofstream(dir / "scene.pov") << "#declare T = \"A\";\n  text { ttf \"broken.ttf\" T 1, 0 }\n";
  try {
    parse_scene_file(dir / "scene.pov", {});
    ADD_FAILURE() << "a corrupt font was read";
  } catch (const InputError& e) {
    EXPECT_TRUE(contains(e.what(), "broken.ttf")) << e.what();
    EXPECT_TRUE(contains(e.what(), "truncated or corrupt")) << e.what();
    EXPECT_EQ(e.loc().line, 2u);
    EXPECT_EQ(e.loc().column, 14u);
  }
  std::filesystem::remove_all(dir);

  // A string doubled in a loop is refused before it turns into glyphs.
  const InputError huge = parse_error(
      "#declare S = \"AAAAAAAAAAAAAAAA\";\n#for (i, 1, 11) #declare S = concat(S, S); #end\n"
      "text { ttf \"timrom.ttf\" S 1, 0 }");
  EXPECT_TRUE(contains(huge.what(), "at most 20000")) << huge.what();
}

// min_extent and max_extent hold each glyph's header box, as POV-Ray's do, also where it
// reaches past the outline: timrom.ttf's "b" has x_max 472 in its header, 468 in its points
// (POV-Ray: "b" 0.476 wide, "ab" 0.885; solidray gave 0.472 and 0.881).
TEST(ParserText, ExtentsHoldTheGlyphsHeaderBoxes) {
  const auto scene = parse(
      "#declare B = text { ttf \"timrom.ttf\" \"b\" 1, 0 }\n"
      "#declare AB = text { ttf \"timrom.ttf\" \"ab\" 1, 0 }\n"
      "#if (abs(max_extent(B).x - 0.476) > 1e-9 | abs(min_extent(B).x) > 1e-9) #error \"b\" #end\n"
      "#if (abs(max_extent(AB).x - 0.885) > 1e-9 | abs(max_extent(AB).y - 0.696) > 1e-9) #error \"ab\" #end\n"
      "#if (abs(min_extent(AB).y + 0.010) > 1e-9) #error \"ab y\" #end\n");
  EXPECT_TRUE(scene.warnings.empty()) << all_warnings(scene);
}

}  // namespace
}  // namespace solidray
