#include "render/renderer.hpp"

#include "render/render_test_support.hpp"
#include "scene/parser.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstring>
#include <string>
#include <mutex>
#include <stdexcept>
#include <numbers>

namespace solidray {
namespace {

SceneDescription spheres_on_a_floor() {
  SceneDescription d;
  for (int i = 0; i < 5; ++i) {
    ObjectDesc s{SphereDesc{{-2.0 + i, 0.5 * i - 0.5, 6.0 + i}, 0.6}};
    s.texture = Texture{};
    s.texture->pigment.colors = {ColorFT{Color(0.2 * i, 0.5, 1 - 0.2 * i)}};
    s.texture->finish.phong = 0.8;
    s.texture->finish.specular = 0.3;
    d.objects.push_back(s);
  }
  ObjectDesc floor{PlaneDesc{{0, 1, 0}, -1}};
  floor.texture = Texture{};
  floor.texture->pigment.kind = Pigment::Kind::checker;
  floor.texture->pigment.colors = {ColorFT{Color(1)}, ColorFT{Color(0.1)}};
  d.objects.push_back(floor);
  d.lights.push_back({{-10, 10, -5}, Color(1, 0.9, 0.8), false});
  d.lights.push_back({{10, 5, -5}, Color(0.3, 0.3, 0.5), true});
  d.assumed_gamma = 1.0;
  return d;
}

TEST(Renderer, SameBytesForOneAndTwoThreads) {
  const Scene scene = build_scene(spheres_on_a_floor());
  const RenderOptions options{97, 61};  // sizes that are not multiples of the tile size
  render_same_on_one_and_two_threads(scene, options);
}

TEST(Renderer, SameBytesForOneAndTwoThreadsWithAntialiasingAndJitteredAreaLights) {
  SceneDescription d = spheres_on_a_floor();
  AreaLightDesc area;
  area.axis1 = {2, 0, 0};
  area.axis2 = {0, 0, 2};
  area.size1 = area.size2 = 4;
  area.jitter = true;
  d.lights[0].area = area;
  const Scene scene = build_scene(d);
  for (const bool adaptive : {true, false}) {
    RenderOptions options{53, 41};
    options.antialiasing.enabled = adaptive;
    options.antialiasing.threshold = 0.1;
    options.samples = adaptive ? 1 : 2;
    render_same_on_one_and_two_threads(scene, options, adaptive ? "antialiasing" : "no antialiasing");
  }
}

TEST(Renderer, SameBytesForOneAndTwoThreadsWithFocalBlur) {
  SceneDescription d = spheres_on_a_floor();
  CameraDesc camera;
  camera.aperture = 1;
  camera.blur_samples_max = 12;
  camera.focal_point = {0, 0, 8};
  d.camera = camera;
  const Scene scene = build_scene(d);
  ASSERT_TRUE(scene.camera.focal_blur.enabled);
  for (const bool adaptive : {false, true}) {
    RenderOptions options{53, 41};
    options.antialiasing.enabled = adaptive;
    options.antialiasing.threshold = 0.1;
    render_same_on_one_and_two_threads(scene, options, adaptive ? "antialiasing" : "no antialiasing");
  }
}

TEST(Renderer, FocalBlurKeepsTheFocalPlaneSharpAndSpreadsWhatIsOffIt) {
  // A white half-plane x > 0 at depth z = 5 over black, seen from the origin along +z with a
  // unit-wide view (100 pixels per unit of x/z): focused on it the edge stays within a pixel;
  // focused at z = 10 a lens of radius 0.5 (aperture 2) spreads it over R·|1 − 10/5| = 0.5
  // on the focal plane, 0.05 of the view, ±5 pixels around the edge, as in POV-Ray.
  SceneDescription d;
  ObjectDesc box{BoxDesc{{0, -100, 5}, {100, 100, 5.1}}};
  box.texture = Texture{};
  box.texture->pigment.colors = {ColorFT{Color(1)}};
  box.texture->finish.ambient = Color(1);
  box.texture->finish.diffuse = 0;
  d.objects.push_back(box);
  d.assumed_gamma = 1.0;
  CameraDesc camera;
  camera.right = {1, 0, 0};
  camera.aperture = 2;
  camera.blur_samples_max = 200;
  camera.blur_samples_min = 200;
  auto row = [&](double focus) {
    camera.focal_point = {0, 0, focus};
    d.camera = camera;
    const Film film = render(build_scene(d), RenderOptions{100, 4}).film;
    std::vector<double> r(100);
    for (int x = 0; x < 100; ++x) r[x] = film.pixels[std::size_t(100 + x)].r;
    return r;
  };
  const std::vector<double> sharp = row(5), blurred = row(10);
  EXPECT_EQ(sharp[48], 0);
  EXPECT_EQ(sharp[51], 1);
  EXPECT_EQ(blurred[44], 0);
  EXPECT_GT(blurred[45], 0);
  EXPECT_LT(blurred[54], 1);
  EXPECT_EQ(blurred[55], 1);
  // The disc's profile: the share of the disc beyond a chord 0.5 pixel from its centre.
  EXPECT_NEAR(blurred[50], 0.5 + (std::asin(0.1) + 0.1 * std::sqrt(1 - 0.01)) / std::numbers::pi, 0.02);
}

TEST(Renderer, AntialiasingRefinesOnlyWhereNeighboursDiffer) {
  SceneDescription d;  // nothing but a uniform background
  d.background.rgb = Color(0.5);
  d.assumed_gamma = 1.0;
  const Scene scene = build_scene(d);
  RenderOptions options{32, 32};
  options.antialiasing.enabled = true;
  const RenderResult flat = render(scene, options);
  // Each 16-pixel tile traces its pixels and a one-pixel frame, and refines nothing.
  EXPECT_EQ(flat.rays.camera, 4u * 17 * 17);
  EXPECT_EQ(flat.film.at(5, 5), Color(0.5));
}

TEST(Renderer, SphereSilhouetteCoversTheProjectedArea) {
  // A sphere of radius r at distance D on the view axis projects onto the view plane
  // (z = 1) as a disc of radius tan(asin(r/D)) = r/√(D² − r²). POV-Ray's default view
  // plane is 1.33 × 1, so the disc covers π·ρ²/1.33 of the image.
  SceneDescription d;
  ObjectDesc s{SphereDesc{{0, 0, 5}, 1}};
  s.texture = Texture{};
  s.texture->pigment.colors = {ColorFT{Color(1)}};
  d.objects.push_back(s);
  d.assumed_gamma = 1.0;
  const Scene scene = build_scene(d);
  const RenderOptions options{532, 400};
  const Film film = render(scene, options).film;
  long covered = 0;
  for (const Color& c : film.pixels) covered += c.r > 0;
  const double rho2 = 1.0 / 24.0;
  const double expected = std::numbers::pi * rho2 / 1.33 * options.width * options.height;
  EXPECT_NEAR(covered / expected, 1.0, 0.01);
}

TEST(Renderer, CancelStopsEarly) {
  const Scene scene = build_scene(spheres_on_a_floor());
  std::atomic<bool> cancel{true};
  RenderOptions options{64, 64};
  options.cancel = &cancel;
  EXPECT_TRUE(render(scene, options).cancelled);
}

TEST(Renderer, ReportsEveryRowOnceWithItsFinalPixels) {
  const Scene scene = build_scene(spheres_on_a_floor());
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
  RenderOptions options{97, 61};  // a last row and column of partial tiles
  std::mutex mutex;
  std::vector<int> times_reported(61, 0);
  std::vector<Color> seen(97 * 61);
  options.rows_done = [&](const FilmRows& rows) {
    ASSERT_EQ(rows.width, 97);
    ASSERT_LE(0, rows.y0);
    ASSERT_LT(rows.y0, rows.y1);
    ASSERT_LE(rows.y1, 61);
    std::lock_guard lock(mutex);
    for (int y = rows.y0; y < rows.y1; ++y) {
      ++times_reported[std::size_t(y)];
      for (int x = 0; x < 97; ++x) seen[std::size_t(y) * 97 + x] = rows.at(x, y);
    }
  };
  const RenderResult r = render(scene, options);
  EXPECT_EQ(times_reported, std::vector<int>(61, 1));
  // What a row held when reported is what the finished film holds.
  EXPECT_EQ(0, std::memcmp(seen.data(), r.film.pixels.data(), seen.size() * sizeof(Color)));
}

// Without a kept film every row lives in a pooled buffer only until rows_done has had it;
// the rows must still be exactly the film's, for any thread count, with and without
// antialiasing (whose tiles read a frame of neighbours).
TEST(Renderer, RowsWithoutAKeptFilmAreTheFilmsRows) {
  const Scene scene = build_scene(spheres_on_a_floor());
  for (bool antialiased : {false, true})
    for (int threads : {1, 2}) {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
      RenderOptions options{97, 61};
      options.antialiasing.enabled = antialiased;
      const RenderResult kept = render(scene, options);
      std::mutex mutex;
      std::vector<int> times_reported(61, 0);
      std::vector<Color> seen(97 * 61, Color(-1.0));
      options.keep_film = false;
      options.rows_done = [&](const FilmRows& rows) {
        std::lock_guard lock(mutex);
        for (int y = rows.y0; y < rows.y1; ++y) {
          ++times_reported[std::size_t(y)];
          for (int x = 0; x < 97; ++x) seen[std::size_t(y) * 97 + x] = rows.at(x, y);
        }
      };
      const RenderResult streamed = render(scene, options);
      EXPECT_TRUE(streamed.film.pixels.empty());
      EXPECT_EQ(streamed.rays.camera, kept.rays.camera);
      EXPECT_EQ(times_reported, std::vector<int>(61, 1));
      EXPECT_EQ(0, std::memcmp(seen.data(), kept.film.pixels.data(), seen.size() * sizeof(Color)))
          << antialiased << " antialiased, " << threads << " threads";
    }
  RenderOptions nowhere{8, 8};
  nowhere.keep_film = false;  // and no rows_done: the pixels would go nowhere
  EXPECT_THROW(render(scene, nowhere), std::invalid_argument);
}

TEST(Renderer, AFilmMadeAheadGivesTheSameImageAndMustFit) {
  const Scene scene = build_scene(spheres_on_a_floor());
  const RenderOptions options{37, 23};
  Film used(37, 23);
  for (Color& c : used.pixels) c = Color(7.0);  // old pixels: all overwritten
  const RenderResult ahead = render(scene, options, std::move(used));
  const RenderResult fresh = render(scene, options);
  ASSERT_EQ(ahead.film.pixels.size(), fresh.film.pixels.size());
  EXPECT_EQ(0, std::memcmp(ahead.film.pixels.data(), fresh.film.pixels.data(), fresh.film.pixels.size() * sizeof(Color)));
  EXPECT_THROW(render(scene, options, Film(37, 24)), std::invalid_argument);
}

TEST(Renderer, AnExceptionFromTheRowCallbackFailsTheRender) {
  const Scene scene = build_scene(spheres_on_a_floor());
  RenderOptions options{40, 40};
  options.rows_done = [](const FilmRows&) { throw std::runtime_error("encoder out of memory"); };
  EXPECT_THROW(render(scene, options), std::runtime_error);
}

TEST(Renderer, CountsEveryCameraRayAndReportsProgress) {
  const Scene scene = build_scene(spheres_on_a_floor());
  std::atomic<std::int64_t> done{0};
  RenderOptions options{50, 40};
  options.pixels_done = &done;
  const RenderResult r = render(scene, options);
  EXPECT_EQ(r.rays.camera, 2000u);
  EXPECT_GT(r.rays.shadow, 0u);
  EXPECT_EQ(done.load(), 2000);
}

}  // namespace
}  // namespace solidray

namespace solidray {
namespace {

TEST(Renderer, CoincidentFacesOfADifferenceShowNoSpeckles) {
  // A box with a slot cut by a box that shares its top and bottom faces. Whether the shared
  // faces are kept or removed, every pixel over the slot must give the same answer.
  SceneDescription d;
  ObjectDesc solid{BoxDesc{{-1, 0, -1}, {1, 1, 1}}};
  ObjectDesc cutter{BoxDesc{{-0.5, 0, -2}, {0.5, 1, 2}}};
  ObjectDesc slotted;
  slotted.texture = Texture{};
  slotted.texture->pigment.colors = {ColorFT{Color(0.8, 0.7, 0.6)}};
  slotted.primitive = CsgDesc{CsgDesc::Kind::difference, {solid, cutter}};
  d.objects.push_back(slotted);
  ObjectDesc floor{PlaneDesc{{0, 1, 0}, -0.5}};
  floor.texture = Texture{};
  floor.texture->pigment.colors = {ColorFT{Color(0.2, 0.3, 0.9)}};
  d.objects.push_back(floor);
  // The light sits on the line of sight, so whatever is seen through the slot is lit: any
  // difference between pixels would be noise from the coincident faces.
  d.lights.push_back({{0.01, 6, 0.02}, Color(1), false});
  d.assumed_gamma = 1.0;
  Scene scene = build_scene(d);
  // Straight down on the slot, rotated a little so the slot's edges are not pixel-aligned.
  scene.camera = Camera::from_fields_of_view({0.01, 4, 0.02}, {0, -1, 0}, normalize(Vec3(0.1, 0, 1)), 40, 40);
  const RenderOptions options{200, 200};
  const Film film = render(scene, options).film;
  // The floor is blue, the box warm: each pixel over the slot shows one or the other.
  auto shows_floor = [](const Color& c) { return c.b > c.r; };
  std::optional<bool> first;
  int pixels = 0;
  for (int y = 0; y < options.height; ++y)
    for (int x = 0; x < options.width; ++x) {
      // Where the pixel's ray crosses the plane y = 1: over the slot, and far enough from its
      // walls that (removed faces) it reaches the floor without meeting a wall.
      const Ray r = scene.camera.ray_through(x + 0.5, y + 0.5, options.width, options.height).value();
      const Vec3 p = r.at((1 - r.origin.y) / r.direction.y);
      if (std::abs(p.x) > 0.25 || std::abs(p.z) > 0.5) continue;
      ++pixels;
      if (!first) first = shows_floor(film.at(x, y));
      ASSERT_EQ(shows_floor(film.at(x, y)), *first) << "pixel " << x << "," << y;
    }
  EXPECT_GT(pixels, 1000);
}

}  // namespace
}  // namespace solidray

namespace solidray {
namespace {

// A mesh camera (scene/mesh_camera.hpp) over a lit sphere and a distant wall: rows of faces
// looking along +z, a second, shifted mesh for a second ray per pixel, and a 9×7 image with
// more pixels than faces, so that the last pixels have no ray.
std::string mesh_camera_scene(const std::string& camera) {
  std::string s = "#version 3.7;\nglobal_settings { assumed_gamma 1 }\nbackground { rgb <0.2, 0.3, 0.4> }\n"
                  "light_source { <-5, 5, -5> rgb 1 }\n"
                  "sphere { <0, 0, 4>, 1.5 pigment { rgb <1, 0.5, 0.2> } }\n"
                  "plane { z, 10 pigment { checker rgb 1 rgb 0 } }\n";
  // M: 6 rows of 9 faces; N: its first row only.
  for (const int rows : {6, 1}) {
    s += rows == 6 ? "#declare M = mesh {\n" : "#declare N = mesh {\n";
    for (int j = 0; j < rows; ++j)
      for (int i = 0; i < 9; ++i) {
        const double x = (i - 4) * 0.5, y = (2.5 - j) * 0.5;
        // Corners ordered so that POV-Ray's outside −(b − a) × (c − a) is +z.
        s += "triangle { <" + std::to_string(x) + "," + std::to_string(y) + ",0>, <" + std::to_string(x) + "," +
             std::to_string(y + 0.1) + ",0>, <" + std::to_string(x + 0.1) + "," + std::to_string(y) + ",0> }\n";
      }
    s += "}\n";
  }
  return s + "camera { " + camera + " }\n";
}

Film::Pixels render_text(const std::string& text, int threads, int width = 9, int height = 7) {
  const Scene scene = build_scene(parse_scene_text("test.pov", text, ParseOptions{}));
  return render_on_threads(threads, scene, RenderOptions{width, height}).pixels;
}

TEST(Renderer, MeshCameraPixelsWithoutAFaceAreBlackAndRaysAverage) {
  const std::string plain = mesh_camera_scene("mesh_camera { 1 0 mesh { M } } location <0, 0, -0.01>");
  const Film::Pixels one = render_text(plain, 1);
  // Faces 0–53 fill rows 0–6 (rows 0 and 1 both take the first row of faces); row 6's
  // pixels are faces 45–53, all there: every pixel has a ray. The centre sees the sphere,
  // a corner the wall.
  const Color& centre = one[3 * 9 + 4];
  EXPECT_GT(centre.r, centre.b);
  // With a shifted mesh of 9 faces for every second ray, the first two image rows average
  // two rays and row 2 on has only the first mesh's.
  const std::string two_rays = mesh_camera_scene(
      "mesh_camera { 2 0 mesh { M } mesh { N translate <0, 0, 20> } } location <0, 0, -0.01>");
  const Film::Pixels averaged = render_text(two_rays, 1);
  // The copy starts past the wall: those rays see the background.
  const Color background(0.2, 0.3, 0.4);
  for (int i = 0; i < 9; ++i) {
    const Color expected = (one[std::size_t(i)] + background) * 0.5;
    EXPECT_NEAR(averaged[std::size_t(i)].r, expected.r, 1e-12);
    EXPECT_NEAR(averaged[std::size_t(i)].b, expected.b, 1e-12);
  }
  for (std::size_t p = 2 * 9; p < one.size(); ++p) EXPECT_EQ(averaged[p].r, one[p].r);
  // A taller image: the pixels past the last face are black, not the background.
  const Film::Pixels tall = render_text(mesh_camera_scene("mesh_camera { 1 0 mesh { M } }"), 2, 9, 9);
  for (int i = 0; i < 9; ++i) {
    const Color& c = tall[std::size_t(8 * 9 + i)];
    EXPECT_EQ(c.r + c.g + c.b, 0.0);
  }
  // One and two threads give the same bytes, in the packet path and the averaging one.
  for (const std::string* text : {&plain, &two_rays}) {
    const Film::Pixels a = render_text(*text, 1, 37, 23), b = render_text(*text, 2, 37, 23);
    EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(Color)));
  }
}

TEST(Renderer, MeshCameraMaxDistanceShowsTheBackgroundBeyond) {
  // The sphere lies 2.5 to 5.5 from the faces, the wall 10: with a limit of 7 the wall is
  // the background, with 1 everything is.
  const Film::Pixels near = render_text(mesh_camera_scene("mesh_camera { 1 0 7 mesh { M } }"), 2);
  const Film::Pixels none = render_text(mesh_camera_scene("mesh_camera { 1 0 1 mesh { M } }"), 2);
  const Film::Pixels all = render_text(mesh_camera_scene("mesh_camera { 1 0 mesh { M } }"), 2);
  EXPECT_EQ(near[3 * 9 + 4].r, all[3 * 9 + 4].r);  // the sphere
  for (const std::size_t corner : {std::size_t(0), std::size_t(8)}) {
    EXPECT_NE(all[corner].b, 0.4);
    EXPECT_NEAR(near[corner].b, 0.4, 1e-12);
    EXPECT_NEAR(none[corner].g, 0.3, 1e-12);
  }
  EXPECT_NEAR(none[3 * 9 + 4].r, 0.2, 1e-12);
}

}  // namespace
}  // namespace solidray
