#include "core/roots.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace solidray {
namespace {

TEST(SolveQuadratic, TwoRootsInOrder) {
  double r[2];
  ASSERT_EQ(solve_quadratic(1, -3, 2, r), 2);  // (t−1)(t−2)
  EXPECT_DOUBLE_EQ(r[0], 1);
  EXPECT_DOUBLE_EQ(r[1], 2);
  ASSERT_EQ(solve_quadratic(-2, 0, 8, r), 2);  // −2(t−2)(t+2)
  EXPECT_DOUBLE_EQ(r[0], -2);
  EXPECT_DOUBLE_EQ(r[1], 2);
}

TEST(SolveQuadratic, NoRealRootsAndDoubleRoot) {
  double r[2];
  EXPECT_EQ(solve_quadratic(1, 0, 1, r), 0);
  ASSERT_EQ(solve_quadratic(1, -2, 1, r), 2);
  EXPECT_DOUBLE_EQ(r[0], 1);
  EXPECT_DOUBLE_EQ(r[1], 1);
}

TEST(SolveQuadratic, LinearWhenLeadingCoefficientIsZero) {
  double r[2];
  ASSERT_EQ(solve_quadratic(0, 2, -4, r), 1);
  EXPECT_DOUBLE_EQ(r[0], 2);
  EXPECT_EQ(solve_quadratic(0, 0, 1, r), 0);
}

TEST(SolveQuadratic, NoCancellationForWidelySeparatedRoots) {
  // Roots 1e-8 and 1e8: the naive formula loses the small root entirely.
  double r[2];
  ASSERT_EQ(solve_quadratic(1, -(1e8 + 1e-8), 1, r), 2);
  EXPECT_NEAR(r[0], 1e-8, 1e-22);
  EXPECT_NEAR(r[1], 1e8, 1e-6);
}

}  // namespace
}  // namespace solidray
