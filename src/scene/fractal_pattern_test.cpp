#include "scene/fractal_pattern.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "scene/parser.hpp"
#include "scene/parser_test_support.hpp"
#include "scene/pattern.hpp"

namespace solidray {
namespace {

// The raw values, by the definitions in fractal_pattern.hpp.
TEST(FractalPattern, EscapeCountsAndColourings) {
  FractalParams f;
  f.iterations = 20;
  // c = 1: z = 1, 2, 5 — 5 escapes after one step that stayed (2).
  EXPECT_DOUBLE_EQ(fractal_value(f, {1, 0, 0}), 1.0 / 20);
  EXPECT_DOUBLE_EQ(fractal_value(f, {3, 0, 0}), 0.0);  // z = 3, then 12: escapes at once
  f.exterior = 2;
  f.exterior_factor = 0.5;
  EXPECT_DOUBLE_EQ(fractal_value(f, {1, 0, 0}), 2.5);  // Re 5 · 0.5
  // c = 0 never escapes: interior 0 gives its factor, interior 1 the orbit's nearest |z|.
  f.interior_factor = 0.7;
  EXPECT_DOUBLE_EQ(fractal_value(f, {0, 0, 0}), 0.7);
  f.interior = 1;
  EXPECT_DOUBLE_EQ(fractal_value(f, {-1, 0, 0}), 0.0);  // −1, 0, −1, 0, …
  // A magnet mandel starts at z = 0 and also stops at the attractor z = 1.
  f = FractalParams{};
  f.magnet = 1;
  f.iterations = 20;
  EXPECT_LT(fractal_value(f, {-1.099, -1.0475, 0}), 1.0);
}

// POV-Ray 3.7's values of `function { pattern { … } }` at (x, y, 0) (from #debug, 8 digits):
// every colouring type it has (interior 6 aside, whose value POV-Ray computes otherwise),
// exponents, julia and both magnets.
TEST(FractalPattern, PatternFunctionsGivePovRaysValues) {
  struct Case {
    const char* pattern;
    double x, y, value;
  } cases[] = {
      {"mandel 20 exterior 0, 0.7", -1.099, -1.0475, 0.7},
      {"mandel 20 exterior 1, 0.7", -1.099, -1.0475, 0.05},
      {"mandel 20 exterior 2, 0.7", -1.099, -1.0475, 0.81229006},
      {"mandel 20 exterior 2, 0.7", 0.0132, -1.2827, 0.85764847},
      {"mandel 20 exterior 3, 0.7", -1.099, -1.0475, 0.53018559},
      {"mandel 20 exterior 4, 0.7", 0.0132, -1.2827, 0.86426125},
      {"mandel 20 exterior 5, 0.7", -1.099, -1.0475, 0.71432287},
      {"mandel 20 exterior 6, 0.7", 0.0132, -1.2827, 0.46775222},
      {"mandel 20 interior 0, 0.7", -0.378, -0.4029, 0.7},
      {"mandel 20 interior 1, 0.7", -0.378, -0.4029, 0.22132045},
      {"mandel 20 interior 2, 0.7", -0.378, -0.4029, 0.76947584},
      {"mandel 20 interior 3, 0.7", -0.378, -0.4029, 0.82747237},
      {"mandel 20 interior 4, 0.7", -0.378, -0.4029, 0.07591627},
      {"mandel 20 interior 5, 0.7", -0.378, -0.4029, 0.04252255},
      {"mandel 20 exponent 3", 0.0132, -1.2827, 0.1},
      {"mandel 20 exponent 5 exterior 6, 0.3", -1.099, -1.0475, 0.96715341},
      {"julia <-0.4, 0.6>, 20 interior 1, 2", -0.378, -0.4029, 0.15},
      {"julia <-0.4, 0.6>, 20 interior 1, 2", -0.7566, 0.9806, 0.05},
      {"magnet 1 mandel 20", -1.099, -1.0475, 0.15},
      {"magnet 1 mandel 20", 0.0132, -1.2827, 0.35},
      {"magnet 2 mandel 20", -0.7566, 0.9806, 0.1},
      {"magnet 1 julia <0.3, 0.2>, 20", -1.099, -1.0475, 1.0},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.pattern);
    const auto scene = parse(std::string("#declare F = function { pattern { ") + c.pattern + " } }\n" +
                             "sphere { 0, F(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ", 0) + 1 }");
    EXPECT_NEAR(std::get<SphereDesc>(scene.objects.at(0).primitive).radius - 1, c.value, 2e-8);
  }
}

// spiral1 N: POV-Ray's pattern function with ramp_wave, and its default triangle wave.
TEST(FractalPattern, Spiral1GivesPovRaysValues) {
  struct Case {
    const char* pattern;
    double x, y, z, value;
  } cases[] = {{"spiral1 3 ramp_wave", 1, 0, 0, 0.749990},     {"spiral1 3 ramp_wave", 0, 1, 0, 0.499980},
               {"spiral1 3 ramp_wave", 0.3, 0.4, 0.1, 0.792741}, {"spiral1 1 ramp_wave", -0.7, 0.2, 0.9, 0.333698},
               {"spiral1 3", 0.2, -1.3, -0.4, 0.023641},         {"spiral1 3", -0.7, 0.2, 0.9, 0.509795}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.pattern);
    const auto scene = parse(std::string("#declare F = function { pattern { ") + c.pattern + " } }\n" +
                             "sphere { 0, F(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ", " +
                             std::to_string(c.z) + ") + 1 }");
    EXPECT_NEAR(std::get<SphereDesc>(scene.objects.at(0).primitive).radius - 1, c.value, 1e-5);
  }
}

TEST(FractalPattern, ErrorsNameWhatIsWrong) {
  EXPECT_TRUE(contains(parse_error("sphere { 0, 1 pigment { mandel 0 } }").what(), "at least 1 iteration"));
  EXPECT_TRUE(contains(parse_error("sphere { 0, 1 pigment { mandel 9 exterior 7, 1 } }").what(), "from 0 to 6"));
  EXPECT_TRUE(contains(parse_error("sphere { 0, 1 pigment { mandel 9 exponent 34 } }").what(), "from 2 to 33"));
  EXPECT_TRUE(contains(parse_error("sphere { 0, 1 pigment { magnet 3 mandel 9 } }").what(), "1 or 2"));
  EXPECT_TRUE(contains(parse_error("sphere { 0, 1 pigment { julia 0.3, 9 } }").what(), "2-D vector"));
  EXPECT_TRUE(contains(parse_error("sphere { 0, 1 pigment { magnet 1 gradient 9 } }").what(), "'mandel' or 'julia'"));
  // A normal takes the fractal too, its bump amount after the iterations.
  const auto scene = parse("sphere { 0, 1 normal { julia <0.3, 0.2>, 30, 0.4 interior 1, 2 } }");
  const Normal& n = scene.objects.at(0).texture->normal;
  EXPECT_EQ(n.kind, PatternKind::fractal);
  EXPECT_DOUBLE_EQ(n.amount, 0.4);
  EXPECT_EQ(n.fractal.iterations, 30u);
  EXPECT_EQ(n.fractal.interior, 1);
}

}  // namespace
}  // namespace solidray
