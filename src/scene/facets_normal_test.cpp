// facets: the statistics of the tilts against those measured from POV-Ray 3.7 (its perturbed
// normals read back through slope pigments: for size 0.1 on a sphere the median tilt was
// 2.33°, 90 % below 3.76°, the largest 6.15°; for coords 1 on a plane 17.4°, 30.3°, 41.1°).

#include "scene/facets_normal.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace solidray {
namespace {

double degrees_between(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(dot(a, b), -1.0, 1.0)) * 180 / std::numbers::pi;
}

// The median and 90th percentile of a sorted list.
double quantile(std::vector<double>& v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

TEST(Facets, SizeSnapsNormalsToFacetsOfPovRaysSize) {
  std::vector<double> tilts;
  for (int i = 0; i < 200; ++i)
    for (int j = 0; j < 100; ++j) {
      const double phi = 2 * std::numbers::pi * i / 200, theta = std::acos(1 - 2 * (j + 0.5) / 100);
      const Vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
      const Vec3 f = facets_by_size(n, 0.1);
      EXPECT_NEAR(length(f), 1, 1e-12);
      tilts.push_back(degrees_between(n, f));
    }
  EXPECT_NEAR(quantile(tilts, 0.5), 2.33, 0.3);
  EXPECT_NEAR(quantile(tilts, 0.9), 3.76, 0.4);
  EXPECT_LT(tilts.back(), 8.0);
  // Neighbouring normals share a facet; the same normal always snaps alike.
  EXPECT_EQ(facets_by_size(normalize(Vec3(0.3, 0.8, 0.2)), 0.1), facets_by_size(normalize(Vec3(0.3001, 0.8, 0.2)), 0.1));
  // Twice the size, twice the tilt.
  std::vector<double> wide;
  for (int i = 0; i < 4000; ++i) {
    const double t = i * 0.618034, z = 1 - 2 * (i + 0.5) / 4000;
    const Vec3 n(std::sqrt(1 - z * z) * std::cos(2 * std::numbers::pi * t), z, std::sqrt(1 - z * z) * std::sin(2 * std::numbers::pi * t));
    wide.push_back(degrees_between(n, facets_by_size(n, 0.2)));
  }
  EXPECT_NEAR(quantile(wide, 0.5), 4.67, 0.6);
}

TEST(Facets, CoordsTiltsEachCrackleCellAlike) {
  // Along a line of a plane: constant within cells, about 14 borders per unit.
  int borders = 0;
  Vec3 previous = facets_cell_tilt({0, 0.3, 0.2});
  std::vector<double> across;
  for (int i = 1; i <= 20000; ++i) {
    const Vec3 v = facets_cell_tilt({i * 0.0005, 0.3, 0.2});
    if (!(v == previous)) ++borders;
    previous = v;
    across.push_back(std::atan(std::hypot(v.x, v.z)) * 180 / std::numbers::pi);  // coords 1 on a floor
  }
  EXPECT_GT(borders, 10 * 12);
  EXPECT_LT(borders, 10 * 17);
  EXPECT_NEAR(quantile(across, 0.5), 17.4, 3.0);
  EXPECT_NEAR(quantile(across, 0.9), 30.3, 4.0);
}

}  // namespace
}  // namespace solidray
