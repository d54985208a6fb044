#include "core/transform.hpp"

#include <gtest/gtest.h>

#include <random>

namespace solidray {
namespace {

void expect_near(const Vec3& a, const Vec3& b, double eps = 1e-12) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
  EXPECT_NEAR(a.z, b.z, eps);
}

TEST(Transform, RotationsFollowPovRaysLeftHandedSense) {
  // research/povray.md §1: rotate 90*y sends +x to −z and +z to +x; rotate 90*z sends +x to +y.
  expect_near(Transform::rotate_degrees({0, 90, 0}).point({1, 0, 0}), {0, 0, -1});
  expect_near(Transform::rotate_degrees({0, 90, 0}).point({0, 0, 1}), {1, 0, 0});
  expect_near(Transform::rotate_degrees({0, 0, 90}).point({1, 0, 0}), {0, 1, 0});
  expect_near(Transform::rotate_degrees({90, 0, 0}).point({0, 1, 0}), {0, 0, 1});
}

TEST(Transform, RotateAppliesXThenYThenZ) {
  const Vec3 p{0.3, -1.2, 2.5};
  const Transform combined = Transform::rotate_degrees({30, 40, 50});
  const Transform stepwise = Transform::rotate_degrees({30, 0, 0})
                                 .then(Transform::rotate_degrees({0, 40, 0}))
                                 .then(Transform::rotate_degrees({0, 0, 50}));
  expect_near(combined.point(p), stepwise.point(p));
}

TEST(Transform, AxisRotationAgreesWithCoordinateRotations) {
  const Vec3 p{0.3, -1.2, 2.5};
  expect_near(Transform::axis_rotate_degrees({0, 1, 0}, 37).point(p), Transform::rotate_degrees({0, 37, 0}).point(p));
  expect_near(Transform::axis_rotate_degrees({1, 0, 0}, -12).point(p), Transform::rotate_degrees({-12, 0, 0}).point(p));
}

TEST(Transform, ThenComposesInWrittenOrder) {
  const Transform t = Transform::scale({2, 2, 2}).then(Transform::translate({1, 0, 0}));
  expect_near(t.point({1, 1, 1}), {3, 2, 2});
  const Transform u = Transform::translate({1, 0, 0}).then(Transform::scale({2, 2, 2}));
  expect_near(u.point({1, 1, 1}), {4, 2, 2});
}

TEST(Transform, InverseUndoesRandomAffineTransforms) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int i = 0; i < 100; ++i) {
    const Transform t = Transform::rotate_degrees({u(rng) * 60, u(rng) * 60, u(rng) * 60})
                            .then(Transform::scale({u(rng) + 3.5, u(rng) + 3.5, 0.2 + std::abs(u(rng))}))
                            .then(Transform::translate({u(rng), u(rng), u(rng)}));
    const Vec3 p{u(rng), u(rng), u(rng)};
    expect_near(t.inverse_point(t.point(p)), p, 1e-11);
    const Transform fresh(t.matrix());  // inverse computed from the matrix alone
    expect_near(fresh.inverse_point(t.point(p)), p, 1e-11);
  }
}

TEST(Transform, NormalsUseTheInverseTranspose) {
  // A plane x + y = 0 scaled by 2 in x becomes x/2 + y = 0, whose normal is (1/2, 1, 0).
  const Transform t = Transform::scale({2, 1, 1});
  const Vec3 n = normalize(t.normal({1, 1, 0}));
  expect_near(n, normalize(Vec3(0.5, 1, 0)));
  // The tangent (1, −1, 0) maps to (2, −1, 0), still perpendicular to the new normal.
  EXPECT_NEAR(dot(n, t.vector({1, -1, 0})), 0, 1e-15);
}

TEST(Transform, PovRayMatrixRowsTranslateLast) {
  const Transform t(Matrix4::from_povray_rows({1, 0, 0, 0, 1, 0, 0, 0, 1, 5, 6, 7}));
  expect_near(t.point({1, 2, 3}), {6, 8, 10});
  // m10 = 2 (row 1, column 0) means x' = x + 2y.
  const Transform shear(Matrix4::from_povray_rows({1, 0, 0, 2, 1, 0, 0, 0, 1, 0, 0, 0}));
  expect_near(shear.point({1, 1, 0}), {3, 1, 0});
}

TEST(Transform, BoundsCoverTheTransformedBox) {
  const Transform t = Transform::rotate_degrees({0, 45, 0});
  const Bounds3 b = t.bounds({Vec3(-1), Vec3(1)});
  EXPECT_NEAR(b.hi.x, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(b.lo.z, -std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(t.bounds(Bounds3::infinite()).lo.x < -1e300);
}

// A box infinite along some axes: a world axis stays bounded exactly when it depends only
// on bounded object axes, and then it matches the finite box's result.
TEST(Transform, BoundsOfAPartlyInfiniteBox) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const Bounds3 column{{-1, -inf, -2}, {1, inf, 2}};  // infinite along y only
  const Bounds3 finite{{-1, -5, -2}, {1, 5, 2}};
  const Transform turn = Transform::rotate_degrees({0, 45, 0}).then(Transform::translate({3, 4, 5}));
  const Bounds3 b = turn.bounds(column), f = turn.bounds(finite);
  for (int axis : {0, 2}) {
    EXPECT_NEAR(b.lo[axis], f.lo[axis], 1e-12);
    EXPECT_NEAR(b.hi[axis], f.hi[axis], 1e-12);
  }
  EXPECT_EQ(b.lo.y, -inf);
  EXPECT_EQ(b.hi.y, inf);
  // Tilted about x, y and z both take some of the object's y: only x stays bounded.
  const Bounds3 tilted = Transform::rotate_degrees({30, 0, 0}).bounds(column);
  EXPECT_NEAR(tilted.hi.x, 1, 1e-12);
  EXPECT_EQ(tilted.hi.z, inf);
  EXPECT_EQ(tilted.lo.y, -inf);
  EXPECT_FALSE(std::isnan(tilted.lo.x));
  // A half-space y ≤ 2 mirrored and moved: y ≥ −2 + 1.
  const Bounds3 below{{-inf, -inf, -inf}, {inf, 2, inf}};
  const Bounds3 m = Transform::scale({1, -1, 1}).then(Transform::translate({0, 1, 0})).bounds(below);
  EXPECT_EQ(m.lo.y, -1);
  EXPECT_EQ(m.hi.y, inf);
  EXPECT_TRUE(Transform().bounds(Bounds3{}).empty());
}

}  // namespace
}  // namespace solidray
