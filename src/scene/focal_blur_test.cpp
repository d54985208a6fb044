#include "scene/focal_blur.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "scene/camera.hpp"
#include "scene/parser_test_support.hpp"

namespace solidray {
namespace {

TEST(FocalBlur, RadicalInverseIsHaltonsSequence) {
  EXPECT_DOUBLE_EQ(radical_inverse(1, 2), 0.5);
  EXPECT_DOUBLE_EQ(radical_inverse(2, 2), 0.25);
  EXPECT_DOUBLE_EQ(radical_inverse(3, 2), 0.75);
  EXPECT_DOUBLE_EQ(radical_inverse(1, 3), 1.0 / 3);
  EXPECT_DOUBLE_EQ(radical_inverse(5, 3), 2.0 / 3 + 1.0 / 9);  // 5 = 12₃ → 0.21₃
  EXPECT_DOUBLE_EQ(radical_inverse(0, 5), 0.0);
}

TEST(FocalBlur, NormalQuantiles) {
  EXPECT_NEAR(normal_quantile_two_sided(0.9), 1.6448536269514722, 1e-12);
  EXPECT_NEAR(normal_quantile_two_sided(0.95), 1.959963984540054, 1e-12);
  EXPECT_NEAR(normal_quantile_two_sided(0.5), 0.6744897501960817, 1e-12);
}

TEST(FocalBlur, TheDiscLensIsUniformAndTheSquareLensFillsItsSquare) {
  FocalBlur disc;
  // Halton points mapped to the disc: all inside, a quarter of them within half the radius
  // (uniform density), centred.
  int inner = 0, n = 4096;
  double sa = 0, sb = 0;
  for (int k = 1; k <= n; ++k) {
    double a, b;
    disc.lens_point(radical_inverse(k, 2), radical_inverse(k, 3), a, b);
    const double r2 = a * a + b * b;
    EXPECT_LE(r2, 1 + 1e-12);
    inner += r2 < 0.25;
    sa += a;
    sb += b;
  }
  EXPECT_NEAR(double(inner) / n, 0.25, 0.01);
  EXPECT_NEAR(sa / n, 0, 0.01);
  EXPECT_NEAR(sb / n, 0, 0.01);
  FocalBlur square;
  square.square_lens = true;
  double a, b;
  square.lens_point(0, 1, a, b);
  EXPECT_EQ(a, -1);
  EXPECT_EQ(b, 1);
  square.lens_point(0.75, 0.25, a, b);
  EXPECT_EQ(a, 0.5);
  EXPECT_EQ(b, -0.5);
}

// A bokeh table draws its points with the density of its weights: none where the weight is
// 0, twice as many where it is twice as large, and (x, y) becomes (2x − 1, 1 − 2y).
TEST(FocalBlur, BokehLensDrawsWithThePigmentsDensity) {
  constexpr int n = BokehLens::cells;
  EXPECT_EQ(BokehLens::from_weights(std::vector<double>(n * n, 0.0)), nullptr);
  // Weight 1 where x < ¼, 2 where ½ ≤ x < ¾, 0 elsewhere: shares ⅓ and ⅔, all on those bands.
  std::vector<double> weights(n * n, 0.0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) weights[j * n + i] = i < n / 4 ? 1.0 : (i >= n / 2 && i < 3 * n / 4 ? 2.0 : 0.0);
  FocalBlur fb;
  fb.bokeh = BokehLens::from_weights(weights);
  ASSERT_NE(fb.bokeh, nullptr);
  int left = 0, middle = 0, total = 3000;
  double sb = 0;
  for (int k = 1; k <= total; ++k) {
    double a, b;
    fb.lens_point(radical_inverse(k, 2), radical_inverse(k, 3), a, b);
    const double x = (a + 1) / 2;
    ASSERT_TRUE((x >= 0 && x <= 0.25) || (x >= 0.5 && x <= 0.75)) << x;
    ASSERT_LE(std::abs(b), 1.0);
    (x <= 0.25 ? left : middle) += 1;
    sb += b;
  }
  EXPECT_NEAR(double(left) / total, 1.0 / 3, 0.01);
  EXPECT_NEAR(double(middle) / total, 2.0 / 3, 0.01);
  EXPECT_NEAR(sb / total, 0, 0.01);
  // Only the lowest row (y < 1/n, the pigment's bottom) weighted: the lens's top edge.
  std::vector<double> bottom(n * n, 0.0);
  for (int i = 0; i < n; ++i) bottom[i] = 1;
  fb.bokeh = BokehLens::from_weights(bottom);
  double a, b;
  fb.lens_point(0.3, 0.7, a, b);
  EXPECT_NEAR(a, -0.4, 1e-12);
  EXPECT_NEAR(b, 1 - 2 * 0.7 / n, 1e-12);
}

// The camera tabulates the bokeh pigment's grey over the unit square.
TEST(FocalBlur, CameraTabulatesTheBokehPigment) {
  const SceneDescription d = parse_scene_text(
      "bokeh.pov",
      "camera { location 0 look_at z aperture 1 blur_samples 10 "
      "bokeh { pigment { gradient x color_map { [0.5 rgb 0] [0.5 rgb 1] } } } }\n",
      {});
  ASSERT_TRUE(d.camera && d.camera->bokeh);
  const Camera c = camera_from_povray(*d.camera);
  ASSERT_TRUE(c.focal_blur.bokeh);
  for (int k = 1; k <= 200; ++k) {
    double a, b;
    c.focal_blur.lens_point(radical_inverse(k, 2), radical_inverse(k, 3), a, b);
    EXPECT_GE(a, -1e-12);  // only x ≥ ½ is white
  }
  EXPECT_THROW(parse_scene_text("bokeh.pov", "camera { bokeh { rgb 1 } }\n", {}), InputError);
}

TEST(FocalBlur, LensRaysMeetWhereThePixelRayMeetsTheFocalPlane) {
  FocalBlur fb;
  fb.lens_u = {0.5, 0, 0};
  fb.lens_v = {0, 0.5, 0};
  fb.focal_distance = 10;
  const Vec3 view{0, 0, 1};
  const Ray pixel{{1, 2, 3}, normalize(Vec3(0.3, -0.2, 1))};
  const Vec3 focus = pixel.origin + (10 / pixel.direction.z) * pixel.direction;  // on z = 13
  for (const auto& [a, b] : {std::pair{1.0, 0.0}, {-0.6, 0.8}, {0.0, 0.0}, {0.3, -0.3}}) {
    const Ray r = fb.through_lens(pixel, view, a, b);
    EXPECT_NEAR(length(r.direction), 1, 1e-12);
    const Vec3 start = pixel.origin + Vec3(0.5 * a, 0.5 * b, 0);
    EXPECT_NEAR(length(r.origin - start), 0, 1e-12);
    const double t = (13 - r.origin.z) / r.direction.z;
    EXPECT_NEAR(length(r.at(t) - focus), 0, 1e-12);
  }
}

TEST(FocalBlur, StopsWhenTheMeanIsCloseEnoughWithTheConfidence) {
  FocalBlur fb;
  fb.quantile_squared = 1.6448536269514722 * 1.6448536269514722;
  fb.variance = 1.0 / 128;
  // Samples that agree: converged at once.
  EXPECT_TRUE(fb.converged(Color(0.7 * 7), Color(0.49 * 7), 7));
  // Half black, half white (s² = n/(4(n − 1))): z²·s²/n ≤ V needs n ≥ z²·128/4 + 1 ≈ 87.6.
  auto half = [&](int n) { return fb.converged(Color(n / 2.0), Color(n / 2.0), n); };
  EXPECT_FALSE(half(86));
  EXPECT_TRUE(half(90));
  // One channel that disagrees is enough to go on.
  EXPECT_FALSE(fb.converged(Color(20, 40, 40), Color(20, 40, 40), 40));
}

CameraDesc blurred_camera() {
  CameraDesc d;
  d.location = {0, 0, -5};
  d.look_at = Vec3(0, 0, 0);
  d.aperture = -2;
  d.blur_samples_max = 20;
  d.focal_point = {3, 0, -1};
  return d;
}

TEST(FocalBlur, CameraLensIsAQuarterOfTheApertureAndFocusesAtTheFocalPointsDistance) {
  const Camera c = camera_from_povray(blurred_camera());
  const FocalBlur& fb = c.focal_blur;
  ASSERT_TRUE(fb.enabled);
  EXPECT_NEAR(length(fb.lens_u), 0.5, 1e-12);
  EXPECT_NEAR(length(fb.lens_v), 0.5, 1e-12);
  EXPECT_NEAR(dot(fb.lens_u, fb.lens_v), 0, 1e-12);
  EXPECT_NEAR(dot(fb.lens_u, c.view), 0, 1e-12);
  EXPECT_NEAR(fb.focal_distance, 5, 1e-12);  // |<3, 0, −1> − <0, 0, −5>|, not its depth 4
  EXPECT_EQ(fb.min_samples, 7);
  EXPECT_EQ(fb.max_samples, 20);
  EXPECT_FALSE(fb.square_lens);
  EXPECT_NEAR(fb.quantile_squared, 1.6448536269514722 * 1.6448536269514722, 1e-9);
}

TEST(FocalBlur, SampleCountDefaultsAndWhenThereIsNoBlur) {
  CameraDesc d = blurred_camera();
  d.blur_samples_max = 5;
  EXPECT_EQ(camera_from_povray(d).focal_blur.min_samples, 4);
  d.blur_samples_max = 3;
  EXPECT_EQ(camera_from_povray(d).focal_blur.min_samples, 3);
  d.blur_samples_max = 4;
  EXPECT_TRUE(camera_from_povray(d).focal_blur.square_lens);
  d.blur_samples_max = 30;
  d.blur_samples_min = 12;
  EXPECT_EQ(camera_from_povray(d).focal_blur.min_samples, 12);
  d.aperture = 0;
  EXPECT_FALSE(camera_from_povray(d).focal_blur.enabled);
  d = blurred_camera();
  d.blur_samples_max = 0;  // aperture without blur_samples: POV-Ray draws it sharp
  EXPECT_FALSE(camera_from_povray(d).focal_blur.enabled);
  d = blurred_camera();
  d.type = "fisheye";
  EXPECT_FALSE(camera_from_povray(d).focal_blur.enabled);
  d = blurred_camera();
  d.orthographic = true;
  EXPECT_FALSE(camera_from_povray(d).focal_blur.enabled);
}

TEST(FocalBlur, ParsedItemsAndTheirErrors) {
  const SceneDescription s = parse(
      "camera { aperture 0.5 blur_samples 10, 40 focal_point <1, 2, 3> confidence 0.95 variance 1/1000 }");
  const CameraDesc& c = s.camera.value();
  EXPECT_EQ(c.aperture, 0.5);
  EXPECT_EQ(c.blur_samples_min, 10);
  EXPECT_EQ(c.blur_samples_max, 40);
  EXPECT_EQ(c.focal_point.x, 1);
  EXPECT_EQ(c.focal_point.y, 2);
  EXPECT_EQ(c.focal_point.z, 3);
  EXPECT_EQ(c.confidence, 0.95);
  EXPECT_EQ(c.variance, 0.001);
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_EQ(parse("camera { blur_samples 9 }").camera->blur_samples_min, std::nullopt);
  const InputError zero = parse_error("camera { aperture 1 blur_samples 0 }");
  EXPECT_EQ(zero.loc().line, 1u);
  EXPECT_EQ(zero.loc().column, 34u);
  EXPECT_TRUE(contains(zero.what(), "1 to 1000000 focal blur samples, not 0"));
  EXPECT_TRUE(contains(parse_error("camera { blur_samples 10, 5 }").what(), "minimum 10 is larger than its maximum 5"));
  // POV-Ray: "Illegal confidence value. Default is used."
  const SceneDescription w = parse("camera { confidence 1 }");
  EXPECT_EQ(w.camera->confidence, 0.9);
  ASSERT_EQ(w.warnings.size(), 1u);
  EXPECT_TRUE(contains(w.warnings[0], "confidence"));
}

TEST(CameraNormal, TiltsRaysInSceneCoordinatesByThePatternAtTheImagePoint) {
  // POV-Ray 3.7's rays, read back from a 16-bit render of a plane z = 100 whose colour encodes
  // where a ray meets it (200 × 100 pixels, right 2x, so x/z runs from −1 to 1): the tilted
  // rays' x/z and y/z at four pixels.
  const SceneDescription s = parse(
      "camera { location 0 direction z right 2*x up y\n"
      "  normal { onion 0.5 scale 0.35 translate <0.1, 0.2, 0> } }");
  const Camera c = camera_from_povray(s.camera.value());
  ASSERT_TRUE(c.normal);
  EXPECT_TRUE(c.needs_pixel_rays());
  struct Probe {
    int px, py;
    double x, y;
  };
  for (const Probe& p : {Probe{0, 50, -0.9060, 0.0254}, Probe{100, 50, 0.0335, 0.0556}, Probe{150, 50, 0.4609, 0.0551},
                         Probe{125, 80, 0.2510, -0.2331}}) {
    Ray r;
    ASSERT_TRUE(c.perturbed_ray_through(p.px + 0.5, p.py + 0.5, 200, 100, r));
    EXPECT_NEAR(length(r.direction), 1, 1e-12);
    EXPECT_NEAR(r.direction.x / r.direction.z, p.x, 0.002) << p.px << ", " << p.py;
    EXPECT_NEAR(r.direction.y / r.direction.z, p.y, 0.002) << p.px << ", " << p.py;
  }
  // A turned camera's tilt stays in scene coordinates (POV-Ray's renders of checkered walls
  // through gradient x and waves camera normals with look_at cameras are identical to
  // solidray's so): the ray is its unperturbed direction perturbed as a normal, the pattern
  // still at the image point.
  const SceneDescription turned = parse(
      "camera { location 0 direction z right 2*x up y look_at <100, 0, 30>\n"
      "  normal { onion 0.5 scale 0.35 translate <0.1, 0.2, 0> } }");
  const Camera t = camera_from_povray(turned.camera.value());
  Ray plain, b;
  ASSERT_TRUE(t.ray_through(125.5, 80.5, 200, 100, plain));
  ASSERT_TRUE(t.perturbed_ray_through(125.5, 80.5, 200, 100, b));
  const Vec3 sx_sy{2.0 * 125.5 / 200 - 1, 1 - 2.0 * 80.5 / 100, 0};
  const Vec3 expected = normalize(t.normal->perturb(normalize(plain.direction), sx_sy * 0.5));
  EXPECT_NEAR(length(b.direction - expected), 0, 1e-12);
  EXPECT_GT(length(b.direction - normalize(plain.direction)), 0.01);  // it is tilted
  // No normal, or one without an amount: the packet path's rays.
  EXPECT_FALSE(camera_from_povray(parse("camera { normal { onion 0 } }").camera.value()).normal);
}

}  // namespace
}  // namespace solidray
