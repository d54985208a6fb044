// square, triangular and spiral2: the entry orders and values measured from POV-Ray 3.7, and
// the properties that make them tilings (every cell one entry, neighbours different).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <set>

#include "scene/block_patterns.hpp"
#include "scene/parser_test_support.hpp"
#include "scene/pattern.hpp"

namespace solidray {
namespace {

TEST(BlockPatterns, SquareGoesRoundEachTwoByTwoBlock) {
  EXPECT_EQ(square_index({0.5, 0, 0.5}), 0);
  EXPECT_EQ(square_index({0.5, 0, 1.5}), 1);
  EXPECT_EQ(square_index({1.5, 0, 1.5}), 2);
  EXPECT_EQ(square_index({1.5, 0, 0.5}), 3);
  EXPECT_EQ(square_index({-0.5, 7, -0.5}), 2);  // columns along y, period 2 in x and z
  EXPECT_EQ(square_index({0, 0, 0}), 0);        // on the lines: the upper side (POV-Ray's x = 0 plane)
}

// Triangle centres of POV-Ray's render (a plane seen from above, a colour per entry).
TEST(BlockPatterns, TriangularEntriesAreThoseOfPovRay) {
  constexpr double h = std::numbers::sqrt3 / 2;
  // Strip 0 (0 < z < h): downward triangles centred on the integers, upward ones between.
  const int strip0[6] = {1, 0, 3, 4, 5, 2};
  const int strip1[6] = {4, 5, 2, 1, 0, 3};
  for (int c = 0; c < 12; ++c) {
    EXPECT_EQ(triangular_index({c / 2.0, 0, h / 2}), strip0[c % 6]) << c;
    EXPECT_EQ(triangular_index({c / 2.0, 0, 1.5 * h}), strip1[c % 6]) << c;
    EXPECT_EQ(triangular_index({c / 2.0 - 3, 0, -1.5 * h}), strip0[c % 6]) << c;  // period 2h in z, 3 in x
    EXPECT_EQ(triangular_index({c / 2.0 - 3, 0, -0.5 * h}), strip1[c % 6]) << c;
  }
  // The downward triangle at the origin is narrow near its lower vertex.
  EXPECT_EQ(triangular_index({0.04, 0, 0.1}), 1);
  EXPECT_EQ(triangular_index({0.1, 0, 0.1}), 0);
  EXPECT_EQ(triangular_index({-0.1, 0, 0.1}), 2);
}

// The six triangles around any vertex take six different entries, and points of one
// triangle (its centre and points near its corners) all take the same.
TEST(BlockPatterns, TriangularIsATilingWithSixColoursRoundEveryVertex) {
  constexpr double h = std::numbers::sqrt3 / 2;
  for (int s = -3; s < 3; ++s) {
    for (int i = -3; i < 3; ++i) {
      const double vx = i + (s % 2 != 0 ? 0.5 : 0.0), vz = s * h;  // a vertex
      std::set<int> around;
      for (int k = 0; k < 6; ++k) {
        const double a = std::numbers::pi / 6 + k * std::numbers::pi / 3;  // towards each centre
        const double r = 1 / std::numbers::sqrt3;
        const Vec3 centre(vx + r * std::cos(a), 0, vz + r * std::sin(a));
        const int e = triangular_index(centre);
        around.insert(e);
        // Near the vertex, inside this triangle.
        EXPECT_EQ(triangular_index({vx + 0.01 * std::cos(a), 0, vz + 0.01 * std::sin(a)}), e);
      }
      EXPECT_EQ(around.size(), 6u) << vx << " " << vz;
    }
  }
}

double spiral2(int arms, const Vec3& p) {
  Pattern pattern;
  pattern.kind = PatternKind::spiral2;
  pattern.spiral_arms = arms;
  return shape_value(raw_pattern_value(pattern, p), 1, 0, WaveType::ramp, 1);
}

// POV-Ray 3.7's pattern function { pattern { spiral2 N ramp_wave } } at random points.
TEST(BlockPatterns, Spiral2GivesPovRaysValues) {
  struct Case {
    int arms;
    double x, y, z, value;
  } cases[] = {{1, 0.340542921783, 0.462471204452, 0.801974598412, 0.3007759294},
               {1, 0.2, 0.1, 0.25, 0.8524164},
               {1, 0.2, 0.1, 0.0, 0.3524064},
               {3, 0.3, 0, 0.1, 0.9},
               {3, 0.2121320344, 0.2121320344, 0.1, 0.54999},
               {1, 0, -0.3, 0, 0.19999}};
  for (const Case& c : cases) EXPECT_NEAR(spiral2(c.arms, {c.x, c.y, c.z}), c.value, 2e-6) << c.x << " " << c.y;
  EXPECT_EQ(spiral2(3, {0, 0, 0}), 0);
}

TEST(BlockPatterns, ParsedWithEntriesDefaultsAndTruncatedArms) {
  auto pigment = [](const std::string& text) {
    static SceneDescription d;
    d = parse("sphere { 0, 1 pigment { " + text + " } }");
    return d.objects.at(0).texture->pigment;
  };
  const Pigment sq = pigment("square rgb 0.1, rgb 0.2 rgb 0.3, rgb 0.4");
  EXPECT_EQ(sq.kind, PatternKind::square);
  EXPECT_NEAR(sq.at({1.5, 0, 1.5}).rgb.r, 0.3, 1e-12);
  EXPECT_NEAR(sq.at({1.5, 0, 0.5}).rgb.r, 0.4, 1e-12);
  // Defaults measured from POV-Ray: red, green, blue, yellow (and cyan, magenta).
  const Pigment sd = pigment("square");
  EXPECT_EQ(sd.at({1.5, 0, 0.5}).rgb, Color(1, 1, 0));
  const Pigment td = pigment("triangular");
  ASSERT_EQ(td.colors.size(), 6u);
  EXPECT_EQ(td.colors[4].rgb, Color(0, 1, 1));
  EXPECT_EQ(td.colors[5].rgb, Color(1, 0, 1));
  const Pigment tp = pigment("triangular pigment { rgb 1 } pigment { rgb 0.5 } scale 2");
  EXPECT_EQ(tp.list_pigments.size(), 6u);
  EXPECT_NEAR(tp.at({0, 0, 0.2}).rgb.r, 0.5, 1e-12);
  EXPECT_EQ(pigment("spiral2 2.7").spiral_arms, 2);
  EXPECT_EQ(pigment("spiral2 -2.7").spiral_arms, -2);
  EXPECT_EQ(pigment("spiral1 2.5").spiral_arms, 2);
  EXPECT_EQ(pigment("spiral2 3").wave, WaveType::triangle);
  // In textures and normals the lists take textures and normals.
  const auto scene = parse(
      "sphere { 0, 1 texture { square texture { pigment { rgb 1 } } texture { pigment { rgb 0 } } } }\n"
      "sphere { 0, 1 normal { triangular normal { bumps 1 } normal { dents 1 } } }\n"
      "sphere { 0, 1 normal { spiral2 4, 0.3 } }");
  EXPECT_EQ(scene.objects.at(0).texture->map_textures.size(), 4u);
  EXPECT_EQ(scene.objects.at(1).texture->normal.map_normals.size(), 6u);
  EXPECT_EQ(scene.objects.at(2).texture->normal.kind, PatternKind::spiral2);
  EXPECT_DOUBLE_EQ(scene.objects.at(2).texture->normal.amount, 0.3);
  EXPECT_TRUE(scene.warnings.empty());
}

}  // namespace
}  // namespace solidray
