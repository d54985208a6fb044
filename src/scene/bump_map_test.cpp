// bump_map: the tilt of each pixel, its frame across the normal, interpolation, once, palette
// indices, and the parser (items, defaults, the file's values taken as they are). The
// expected numbers are POV-Ray 3.7's, read back from its renders (bump_map.hpp).
#include "scene/bump_map.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "image/image.hpp"
#include "scene/material.hpp"
#include "scene/parser.hpp"

namespace solidray {
namespace {

// An image given as the file's rows, top first, of grey levels 0 … 255.
std::shared_ptr<ImageMapPixels> grey_pixels(const std::vector<std::vector<int>>& file_rows) {
  auto p = std::make_shared<ImageMapPixels>();
  p->height = static_cast<int>(file_rows.size());
  p->width = static_cast<int>(file_rows[0].size());
  p->rgb.resize(static_cast<std::size_t>(p->width * p->height));
  for (int row = 0; row < p->height; ++row)
    for (int i = 0; i < p->width; ++i)
      p->rgb[static_cast<std::size_t>((p->height - 1 - row) * p->width + i)] = Color(file_rows[row][i] / 255.0);
  return p;
}

// 8×8, every row 0 32 64 128 255 255 0 0 (the probe image the measurements used).
ImageMap ramp_map() {
  std::vector<std::vector<int>> rows(8, {0, 32, 64, 128, 255, 255, 0, 0});
  ImageMap m;
  m.pixels = grey_pixels(rows);
  return m;
}

// 8×8 black with one white pixel in the file's row 3, column 3.
ImageMap impulse_map() {
  std::vector<std::vector<int>> rows(8, std::vector<int>(8, 0));
  rows[3][3] = 255;
  ImageMap m;
  m.pixels = grey_pixels(rows);
  return m;
}

// The centre of the pixel in column i and the file's row `row` (top first) of an 8×8 image.
Vec3 centre(int i, int row) { return {(i + 0.5) / 8, (8 - row - 0.5) / 8, 0}; }

void expect_near(const Vec3& a, const Vec3& b, double tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(BumpMap, AnImpulseTiltsItsPixelAndTheTwoDiagonallyAbove) {
  // POV-Ray, plane z seen from −z (the normal facing the ray is −z), bump_size 0.1:
  // n_x/n_z = +0.05 at (2, row 2), −0.05 at (4, row 2); n_y/n_z = +0.1 at the pixel itself
  // and −0.05 at (2, row 2) and (4, row 2); nothing elsewhere.
  const ImageMap m = impulse_map();
  const Vec3 n{0, 0, -1};
  for (int row = 0; row < 8; ++row) {
    for (int i = 0; i < 8; ++i) {
      const Vec3 t = normalize(bump_map_normal(m, false, 0.1, n, centre(i, row)));
      double rx = 0, ry = 0;
      if (row == 2 && (i == 2 || i == 4)) {
        rx = i == 2 ? 0.05 : -0.05;
        ry = -0.05;
      }
      if (row == 3 && i == 3) ry = 0.1;
      EXPECT_NEAR(t.x / t.z, rx, 1e-12) << i << ", " << row;
      EXPECT_NEAR(t.y / t.z, ry, 1e-12) << i << ", " << row;
    }
  }
  // Within a pixel the tilt is constant without interpolation.
  expect_near(bump_map_normal(m, false, 0.1, n, {3.01 / 8, 4.99 / 8, 0}),
              bump_map_normal(m, false, 0.1, n, {3.99 / 8, 4.01 / 8, 0}), 0);
}

TEST(BumpMap, TheFrameLeansAcrossAnyNormal) {
  const ImageMap m = ramp_map();
  // POV-Ray's plane <0.6, 0, 0.8> seen from −z, bump_size 1, column 3 and columns 5, 6.
  expect_near(normalize(bump_map_normal(m, false, 1, {-0.6, 0, -0.8}, centre(3, 4))), {-0.8369, 0.1149, -0.5352}, 2e-4);
  expect_near(normalize(bump_map_normal(m, false, 1, {-0.6, 0, -0.8}, centre(5, 4))), {-0.1633, -0.4082, -0.8981},
              2e-4);
  // <0, 0.6, 0.8> from −z, column 5.
  expect_near(normalize(bump_map_normal(m, false, 1, {0, -0.6, -0.8}, centre(5, 4))), {0.4082, -0.8165, -0.4082}, 2e-4);
  // A plane facing +y (along the image's v axis: every point reads the bottom row), POV-Ray's
  // columns 6 and 5: the frame falls back to ẑ × n.
  expect_near(normalize(bump_map_normal(m, false, 1, {0, 1, 0}, {6.5 / 8, 0, 0.3})), {0.4082, 0.8165, 0.4082}, 2e-4);
  expect_near(normalize(bump_map_normal(m, false, 1, {0, 1, 0}, {5.5 / 8, 0, 0.3})), {0.4082, 0.8165, -0.4082}, 2e-4);
  // The tilt lies across n: its length grows as the bump size does, linearly.
  const Vec3 n = normalize(Vec3{0.3, -0.5, 0.8});
  const Vec3 t1 = bump_map_normal(m, false, 1, n, centre(3, 1)) - n;
  const Vec3 t4 = bump_map_normal(m, false, 4, n, centre(3, 1)) - n;
  EXPECT_NEAR(dot(t1, n), 0, 1e-12);
  expect_near(t4, t1 * 4, 1e-12);
}

TEST(BumpMap, NeighboursWrapRoundTheEdgesAlsoForOnce) {
  // Columns 255 0 0 0 0 0 0 128: POV-Ray's column 0 leans by −0.251 and its last by +0.5
  // across (its neighbour across the edge is the other side's), with or without once.
  std::vector<std::vector<int>> rows(8, {255, 0, 0, 0, 0, 0, 0, 128});
  ImageMap m;
  m.pixels = grey_pixels(rows);
  for (bool once : {false, true}) {
    m.once = once;
    const Vec3 first = bump_map_normal(m, false, 1, {0, 0, -1}, centre(0, 4));
    const Vec3 last = bump_map_normal(m, false, 1, {0, 0, -1}, centre(7, 4));
    EXPECT_NEAR(first.x / first.z, -0.2510, 1e-4);
    EXPECT_NEAR(first.y / first.z, 0.7490, 1e-4);
    EXPECT_NEAR(last.x / last.z, 0.5, 1e-4);
    EXPECT_NEAR(last.y / last.z, 0.0020, 1e-4);
  }
  // Outside a once image: no tilt; without once the image repeats.
  m.once = true;
  expect_near(bump_map_normal(m, false, 1, {0, 0, -1}, {1.5, 0.5, 0}), {0, 0, -1}, 0);
  m.once = false;
  expect_near(bump_map_normal(m, false, 1, {0, 0, -1}, {1 + 0.5 / 8, 0.5, 0}),
              bump_map_normal(m, false, 1, {0, 0, -1}, {0.5 / 8, 0.5, 0}), 1e-12);
}

TEST(BumpMap, TheFarEdgesOfAOnceImageReadTheFirstColumnAndBottomRow) {
  // As for image_map: u = 1 and v = 1, still inside a once image, wrap to pixel 0.
  ImageMap m = ramp_map();
  m.once = true;
  const Vec3 n{0, 0, -1};
  expect_near(bump_map_normal(m, false, 1, n, {1, 0.3, 0}), bump_map_normal(m, false, 1, n, {0, 0.3, 0}), 1e-12);
  expect_near(bump_map_normal(m, false, 1, n, {0.45, 1, 0}), bump_map_normal(m, false, 1, n, {0.45, 0, 0}), 1e-12);
  // ... and differ from the last column's tilt.
  const Vec3 last = bump_map_normal(m, false, 1, n, {0.99, 0.3, 0});
  EXPECT_GT(std::abs(last.x - bump_map_normal(m, false, 1, n, {1, 0.3, 0}).x), 0.05);
}

TEST(BumpMap, InterpolationMixesThePixelTiltsBetweenTheirCentres) {
  ImageMap m = impulse_map();
  m.interpolate = true;
  const Vec3 n{0, 0, -1};
  // At a pixel's centre its own tilt; a quarter of the way to the next centre, the mix.
  const Vec3 at = bump_map_normal(m, false, 0.1, n, centre(3, 3));
  EXPECT_NEAR(at.y / at.z, 0.1, 1e-12);
  const Vec3 between = bump_map_normal(m, false, 0.1, n, {(3.5 + 0.25) / 8, 4.5 / 8, 0});
  EXPECT_NEAR(between.y / between.z, 0.075, 1e-12);
  // POV-Ray's 255 0 0 0 0 0 0 128 columns, 1/16 of a pixel inside the left edge: 0.078
  // across, once or not (the left sample, taken modulo the width, lies inside the image).
  ImageMap edge;
  edge.pixels = grey_pixels(std::vector<std::vector<int>>(8, {255, 0, 0, 0, 0, 0, 0, 128}));
  edge.interpolate = true;
  for (bool once : {false, true}) {
    edge.once = once;
    const Vec3 t = bump_map_normal(edge, false, 1, n, {0.0625 / 8, 0.5, 0});
    EXPECT_NEAR(t.x / t.z, 0.078, 1e-3);
  }
  // Rows 255 0 0 0 0 0 0 128 (top first): POV-Ray's tilts up the last 10 and first 10 render
  // rows of 64 (8 per pixel), with and without once.
  ImageMap rows;
  rows.pixels = grey_pixels({{255, 255, 255, 255, 255, 255, 255, 255},
                             std::vector<int>(8, 0),
                             std::vector<int>(8, 0),
                             std::vector<int>(8, 0),
                             std::vector<int>(8, 0),
                             std::vector<int>(8, 0),
                             std::vector<int>(8, 0),
                             std::vector<int>(8, 128)});
  rows.interpolate = true;
  const double once_top[] = {0.562, 0.687, 0.812, 0.938, 0.938, 0.812, 0.687, 0.562, 0.438, 0.313};
  const double once_bottom[] = {-0.345, -0.282, -0.718, -0.655, -0.592, -0.529, -0.436, -0.311, -0.186, -0.061};
  const double repeat_top[] = {0.345, 0.532, 0.719, 0.906, 0.938, 0.812, 0.687, 0.562, 0.438, 0.313};
  const double repeat_bottom[] = {-0.501, -0.500, -0.500, -0.499, -0.499, -0.498, -0.404, -0.217, -0.030, 0.157};
  for (bool once : {false, true}) {
    rows.once = once;
    for (int r = 0; r < 10; ++r) {
      // Render row r (top first) of 64 over the unit square, and row 54 + r.
      const Vec3 top = bump_map_normal(rows, false, 1, n, {0.57, 1 - (r + 0.5) / 64, 0});
      const Vec3 bottom = bump_map_normal(rows, false, 1, n, {0.57, 1 - (54 + r + 0.5) / 64, 0});
      EXPECT_NEAR(top.y / top.z, once ? once_top[r] : repeat_top[r], 1.5e-3) << once << " " << r;
      EXPECT_NEAR(bottom.y / bottom.z, once ? once_bottom[r] : repeat_bottom[r], 1.5e-3) << once << " " << r;
    }
  }
  // POV-Ray's value half a render pixel off the centre at 8 render pixels per image pixel:
  // 0.9375² of the peak (0.044 of 0.05).
  const Vec3 near = bump_map_normal(m, false, 0.1, n, {(2.5 - 1.0 / 16) / 8, (5.5 + 1.0 / 16) / 8, 0});
  EXPECT_NEAR(near.x / near.z, 0.05 * 0.9375 * 0.9375, 1e-12);
}

TEST(BumpMap, UseIndexTakesThePaletteIndexItself) {
  // POV-Ray: indices 0 1 2 16 128 255 0 0 across lean by ½·(difference of the indices),
  // unscaled (7.5 at column 2); use_color, the default, by the palette's colours.
  auto p = grey_pixels(std::vector<std::vector<int>>(8, {255, 254, 253, 239, 127, 0, 255, 255}));
  const std::vector<int> indices{0, 1, 2, 16, 128, 255, 0, 0};
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i) p->palette_index.push_back(static_cast<std::uint8_t>(indices[i]));
  ImageMap m;
  m.pixels = p;
  const Vec3 by_index = bump_map_normal(m, true, 1, {0, 0, -1}, centre(2, 4));
  EXPECT_NEAR(by_index.x / by_index.z, 7.5, 1e-12);
  const Vec3 by_colour = bump_map_normal(m, false, 1, {0, 0, -1}, centre(0, 4));
  EXPECT_NEAR(by_colour.x / by_colour.z, 0.5 * (254 - 255) / 255.0, 1e-12);
  // use_index on an image without a palette: its colours.
  ImageMap plain = ramp_map();
  expect_near(bump_map_normal(plain, true, 1, {0, 0, -1}, centre(3, 4)),
              bump_map_normal(plain, false, 1, {0, 0, -1}, centre(3, 4)), 0);
}

class BumpMapParser : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = std::filesystem::temp_directory_path() / ("solidray_bump_map_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    Image image;  // 2×1: a grey of 128, then black
    image.width = 2;
    image.height = 1;
    image.samples = {128, 128, 128, 0, 0, 0};
    write_image(image, dir / "bumps.png", ImageFormat::png);
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  SceneDescription parse(const std::string& text) {
    std::ofstream(dir / "scene.pov") << text;
    return parse_scene_file(dir / "scene.pov", {});
  }
  std::filesystem::path dir;
};

TEST_F(BumpMapParser, ReadsItsItemsAndTakesTheFilesValuesAsTheyAre) {
  const auto scene = parse(
      "plane { z, 0 normal { bump_map { png \"bumps.png\" bump_size 3 use_index interpolate 2 once } scale 2 } }\n"
      "plane { z, 0 normal { bump_map { \"bumps.png\" map_type 1 } bump_size 2 } }\n"
      "plane { z, 0 normal { bump_map { png \"bumps.png\" use_index use_color } } }\n");
  ASSERT_EQ(scene.objects.size(), 3u);
  EXPECT_TRUE(scene.warnings.empty()) << scene.warnings[0];
  const Normal& a = scene.objects[0].texture->normal;
  EXPECT_EQ(a.kind, PatternKind::image_map);
  EXPECT_TRUE(a.active());
  EXPECT_EQ(a.amount, 3);
  EXPECT_TRUE(a.bump_use_index);
  EXPECT_TRUE(a.image_map.once);
  EXPECT_TRUE(a.image_map.interpolate);
  // Gamma 1: the grey of 128 is a height of 128/255 (POV-Ray: 0.502).
  EXPECT_NEAR(a.image_map.pixels->at(0, 0).r, 128 / 255.0, 1e-12);
  const Normal& b = scene.objects[1].texture->normal;
  EXPECT_EQ(b.amount, 2);  // a bump_size after the map is the same amount
  EXPECT_EQ(b.image_map.mapping, ImageMapping::spherical);
  const Normal& c = scene.objects[2].texture->normal;
  EXPECT_EQ(c.amount, 0.5);  // POV-Ray's default bump_size
  EXPECT_FALSE(c.bump_use_index);
  // The plane's normal tilts: at the black pixel both diagonal neighbours below (the image
  // wraps) are the grey one, so b = 128/255 − 0, times the default bump_size ½, up.
  const Vec3 tilted = c.perturb({0, 0, 1}, {0.75, 0.5, 0});
  EXPECT_NEAR(tilted.x, 0, 1e-12);
  EXPECT_NEAR(tilted.y / tilted.z, 0.5 * 128 / 255.0, 1e-12);
}

TEST_F(BumpMapParser, BadItemsAreErrors) {
  try {
    parse("plane { z, 0 normal { bump_map { png \"bumps.png\" bump_size } } }");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected an expression but found '}'"), std::string::npos) << e.what();
    EXPECT_EQ(e.loc().line, 1);
    EXPECT_EQ(e.loc().column, 60);
  }
  try {
    parse("plane { z, 0 normal { bump_map { png \"missing.png\" } } }");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot find the bump_map file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace solidray
