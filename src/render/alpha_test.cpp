// Alpha output (RenderOptions::alpha): the background shares a render carries and how the
// film encodes them, against the values POV-Ray 3.7 writes with +UA (16-bit PNG probes,
// File_Gamma 1; docs/scene-language.md, "Alpha output").

#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "render/render_test_support.hpp"
#include "render/film.hpp"
#include "render/renderer.hpp"
#include "scene/parser.hpp"

namespace solidray {
namespace {

// A scene without #version (language 3.62, whose background POV-Ray leaves all clear) and
// the background rgb <0.2, 0.4, 0.6>, plus `objects`.
Scene scene_from(const std::string& objects) {
  const std::string text = R"(
global_settings { assumed_gamma 1 }
camera { location <0, 0, -5> look_at 0 angle 40 }
light_source { <-5, 5, -10> rgb 1 }
background { rgb <0.2, 0.4, 0.6> }
)" + objects;
  return build_scene(parse_scene_text("test.pov", text, ParseOptions{}));
}

// A #version 3.7 scene with `sky` (background and sky_sphere, or nothing) and a red ball of
// transmit 0.5 in the middle.
Scene scene_37(const std::string& sky) {
  const std::string text = R"(
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -5> look_at 0 angle 40 }
)" + sky + R"(
sphere { 0, 1 pigment { rgb <1, 0, 0> transmit 0.5 } finish { ambient 1 diffuse 0 } }
)";
  return build_scene(parse_scene_text("test.pov", text, ParseOptions{}));
}

RenderResult render_alpha(const Scene& scene, int w = 40, int h = 30) {
  RenderOptions options{w, h};
  options.alpha = true;
  return render(scene, options);
}

double share_at(const Film& film, int x, int y) { return film.background_share[std::size_t(y) * film.width + x]; }

TEST(Alpha, TheBackgroundIsClearAndAddsNoColour) {
  const RenderResult r = render_alpha(scene_from(""));
  ASSERT_EQ(r.film.background_share.size(), r.film.pixels.size());
  EXPECT_EQ(share_at(r.film, 0, 0), 1.0);
  EXPECT_EQ(r.film.at(0, 0).r, 0.0);
  EXPECT_EQ(r.film.at(0, 0).b, 0.0);
}

TEST(Alpha, ASkySphereIsBackgroundToo) {
  const RenderResult r = render_alpha(scene_from("sky_sphere { pigment { rgb <0.8, 0.3, 0.1> } }"));
  EXPECT_EQ(share_at(r.film, 3, 3), 1.0);
  EXPECT_EQ(r.film.at(3, 3).r, 0.0);
}

TEST(Alpha, Version37BackgroundsAreLayersWithTheirOwnTransmit) {
  // POV-Ray 3.7 with #version 3.7, 16-bit probes: (background pixel straight rgb, alpha;
  // ball centre alpha).
  struct Case {
    const char* sky;
    double r, alpha, ball_alpha;
  };
  const Case cases[] = {
      {"", 0.0, 0.0, 0.75},  // the default background is clear black
      {"background { rgb <0.2, 0.4, 0.6> }", 0.2, 1.0, 1.0},
      {"background { rgbt <0.2, 0.4, 0.6, 0.5> }", 0.2, 0.5, 0.875},
      {"background { rgbf <0.2, 0.4, 0.6, 0.5> }", 0.1222, 0.8183, 0.9546},
      {"background { rgbft <0.2, 0.4, 0.6, 0.3, 0.2> }", 0.1447, 0.6910, 0.9227},
      {"sky_sphere { pigment { rgbt <0.8, 0.3, 0.1, 0.5> } }", 0.8, 0.5, 0.875},
      {"background { rgbt <0.2, 0.4, 0.6, 0.5> } sky_sphere { pigment { rgbt <0.8, 0.3, 0.1, 0.5> } }", 0.6, 0.75,
       0.9375},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.sky);
    const RenderResult r = render_alpha(scene_37(c.sky));
    const Image image = encode_film(r.film, OutputEncoding{false, 1.0}, 16);
    EXPECT_NEAR(image.at(0, 0, 0) / 65535.0, c.r, 1e-4);
    EXPECT_NEAR(image.alpha[0] / 65535.0, c.alpha, 1e-4);
    EXPECT_NEAR(image.alpha[15 * 40 + 20] / 65535.0, c.ball_alpha, 1e-4);
  }
}

TEST(Alpha, WithoutAlphaTheFilmHasNoShares) {
  const Scene scene = scene_from("");
  const RenderResult r = render(scene, RenderOptions{8, 6});
  EXPECT_TRUE(r.film.background_share.empty());
  EXPECT_NEAR(r.film.at(0, 0).b, 0.6, 1e-12);
}

TEST(Alpha, TransmitLetsTheBackgroundThroughBothSurfaces) {
  // POV-Ray: alpha 0.75 and straight rgb <1, 0, 0> at the centre (0.5 through each surface).
  const RenderResult r =
      render_alpha(scene_from("sphere { 0, 1 pigment { rgb <1, 0, 0> transmit 0.5 } finish { ambient 1 diffuse 0 } }"));
  EXPECT_NEAR(share_at(r.film, 20, 15), 0.25, 1e-9);
  EXPECT_NEAR(r.film.at(20, 15).r, 0.75, 1e-9);  // premultiplied
  const Image image = encode_film(r.film, OutputEncoding{false, 1.0}, 16);
  ASSERT_TRUE(image.has_alpha());
  EXPECT_EQ(image.alpha[15 * 40 + 20], 49151);  // 0.75·65535
  EXPECT_EQ(image.at(20, 15, 0), 65535);        // straight: 0.75 / 0.75
  EXPECT_EQ(image.alpha[0], 0);
  EXPECT_EQ(image.at(0, 0, 2), 0);
}

TEST(Alpha, FilterPassesTheGreyscaleOfItsColour) {
  // POV-Ray: alpha 0.9125 = 1 − (0.5·0.5915)², rgb <0.8219, 0.3425, 0> straight.
  const RenderResult r =
      render_alpha(scene_from("sphere { 0, 1 pigment { rgb <1, 0.5, 0> filter 0.5 } finish { ambient 1 diffuse 0 } }"));
  EXPECT_NEAR(1 - share_at(r.film, 20, 15), 0.9125, 5e-5);
  const Image image = encode_film(r.film, OutputEncoding{false, 1.0}, 16);
  EXPECT_NEAR(image.at(20, 15, 0) / 65535.0, 0.8219, 1e-4);
  EXPECT_NEAR(image.at(20, 15, 1) / 65535.0, 0.3425, 1e-4);
}

TEST(Alpha, RefractionCarriesTheShare) {
  // POV-Ray: alpha 0.19 at the centre of a glass ball of filter 0.9 (0.9 per surface).
  const RenderResult r = render_alpha(scene_from(
      "sphere { 0, 1 pigment { rgbf <1, 1, 1, 0.9> } finish { ambient 0 diffuse 0 } interior { ior 1.5 } }"));
  EXPECT_NEAR(1 - share_at(r.film, 20, 15), 0.19, 1e-9);
}

TEST(Alpha, HighlightsMakeAClearSurfaceOpaqueByTheirGreyscale) {
  // POV-Ray: a ball of transmit 0.9 with a phong highlight of a light rgb <1, 0.3, 0.1>:
  // where the premultiplied colour's greyscale passes the alpha (0.19), it is the alpha.
  const std::string text = R"(
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -5> look_at 0 angle 40 }
light_source { <-5, 5, -10> rgb <1, 0.3, 0.1> }
sphere { 0, 1 pigment { rgb <1, 0.5, 0.2> transmit 0.9 } finish { ambient 0 diffuse 0 phong 1 phong_size 10 } }
)";
  const Scene scene = build_scene(parse_scene_text("test.pov", text, ParseOptions{}));
  const RenderResult r = render_alpha(scene, 80, 60);
  const Image image = encode_film(r.film, OutputEncoding{false, 1.0}, 16);
  auto alpha = [&](int x, int y) { return image.alpha[std::size_t(y) * 80 + x] / 65535.0; };
  EXPECT_NEAR(alpha(34, 24), 0.4849, 2e-3);  // the highlight's peak
  EXPECT_NEAR(alpha(32, 22), 0.3325, 2e-3);
  EXPECT_NEAR(alpha(40, 30), 0.19, 1e-4);  // a weaker one, under the alpha
  EXPECT_NEAR(alpha(26, 16), 0.19, 1e-4);  // none
  EXPECT_NEAR(image.at(32, 22, 1) / 65535.0, 0.6184, 2e-3);
}

TEST(Alpha, AMirrorShowsTheBackgroundColourOpaque) {
  // POV-Ray: rgb <0.1, 0.2, 0.3>, alpha 1.
  const RenderResult r =
      render_alpha(scene_from("sphere { 0, 1 pigment { rgb 0 } finish { ambient 0 diffuse 0 reflection 0.5 } }"));
  EXPECT_EQ(share_at(r.film, 20, 15), 0.0);
  EXPECT_NEAR(r.film.at(20, 15).b, 0.3, 1e-9);
}

TEST(Alpha, FogMakesTheBackgroundOpaqueUpToItsTransmit) {
  // POV-Ray: a fog of distance 5 in front of the background: rgb 1, alpha 1; with
  // rgbt <1, 1, 1, 0.5>: rgb 1 straight, alpha 0.5.
  const RenderResult solid = render_alpha(scene_from("fog { distance 5 rgb 1 }"));
  EXPECT_EQ(share_at(solid.film, 0, 0), 0.0);
  EXPECT_NEAR(solid.film.at(0, 0).g, 1.0, 1e-12);
  const RenderResult clear = render_alpha(scene_from("fog { distance 5 rgbt <1, 1, 1, 0.5> }"));
  EXPECT_NEAR(share_at(clear.film, 0, 0), 0.5, 1e-12);
  EXPECT_NEAR(clear.film.at(0, 0).g, 0.5, 1e-12);
}

TEST(Alpha, AntialiasingRefinesOnTheShareAndAveragesIt) {
  // An opaque black ball over the clear background: the colours are all 0, so only the
  // shares' difference (1) can make an edge pixel refined (POV-Ray: refined at +A0.9).
  const Scene scene = scene_from("sphere { 0, 1 pigment { rgb 0 } finish { ambient 1 diffuse 0 } }");
  RenderOptions options{40, 30};
  options.alpha = true;
  options.antialiasing.enabled = true;
  options.antialiasing.threshold = 0.9;
  options.antialiasing.jitter = 0;
  const RenderResult r = render(scene, options);
  int partial = 0;
  for (double s : r.film.background_share) partial += s > 0 && s < 1;
  EXPECT_GT(partial, 10);
  // Each refined pixel is the mean of 10 samples: its share is a multiple of 0.1.
  for (double s : r.film.background_share) EXPECT_NEAR(s * 10, std::round(s * 10), 1e-9);
}

TEST(Alpha, SameBytesForOneAndTwoThreads) {
  const Scene scene = scene_from(R"(
sphere { <-0.6, 0, 0>, 0.8 pigment { rgbf <1, 0.8, 0.6, 0.7> } interior { ior 1.3 } }
sphere { <0.7, 0.2, 1>, 0.7 pigment { rgb <0.2, 0.9, 0.3> transmit 0.4 } }
fog { distance 20 rgbt <0.9, 0.9, 1, 0.3> }
)");
  RenderOptions options{53, 37};
  options.alpha = true;
  options.antialiasing.enabled = true;
  options.antialiasing.threshold = 0.1;
  const Film one = render_same_on_one_and_two_threads(scene, options);
  EXPECT_EQ(one.background_share.size(), one.pixels.size());
}

TEST(Alpha, ColoursMatchARenderWithoutAlphaWhereNoBackgroundIsSeen) {
  const Scene scene = scene_from(
      "plane { z, 3 pigment { rgb <0.7, 0.5, 0.2> } }\n"
      "sphere { 0, 1 pigment { rgb 1 } finish { reflection 0.3 } }");
  RenderOptions options{24, 18};
  const RenderResult plain = render(scene, options);
  options.alpha = true;
  const RenderResult alpha = render(scene, options);
  for (std::size_t i = 0; i < plain.film.pixels.size(); ++i) {
    EXPECT_EQ(alpha.film.background_share[i], 0.0);
    EXPECT_EQ(0, std::memcmp(&plain.film.pixels[i], &alpha.film.pixels[i], sizeof(Color)));
  }
}

TEST(Alpha, FormatsWithoutAlphaGetThePremultipliedColour) {
  Film film(2, 1);
  film.pixels[0] = Color(0.75, 0, 0);
  film.pixels[1] = Color(0.0);
  film.background_share = {0.25, 1.0};
  const Image over_black = encode_film(film, OutputEncoding{false, 1.0}, 8, false);
  EXPECT_FALSE(over_black.has_alpha());
  EXPECT_EQ(over_black.at(0, 0, 0), 191);  // POV-Ray's +UA +FP: 191, 0, 0
  const FloatImage exr = linear_film(film, OutputEncoding{false, 1.0});
  ASSERT_EQ(exr.channels.size(), 4u);
  EXPECT_EQ(exr.channels[3], "A");
  EXPECT_FLOAT_EQ(exr.at(0, 0, 0), 0.75f);  // premultiplied, as POV-Ray's +UA +FE
  EXPECT_FLOAT_EQ(exr.at(0, 0, 3), 0.75f);
  EXPECT_FLOAT_EQ(exr.at(1, 0, 3), 0.0f);
  EXPECT_EQ(linear_film(film, OutputEncoding{false, 1.0}, false).channels.size(), 3u);
}

TEST(Alpha, StraightColourIsEncodedAfterTheDivision) {
  // POV-Ray (sRGB file): rgb 0.5 transmit 0.5 → 16-bit 0.7354 = sRGB(0.5), alpha 0.75.
  Film film(1, 1);
  film.pixels[0] = Color(0.375);
  film.background_share = {0.25};
  const Image image = encode_film(film, OutputEncoding{true, 1.0}, 16);
  EXPECT_NEAR(image.at(0, 0, 0) / 65535.0, 0.7354, 1e-4);
  EXPECT_EQ(image.alpha[0], 49151);
}

TEST(Alpha, APixelIsAtLeastAsOpaqueAsItsColoursGreyscale) {
  // The pixel's rule, after averaging: a mean colour whose greyscale passes 1 is opaque.
  Film film(3, 1);
  film.pixels = {Color(2.0), Color(0.5, 0.5, 0.5), Color(0.1)};
  film.background_share = {0.25, 0.75, 0.25};
  const Image image = encode_film(film, OutputEncoding{false, 1.0}, 16);
  EXPECT_EQ(image.alpha[0], 65535);
  EXPECT_NEAR(image.alpha[1], 32767.5, 1);  // greyscale 0.5 over 1 − 0.75
  EXPECT_EQ(image.alpha[2], 49151);  // 1 − 0.25 over greyscale 0.1
  EXPECT_EQ(image.at(1, 0, 0), 65535);
  EXPECT_FLOAT_EQ(linear_film(film, OutputEncoding{false, 1.0}).at(1, 0, 3), 0.5f);
}

TEST(Alpha, NeedsAKeptFilm) {
  const Scene scene = scene_from("");
  RenderOptions options{8, 8};
  options.alpha = true;
  options.keep_film = false;
  options.rows_done = [](const FilmRows&) {};
  EXPECT_THROW(render(scene, options), std::invalid_argument);
}

}  // namespace
}  // namespace solidray
