#include "core/vec3.hpp"

#include <gtest/gtest.h>

namespace solidray {
namespace {

TEST(Vec3, ArithmeticAndProducts) {
  const Vec3 a{1, 2, 3}, b{4, 5, 6};
  EXPECT_EQ(a + b, Vec3(5, 7, 9));
  EXPECT_EQ(b - a, Vec3(3, 3, 3));
  EXPECT_EQ(2.0 * a, Vec3(2, 4, 6));
  EXPECT_EQ(a * b, Vec3(4, 10, 18));
  EXPECT_DOUBLE_EQ(dot(a, b), 32);
  EXPECT_EQ(cross(a, b), Vec3(-3, 6, -3));
}

TEST(Vec3, CrossOfAxesFollowsTheFormula) {
  // The formula is the same in either handedness; in POV-Ray's left-handed frame
  // cross(y, z) = x is what makes `right` point right for a camera looking along +z.
  EXPECT_EQ(cross(Vec3(0, 1, 0), Vec3(0, 0, 1)), Vec3(1, 0, 0));
  EXPECT_EQ(cross(Vec3(1, 0, 0), Vec3(0, 1, 0)), Vec3(0, 0, 1));
}

TEST(Vec3, NormalizeAndLength) {
  EXPECT_DOUBLE_EQ(length(Vec3(3, 4, 12)), 13);
  EXPECT_NEAR(length(normalize(Vec3(-2, 7, 0.5))), 1.0, 1e-15);
  EXPECT_EQ(normalize(Vec3(0, 0, 0)), Vec3(0, 0, 0));  // no NaN from a zero vector
  EXPECT_EQ(min(Vec3(1, 5, 3), Vec3(2, 4, 3)), Vec3(1, 4, 3));
  EXPECT_EQ(max(Vec3(1, 5, 3), Vec3(2, 4, 3)), Vec3(2, 5, 3));
}

}  // namespace
}  // namespace solidray
