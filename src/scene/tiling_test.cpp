// tiling N: the measured tilings against POV-Ray's values, and the properties that make
// them tilings (the tiles cover the plane once; values stay in [0, 1]).

#include "scene/tiling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

namespace solidray {
namespace {

// Points inside the square [−20, 20]² from a fixed linear congruential sequence.
struct Points {
  std::uint64_t state = 12345;
  double next() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0 * 40 - 20;
  }
};

// POV-Ray 3.7's values (16-bit renders of a plane seen from above through a grey colour map
// from 0 to 1, read back exactly) at four points of a 16 × 16 grid for each tiling, away
// from the tiles' edges; one step of 16 bits is 1.5·10⁻⁵.
struct Measured {
  int tiling;
  double x, z, value;
};
constexpr Measured measured[] = {
    {1, 2.1500, 1.5500, 0.700008},
    {1, -2.3500, -1.4500, 0.300008},
    {1, 3.6500, 2.5500, 0.300008},
    {1, -1.8500, -0.4500, 0.700008},
    {2, 1.1500, 2.5500, 0.677760},
    {2, -0.3500, 2.0500, 0.833570},
    {2, -2.8500, 3.0500, 0.610925},
    {2, 2.6500, 2.0500, 0.833570},
    {3, -2.8500, 2.0500, 0.949645},
    {3, -3.8500, 3.0500, 0.366384},
    {3, 3.6500, 3.0500, 0.833616},
    {3, 3.6500, -2.4500, 0.403235},
    {4, -2.3500, 2.0500, 0.265721},
    {4, -2.3500, 3.5500, 0.801633},
    {4, -0.3500, 3.5500, 0.801633},
    {4, 0.6500, -1.4500, 0.348638},
    {5, 3.1500, 4.0500, 0.541161},
    {5, -3.3500, -2.9500, 0.964538},
    {5, -3.8500, -1.9500, 0.165560},
    {5, 3.1500, 0.0500, 0.294850},
    {6, -3.8500, -3.4500, 0.850004},
    {6, -1.8500, 0.5500, 0.050004},
    {6, -0.3500, -3.4500, 0.650004},
    {6, 2.1500, 0.5500, 0.050004},
    {7, -3.8500, 3.0500, 0.934310},
    {7, -3.3500, -1.4500, 0.363607},
    {7, 3.1500, 1.0500, 0.444358},
    {7, 0.1500, 3.5500, 0.928679},
    {8, -3.3500, -0.4500, 0.576471},
    {8, 0.1500, 3.5500, 0.621775},
    {8, 1.6500, 3.5500, 0.456458},
    {8, 1.1500, 3.0500, 0.120897},
    {9, -3.3500, 2.5500, 0.877760},
    {9, -3.3500, -0.4500, 0.576471},
    {9, -1.8500, -1.9500, 0.748333},
    {9, 3.6500, -1.9500, 0.442496},
    {10, -1.8500, -2.4500, 0.300008},
    {10, -3.3500, 2.5500, 0.300008},
    {10, -1.8500, -0.4500, 0.300008},
    {10, -3.8500, -1.4500, 0.700008},
    {11, 3.6500, -3.4500, 0.366674},
    {11, 0.6500, -1.9500, 0.766674},
    {11, 1.1500, 2.5500, 0.366674},
    {11, -3.3500, -2.4500, 0.433341},
    {12, 1.6500, -2.4500, 0.433341},
    {12, 3.6500, -1.4500, 0.766674},
    {12, -1.3500, -0.4500, 0.433341},
    {12, -0.8500, -0.4500, 0.900008},
    {13, -0.3500, -2.9500, 0.552041},
    {13, -1.3500, -0.4500, 0.424262},
    {13, 2.1500, 2.5500, 0.404166},
    {13, -3.3500, 2.5500, 0.504570},
    {14, 3.6500, 0.0500, 0.571710},
    {14, -3.8500, -2.9500, 0.731228},
    {14, -1.3500, 3.0500, 0.474662},
    {14, -3.3500, 1.5500, 0.095048},
    {15, 1.6500, 1.0500, 0.949996},
    {15, -2.3500, 0.5500, 0.650004},
    {15, -3.8500, 0.5500, 0.850004},
    {15, 1.1500, -0.9500, 0.949996},
    {16, 0.1500, 1.5500, 0.274083},
    {16, 0.6500, 2.0500, 0.222416},
    {16, 3.1500, -1.4500, 0.571923},
    {16, 1.1500, -3.4500, 0.748333},
    {17, -1.3500, 1.5500, 0.080064},
    {17, 1.1500, -2.4500, 0.040833},
    {17, 2.1500, 4.0500, 0.905867},
    {17, 0.6500, 3.0500, 0.804669},
    {18, 0.1500, -2.9500, 0.850004},
    {18, -3.3500, 1.0500, 0.650004},
    {18, -3.3500, 4.0500, 0.949996},
    {18, -1.3500, -0.9500, 0.650004},
    {19, -2.3500, 3.0500, 0.555749},
    {19, 0.1500, -0.4500, 0.223529},
    {19, 2.1500, -2.4500, 0.162356},
    {19, 1.1500, 4.0500, 0.811734},
    {20, 3.6500, -0.9500, 0.569696},
    {20, -1.8500, -0.9500, 0.903029},
    {20, -1.8500, 3.5500, 0.899596},
    {20, -2.3500, -2.4500, 0.829023},
    {21, -3.8500, 3.5500, 0.904341},
    {21, 2.6500, -3.4500, 0.644770},
    {21, -1.8500, -0.4500, 0.878111},
    {21, -0.8500, -2.4500, 0.910567},
    {22, -2.8500, 0.5500, 0.729427},
    {22, 1.1500, 3.5500, 0.942672},
    {22, -1.8500, 3.5500, 0.789792},
    {22, -1.8500, -0.4500, 0.442496},
    {23, -2.8500, 0.0500, 0.052079},
    {23, 3.1500, -1.4500, 0.810681},
    {23, -1.3500, 1.0500, 0.600870},
    {23, -3.3500, -2.9500, 0.603265},
    {24, 0.6500, 0.0500, 0.874113},
    {24, 1.6500, -2.9500, 0.145220},
    {24, -0.3500, -2.9500, 0.887175},
    {24, -1.8500, 0.0500, 0.042344},
};

TEST(Tiling, MatchesPovRaysValuesToSixteenBits) {
  for (const Measured& m : measured)
    EXPECT_NEAR(tiling_value(m.tiling, {m.x, 0.25, m.z}), m.value, 1.6e-5) << "tiling " << m.tiling << " at (" << m.x << ", " << m.z << ")";
}

TEST(Tiling, EveryDrawnTilingCoversThePlaneOnce) {
  for (int n = 1; n <= 27; ++n) {
    if (!tiling_supported(n)) continue;
    Points pts;
    int on_edges = 0;
    for (int i = 0; i < 4000; ++i) {
      const double x = pts.next(), z = pts.next();
      const int holding = tiling_tiles_holding(n, x, z, 1e-6);
      // Within 10⁻⁶ of an edge no tile holds the point with that much to spare.
      if (holding == 0 && tiling_tiles_holding(n, x, z, -1e-6) >= 2) {
        ++on_edges;
        continue;
      }
      EXPECT_EQ(holding, 1) << "tiling " << n << " at (" << x << ", " << z << ")";
    }
    EXPECT_LT(on_edges, 10) << "tiling " << n;
  }
}

TEST(Tiling, ValuesStayInTheUnitIntervalAndYDoesNotMatter) {
  for (int n = 1; n <= 27; ++n) {
    Points pts;
    for (int i = 0; i < 500; ++i) {
      const double x = pts.next(), y = pts.next(), z = pts.next();
      const double v = tiling_value(n, {x, y, z});
      EXPECT_GE(v, 0);
      EXPECT_LE(v, 1);
      EXPECT_EQ(v, tiling_value(n, {x, 0, z}));
    }
  }
}

// POV-Ray's pavement values, measured the same way.
struct MeasuredPavement {
  int sides, tiles;
  double x, z, value;
};
constexpr MeasuredPavement measured_pavements[] = {
    {3, 1, 2.6500, -2.4500, 0.806470},
    {3, 1, 1.6500, 3.0500, 0.667247},
    {3, 1, 1.6500, -0.4500, 0.729427},
    {3, 1, 0.6500, -2.4500, 0.806470},
    {4, 1, 0.6500, 1.0500, 0.900008},
    {4, 1, -0.3500, -2.4500, 0.300008},
    {4, 1, -1.3500, 3.5500, 0.300008},
    {4, 1, 1.1500, 3.0500, 0.900008},
    {6, 1, 0.1500, 0.5500, 0.497368},
    {6, 1, 2.6500, 1.5500, 0.369360},
    {6, 1, 1.6500, -1.9500, 0.327504},
    {6, 1, -2.8500, -2.4500, 0.206470},
    {3, 2, 0.6500, 1.0500, 0.362692},
    {3, 2, -0.8500, -1.9500, 0.927504},
    {3, 2, -3.3500, -0.9500, 0.709102},
    {3, 2, -0.3500, -0.9500, 0.709102},
    {4, 2, 0.6500, 0.0500, 0.900008},
    {4, 2, 2.6500, -1.9500, 0.900008},
    {4, 2, 0.6500, -3.4500, 0.300008},
    {4, 2, -0.8500, 1.5500, 0.700008},
};

TEST(Pavement, MatchesPovRaysValuesToSixteenBits) {
  for (const MeasuredPavement& m : measured_pavements)
    EXPECT_NEAR(pavement_value(m.sides, m.tiles, {m.x, -3, m.z}), m.value, 1.6e-5)
        << "pavement " << m.sides << " sides, " << m.tiles << " tiles at (" << m.x << ", " << m.z << ")";
}

TEST(Pavement, OnlySomeAreDrawnTheOthersAreHalf) {
  for (int sides : {3, 4, 6}) EXPECT_TRUE(pavement_supported(sides, 1));
  EXPECT_TRUE(pavement_supported(3, 2));
  EXPECT_TRUE(pavement_supported(4, 2));
  EXPECT_FALSE(pavement_supported(6, 2));
  EXPECT_FALSE(pavement_supported(4, 3));
  EXPECT_EQ(pavement_value(4, 6, {0.3, 0, 0.2}), 0.5);
  // The values stay in [0, 1] and are 1 on the cells' edges: z = 0 is an edge of every one.
  for (int sides : {3, 4, 6})
    for (double x = -3; x < 3; x += 0.0625) {
      const double v = pavement_value(sides, 1, {x, 0, 0.3});
      EXPECT_GE(v, 0);
      EXPECT_LE(v, 1);
      if (sides != 6) { EXPECT_NEAR(pavement_value(sides, 1, {x + 0.01, 0, 0}), 1, 1e-12); }
    }
}

TEST(Tiling, PenroseTilingsAreNotDrawn) {
  for (int n : {25, 26, 27}) {
    EXPECT_FALSE(tiling_supported(n));
    EXPECT_EQ(tiling_value(n, {0.3, 0, 0.7}), 0.5);
  }
  for (int n = 1; n <= 24; ++n) EXPECT_TRUE(tiling_supported(n)) << n;
}

}  // namespace
}  // namespace solidray
