// image_map pigments: the three mappings, once, the pixel lookup with and without
// interpolation, decoding to linear light, and the parser's file handling (search, access
// rule, errors with their position, one decode per file).
#include "scene/image_map.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "core/error.hpp"
#include "image/image.hpp"
#include "scene/parser.hpp"

namespace solidray {
namespace {

// A W×H map whose pixel (i, j) (row j from the bottom) has the colour (i, j, 0).
std::shared_ptr<const ImageMapPixels> index_pixels(int w, int h) {
  auto p = std::make_shared<ImageMapPixels>();
  p->width = w;
  p->height = h;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) p->rgb.push_back(Color(i, j, 0));
  return p;
}

ImageMap index_map(int w, int h) {
  ImageMap m;
  m.pixels = index_pixels(w, h);
  return m;
}

TEST(ImageMap, PlanarPicksThePixelAndRepeats) {
  const ImageMap m = index_map(4, 2);
  EXPECT_EQ(m.at({0.1, 0.1, 5}).rgb, Color(0, 0, 0));  // z does not matter
  EXPECT_EQ(m.at({0.9, 0.9, -3}).rgb, Color(3, 1, 0));
  EXPECT_EQ(m.at({0.3, 0.6, 0}).rgb, Color(1, 1, 0));
  // Repeats every unit, negative coordinates included.
  EXPECT_EQ(m.at({2.3, 5.6, 0}).rgb, Color(1, 1, 0));
  EXPECT_EQ(m.at({-0.1, -0.1, 0}).rgb, Color(3, 1, 0));
  EXPECT_EQ(m.at({0.5, 0.5, 0}).transmit, 0);
}

TEST(ImageMap, APointOnAPixelBoundaryTakesThePixelRightOfAndAboveIt) {
  for (bool once : {false, true}) {
    ImageMap m = index_map(4, 2);
    m.once = once;
    EXPECT_EQ(m.at({0.25, 0.5, 0}).rgb, Color(1, 1, 0));
    EXPECT_EQ(m.at({0.75, 0, 0}).rgb, Color(3, 0, 0));
    EXPECT_EQ(m.at({0.5, 0.5, 0}).rgb, Color(2, 1, 0));
  }
}

TEST(ImageMap, OnceIsClearOutsideTheUnitSquare) {
  ImageMap m = index_map(4, 2);
  m.once = true;
  EXPECT_EQ(m.at({0.3, 0.6, 0}).rgb, Color(1, 1, 0));
  const ColorFT outside = m.at({1.2, 0.5, 0});
  EXPECT_EQ(outside.rgb, Color(1));
  EXPECT_EQ(outside.transmit, 1);
  EXPECT_EQ(m.at({0.5, -0.01, 0}).transmit, 1);
  // The right and top edges are still shown, but (as in POV-Ray 3.7) the place is taken
  // modulo the size there too: they read the first column and the bottom row.
  EXPECT_EQ(m.at({1, 1, 0}).rgb, Color(0, 0, 0));
  EXPECT_EQ(m.at({1, 0.75, 0}).rgb, Color(0, 1, 0));
  EXPECT_EQ(m.at({0.6, 1, 0}).rgb, Color(2, 0, 0));
  EXPECT_EQ(m.at({0, 0, 0}).rgb, Color(0, 0, 0));
  EXPECT_TRUE(m.can_transmit());
  EXPECT_FALSE(index_map(4, 2).can_transmit());
}

TEST(ImageMap, SphericalAndCylindricalCoordinates) {
  double u = -1, v = -1;
  ASSERT_TRUE(image_map_uv(ImageMapping::spherical, {2, 0, 0}, u, v));
  EXPECT_NEAR(u, 0, 1e-12);
  EXPECT_NEAR(v, 0.5, 1e-12);
  ASSERT_TRUE(image_map_uv(ImageMapping::spherical, {0, 0, 1}, u, v));  // a quarter turn towards +z
  EXPECT_NEAR(u, 0.25, 1e-12);
  ASSERT_TRUE(image_map_uv(ImageMapping::spherical, {-1, 0, -1e-9}, u, v));
  EXPECT_NEAR(u, 0.5, 1e-9);
  ASSERT_TRUE(image_map_uv(ImageMapping::spherical, {0, 0, -3}, u, v));
  EXPECT_NEAR(u, 0.75, 1e-12);
  ASSERT_TRUE(image_map_uv(ImageMapping::spherical, {0, 5, 0}, u, v));  // north pole
  EXPECT_NEAR(v, 1, 1e-12);
  ASSERT_TRUE(image_map_uv(ImageMapping::spherical, {1, -1, 0}, u, v));  // 45° south
  EXPECT_NEAR(v, 0.25, 1e-12);
  EXPECT_FALSE(image_map_uv(ImageMapping::spherical, {0, 0, 0}, u, v));
  // Torus (POV-Ray 3.7's eval_pigment of a 256 × 256 (u, v) image at these points gave
  // these pixels): the longitude, and the angle round a tube of major radius 1.
  ASSERT_TRUE(image_map_uv(ImageMapping::torus, {1.5, 0, 0}, u, v));
  EXPECT_NEAR(u, 0, 1e-12);
  EXPECT_NEAR(v, 0.5, 1e-12);
  ASSERT_TRUE(image_map_uv(ImageMapping::torus, {1, 0.5, 0}, u, v));
  EXPECT_NEAR(v, 0.75, 1e-12);
  ASSERT_TRUE(image_map_uv(ImageMapping::torus, {1, -0.5, 0}, u, v));
  EXPECT_NEAR(v, 0.25, 1e-12);
  ASSERT_TRUE(image_map_uv(ImageMapping::torus, {0.5, 0, 0}, u, v));
  EXPECT_NEAR(v, 0, 1e-12);
  ASSERT_TRUE(image_map_uv(ImageMapping::torus, {2, 0.3, 1}, u, v));
  EXPECT_EQ(static_cast<int>(u * 256), 18);
  EXPECT_EQ(static_cast<int>(v * 256), 137);
  ASSERT_TRUE(image_map_uv(ImageMapping::torus, {1.2, 0.2, -0.7}, u, v));
  EXPECT_EQ(static_cast<int>(u * 256), 234);
  EXPECT_EQ(static_cast<int>(v * 256), 147);
  // Cylindrical: the same longitude, v = y without scaling.
  ASSERT_TRUE(image_map_uv(ImageMapping::cylindrical, {0, 0.3, 2}, u, v));
  EXPECT_NEAR(u, 0.25, 1e-12);
  EXPECT_NEAR(v, 0.3, 1e-12);
  EXPECT_FALSE(image_map_uv(ImageMapping::planar, {INFINITY, 0, 0}, u, v));
  EXPECT_FALSE(image_map_uv(ImageMapping::cylindrical, {NAN, 0, 0}, u, v));

  ImageMap m = index_map(4, 2);
  m.mapping = ImageMapping::spherical;
  EXPECT_EQ(m.at({0, 0.1, 1}).rgb, Color(1, 1, 0));    // u = ¼, just north of the equator
  EXPECT_EQ(m.at({0, -0.1, -1}).rgb, Color(3, 0, 0));  // u = ¾, south
  m.mapping = ImageMapping::cylindrical;
  m.once = true;
  EXPECT_EQ(m.at({0, 1.5, 1}).transmit, 1);  // once limits v to [0, 1]
  EXPECT_EQ(m.at({0, 0.2, 1}).rgb, Color(1, 0, 0));
  EXPECT_EQ(m.at({0, 0, 0}).rgb, Color(0, 0, 0));  // the axis: u = 0
}

TEST(ImageMap, BilinearInterpolationBetweenPixelCentres) {
  ImageMap m = index_map(4, 2);
  m.interpolate = true;
  // At a pixel centre, the pixel itself.
  const ColorFT c = m.at({(1 + 0.5) / 4, (0 + 0.5) / 2, 0});
  EXPECT_NEAR(c.rgb.r, 1, 1e-12);
  EXPECT_NEAR(c.rgb.g, 0, 1e-12);
  // A quarter of the way from centre (1, 0) to (2, 1) in both directions.
  const ColorFT q = m.at({(1.75) / 4, (0.75) / 2, 0});
  EXPECT_NEAR(q.rgb.r, 1.25, 1e-12);
  EXPECT_NEAR(q.rgb.g, 0.25, 1e-12);
  // Left of the first centre a repeating map blends with the last column (r = 3) ...
  const ColorFT wrapped = m.at({0.25 / 4, 0.5 / 2, 0});
  EXPECT_NEAR(wrapped.rgb.r, 0.25 * 3 + 0.75 * 0, 1e-12);
  // ... and a `once` map keeps the first column.
  m.once = true;
  EXPECT_NEAR(m.at({0.25 / 4, 0.5 / 2, 0}).rgb.r, 0, 1e-12);
  EXPECT_NEAR(m.at({3.9 / 4, 1.9 / 2, 0}).rgb.r, 3, 1e-12);
}

TEST(ImageMap, FilterAndTransmitAll) {
  ImageMap m = index_map(2, 2);
  m.filter_all = 0.25;
  m.transmit_all = 0.5;
  const ColorFT c = m.at({0.75, 0.25, 0});
  EXPECT_EQ(c.rgb, Color(1, 0, 0));
  EXPECT_EQ(c.filter, 0.25);
  EXPECT_EQ(c.transmit, 0.5);
  EXPECT_TRUE(m.can_transmit());
}

// A palette image's entries carry their own filter and transmit; interpolation mixes them
// with the colours. Without a palette table the `all` values hold everywhere.
TEST(ImageMap, PaletteEntriesCarryTheirOwnFilterAndTransmit) {
  auto pixels = std::make_shared<ImageMapPixels>(*index_pixels(2, 1));
  pixels->palette_index = {0, 1};
  ImageMap m;
  m.pixels = pixels;
  m.transmit_all = 0.5;
  EXPECT_EQ(m.at({0.25, 0.5, 0}).transmit, 0.5);
  EXPECT_EQ(m.at({0.75, 0.5, 0}).transmit, 0.5);
  auto palette = std::make_shared<std::vector<PaletteFilterTransmit>>(256);
  (*palette)[1] = {0.25f, 1.0f};
  m.palette = palette;
  EXPECT_FALSE(ImageMap{m}.at({0.25, 0.5, 0}).transmit > 0);  // entry 0: opaque
  const ColorFT right = m.at({0.75, 0.5, 0});
  EXPECT_EQ(right.rgb, Color(1, 0, 0));
  EXPECT_EQ(right.filter, 0.25);
  EXPECT_EQ(right.transmit, 1.0);
  EXPECT_TRUE(m.can_transmit());
  m.interpolate = true;
  const ColorFT middle = m.at({0.5, 0.5, 0});  // halfway between the two pixels' centres
  EXPECT_NEAR(middle.rgb.r, 0.5, 1e-12);
  EXPECT_NEAR(middle.transmit, 0.5, 1e-12);
  EXPECT_NEAR(middle.filter, 0.125, 1e-12);
  ImageMap opaque;
  opaque.pixels = pixels;
  opaque.palette = std::make_shared<std::vector<PaletteFilterTransmit>>(256);
  EXPECT_FALSE(opaque.can_transmit());
}

TEST(ImageMap, DecodesSrgbAndPowerLawToLinearWithRowZeroAtTheBottom) {
  Image image;
  image.width = 1;
  image.height = 2;
  image.samples = {255, 188, 0,  // top row
                   0,   128, 255};
  const ImageMapPixels srgb = decode_image_map(image, 0);
  EXPECT_NEAR(srgb.at(0, 1).r, 1, 1e-12);
  EXPECT_NEAR(srgb.at(0, 1).g, 0.5, 0.003);       // sRGB 188 ≈ linear 0.5
  EXPECT_NEAR(srgb.at(0, 0).g, 0.2158605, 1e-6);  // sRGB 128
  const ImageMapPixels power = decode_image_map(image, 2.2);
  EXPECT_NEAR(power.at(0, 0).g, std::pow(128.0 / 255, 2.2), 1e-12);
  const ImageMapPixels linear = decode_image_map(image, 1);
  EXPECT_NEAR(linear.at(0, 0).g, 128.0 / 255, 1e-12);
}

// ---- the parser ------------------------------------------------------------------------

class ImageMapParser : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = std::filesystem::temp_directory_path() / ("solidray_image_map_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    Image image;  // 2×1: red, then blue
    image.width = 2;
    image.height = 1;
    image.samples = {255, 0, 0, 0, 0, 255};
    write_image(image, dir / "two.png", ImageFormat::png);
    std::ofstream(dir / "fake.png") << "not a png at all";
    std::ofstream(dir / "picture.gif") << "GIF89a";
  }
  void TearDown() override { std::filesystem::remove_all(dir); }

  SceneDescription parse(const std::string& text) {
    std::ofstream(dir / "scene.pov") << text;
    return parse_scene_file(dir / "scene.pov", {});
  }
  InputError parse_error(const std::string& text) {
    try {
      parse(text);
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return InputError("none");
  }
  std::filesystem::path dir;
};

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST_F(ImageMapParser, ReadsAPngWithItsOptionsAndTransforms) {
  const auto scene = parse(
      "plane { z, 0 pigment { image_map { png \"two.png\" map_type 0 once interpolate 2 filter all 0.25 transmit all "
      "0.5 }"
      " scale 2 } }\n"
      "sphere { 0, 1 pigment { image_map { \"two.png\" map_type 1 } } }\n");
  ASSERT_EQ(scene.objects.size(), 2u);
  EXPECT_TRUE(scene.warnings.empty());
  const Pigment& p = scene.objects[0].texture->pigment;
  ASSERT_EQ(p.kind, PatternKind::image_map);
  EXPECT_TRUE(p.image_map.once);
  EXPECT_TRUE(p.image_map.interpolate);
  EXPECT_EQ(p.image_map.filter_all, 0.25);
  EXPECT_EQ(p.image_map.transmit_all, 0.5);
  // scale 2: the image covers [0, 2]²; red on the left half, blue on the right (interpolated
  // between the centres at x = 0.5 and 1.5).
  EXPECT_NEAR(p.at({0.2, 1, 0}).rgb.r, 1, 1e-12);
  EXPECT_NEAR(p.at({1.8, 1, 0}).rgb.b, 1, 1e-12);
  EXPECT_NEAR(p.at({1.0, 1, 0}).rgb.r, 0.5, 1e-12);
  EXPECT_EQ(p.at({2.5, 1, 0}).transmit, 1);
  const Pigment& s = scene.objects[1].texture->pigment;
  EXPECT_EQ(s.image_map.mapping, ImageMapping::spherical);
  EXPECT_FALSE(s.image_map.interpolate);
  // The same file is decoded once and shared.
  EXPECT_EQ(p.image_map.pixels.get(), s.image_map.pixels.get());
  EXPECT_EQ(s.at({1, 0, 0.1}).rgb, Color(1, 0, 0));    // u ≈ 0: the left pixel
  EXPECT_EQ(s.at({-1, 0, -0.1}).rgb, Color(0, 0, 1));  // u ≈ ½⁺: the right pixel
}

TEST_F(ImageMapParser, GammaDecidesTheDecoding) {
  Image image;
  image.width = image.height = 1;
  image.samples = {128, 128, 128};
  write_image(image, dir / "grey.png", ImageFormat::png);
  const auto scene = parse(
      "#version 3.7;\n"
      "plane { z, 0 pigment { image_map { png \"grey.png\" } } }\n"
      "plane { z, 0 pigment { image_map { png \"grey.png\" gamma 1 } } }\n"
      "plane { z, 0 pigment { image_map { png \"grey.png\" gamma 2.2 } } }\n"
      // Before 3.7 (POV-Ray 3.7 shows test.png's 85 as 156 under #version 3.6): linear.
      "#version 3.6;\n"
      "plane { z, 0 pigment { image_map { png \"grey.png\" } } }\n"
      "plane { z, 0 pigment { image_map { png \"grey.png\" gamma 2.2 } } }\n");
  ASSERT_EQ(scene.objects.size(), 5u);
  EXPECT_NEAR(scene.objects[3].texture->pigment.at({0.5, 0.5, 0}).rgb.g, 128.0 / 255, 1e-12);
  EXPECT_NEAR(scene.objects[4].texture->pigment.at({0.5, 0.5, 0}).rgb.g, std::pow(128.0 / 255, 2.2), 1e-12);
  // A scene that never sets #version counts as older than 3.7, as in POV-Ray.
  const auto unversioned = parse("plane { z, 0 pigment { image_map { png \"grey.png\" } } }\n");
  EXPECT_NEAR(unversioned.objects[0].texture->pigment.at({0.5, 0.5, 0}).rgb.g, 128.0 / 255, 1e-12);
  EXPECT_NEAR(scene.objects[0].texture->pigment.at({0.5, 0.5, 0}).rgb.g, 0.2158605, 1e-6);
  EXPECT_NEAR(scene.objects[1].texture->pigment.at({0.5, 0.5, 0}).rgb.g, 128.0 / 255, 1e-12);
  EXPECT_NEAR(scene.objects[2].texture->pigment.at({0.5, 0.5, 0}).rgb.g, std::pow(128.0 / 255, 2.2), 1e-12);
}

// A PNG with a palette (colour type 3), 8-bit indices, stored uncompressed: bytes written
// here, so that the test needs no encoder with palette support.
void write_palette_png(const std::filesystem::path& path, int width, int height,
                       const std::vector<std::uint8_t>& indices, const std::vector<std::uint8_t>& palette) {
  auto crc32 = [](const std::string& bytes) {
    std::uint32_t c = 0xFFFFFFFFu;
    for (unsigned char b : bytes) {
      c ^= b;
      for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return c ^ 0xFFFFFFFFu;
  };
  auto be32 = [](std::uint32_t v) {
    return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
  };
  auto chunk = [&](const std::string& kind, const std::string& data) {
    return be32(static_cast<std::uint32_t>(data.size())) + kind + data + be32(crc32(kind + data));
  };
  std::string raw;  // each row: filter byte 0, then the indices
  for (int y = 0; y < height; ++y) {
    raw += '\0';
    for (int x = 0; x < width; ++x) raw += static_cast<char>(indices[static_cast<std::size_t>(y * width + x)]);
  }
  // zlib: one stored deflate block, then the Adler-32 of the data.
  std::uint32_t a = 1, b = 0;
  for (unsigned char c : raw) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  const auto n = static_cast<std::uint16_t>(raw.size());
  std::string zlib = {char(0x78), char(0x01), char(0x01), char(n & 0xFF), char(n >> 8), char(~n & 0xFF),
                      char((~n >> 8) & 0xFF)};
  zlib += raw + be32((b << 16) | a);
  std::string png = "\x89PNG\r\n\x1a\n";
  png += chunk("IHDR", be32(static_cast<std::uint32_t>(width)) + be32(static_cast<std::uint32_t>(height)) +
                           std::string{char(8), char(3), char(0), char(0), char(0)});
  png += chunk("PLTE", std::string(palette.begin(), palette.end()));
  png += chunk("IDAT", zlib);
  png += chunk("IEND", "");
  std::ofstream(path, std::ios::binary) << png;
}

// `filter N, F` and `transmit N, T` set palette entries, in their order with the `all` forms
// (POV-Ray 3.7's renders: `transmit all 0.5 transmit 1, 1` makes entry 1 clear, `transmit 1, 1
// transmit all 0.5` makes every entry half clear); an image without a palette ignores them
// with a warning; an index outside 0 … 255 is an error.
TEST_F(ImageMapParser, PaletteEntriesTakeFilterAndTransmitInTheirOrder) {
  // 3×1: entries 0, 1, 2 (black, red, white).
  write_palette_png(dir / "pal.png", 3, 1, {0, 1, 2}, {0, 0, 0, 255, 0, 0, 255, 255, 255});
  const auto scene = parse(
      "#version 3.7;\n"
      "plane { z, 0 pigment { image_map { png \"pal.png\" transmit all 0.5 transmit 1, 1 filter 2, 0.25 } } }\n"
      "plane { z, 0 pigment { image_map { png \"pal.png\" transmit 1, 1 transmit all 0.5 } } }\n"
      "plane { z, 0 pigment { image_map { png \"pal.png\" transmit 2, 1 transmit 2, 0.3 } } }\n"
      "plane { z, 0 pigment { image_map { png \"pal.png\" } } }\n");
  ASSERT_EQ(scene.objects.size(), 4u);
  EXPECT_TRUE(scene.warnings.empty());
  auto at = [&](int object, double u) { return scene.objects[object].texture->pigment.at({u, 0.5, 0}); };
  EXPECT_EQ(at(0, 0.1).transmit, 0.5);
  EXPECT_EQ(at(0, 0.1).filter, 0);
  EXPECT_EQ(at(0, 0.5).transmit, 1);
  EXPECT_EQ(at(0, 0.5).rgb, Color(1, 0, 0));
  EXPECT_EQ(at(0, 0.9).transmit, 0.5);
  EXPECT_EQ(at(0, 0.9).filter, 0.25);
  for (double u : {0.1, 0.5, 0.9}) EXPECT_EQ(at(1, u).transmit, 0.5);
  EXPECT_NEAR(at(2, 0.9).transmit, 0.3, 1e-7);  // the later item wins
  EXPECT_EQ(at(2, 0.1).transmit, 0);
  EXPECT_EQ(at(3, 0.9).transmit, 0);
  EXPECT_FALSE(scene.objects[3].texture->pigment.image_map.can_transmit());
  // The indices and colours come from one decode of the file, shared.
  EXPECT_EQ(scene.objects[0].texture->pigment.image_map.pixels.get(),
            scene.objects[3].texture->pigment.image_map.pixels.get());

  const auto rgb = parse("#version 3.7;\nplane { z, 0 pigment { image_map { png \"two.png\" transmit 1, 1 } } }\n");
  ASSERT_EQ(rgb.warnings.size(), 1u);
  EXPECT_TRUE(contains(rgb.warnings[0], "has no palette; ignored")) << rgb.warnings[0];
  EXPECT_EQ(rgb.objects[0].texture->pigment.at({0.75, 0.5, 0}).transmit, 0);

  const InputError e = parse_error("plane { z, 0 pigment { image_map { png \"pal.png\" transmit 256, 1 } } }");
  EXPECT_TRUE(contains(e.what(), "a palette index is 0 to 255, not 256")) << e.what();
  EXPECT_EQ(e.loc().column, 59);  // at the index
}

TEST_F(ImageMapParser, AnImageMapAsANormalIsIgnoredWithAWarning) {
  // A bump map is not drawn yet: the surface stays smooth and the scene goes on.
  const auto scene = parse(
      "plane { z, 0 normal { image_map { png \"two.png\" } scale 2 } pigment { rgb 1 } }\n"
      "sphere { 0, 1 }\n");
  ASSERT_EQ(scene.objects.size(), 2u);
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_TRUE(contains(scene.warnings[0], "'image_map' in a normal is not supported yet")) << scene.warnings[0];
  EXPECT_FALSE(scene.objects[0].texture->normal.active());
}

TEST_F(ImageMapParser, ImagePatternIsTheBrightnessOfTheFilesValues) {
  Image image;  // 2×1: mid grey, then pure green
  image.width = 2;
  image.height = 1;
  image.samples = {128, 128, 128, 0, 255, 0};
  write_image(image, dir / "pattern.png", ImageFormat::png);
  const auto scene = parse(
      "plane { z, 0 pigment { image_pattern { png \"pattern.png\" once } color_map { [0 rgb 0] [1 rgb 1] } } }\n"
      "plane { z, 0 pigment { image_pattern { png \"pattern.png\" gamma 2.2 } } }\n");
  ASSERT_EQ(scene.objects.size(), 2u);
  EXPECT_TRUE(scene.warnings.empty());
  const Pigment& p = scene.objects[0].texture->pigment;
  ASSERT_EQ(p.kind, PatternKind::image_pattern);
  // The file's values as they are (POV-Ray's gamma 1 for patterns), greyscale-weighted.
  EXPECT_NEAR(p.at({0.25, 0.5, 0}).rgb.r, 128.0 / 255, 1e-9);
  EXPECT_NEAR(p.at({0.75, 0.5, 0}).rgb.r, 0.589, 1e-9);
  EXPECT_NEAR(p.at({1.5, 0.5, 0}).rgb.r, 0, 1e-12);  // outside a once image: 0
  EXPECT_FALSE(p.can_transmit());
  // An explicit gamma decodes the values first.
  EXPECT_NEAR(scene.objects[1].texture->pigment.value({0.25, 0.5, 0}), std::pow(128.0 / 255, 2.2), 1e-9);
}

TEST_F(ImageMapParser, AnAlphaChannelIsTransmit) {
  // A grey+alpha PNG (colour type 4), 1×1, written by hand: grey 200, alpha 0.
  const unsigned char png[] = {0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
                               0x44, 0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x04, 0x00, 0x00,
                               0x00, 0xb5, 0x1c, 0x0c, 0x02, 0x00, 0x00, 0x00, 0x0b, 0x49, 0x44, 0x41, 0x54, 0x78,
                               0x9c, 0x63, 0x38, 0xc1, 0x00, 0x00, 0x01, 0x93, 0x00, 0xc9, 0x0f, 0xa2, 0x9f, 0xdd,
                               0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
  std::ofstream(dir / "alpha.png", std::ios::binary).write(reinterpret_cast<const char*>(png), sizeof png);
  const auto scene = parse(
      "#version 3.7;\n"
      "plane { z, 0 pigment { image_map { png \"alpha.png\" } } }\n"
      "plane { z, 0 pigment { image_map { png \"alpha.png\" } } }\n");
  ASSERT_EQ(scene.objects.size(), 2u);
  EXPECT_TRUE(scene.warnings.empty());
  // POV-Ray 3.7: the colour kept, 1 − alpha added to the transmit.
  EXPECT_NEAR(scene.objects[0].texture->pigment.at({0.5, 0.5, 0}).rgb.r, 0.5776, 1e-3);  // sRGB 200
  EXPECT_EQ(scene.objects[0].texture->pigment.at({0.5, 0.5, 0}).transmit, 1);
  EXPECT_TRUE(scene.objects[0].texture->pigment.can_transmit());
  const auto more = parse(
      "#version 3.7;\n"
      "plane { z, 0 pigment { image_map { png \"alpha.png\" transmit all 0.25 filter all 0.5 } } }\n"
      "plane { z, 0 pigment { image_pattern { png \"alpha.png\" use_alpha } } }\n"
      "plane { z, 0 pigment { image_pattern { png \"alpha.png\" } } }\n");
  const ColorFT both = more.objects[0].texture->pigment.at({0.5, 0.5, 0});
  EXPECT_FLOAT_EQ(both.transmit, 1.25);
  EXPECT_FLOAT_EQ(both.filter, 0.5);
  EXPECT_NEAR(more.objects[1].texture->pigment.value({0.5, 0.5, 0}), 1, 1e-12);  // 1 − alpha
  EXPECT_NEAR(more.objects[2].texture->pigment.value({0.5, 0.5, 0}), 200.0 / 255, 1e-6);  // the grey
  // assumed_gamma 2.2 (POV-Ray 3.7, measured): the image_map's linear colour in the working
  // space, c^(1/2.2); image_pattern's value is not re-encoded.
  const auto working = parse(
      "#version 3.7;\nglobal_settings { assumed_gamma 2.2 }\n"
      "plane { z, 0 pigment { image_map { png \"alpha.png\" } } }\n"
      "plane { z, 0 pigment { image_pattern { png \"alpha.png\" } } }\n");
  EXPECT_NEAR(working.objects[0].texture->pigment.at({0.5, 0.5, 0}).rgb.r, std::pow(0.5776, 1 / 2.2), 1e-3);
  EXPECT_NEAR(working.objects[1].texture->pigment.value({0.5, 0.5, 0}), 200.0 / 255, 1e-6);
}

TEST(ImageMap, AlphaIsAddedToTransmitAndPremultipliedIsUndone) {
  Image image;
  image.width = 2;
  image.height = 1;
  image.samples = {255, 0, 0, 100, 100, 100};
  image.alpha = {255, 51};
  image.file_gamma = 1;
  const ImageMapPixels plain = decode_image_map(image, 1.0);
  ASSERT_TRUE(plain.has_alpha());
  EXPECT_FLOAT_EQ(plain.clearness_at(0, 0), 0);
  EXPECT_FLOAT_EQ(plain.clearness_at(1, 0), 0.8f);
  const ImageMapPixels premultiplied = decode_image_map(image, 1.0, nullptr, true);
  EXPECT_NEAR(premultiplied.at(1, 0).r, (100.0 / 255) / 0.2, 1e-9);
  ImageMap m;
  m.pixels = std::make_shared<const ImageMapPixels>(plain);
  m.transmit_all = 0.1;
  EXPECT_NEAR(m.at({0.75, 0.5, 0}).transmit, 0.9, 1e-6);
  EXPECT_NEAR(m.at({0.25, 0.5, 0}).transmit, 0.1, 1e-6);
  m.interpolate = true;
  EXPECT_NEAR(m.at({0.5, 0.5, 0}).transmit, 0.5, 1e-6);  // halfway between the two centres
  EXPECT_TRUE(m.can_transmit());
  // The working gamma re-encodes the linear colours: c^(1/G).
  EXPECT_NEAR(decode_image_map(image, 1.0, nullptr, false, 2.0).at(1, 0).r, std::sqrt(100.0 / 255), 1e-9);
  // An alpha that is opaque everywhere is dropped: the map is opaque.
  image.alpha = {255, 255};
  EXPECT_FALSE(decode_image_map(image, 1.0).has_alpha());
}

TEST_F(ImageMapParser, AMissingFileIsAnErrorAtItsName) {
  const InputError e = parse_error("\nplane { z, 0 pigment { image_map { png \"missing.png\" } } }\n");
  EXPECT_TRUE(contains(e.what(), "cannot find the image_map file \"missing.png\"")) << e.what();
  EXPECT_EQ(e.loc().line, 2u);
  EXPECT_EQ(e.loc().column, 40u);  // the file name
}

TEST_F(ImageMapParser, AFileThatIsNotAPngIsAnError) {
  const InputError e = parse_error("plane { z, 0 pigment { image_map { png \"fake.png\" } } }\n");
  EXPECT_TRUE(contains(e.what(), "not a PNG file")) << e.what();
  EXPECT_TRUE(contains(e.what(), "fake.png")) << e.what();
  EXPECT_EQ(e.loc().column, 40u);
}

TEST_F(ImageMapParser, UnreadableTypesAreRefusedClearly) {
  const InputError iff = parse_error("plane { z, 0 pigment { image_map { iff \"picture.iff\" } } }\n");
  EXPECT_TRUE(contains(iff.what(), "'iff' files are not supported")) << iff.what();
  EXPECT_EQ(iff.loc().column, 36u);
  const InputError by_name = parse_error("plane { z, 0 pigment { image_map { \"picture.bmp\" } } }\n");
  EXPECT_TRUE(contains(by_name.what(), "cannot tell the type of \"picture.bmp\"")) << by_name.what();
  EXPECT_EQ(by_name.loc().column, 36u);
  // A PNG named as a GIF: read as a GIF (the keyword decides), an error at the name that
  // says what the bytes are.
  const InputError wrong = parse_error("plane { z, 0 pigment { image_map { gif \"two.png\" } } }\n");
  EXPECT_TRUE(contains(wrong.what(), "not a GIF file")) << wrong.what();
  EXPECT_TRUE(contains(wrong.what(), "look like a png file")) << wrong.what();
  EXPECT_EQ(wrong.loc().column, 40u);
  const InputError bad_type = parse_error("plane { z, 0 pigment { image_map { png \"two.png\" map_type 3.5 } } }\n");
  EXPECT_TRUE(contains(bad_type.what(), "there is no map_type 3.5")) << bad_type.what();
  // POV-Ray's torus map is drawn. As in POV-Ray 3.7, an image_map has no map_type 7 (nor
  // 3, 4, 6, …), while image_pattern, bump_map and material_map take those as planar.
  const auto torus = parse("plane { z, 0 pigment { image_map { png \"two.png\" map_type 5 } } }\n");
  EXPECT_TRUE(torus.warnings.empty());
  EXPECT_EQ(torus.objects[0].texture->pigment.image_map.mapping, ImageMapping::torus);
  const InputError seven = parse_error("plane { z, 0 pigment { image_map { png \"two.png\" map_type 7 } } }\n");
  EXPECT_TRUE(contains(seven.what(), "there is no map_type 7")) << seven.what();
  EXPECT_EQ(seven.loc().column, 59u);
  const auto pattern = parse("plane { z, 0 pigment { image_pattern { png \"two.png\" map_type 7 } } }\n"
                             "plane { z, 0 normal { bump_map { png \"two.png\" map_type 7 } } }\n");
  EXPECT_TRUE(pattern.warnings.empty());
  EXPECT_EQ(pattern.objects[0].texture->pigment.image_map.mapping, ImageMapping::planar);
  EXPECT_EQ(pattern.objects[1].texture->normal.image_map.mapping, ImageMapping::planar);
  EXPECT_THROW(parse("plane { z, 0 pigment { image_pattern { png \"two.png\" map_type 7.5 } } }\n"), InputError);
}

TEST_F(ImageMapParser, FilesOutsideTheAllowedFoldersAreRefused) {
  const InputError e = parse_error("plane { z, 0 pigment { image_map { png \"/etc/passwd.png\" } } }\n");
  // Not found (it does not exist) or not allowed: never read.
  EXPECT_TRUE(contains(e.what(), "cannot find") || contains(e.what(), "not allowed")) << e.what();
  const auto outside = dir.parent_path() / ("solidray_image_map_outside_" + std::to_string(::getpid()) + ".png");
  std::filesystem::copy_file(dir / "two.png", outside, std::filesystem::copy_options::overwrite_existing);
  const InputError refused =
      parse_error("plane { z, 0 pigment { image_map { png \"../" + outside.filename().string() + "\" } } }\n");
  std::filesystem::remove(outside);
  EXPECT_TRUE(contains(refused.what(), "is not allowed")) << refused.what();
}

}  // namespace
}  // namespace solidray
