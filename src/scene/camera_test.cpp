#include "scene/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace solidray {
namespace {

void expect_near(const Vec3& a, const Vec3& b, double eps = 1e-12) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
  EXPECT_NEAR(a.z, b.z, eps);
}

TEST(Camera, RaysStepEquallyAcrossTheViewPlane) {
  // DESIGN.md: ray(i, j) = normalize(v + ((i+0.5)/W·2−1)·right + (1−(j+0.5)/H·2)·up).
  const Camera cam{{1, 2, 3}, {0, 0, 1}, {0.5, 0, 0}, {0, 0.25, 0}};
  const int w = 8, h = 4;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const Ray r = cam.ray_through(i + 0.5, j + 0.5, w, h);
      expect_near(r.origin, {1, 2, 3});
      const Vec3 expected = normalize(Vec3((2.0 * (i + 0.5) / w - 1) * 0.5, (1 - 2.0 * (j + 0.5) / h) * 0.25, 1));
      expect_near(r.direction, expected);
      // Equal steps on the plane z = 1: the x intercepts are evenly spaced.
      EXPECT_NEAR(r.direction.x / r.direction.z, (2.0 * (i + 0.5) / w - 1) * 0.5, 1e-12);
    }
}

TEST(Camera, FromFieldsOfView) {
  const Camera cam = Camera::from_fields_of_view({0, 0, 0}, {0, 0, 2}, {0, 1, 0}, 90, 60);
  expect_near(cam.right, {1, 0, 0});
  expect_near(cam.up, {0, std::tan(std::numbers::pi / 6), 0});
  // The ray through the right edge's middle is 45° off the view axis.
  const Ray r = cam.ray_through(100, 50, 100, 100);
  EXPECT_NEAR(std::atan2(r.direction.x, r.direction.z), std::numbers::pi / 4, 1e-12);
}

TEST(Camera, PovRayDefaults) {
  // location 0, direction z, up y, right 1.33x: half-axes 0.665 and 0.5.
  const Camera cam = camera_from_povray({});
  expect_near(cam.view, {0, 0, 1});
  expect_near(cam.right, {0.665, 0, 0});
  expect_near(cam.up, {0, 0.5, 0});
}

TEST(Camera, PovRayAngleIsHorizontalAcrossRight) {
  CameraDesc d;
  d.right = {4.0 / 3.0, 0, 0};
  d.angle = 60;
  const Camera cam = camera_from_povray(d);
  // The image's left and right edges are ±30° from the view direction.
  EXPECT_NEAR(std::atan(length(cam.right)), std::numbers::pi / 6, 1e-12);
  // The vertical extent keeps the aspect ratio |right| / |up|.
  EXPECT_NEAR(length(cam.right) / length(cam.up), 4.0 / 3.0, 1e-12);
}

TEST(Camera, PovRayLookAtKeepsLengthsAndHandedness) {
  CameraDesc d;
  d.location = {0, 2, -5};
  d.look_at = Vec3{0, 2, 0};
  d.direction = {0, 0, 2};
  Camera cam = camera_from_povray(d);
  expect_near(cam.view, {0, 0, 1});
  expect_near(cam.right, {0.665 / 2, 0, 0});  // |right| / (2·|direction|)
  d.look_at = Vec3{5, 2, -5};                 // look along +x: right turns to −z
  cam = camera_from_povray(d);
  expect_near(cam.view, {1, 0, 0});
  expect_near(normalize(cam.right), {0, 0, -1});
  expect_near(normalize(cam.up), {0, 1, 0});
  d.right = {-1.33, 0, 0};  // right-handed camera: right flips, like POV-Ray's `right -x`
  cam = camera_from_povray(d);
  expect_near(normalize(cam.right), {0, 0, 1});
}

TEST(Camera, PovRayLookAtDownwards) {
  CameraDesc d;
  d.location = {0, 10, -10};
  d.look_at = Vec3{0, 0, 0};
  const Camera cam = camera_from_povray(d);
  expect_near(cam.view, normalize(Vec3(0, -1, 1)));
  expect_near(normalize(cam.right), {1, 0, 0});
  expect_near(normalize(cam.up), normalize(Vec3(0, 1, 1)));
}

TEST(Camera, TransformsApplyLast) {
  CameraDesc d;
  d.transform = Transform::rotate_degrees({0, 90, 0}).then(Transform::translate({1, 0, 0}));
  const Camera cam = camera_from_povray(d);
  expect_near(cam.eye, {1, 0, 0});
  expect_near(cam.view, {1, 0, 0});
}

TEST(Camera, OrthographicRaysAreParallelFromTheViewRectangle) {
  // right 8x, up 6y: the view is 8 by 6 units; each ray starts on the camera plane at its
  // pixel's place and runs along the view direction.
  CameraDesc d;
  d.orthographic = true;
  d.location = {0, 0, -5};
  d.look_at = Vec3{0, 0, 0};
  d.right = {8, 0, 0};
  d.up = {0, 6, 0};
  d.had_right = d.had_up = true;
  const Camera cam = camera_from_povray(d);
  EXPECT_TRUE(cam.orthographic);
  expect_near(cam.right, {4, 0, 0});
  expect_near(cam.up, {0, 3, 0});
  const Ray corner = cam.ray_through(0, 0, 80, 60);  // the top-left corner
  expect_near(corner.origin, {-4, 3, -5});
  expect_near(corner.direction, {0, 0, 1});
  const Ray centre = cam.ray_through(40, 30, 80, 60);
  expect_near(centre.origin, {0, 0, -5});
  expect_near(centre.direction, {0, 0, 1});
}

// The spherical camera: longitude across the image, latitude up it, in the look_at frame;
// `angle H` alone makes the vertical angle H/2. (Its image against POV-Ray's:
// tests/scenes/spherical_camera.pov.)
TEST(Camera, SphericalRaysStepEquallyInLongitudeAndLatitude) {
  CameraDesc d;
  d.type = "spherical";
  d.location = {1, 2, 3};
  d.look_at = Vec3{1, 2, 10};
  d.angle = 360;
  const Camera cam = camera_from_povray(d);
  ASSERT_TRUE(cam.spherical);
  const double c = std::sqrt(0.5);
  expect_near(cam.ray_through(40, 20, 80, 40).origin, {1, 2, 3});
  expect_near(cam.ray_through(40, 20, 80, 40).direction, {0, 0, 1});   // the centre: along the view
  expect_near(cam.ray_through(60, 20, 80, 40).direction, {1, 0, 0});   // a quarter across: 90° right
  expect_near(cam.ray_through(0, 20, 80, 40).direction, {0, 0, -1});   // the left edge: behind
  expect_near(cam.ray_through(40, 10, 80, 40).direction, {0, c, c});   // a quarter up: 45° of 90
  expect_near(cam.ray_through(40, 0, 80, 40).direction, {0, 1, 0});    // the top edge: straight up
  d.angle = 180;
  d.angle2 = 90;
  const Camera narrow = camera_from_povray(d);
  expect_near(narrow.ray_through(80, 20, 80, 40).direction, {1, 0, 0});  // the right edge: 90°
  expect_near(narrow.ray_through(40, 0, 80, 40).direction, {0, c, c});   // the top: 45°
}

TEST(Camera, OrthographicAngleSizesTheViewAtTheLookAtDistance) {
  // angle 90 at distance 5: the view is 2·5·tan(45°) = 10 wide; up keeps |right| : |up|.
  CameraDesc d;
  d.orthographic = true;
  d.location = {0, 0, -5};
  d.look_at = Vec3{0, 0, 0};
  d.angle = 90;
  const Camera cam = camera_from_povray(d);
  EXPECT_NEAR(length(cam.right), 5, 1e-12);
  EXPECT_NEAR(length(cam.up), 5 / 1.33, 1e-12);
  // Without angle and without right/up written, the default right and up are scaled by
  // |look_at − location| / |direction| = 5; with right written they are taken as they are.
  d.angle.reset();
  EXPECT_NEAR(length(camera_from_povray(d).right), 1.33 * 5 / 2, 1e-12);
  d.had_right = true;
  EXPECT_NEAR(length(camera_from_povray(d).right), 1.33 / 2, 1e-12);
}

}  // namespace
}  // namespace solidray
