// Subsurface transport's diffusion term (render/subsurface.hpp) in whole scenes: the rules
// measured on POV-Ray 3.7's renders that it keeps.
#include "render/subsurface.hpp"

#include <gtest/gtest.h>

#include <string>

#include <fmt/format.h>

#include "render/shading.hpp"
#include "scene/parser.hpp"

namespace solidray {
namespace {

// The mean colour seen straight down at 16 points along z at x: one point's estimate has the
// sampling noise of its few hundred samples (about 10 %), the mean a quarter of it.
Color seen_along_z(const Scene& s, double x) {
  RayCounters counters;
  Color sum(0.0);
  for (int k = 0; k < 16; ++k) sum += trace(s, Ray{{x, 5, 0.01 + 0.173 * k}, {0, -1, 0}}, counters);
  return sum * (1.0 / 16);
}

// A thick slab (top face y = 0) under a parallel light from above, seen from above at x;
// `blocker` adds a sheet over x < 0 that shadows that half.
Color slab_seen_at(double x, const std::string& finish, bool blocker = false, int samples = 200) {
  const std::string text = fmt::format(R"(
    global_settings {{ assumed_gamma 1 mm_per_unit 10 subsurface {{ samples {}, 10 }} }}
    camera {{ location <0, 5, -1> look_at 0 }}  // outside the slab (the default camera is on it)
    light_source {{ <0, 100, 0> color 1 parallel point_at 0 }}
    {}
    box {{ <-50, -10, -50>, <50, 0, 50> pigment {{ rgb <0.8, 0.5, 0.2> }} finish {{ ambient 0 {} }} interior {{ ior 1.3 }} }})",
                                       samples, blocker ? "box { <-100, 1, -100>, <0, 1.1, 100> pigment { rgb 0 } }" : "",
                                       finish);
  const Scene s = build_scene(parse_scene_text("slab.pov", text, {}));
  return seen_along_z(s, x);
}

// Evenly lit, the slab shows diffuse × pigment whatever the translucency (POV-Ray: 0.48 for
// diffuse 0.6, rgb 0.8): the dipole is normalised to the pigment. The estimate is a sum of
// 200 samples at each of 16 points, so it is close, not exact.
TEST(Subsurface, AnEvenlyLitSlabKeepsThePigmentsColour) {
  for (const double translucency : {0.1, 1.0, 5.0}) {
    const Color c = slab_seen_at(0, fmt::format("diffuse 0.6 subsurface {{ translucency {} }}", translucency));
    EXPECT_NEAR(c.r, 0.6 * 0.8, 0.05 * 0.48) << translucency;
    EXPECT_NEAR(c.g, 0.6 * 0.5, 0.05 * 0.30) << translucency;
    EXPECT_NEAR(c.b, 0.6 * 0.2, 0.05 * 0.12) << translucency;
  }
  // translucency 0 in a channel: that channel is black (POV-Ray renders translucency 0 black).
  const Color zero = slab_seen_at(0, "diffuse 0.6 subsurface { translucency <1, 0, 1> }");
  EXPECT_EQ(zero.g, 0.0);
  EXPECT_GT(zero.r, 0.4);
}

// Next to another object's shadow the lit side darkens (light it would gather from the
// shadowed side is missing) and the shadowed side stays black, as in POV-Ray.
TEST(Subsurface, AnOrdinaryObjectsShadowIsNotBledInto) {
  const std::string finish = "diffuse 1 subsurface { translucency 5 }";
  const double far_lit = slab_seen_at(3, finish, true).r;
  const double near_lit = slab_seen_at(0.05, finish, true).r;
  EXPECT_GT(far_lit, 0.6);
  EXPECT_LT(near_lit, 0.8 * far_lit);
  EXPECT_EQ(slab_seen_at(-0.05, finish, true).r, 0.0);
}

// A thin translucent sheet lit from behind glows on the side in view (the object does not
// shadow the light entering it); an ordinary sheet with the same pigment stays dark.
TEST(Subsurface, AThinSlabLitFromBehindGlows) {
  auto sheet = [](const std::string& finish, bool checker = false) {
    const std::string texture = fmt::format("texture {{ pigment {{ rgb 0.8 }} finish {{ ambient 0 {} }} }}", finish);
    const Scene s = build_scene(parse_scene_text("sheet.pov", fmt::format(R"(
      global_settings {{ assumed_gamma 1 mm_per_unit 10 subsurface {{ samples 200, 10 }} }}
      camera {{ location <0, 5, -1> look_at 0 }}
      light_source {{ <0, -100, 0> color 1 parallel point_at 0 }}
      box {{ <-50, -0.1, -50>, <50, 0, 50> {} interior {{ ior 1.3 }} }})",
                                                                           checker ? "texture { checker " + texture + " " + texture + " }" : texture),
                                                 {}));
    return seen_along_z(s, 0).r;
  };
  EXPECT_EQ(sheet("diffuse 1"), 0.0);
  // POV-Ray: 0.42 at translucency 0.5, 0.70 at 2.
  EXPECT_NEAR(sheet("diffuse 1 subsurface { translucency 0.5 }"), 0.42, 0.05);
  EXPECT_NEAR(sheet("diffuse 1 subsurface { translucency 2 }"), 0.70, 0.07);
  // Also in the entries of a checker texture (the builder looks below the top texture).
  EXPECT_NEAR(sheet("diffuse 1 subsurface { translucency 2 }", true), 0.70, 0.07);
}

// The samples depend on the point only: the same point gives the same colour.
TEST(Subsurface, TheSameColourForTheSamePoint) {
  const std::string finish = "diffuse 1 subsurface { translucency 2 }";
  const Color a = slab_seen_at(0.3, finish, true, 20);
  const Color b = slab_seen_at(0.3, finish, true, 20);
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace solidray
