// DF3 files and the density_file pattern: the format's three sample widths, POV-Ray's values
// for its three interpolations (measured with its pattern functions on small hand-made
// grids), and the errors for missing and malformed files.

#include "scene/density_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "scene/parser_test_support.hpp"

namespace solidray {
namespace {

// A grid of nx × ny × nz samples value(i, j, k), `bytes` wide, as a DF3 file's bytes.
template <class F>
std::vector<std::uint8_t> df3(int nx, int ny, int nz, int bytes, F value) {
  std::vector<std::uint8_t> out = {std::uint8_t(nx >> 8), std::uint8_t(nx), std::uint8_t(ny >> 8),
                                   std::uint8_t(ny),      std::uint8_t(nz >> 8), std::uint8_t(nz)};
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::uint64_t v = value(i, j, k);
        for (int b = bytes - 1; b >= 0; --b) out.push_back(std::uint8_t(v >> (8 * b)));
      }
  return out;
}

// The grid of the measurements: 4 × 3 × 2, sample (i, j, k) = 10·(i + 4j + 12k) + 5.
DensityGrid probe_grid() {
  return parse_df3(df3(4, 3, 2, 1, [](int i, int j, int k) { return 10 * (i + 4 * j + 12 * k) + 5; }));
}

TEST(DensityFile, ReadsEightSixteenAndThirtyTwoBitSamples) {
  const DensityGrid g8 = probe_grid();
  EXPECT_EQ(g8.bytes, 1);
  EXPECT_DOUBLE_EQ(g8.sample(1, 2, 1), (10 * (1 + 8 + 12) + 5) / 255.0);
  const DensityGrid g16 = parse_df3(df3(4, 3, 2, 2, [](int i, int j, int k) { return (i + 4 * j + 12 * k) * 2000 + 123; }));
  EXPECT_EQ(g16.bytes, 2);
  // POV-Ray: 0.612237736 at (0.1, 0.9, 0.75), the cell (0, 2, 1).
  EXPECT_NEAR(density_file_value(g16, 0, {0.1, 0.9, 0.75}), 0.612237736, 1e-9);
  const DensityGrid g32 =
      parse_df3(df3(4, 3, 2, 4, [](int i, int j, int k) { return std::uint64_t(i + 4 * j + 12 * k) * 150000000 + 77; }));
  EXPECT_EQ(g32.bytes, 4);
  EXPECT_NEAR(density_file_value(g32, 0, {0.85, 0.9, 0.75}), 0.803265739, 1e-9);
}

TEST(DensityFile, NearestIsTheCellAndZeroOutsideTheUnitCube) {
  const DensityGrid g = probe_grid();
  // POV-Ray along x at y = 0.5, z = 0.25: 45/255 up to x = 0.25, then 55/255 …; 0 from x = 1.
  EXPECT_NEAR(density_file_value(g, 0, {0, 0.5, 0.25}), 45 / 255.0, 1e-12);
  EXPECT_NEAR(density_file_value(g, 0, {0.2499, 0.5, 0.25}), 45 / 255.0, 1e-12);
  EXPECT_NEAR(density_file_value(g, 0, {0.25, 0.5, 0.25}), 55 / 255.0, 1e-12);
  EXPECT_NEAR(density_file_value(g, 0, {0.975, 0.5, 0.25}), 75 / 255.0, 1e-12);
  for (int interpolate = 0; interpolate < 3; ++interpolate) {
    EXPECT_EQ(density_file_value(g, interpolate, {1, 0.5, 0.25}), 0);
    EXPECT_EQ(density_file_value(g, interpolate, {-0.025, 0.5, 0.25}), 0);
    EXPECT_EQ(density_file_value(g, interpolate, {0.5, 0.5, 1.2}), 0);
  }
}

// POV-Ray's values along x at y = 0.5, z = 0.25 (trilinear and tricubic) and along y and z.
TEST(DensityFile, TrilinearAndTricubicGivePovRaysValues) {
  const DensityGrid g = probe_grid();
  struct Case {
    double x, linear, cubic;
  } along_x[] = {{0, 0.4901961, 0.5196079},     {0.05, 0.4980392, 0.5174118}, {0.35, 0.5450980, 0.5745099},
                 {0.625, 0.5882353, 0.6274511}, {0.75, 0.6078431, 0.6372550}, {0.975, 0.5019608, 0.5257255}};
  for (const Case& c : along_x) {
    EXPECT_NEAR(density_file_value(g, 1, {c.x, 0.5, 0.25}), c.linear, 2e-7) << c.x;
    EXPECT_NEAR(density_file_value(g, 2, {c.x, 0.5, 0.25}), c.cubic, 2e-7) << c.x;
  }
  // Along y (3 samples: the sample before the first is sample 0, POV-Ray's unsigned index).
  EXPECT_NEAR(density_file_value(g, 2, {0.3, 0.025, 0.3}), 0.378339499, 1e-7);
  EXPECT_NEAR(density_file_value(g, 2, {0.3, 0.25, 0.3}), 0.485578477, 1e-7);
  EXPECT_NEAR(density_file_value(g, 2, {0.3, 0.5, 0.175}), 0.463960797, 1e-7);
}

TEST(DensityFile, TricubicClampsBelowZeroAndKeepsValuesAboveOne) {
  // Five samples along x: the sample before the first is sample 0 ((2⁶⁴ − 1) mod 5 = 0).
  const std::uint8_t five[5] = {10, 200, 60, 240, 30};
  const DensityGrid g = parse_df3(df3(5, 1, 1, 1, [&](int i, int, int) { return five[i]; }));
  EXPECT_NEAR(density_file_value(g, 2, {0.025, 0.5, 0.5}), 0.10555, 1e-5);
  EXPECT_NEAR(density_file_value(g, 2, {0.625, 0.5, 0.5}), 0.90633, 1e-5);
  EXPECT_EQ(density_file_value(g, 2, {0.875, 0.5, 0.5}), 0);  // the spline dips below 0
  EXPECT_NEAR(density_file_value(g, 2, {0.975, 0.5, 0.5}), 0.00452, 1e-5);
  EXPECT_NEAR(density_file_value(g, 1, {0.925, 0.5, 0.5}), 0.06863, 1e-5);  // wraps to sample 0
  // Four samples 255, 255, 0, 0: the spline rises above 1 between the first two (POV-Ray's
  // pattern then wraps it to 0.125).
  const DensityGrid over = parse_df3(df3(4, 1, 1, 1, [](int i, int, int) { return i < 2 ? 255 : 0; }));
  EXPECT_NEAR(density_file_value(over, 2, {0.125, 0.5, 0.5}), 1.125, 1e-12);
  // The sample before the first of n is (2⁶⁴ − 1) mod n: POV-Ray's values at the middle of
  // the first cell of grids whose sample i is 5i + 3.
  const struct {
    int n;
    double value;  // · 255
  } firsts[] = {{50, 0.5}, {6, 4.25}, {7, 4.875}, {8, 3.0}, {10, 3.625}, {12, 4.25}};
  for (const auto& f : firsts) {
    const DensityGrid line = parse_df3(df3(f.n, 1, 1, 1, [](int i, int, int) { return (5 * i + 3) % 256; }));
    EXPECT_NEAR(density_file_value(line, 2, {0.5 / f.n, 0.5, 0.5}) * 255, f.value, 1e-6) << f.n;
  }
}

TEST(DensityFile, MalformedFilesAreRejected) {
  EXPECT_THROW(parse_df3({0, 1, 0}), std::runtime_error);
  EXPECT_THROW(parse_df3({0, 0, 0, 1, 0, 1}), std::runtime_error);     // a size of 0
  EXPECT_THROW(parse_df3({0, 2, 0, 1, 0, 1, 7}), std::runtime_error);  // 2 samples, 1 byte
  auto odd = df3(2, 2, 2, 2, [](int, int, int) { return 1; });
  odd.push_back(0);  // 17 bytes after the header: no sample width fits (POV-Ray refuses it too)
  EXPECT_THROW(parse_df3(odd), std::runtime_error);
}

class DensityFileParser : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = std::filesystem::temp_directory_path() / ("solidray_density_file_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto bytes = df3(4, 3, 2, 1, [](int i, int j, int k) { return 10 * (i + 4 * j + 12 * k) + 5; });
    std::ofstream(dir / "grid.df3", std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    std::ofstream(dir / "short.df3", std::ios::binary) << "abcdefgh";
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  SceneDescription parse_file(const std::string& text) {
    std::ofstream(dir / "scene.pov") << text;
    return parse_scene_file(dir / "scene.pov", {});
  }
  // "LINE:COLUMN: message" of the error parsing `text` raises.
  std::string error_of(const std::string& text) {
    try {
      parse_file(text);
    } catch (const InputError& e) {
      return std::to_string(e.loc().line) + ":" + std::to_string(e.loc().column) + ": " + e.what();
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return "";
  }
  std::filesystem::path dir;
};

TEST_F(DensityFileParser, PigmentNormalAndMediaDensity) {
  const auto scene = parse_file(
      "box { 0, 1 pigment { density_file df3 \"grid.df3\" interpolate 1 color_map { [0 rgb 0] [1 rgb 1] } } }\n"
      "box { 0, 1 pigment { rgb 1 } normal { density_file df3 \"grid.df3\", 2.6 interpolate 2 } }\n"
      "box { 0, 1 hollow pigment { rgbt 1 } interior { media { emission 1 density { density_file df3 \"grid.df3\" } } } }\n");
  ASSERT_EQ(scene.objects.size(), 3u);
  const Pigment& p = scene.objects[0].texture->pigment;
  EXPECT_EQ(p.kind, PatternKind::density_file);
  EXPECT_EQ(p.density_interpolate, 1);
  EXPECT_NEAR(p.at({0.05, 0.5, 0.25}).rgb.r, 0.4980392, 1e-7);
  const Normal& n = scene.objects[1].texture->normal;
  EXPECT_EQ(n.kind, PatternKind::density_file);
  EXPECT_EQ(n.density_interpolate, 2);
  EXPECT_DOUBLE_EQ(n.amount, 2.6);
  EXPECT_EQ(p.density_grid, n.density_grid);  // the file is read once
}

TEST_F(DensityFileParser, BadFilesAreErrorsAtTheName) {
  EXPECT_TRUE(contains(error_of("box { 0, 1 pigment { density_file df3 \"none.df3\" } }"), "1:39: cannot find the density file"));
  const std::string bad = error_of("box { 0, 1 pigment {\n density_file df3 \"short.df3\" } }");
  EXPECT_TRUE(contains(bad, "2:19: density_file \"short.df3\"")) << bad;
  EXPECT_TRUE(contains(bad, "truncated or not a DF3 file")) << bad;
  EXPECT_TRUE(contains(error_of("box { 0, 1 pigment { density_file \"grid.df3\" } }"), "'df3'"));
  EXPECT_TRUE(contains(error_of("box { 0, 1 pigment { density_file df3 \"grid.df3\" interpolate 3 } }"), "interpolate takes 0"));
}

}  // namespace
}  // namespace solidray
