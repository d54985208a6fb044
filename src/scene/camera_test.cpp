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
      const Ray r = cam.ray_through(i + 0.5, j + 0.5, w, h).value();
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
  const Ray r = cam.ray_through(100, 50, 100, 100).value();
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

// An `up` along the direction (POV-Ray's objects/prism3.inc writes `up z`) leaves the
// handedness test at 0, which POV-Ray takes as right-handed: its image is mirrored (checked
// with a sphere at x = 1, drawn left of the centre by POV-Ray 3.7).
TEST(Camera, PovRayUpAlongTheDirectionIsRightHanded) {
  CameraDesc d;
  d.location = {0, 0, -5};
  d.look_at = Vec3{0, 0, 0};
  d.up = {0, 0, 1};
  d.right = {1, 0, 0};
  const Camera cam = camera_from_povray(d);
  expect_near(normalize(cam.right), {-1, 0, 0});
  expect_near(normalize(cam.up), {0, 1, 0});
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
  EXPECT_EQ(cam.projection, Projection::orthographic);
  expect_near(cam.right, {4, 0, 0});
  expect_near(cam.up, {0, 3, 0});
  const Ray corner = cam.ray_through(0, 0, 80, 60).value();  // the top-left corner
  expect_near(corner.origin, {-4, 3, -5});
  expect_near(corner.direction, {0, 0, 1});
  const Ray centre = cam.ray_through(40, 30, 80, 60).value();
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
  ASSERT_EQ(cam.projection, Projection::spherical);
  const double c = std::sqrt(0.5);
  expect_near(cam.ray_through(40, 20, 80, 40)->origin, {1, 2, 3});
  expect_near(cam.ray_through(40, 20, 80, 40)->direction, {0, 0, 1});  // the centre: along the view
  expect_near(cam.ray_through(60, 20, 80, 40)->direction, {1, 0, 0});  // a quarter across: 90° right
  expect_near(cam.ray_through(0, 20, 80, 40)->direction, {0, 0, -1});  // the left edge: behind
  expect_near(cam.ray_through(40, 10, 80, 40)->direction, {0, c, c});  // a quarter up: 45° of 90
  expect_near(cam.ray_through(40, 0, 80, 40)->direction, {0, 1, 0});   // the top edge: straight up
  d.angle = 180;
  d.angle2 = 90;
  const Camera narrow = camera_from_povray(d);
  expect_near(narrow.ray_through(80, 20, 80, 40)->direction, {1, 0, 0});  // the right edge: 90°
  expect_near(narrow.ray_through(40, 0, 80, 40)->direction, {0, c, c});   // the top: 45°
}

// An orthographic ray starts at location + (px − W/2)·(R/W) + (H/2 − py)·(U/H), rounded
// as POV-Ray 3.7 rounds it: exact here, where the pixel is 1/16 wide (2·px/W − 1 gave
// 0.7499999999999998 for the centre of column 16 of 72).
TEST(Camera, OrthographicRayStartsAreRoundedAsPovRays) {
  CameraDesc d;
  d.orthographic = true;
  d.location = {1.96875, 0.46875, -1};
  d.right = {4.5, 0, 0};
  d.up = {0, 1.5, 0};
  d.had_right = d.had_up = true;
  const Camera cam = camera_from_povray(d);
  const Ray r = *cam.ray_through(16.5, 15.5, 72, 24);
  EXPECT_EQ(r.origin.x, 0.75);
  EXPECT_EQ(r.origin.y, 0.25);
  EXPECT_EQ(r.origin.z, -1);
}

// vertical_angle (an extension) is a spherical camera's vertical angle when `angle H, V`
// gives none (V wins when both are written), and no other projection's: only perspective
// cameras take it as the field of view across up.
TEST(Camera, VerticalAngleIsASphericalCamerasVerticalAngle) {
  CameraDesc d;
  d.type = "spherical";
  d.look_at = Vec3{0, 0, 1};
  d.angle = 180;
  d.vertical_angle = 120;
  const double c = std::sqrt(0.5);
  expect_near(camera_from_povray(d).ray_through(40, 0, 80, 40)->direction, {0, std::sqrt(0.75), 0.5});  // top: 60°
  d.angle2 = 180;
  expect_near(camera_from_povray(d).ray_through(40, 0, 80, 40)->direction, {0, 1, 0});  // angle's V wins
  // A fisheye is not changed by it: up keeps its length.
  CameraDesc f;
  f.type = "fisheye";
  f.look_at = Vec3{0, 0, 1};
  CameraDesc g = f;
  g.vertical_angle = 30;
  expect_near(camera_from_povray(f).ray_through(40, 5, 80, 60)->direction,
              camera_from_povray(g).ray_through(40, 5, 80, 60)->direction);
  // A perspective camera's vertical field of view.
  CameraDesc p;
  p.look_at = Vec3{0, 0, 1};
  p.vertical_angle = 90;
  expect_near(camera_from_povray(p).ray_through(40, 0, 80, 60)->direction, {0, c, c});
}

// POV-Ray's other projections, against POV-Ray 3.7's own rays. Each row is a pixel of a
// 64×48 image and two points its POV-Ray ray meets: on the unit sphere and on the sphere of
// radius 3 around the location, read back from 16-bit renders whose colour encodes the hit
// point (camera.hpp). The cameras stretch right, up and direction unequally, sweep an angle
// and look along a turned look_at, so each length's part in the formula is pinned down.
struct PovRayRay {
  int i, j;        // the pixel
  Vec3 near, far;  // where POV-Ray's ray meets the spheres of radius 1 and 3
};

CameraDesc fitted_camera(const std::string& type, int cylinder_type, double lr, double lu, double ld, double angle) {
  CameraDesc d;
  d.type = type;
  d.cylinder_type = cylinder_type;
  d.location = {1, 2, 3};
  d.look_at = Vec3{3, 2.5, 6};
  d.right = {lr, 0, 0};
  d.up = {0, lu, 0};
  d.direction = {0, 0, ld};
  d.had_right = d.had_up = true;
  d.angle = angle;
  return d;
}

// The ray through the pixel's centre runs from its origin through both of POV-Ray's points
// (to 10⁻⁴: the 16-bit colours resolve 3·10⁻⁵ of the radius).
void expect_povray_rays(const Camera& cam, std::initializer_list<PovRayRay> rays) {
  for (const PovRayRay& p : rays) {
    SCOPED_TRACE(testing::Message() << "pixel " << p.i << ", " << p.j);
    const std::optional<Ray> r = cam.ray_through(p.i + 0.5, p.j + 0.5, 64, 48);
    ASSERT_TRUE(r);
    expect_near(r->direction, normalize(p.near - r->origin), 1e-4);
    expect_near(r->direction, normalize(p.far - r->origin), 1e-4);
  }
}

TEST(Camera, FisheyeSweepsTheAngleOverTheImageCircle) {
  const Camera cam = camera_from_povray(fitted_camera("fisheye", 0, 1.6, 1.2, 0.7, 150));
  ASSERT_EQ(cam.projection, Projection::fisheye);
  expect_povray_rays(cam, {{40, 24, {1.90797, 2.08581, 3.41014}, {3.72392, 2.25742, 4.23041}},
                           {32, 10, {1.31324, 2.85261, 3.41826}, {1.93971, 4.55783, 4.25477}},
                           {50, 30, {1.93278, 1.72406, 2.76810}, {3.79835, 1.17217, 2.30429}}});
  // Outside the circle |x0·2·right + y0·2·up| ≤ 1 POV-Ray traces nothing (a black pixel).
  EXPECT_FALSE(cam.ray_through(2.5, 2.5, 64, 48));
  EXPECT_FALSE(cam.ray_through(63.5, 0.5, 64, 48));
  // The default angle is 90°: the circle's rim looks 45° off the view.
  CameraDesc d;
  d.type = "fisheye";
  d.right = {1, 0, 0};  // the circle fills a square image: ρ = 1 at the edges' middles
  const Camera plain = camera_from_povray(d);
  const Ray rim = plain.ray_through(64, 32, 64, 64).value();
  EXPECT_NEAR(std::acos(rim.direction.z), std::numbers::pi / 4, 1e-12);
}

TEST(Camera, UltraWideAngleWrapsTheImageOnAQuartic) {
  const Camera cam = camera_from_povray(fitted_camera("ultra_wide_angle", 0, 1.0, 1.3, 2.0, 300));
  ASSERT_EQ(cam.projection, Projection::ultra_wide_angle);
  expect_povray_rays(cam, {{40, 24, {1.95830, 2.03499, 3.28360}, {3.87490, 2.10497, 3.85081}},
                           {32, 10, {0.77750, 2.88572, 2.59258}, {0.33249, 4.65717, 1.77774}},
                           {50, 30, {1.71253, 1.38614, 2.66015}, {3.13758, 0.15843, 1.98045}},
                           {0, 47, {0.99617, 2.30033, 3.95381}, {0.98851, 2.90098, 5.86144}}});
}

TEST(Camera, PanoramicUsesTheLengthsNotTheAngle) {
  const Camera cam = camera_from_povray(fitted_camera("panoramic", 0, 1.6, 1.2, 0.7, 150));
  ASSERT_EQ(cam.projection, Projection::panoramic);
  expect_povray_rays(cam, {{40, 24, {1.98052, 2.05373, 3.18890}, {3.94155, 2.16119, 3.56670}},
                           {32, 10, {1.18857, 2.95250, 3.23920}, {1.56570, 4.85750, 3.71759}},
                           {50, 30, {1.92226, 1.66696, 2.80368}, {3.76677, 1.00087, 2.41105}},
                           {0, 47, {1.04012, 1.01048, 3.13876}, {1.12035, -0.96856, 3.41627}}});
}

TEST(Camera, CylinderTypesOneToFour) {
  const Camera one = camera_from_povray(fitted_camera("cylinder", 1, 1.6, 1.2, 0.7, 150));
  ASSERT_EQ(one.projection, Projection::cylinder_1);
  expect_povray_rays(one, {{40, 24, {1.80097, 2.11675, 3.58721}, {3.40291, 2.35026, 4.76164}},
                           {32, 10, {1.51226, 2.44688, 3.73343}, {2.53677, 3.34065, 5.20029}},
                           {50, 30, {1.97038, 1.93971, 3.23389}, {3.91115, 1.81913, 3.70166}},
                           {0, 47, {0.48152, 1.53123, 3.71515}, {-0.55545, 0.59370, 5.14545}}});
  const Camera two = camera_from_povray(fitted_camera("cylinder", 2, 1.0, 1.3, 2.0, 300));
  ASSERT_EQ(two.projection, Projection::cylinder_2);
  expect_povray_rays(two, {{40, 24, {1.65750, 2.08245, 3.74893}, {2.97250, 2.24735, 5.24680}},
                           {32, 10, {0.98454, 2.99920, 2.96272}, {0.95363, 4.99759, 2.88816}},
                           {50, 30, {1.67932, 1.48057, 3.51839}, {3.03796, 0.44172, 4.55517}},
                           {0, 47, {0.25708, 1.41114, 2.68173}, {-1.22877, 0.23342, 2.04518}}});
  // Types 3 and 4 move the eye along the cylinder's axis (up for 3, right for 4).
  const Camera three = camera_from_povray(fitted_camera("cylinder", 3, 1.6, 1.2, 0.7, 150));
  ASSERT_EQ(three.projection, Projection::cylinder_3);
  expect_povray_rays(three, {{40, 24, {1.80097, 2.11675, 3.58721}, {3.40117, 2.37507, 4.75889}},
                             {32, 10, {1.50740, 2.46358, 3.72638}, {2.66257, 2.74369, 5.38387}},
                             {50, 30, {1.97023, 1.93757, 3.23404}, {3.92031, 2.13821, 3.67273}},
                             {0, 47, {0.52193, 1.44901, 3.68402}, {-0.85603, 1.53062, 5.30980}}});
  const Camera four = camera_from_povray(fitted_camera("cylinder", 4, 1.0, 1.3, 2.0, 300));
  ASSERT_EQ(four.projection, Projection::cylinder_4);
  expect_povray_rays(four, {{40, 24, {1.65838, 2.08242, 3.74814}, {2.76722, 2.24927, 5.41143}},
                            {32, 10, {0.98454, 2.99920, 2.96272}, {0.94062, 4.99768, 2.89677}},
                            {50, 30, {1.68722, 1.48240, 3.50972}, {2.63391, 0.38550, 4.92974}},
                            {0, 47, {0.22616, 1.42869, 2.72656}, {-0.64801, 0.05772, 1.41526}}});
  // Without `angle` a cylinder sweeps 90°: type 1's right edge looks 45° to the right.
  CameraDesc d;
  d.type = "cylinder";
  d.cylinder_type = 1;
  const Ray edge = camera_from_povray(d).ray_through(64, 24, 64, 48).value();
  EXPECT_NEAR(std::atan2(edge.direction.x, edge.direction.z), std::numbers::pi / 4, 1e-12);
}

TEST(Camera, OmnimaxFitsTheImageToTheDomeFrame) {
  // |right| : |up| = 1.33, wider than the frame (2 by 1 + c): the image is as tall as the
  // frame, and the circle's sides are cut off.
  const Camera wide = camera_from_povray(fitted_camera("omnimax", 0, 1.6, 1.2, 0.7, 150));
  ASSERT_EQ(wide.projection, Projection::omnimax);
  expect_povray_rays(wide, {{40, 24, {1.77570, 2.39530, 3.49199}, {3.32710, 3.18591, 4.47597}},
                            {32, 10, {1.28125, 2.87849, 3.38618}, {1.84376, 4.63547, 4.15854}},
                            {50, 30, {1.98635, 2.10308, 3.12847}, {3.95904, 2.30924, 3.38542}},
                            {10, 40, {0.59645, 1.69760, 3.86354}, {-0.21064, 1.09279, 5.59061}},
                            {60, 20, {1.77564, 2.34144, 2.46916}, {3.32692, 3.02431, 1.40747}}});
  EXPECT_FALSE(wide.ray_through(0.5, 24.5, 64, 48));  // outside the circle
  EXPECT_FALSE(wide.ray_through(63.5, 0.5, 64, 48));
  // Taller than wide: the image spans the circle's width, centred on it.
  const Camera tall = camera_from_povray(fitted_camera("omnimax", 0, 1.0, 1.3, 2.0, 300));
  expect_povray_rays(tall, {{40, 24, {1.81748, 2.09096, 3.56872}, {3.45245, 2.27289, 4.70615}},
                            {32, 10, {1.22320, 2.92699, 3.30143}, {1.66961, 4.78096, 3.90428}},
                            {50, 30, {1.92967, 1.65569, 3.13101}, {3.78902, 0.96708, 3.39302}},
                            {2, 20, {0.24896, 2.21582, 3.62399}, {-1.25312, 2.64746, 4.87196}}});
  EXPECT_FALSE(tall.ray_through(32.5, 47.5, 64, 48));
  // A little wider than high: as wide as the circle, the top edge on the circle's top; the
  // bottom rows look more than 45° below the view and have no ray.
  const Camera mid = camera_from_povray(fitted_camera("omnimax", 0, 1.2, 1.0, 1.0, 90));
  expect_povray_rays(mid, {{40, 24, {1.78544, 2.32642, 3.52587}, {3.35631, 2.97927, 4.57760}},
                           {32, 4, {1.11877, 2.98204, 3.14651}, {1.35630, 4.94613, 3.43953}},
                           {50, 30, {1.98546, 2.02037, 3.16861}, {3.95638, 2.06112, 3.50582}},
                           {5, 28, {0.41044, 2.05950, 3.80552}, {-0.76869, 2.17849, 5.41655}}});
  EXPECT_FALSE(mid.ray_through(32.5, 45.5, 64, 48));
  EXPECT_FALSE(mid.ray_through(20.5, 46.5, 64, 48));
  EXPECT_FALSE(mid.ray_through(0.5, 0.5, 64, 48));
  // The frame's bottom: straight below the view, the last ray looks 45° down.
  CameraDesc d;
  d.type = "omnimax";
  d.right = {1, 0, 0};  // a square frame: the image is the circle, centred
  const Camera square = camera_from_povray(d);
  const double c = 0.5582906057151603;  // (camera.hpp)
  const double py = 500 * (1 + c) - 1e-9;
  const Ray bottom = square.ray_through(500, py, 1000, 1000).value();
  EXPECT_NEAR(std::atan2(-bottom.direction.y, bottom.direction.z), std::numbers::pi / 4, 1e-9);
  EXPECT_FALSE(square.ray_through(500, py + 2e-9, 1000, 1000));
  // To the right, ρ = 0.9 looks θ(0.9) off the view.
  const Ray side = square.ray_through(950, 500, 1000, 1000).value();
  EXPECT_NEAR(std::acos(side.direction.z), 0.9 * (1.411269 + 0.81 * (-0.09439 + 0.81 * 0.25674)), 1e-12);
  // At the rim θ(1) ≈ 90.16°: past 90°, straight to the side, the ray is below the plane
  // 45° under the view, and POV-Ray traces nothing there either (measured at 4000×4000).
  EXPECT_FALSE(square.ray_through(1000 - 1e-9, 500, 1000, 1000));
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
