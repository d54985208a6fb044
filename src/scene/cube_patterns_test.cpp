// quilted and cells against POV-Ray 3.7: the numbers are POV-Ray's
// `function { pattern { quilted control0 … control1 … } }` evaluated with #debug at parse time.

#include "scene/cube_patterns.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace solidray {
namespace {

struct Sample {
  Vec3 p;
  double value;
};

TEST(Quilted, MatchesPovRayWithDefaultControls) {
  // Along x through the middle of a cube, control0 and control1 at their defaults (1, 1).
  const std::vector<Sample> samples = {{{0.0, 0.5, 0.5}, 0.16839383}, {{0.1, 0.5, 0.5}, 0.12070470},
                                       {{0.25, 0.5, 0.5}, 0.05563010}, {{0.45, 0.5, 0.5}, 0.00274482},
                                       {{0.5, 0.5, 0.5}, 0.0},         {{0.85, 0.5, 0.5}, 0.09771894},
                                       {{1.1, 0.5, 0.5}, 0.12070470},  {{-0.1, 0.5, 0.5}, 0.12070470}};
  for (const Sample& s : samples) EXPECT_NEAR(quilted_value(s.p, 1, 1), s.value, 1e-8) << s.p.x;
}

TEST(Quilted, MatchesPovRayWithOtherControls) {
  // control0 0 control1 0: the Bézier is t³ (a face centre, an edge, a corner).
  EXPECT_NEAR(quilted_value({0, 0.5, 0.5}, 0, 0), 0.02405626, 1e-8);
  EXPECT_NEAR(quilted_value({0, 0, 0.5}, 0, 0), 0.13608276, 1e-8);
  EXPECT_NEAR(quilted_value({0, 0, 0}, 0, 0), 0.375, 1e-8);
  EXPECT_NEAR(quilted_value({0.2, 0.3, 0.5}, 0, 0), 0.00902055, 1e-8);
  // Random points, control0 0.3 control1 0.7, and control0 −0.5 control1 2 (where the
  // Bézier goes negative POV-Ray gives its magnitude: the point (−2.6158, 1.5494, 0.5466)).
  const std::vector<Sample> a = {{{-1.5722, 0.2654, -0.7803}, 0.08284824}, {{0.6235, 0.7543, -2.6068}, 0.05481180},
                                 {{-2.9210, 2.0248, -1.4439}, 0.23593830}, {{2.0188, -0.1419, 0.8344}, 0.31386972},
                                 {{-2.6158, 1.5494, 0.5466}, 0.01025077},  {{1.8055, -0.3323, 2.6135}, 0.08136781}};
  for (const Sample& s : a) EXPECT_NEAR(quilted_value(s.p, 0.3, 0.7), s.value, 1e-8) << s.p.x;
  const std::vector<Sample> b = {{{-1.5722, 0.2654, -0.7803}, 0.08006293}, {{2.0188, -0.1419, 0.8344}, 0.50109447},
                                 {{-2.6158, 1.5494, 0.5466}, 0.00447538},  {{-1.1924, -2.8139, 2.1932}, 0.27893922},
                                 {{1.2848, 2.5266, -0.6302}, 0.01305560}};
  for (const Sample& s : b) EXPECT_NEAR(quilted_value(s.p, -0.5, 2), s.value, 1e-8) << s.p.x;
}

TEST(Cells, OneValuePerUnitCube) {
  // As POV-Ray's: constant inside a cube (floor of each coordinate), new in each neighbour.
  EXPECT_EQ(cells_value({0.1, 0.1, 0.1}), cells_value({0.9, 0.9, 0.9}));
  EXPECT_EQ(cells_value({0, 0, 0}), cells_value({0.999999, 0.5, 0.5}));
  EXPECT_NE(cells_value({0.1, 0.1, 0.1}), cells_value({1.1, 0.1, 0.1}));
  EXPECT_NE(cells_value({0.1, 0.1, 0.1}), cells_value({-0.1, 0.1, 0.1}));
  EXPECT_NE(cells_value({0.1, 0.1, 0.1}), cells_value({0.1, 1.1, 0.1}));
  EXPECT_NE(cells_value({0.1, 0.1, 0.1}), cells_value({0.1, 0.1, 1.1}));
}

TEST(Cells, ValuesAreUniformInTheUnitInterval) {
  // POV-Ray's own values differ (its random table); their distribution is the same.
  int bins[10] = {};
  const int n = 20 * 20 * 20;
  double sum = 0;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      for (int k = 0; k < 20; ++k) {
        const double v = cells_value({i - 10.5, j - 10.5, k - 10.5});
        ASSERT_GE(v, 0);
        ASSERT_LT(v, 1);
        sum += v;
        ++bins[static_cast<int>(v * 10)];
      }
  EXPECT_NEAR(sum / n, 0.5, 0.02);
  for (int b : bins) EXPECT_NEAR(b, n / 10, n / 10 * 0.15);
}

}  // namespace
}  // namespace solidray
