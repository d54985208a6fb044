#include "scene/parser.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "core/error.hpp"
#include "image/image.hpp"
#include "scene/noise.hpp"
#include "scene/parser_keywords.hpp"
#include "scene/parser_test_support.hpp"

namespace solidray {
namespace {

namespace fs = std::filesystem;

// Evaluates a float expression through a sphere radius.
double eval(const std::string& prelude, const std::string& expr) {
  const auto scene = parse(prelude + "\nsphere { 0, " + expr + " }");
  return std::get<SphereDesc>(scene.objects.at(0).primitive).radius;
}
double eval(const std::string& expr) { return eval("", expr); }

// Evaluates a vector expression through a sphere centre.
Vec3 eval_vector(const std::string& prelude, const std::string& expr) {
  const auto scene = parse(prelude + "\nsphere { " + expr + ", 1 }");
  return std::get<SphereDesc>(scene.objects.at(0).primitive).centre;
}

// Evaluates a colour through the background.
ColorFT eval_color(const std::string& prelude, const std::string& expr) {
  return parse(prelude + "\nbackground { " + expr + " }").background;
}

void expect_vec(const Vec3& v, double x, double y, double z) {
  EXPECT_NEAR(v.x, x, 1e-12);
  EXPECT_NEAR(v.y, y, 1e-12);
  EXPECT_NEAR(v.z, z, 1e-12);
}

// ---- expressions -------------------------------------------------------------------------

TEST(ParserExpressions, Precedence) {
  EXPECT_DOUBLE_EQ(eval("1 + 2 * 3"), 7);
  EXPECT_DOUBLE_EQ(eval("(1 + 2) * 3"), 9);
  EXPECT_DOUBLE_EQ(eval("10 - 4 - 3"), 3);
  EXPECT_DOUBLE_EQ(eval("12 / 3 / 2"), 2);
  EXPECT_DOUBLE_EQ(eval("-2 * -3"), 6);
  EXPECT_DOUBLE_EQ(eval("- (1 + 1)"), -2);
  EXPECT_DOUBLE_EQ(eval("(1 < 2) + (2 <= 2) + (3 = 3) + (3 != 3) + (1 >= 2) + (2 > 1)"), 4);
  EXPECT_DOUBLE_EQ(eval("(1 < 2 & 2 < 1) + 2 * (0 | 1)"), 2);
  EXPECT_DOUBLE_EQ(eval("(!0) + (!5)"), 1);
  EXPECT_DOUBLE_EQ(eval("(1 ? 2 : 3) + (0 ? 10 : 20)"), 22);
  EXPECT_DOUBLE_EQ(eval("(1 + 1 = 2 ? 5 : 6)"), 5);
  EXPECT_DOUBLE_EQ(eval("(0.1 + 0.2 = 0.3)"), 1);  // '=' within POV-Ray's epsilon
}

TEST(ParserExpressions, BuiltinConstants) {
  EXPECT_DOUBLE_EQ(eval("pi"), 3.14159265358979323846);
  EXPECT_DOUBLE_EQ(eval("true + yes + on + false + no + off"), 3);
  ParseOptions options;
  options.image_width = 320;
  options.image_height = 240;
  options.clock = 0.25;
  const auto scene = parse("sphere { 0, image_width / image_height + clock }", options);
  EXPECT_DOUBLE_EQ(std::get<SphereDesc>(scene.objects[0].primitive).radius, 320.0 / 240.0 + 0.25);
  expect_vec(eval_vector("", "x + 2*y - 3*z"), 1, 2, -3);
}

// Each one-argument function by name, at an argument where they all differ: the table
// lookup must find each name's own function (names of one length share letters).
TEST(ParserExpressions, EveryOneArgumentFunctionIsItself) {
  const double a = 0.7;
  const std::pair<const char*, double> expected[] = {
      {"sin", std::sin(a)},     {"cos", std::cos(a)},     {"tan", std::tan(a)},       {"atan", std::atan(a)},
      {"sinh", std::sinh(a)},   {"cosh", std::cosh(a)},   {"tanh", std::tanh(a)},     {"asinh", std::asinh(a)},
      {"exp", std::exp(a)},     {"abs", 0.7},             {"floor", 0.0},             {"ceil", 1.0},
      {"int", 0.0},             {"sqr", a * a},           {"degrees", a * 180 / M_PI}, {"radians", a * M_PI / 180},
      {"asin", std::asin(a)},   {"acos", std::acos(a)},   {"atanh", std::atanh(a)},   {"sqrt", std::sqrt(a)},
      {"ln", std::log(a)},      {"log", std::log10(a)}};
  for (const auto& [name, value] : expected)
    EXPECT_NEAR(eval(std::string(name) + "(0.7) + 10"), value + 10, 1e-12) << name;
  EXPECT_TRUE(contains(parse_error("sphere { 0, sim(1) }").what(), "sim"));
}

// The object list is reserved for 4,096 objects before the parse (a ~2 KB ObjectDesc moved
// at every doubling cost more in page faults than the parse itself); past that it grows,
// and every object keeps its place.
TEST(ParserScene, ObjectListIsReservedAndGrowsPastIt) {
  EXPECT_GE(parse("sphere { 0, 1 }").objects.capacity(), 4096u);
  const auto scene = parse("#for (I, 1, 5000) sphere { <I, 0, 0>, 1 } #end");
  ASSERT_EQ(scene.objects.size(), 5000u);
  for (std::size_t i = 0; i < scene.objects.size(); i += 499)
    EXPECT_DOUBLE_EQ(std::get<SphereDesc>(scene.objects[i].primitive).centre.x, double(i + 1)) << i;
}

// A declared object or light named alone at the top level is drawn as `object { Name }`
// (POV-Ray 3.7 accepts it); any other identifier alone is still an error.
TEST(ParserScene, ADeclaredObjectNamedAloneIsDrawn) {
  const auto scene = parse(
      "#declare B = sphere { 0, 1 translate x }\n#declare L = light_source { <0, 9, 0>, 1 }\nB\nL\n"
      "object { B translate y }\n");
  ASSERT_EQ(scene.objects.size(), 2u);
  EXPECT_EQ(scene.lights.size(), 1u);
  expect_vec(scene.objects[0].world_from_object.point({0, 0, 0}), 1, 0, 0);
  expect_vec(scene.objects[1].world_from_object.point({0, 0, 0}), 1, 1, 0);
  const InputError e = parse_error("#declare F = 2;\nF\n");
  EXPECT_TRUE(contains(format_error(e), "test.pov:2:1: error: a float identifier cannot stand alone")) << format_error(e);
}

// POV-Ray 3.7's checks of circular and orient, at the light's closing brace (its parser's
// warnings and error, measured): orient makes the light circular, wants equal axes (after
// the transformations) and equal counts; a written circular needs 2 points along axis 2.
TEST(ParserScene, OrientAndCircularAreCheckedAsPovRayChecksThem) {
  const auto light = [](const std::string& items) {
    return "light_source { <0, 5, 0>, 1 " + items + "\n}\nplane { y, 0 }\n";
  };
  EXPECT_TRUE(parse(light("area_light 2*x, 2*z, 3, 3 circular orient")).warnings.empty());
  const auto made_circular = parse(light("area_light 2*x, 2*z, 1, 3 orient"));
  EXPECT_EQ(warnings_with(made_circular, "test.pov:2:1: warning: orient can only be used with circular"), 1u);
  EXPECT_EQ(warnings_with(made_circular, "two sample counts of the area light should be equal"), 1u);
  EXPECT_EQ(warnings_with(made_circular, "more than one sample along each axis"), 1u);
  EXPECT_EQ(warnings_with(parse(light("area_light 2*x, 2*z, 3, 3 circular orient scale <1, 1, 2>")),
                          "two axes of the area light must be of equal length"),
            1u);
  EXPECT_EQ(warnings_with(parse(light("orient area_light 2*x, 2*z, 3, 3 circular")),
                          "test.pov:1:29: warning: orient only affects area_light"),
            1u);
  EXPECT_TRUE(parse(light("area_light 2*x, 2*z, 1, 3 circular")).warnings.empty());
  const InputError e = parse_error(light("area_light 2*x, 2*z, 3, 1 circular"));
  EXPECT_TRUE(contains(format_error(e), "test.pov:2:1: error: a circular area light must have more than 1 point"))
      << format_error(e);
}

TEST(ParserExpressions, Functions) {
  EXPECT_NEAR(eval("sin(pi/2) + cos(0) + tan(0)"), 2, 1e-12);
  EXPECT_NEAR(eval("asin(1) + acos(1) + atan(0)"), M_PI / 2, 1e-12);
  EXPECT_NEAR(eval("atan2(1, 1)"), M_PI / 4, 1e-12);
  EXPECT_DOUBLE_EQ(eval("sqrt(16) + pow(2, 10)"), 1028);
  EXPECT_NEAR(eval("exp(ln(5)) + log(1000)"), 8, 1e-12);
  EXPECT_DOUBLE_EQ(eval("abs(-3) + floor(2.7) + ceil(2.1) + int(-2.7)"), 6);
  EXPECT_DOUBLE_EQ(eval("mod(7, 3) + div(7, 2) + mod(-7, 3)"), 3);
  EXPECT_DOUBLE_EQ(eval("min(3, 1, 2) + max(3, 1, 2)"), 4);
  EXPECT_NEAR(eval("degrees(pi) + radians(180)"), 180 + M_PI, 1e-12);
  EXPECT_DOUBLE_EQ(eval("select(-1, 10, 20) + select(1, 100, 200) + select(0, 1, 2, 3)"), 212);
  EXPECT_DOUBLE_EQ(eval("vlength(<3, 4, 0>) + vdot(x, <2, 3, 4>)"), 7);
  expect_vec(eval_vector("", "vnormalize(<0, 0, 5>)"), 0, 0, 1);
  expect_vec(eval_vector("", "vcross(x, y)"), 0, 0, 1);
  expect_vec(eval_vector("", "vrotate(x, <0, 0, 90>)"), 0, 1, 0);
  EXPECT_DOUBLE_EQ(eval("strlen(concat(\"ab\", str(12.5, 0, 1), chr(65)))"), 7);
  EXPECT_DOUBLE_EQ(eval("#declare U = 1;", "defined(U) + defined(Nope)"), 1);
}

TEST(ParserExpressions, VturbulenceIsTheDisplacementOfTurbulenceOne) {
  // vturbulence(λ, ω, octaves, P): solidray's vector turbulence at P, without a warning.
  const Vec3 p{0.3, 0.7, 1.1};
  const auto scene = parse("sphere { vturbulence(2, 0.5, 6, <0.3, 0.7, 1.1>), 1 }");
  EXPECT_TRUE(scene.warnings.empty());
  const Vec3 v = std::get<SphereDesc>(scene.objects.at(0).primitive).centre;
  const Vec3 expected = vector_turbulence(p, TurbulenceParams{6, 0.5, 2});
  expect_vec(v, expected.x, expected.y, expected.z);
  EXPECT_GT(length(v), 1e-3);
  // As POV-Ray's (measured): octaves truncated, at least 1 and at most 10.
  auto with_octaves = [&](const char* octaves) {
    return eval_vector("", std::string("vturbulence(3, 0.6, ") + octaves + ", <0.3, 0.7, 1.1>)");
  };
  const Vec3 one = vector_turbulence(p, TurbulenceParams{1, 0.6, 3});
  const Vec3 two = vector_turbulence(p, TurbulenceParams{2, 0.6, 3});
  const Vec3 ten = vector_turbulence(p, TurbulenceParams{10, 0.6, 3});
  for (const char* o : {"0", "-3", "1"}) expect_vec(with_octaves(o), one.x, one.y, one.z);
  expect_vec(with_octaves("2.7"), two.x, two.y, two.z);
  expect_vec(with_octaves("20"), ten.x, ten.y, ten.z);
  // POV-Ray: a gradient x pattern with turbulence 1 at P is P.x + vturbulence(…).x.
  const auto pattern = parse(
      "#declare F = function { pattern { gradient x turbulence 1 octaves 3 omega 0.5 lambda 2 } }\n"
      "#declare V = vturbulence(2, 0.5, 3, <0.3, 0.7, 1.1>);\n"
      "sphere { 0, F(0.3, 0.7, 1.1) - (0.3 + V.x) + 1 }");
  EXPECT_NEAR(std::get<SphereDesc>(pattern.objects.at(0).primitive).radius, 1, 1e-12);
  const InputError e = parse_error("sphere { vturbulence(2, 0.5, <1, 2, 3>), 1 }");
  EXPECT_TRUE(contains(e.what(), "vturbulence")) << e.what();
}

TEST(ParserExpressions, VectorsAndPromotion) {
  expect_vec(eval_vector("", "<1, 2, 3> * 2"), 2, 4, 6);
  expect_vec(eval_vector("", "2 * <1, 2, 3> + 1"), 3, 5, 7);
  expect_vec(eval_vector("", "<1, 2, 3> * <2, 3, 4>"), 2, 6, 12);
  expect_vec(eval_vector("", "<1, 2, 3> / 2"), 0.5, 1, 1.5);
  expect_vec(eval_vector("", "-<1, 2, 3>"), -1, -2, -3);
  expect_vec(eval_vector("", "5"), 5, 5, 5);  // a float where a vector is expected
  expect_vec(eval_vector("#declare A = 1;", "<A + 1, -A, (A < 2)>"), 2, -1, 1);
  EXPECT_DOUBLE_EQ(eval("#declare V = <1, 2, 3>;", "V.x + V.y * V.z"), 7);
  EXPECT_DOUBLE_EQ(eval("<4, 5, 6>.z"), 6);
  EXPECT_DOUBLE_EQ(eval("(<1,2,3> = <1,2,3>) + (<1,2,3> != <1,2,4>)"), 2);
  EXPECT_DOUBLE_EQ(eval("#declare V4 = <1, 2, 3, 4>;", "V4.t"), 4);
}

TEST(ParserExpressions, Colours) {
  EXPECT_EQ(eval_color("", "rgb <1, 0.5, 0>"), (ColorFT{Color(1, 0.5, 0), 0, 0}));
  EXPECT_EQ(eval_color("", "rgb 0.5"), (ColorFT{Color(0.5), 0, 0}));
  EXPECT_EQ(eval_color("", "rgbf <1, 0, 0, 0.5>"), (ColorFT{Color(1, 0, 0), 0.5, 0}));
  EXPECT_EQ(eval_color("", "rgbt <1, 0, 0, 0.25>"), (ColorFT{Color(1, 0, 0), 0, 0.25}));
  EXPECT_EQ(eval_color("", "rgbft <1, 0, 0, 0.5, 0.25>"), (ColorFT{Color(1, 0, 0), 0.5, 0.25}));
  EXPECT_EQ(eval_color("", "rgbf 1"), (ColorFT{Color(1), 1, 0}));
  EXPECT_EQ(eval_color("", "color red 0.25 green 0.5 blue 1 filter 0.1 transmit 0.2"),
            (ColorFT{Color(0.25, 0.5, 1), 0.1, 0.2}));
  EXPECT_EQ(eval_color("", "colour <0, 1, 0>"), (ColorFT{Color(0, 1, 0), 0, 0}));
  EXPECT_EQ(eval_color("", "color <0, 1, 0, 0.5, 0.25>"), (ColorFT{Color(0, 1, 0), 0.5, 0.25}));
  // POV-Ray's pitfall: a lone float sets all five components.
  EXPECT_EQ(eval_color("", "color 0.5"), (ColorFT{Color(0.5), 0.5, 0.5}));
  EXPECT_EQ(eval_color("#declare C = rgb <1, 0, 0>;", "C * 0.5 + rgb <0, 0.5, 0>"),
            (ColorFT{Color(0.5, 0.5, 0), 0, 0}));
  EXPECT_EQ(eval_color("#declare C = rgb <1, 0, 0>;", "color C filter 0.5 green 1"), (ColorFT{Color(1, 1, 0), 0.5, 0}));
  EXPECT_DOUBLE_EQ(
      eval("#declare C = rgbft <0.1, 0.2, 0.3, 0.4, 0.5>;", "C.red + C.green + C.blue + C.filter + C.transmit"), 1.5);
  EXPECT_NEAR(eval_color("", "srgb 0.5").rgb.r, 0.21404114, 1e-7);
  // Every colour keyword is recognised (they are matched by first letter, then by name).
  EXPECT_EQ(eval_color("", "srgbf <1, 1, 1, 0.5>"), (ColorFT{Color(1), 0.5, 0}));
  EXPECT_EQ(eval_color("", "srgbt <1, 1, 1, 0.25>"), (ColorFT{Color(1), 0, 0.25}));
  EXPECT_EQ(eval_color("", "srgbft <0, 0, 0, 0.5, 0.25>"), (ColorFT{Color(0), 0.5, 0.25}));
  EXPECT_EQ(eval_color("", "rgb 0 green 1 transmit 0.5"), (ColorFT{Color(0, 1, 0), 0, 0.5}));
}

TEST(ParserExpressions, Strings) {
  EXPECT_DOUBLE_EQ(eval("#declare S = \"hello\";", "strlen(S) + strcmp(S, \"help\")"), 4);
  EXPECT_DOUBLE_EQ(eval("val(substr(strupr(\"x12.5y\"), 2, 4))"), 12.5);
}

// ---- directives ------------------------------------------------------------------------

TEST(ParserDirectives, DeclareLocalUndef) {
  EXPECT_DOUBLE_EQ(eval("#declare A = 2; #declare A = A * 3; #local B = A + 1;", "B"), 7);
  EXPECT_DOUBLE_EQ(eval("#declare A = 2; #undef A", "defined(A)"), 0);
  EXPECT_DOUBLE_EQ(eval("#declare A = 1 #declare B = 2", "A + B"), 3);  // ';' is optional
}

TEST(ParserDirectives, IfElseifElse) {
  const std::string prelude = R"(
    #macro Pick(N)
      #if (N < 0) 1
      #elseif (N = 0) 2
      #elseif (N < 10) 3
      #else 4
      #end
    #end)";
  EXPECT_DOUBLE_EQ(eval(prelude, "Pick(-1)"), 1);
  EXPECT_DOUBLE_EQ(eval(prelude, "Pick(0)"), 2);
  EXPECT_DOUBLE_EQ(eval(prelude, "Pick(5)"), 3);
  EXPECT_DOUBLE_EQ(eval(prelude, "Pick(50)"), 4);
  EXPECT_DOUBLE_EQ(eval("#declare A = 0; #ifdef (A) #declare A = 5; #end #ifndef (Q) #declare A = A + 1; #end", "A"),
                   6);
  EXPECT_DOUBLE_EQ(eval("#declare A = 1; #if (0) #if (1) #declare A = 2; #else #declare A = 3; #end #end", "A"), 1);
}

TEST(ParserDirectives, DirectivesInsideBlocks) {
  const auto scene = parse("sphere { 0, 1 #if (1) translate x #else translate y #end }");
  expect_vec(scene.objects[0].world_from_object.point({0, 0, 0}), 1, 0, 0);
}

TEST(ParserDirectives, While) {
  const auto scene = parse(R"(
    #declare I = 0;
    #while (I < 5)
      sphere { <I, 0, 0>, 0.5 }
      #declare I = I + 1;
    #end)");
  ASSERT_EQ(scene.objects.size(), 5u);
  expect_vec(std::get<SphereDesc>(scene.objects[4].primitive).centre, 4, 0, 0);
}

TEST(ParserDirectives, For) {
  EXPECT_DOUBLE_EQ(eval("#declare S = 0; #for (I, 1, 10) #declare S = S + I; #end", "S"), 55);
  EXPECT_DOUBLE_EQ(eval("#declare S = 0; #for (I, 10, 1, -3) #declare S = S + I; #end", "S"), 22);  // 10 7 4 1
  EXPECT_DOUBLE_EQ(eval("#declare S = 0; #for (I, 0, 1, 0.25) #declare S = S + 1; #end", "S"), 5);
  EXPECT_DOUBLE_EQ(eval("#declare S = 7; #for (I, 5, 1) #declare S = 0; #end", "S"), 7);
}

TEST(ParserDirectives, Switch) {
  const std::string prelude = R"(
    #macro Classify(V)
      #switch (V)
        #case (1) 10 #break
        #range (2, 4) 20 #break
        #case (5)
        #case (6) 30 #break
        #else 40
      #end
    #end)";
  EXPECT_DOUBLE_EQ(eval(prelude, "Classify(1)"), 10);
  EXPECT_DOUBLE_EQ(eval(prelude, "Classify(3)"), 20);
  EXPECT_DOUBLE_EQ(eval(prelude, "Classify(5)"), 30);
  EXPECT_DOUBLE_EQ(eval(prelude, "Classify(6)"), 30);
  EXPECT_DOUBLE_EQ(eval(prelude, "Classify(9)"), 40);
}

TEST(ParserDirectives, BreakLeavesLoop) {
  EXPECT_DOUBLE_EQ(eval("#declare S = 0; #for (I, 1, 100) #if (I > 3) #break #end #declare S = S + I; #end", "S"), 6);
}

TEST(ParserDirectives, MacroParametersLocalsAndReturn) {
  const std::string prelude = R"(
    #declare L = 100;
    #macro Add(A, B) #local L = A + B; L #end
    #macro Double(V) V * 2 #end)";
  EXPECT_DOUBLE_EQ(eval(prelude, "Add(1, 2) + L"), 103);  // #local did not touch the global L
  expect_vec(eval_vector(prelude, "Double(<1, 2, 3>)"), 2, 4, 6);
  EXPECT_DOUBLE_EQ(eval(prelude, "Double(Add(2, 3))"), 10);
}

// `#local M = Mac()` where Mac's body ends with the value (no ';' before its #end), as
// transforms.inc's Spline_Trans does with Matrix_Trans: M belongs to the caller's scope, not to
// Mac's, which its #end closes right after the value.
TEST(ParserDirectives, LocalFromAMacroValueStaysInTheCallersScope) {
  const std::string prelude = R"(
    #macro Shift() transform { translate <1, 2, 3> } #end
    #macro Three() 3 #end
    #macro Placed() #local M = Shift() #local K = Three() sphere { 0, K transform M } #end)";
  const auto scene = parse(prelude + "\nPlaced()");
  const auto& s = std::get<SphereDesc>(scene.objects.at(0).primitive);
  EXPECT_DOUBLE_EQ(s.radius, 3);
  expect_vec(scene.objects.at(0).world_from_object.point({0, 0, 0}), 1, 2, 3);
}

// ParseOptions::declared (the command line's Declare=NAME=VALUE) are globals the scene sees
// from its first line, and a #declare may change them.
TEST(ParserDirectives, DeclaredOptionsAreGlobalsBeforeTheScene) {
  ParseOptions options;
  options.declared = {{"Radius", 2.5}, {"Unused", 1}};
  const auto scene = parse("#ifndef (Radius) #declare Radius = 7; #end\nsphere { 0, Radius }", options);
  EXPECT_DOUBLE_EQ(std::get<SphereDesc>(scene.objects.at(0).primitive).radius, 2.5);
  const auto changed = parse("#declare Radius = Radius * 2;\nsphere { 0, Radius }", options);
  EXPECT_DOUBLE_EQ(std::get<SphereDesc>(changed.objects.at(0).primitive).radius, 5);
  EXPECT_DOUBLE_EQ(std::get<SphereDesc>(parse("#ifndef (Radius) #declare Radius = 7; #end\nsphere { 0, Radius }")
                                            .objects.at(0)
                                            .primitive)
                       .radius,
                   7);
}

TEST(ParserDirectives, MacroIdentifierArgumentIsByReference) {
  EXPECT_DOUBLE_EQ(eval("#macro Inc(V) #declare V = V + 1; #end #declare N = 1; Inc(N) Inc(N)", "N"), 3);
}

// #local on a parameter bound to the caller's identifier changes that identifier, as
// #declare does (POV-Ray 3.7); it makes a new local only for a name the macro's own scope
// lacks. tracevines.pov relies on it: a branch's Grow() moves its caller's NewRoot on, and
// with a fresh local instead every plant regrew from its branch points until its watchdog ran out.
TEST(ParserDirectives, LocalOnByReferenceParameterChangesTheArgument) {
  EXPECT_DOUBLE_EQ(eval("#macro Set(P) #local P = 5; #end #declare A = 1; Set(A)", "A"), 5);
  EXPECT_DOUBLE_EQ(eval("#macro Set(P) #local P = 5; #end #declare A = 1; Set((A))", "A"), 1);  // a value
  const std::string nested = R"(
    #macro Inner(P) #local Q = P; #local P = P + 100; #end
    #macro Outer() #local X = 1; Inner(X) X #end)";
  EXPECT_DOUBLE_EQ(eval(nested, "Outer()"), 101);
  // A name only an outer scope has gets a local of its own.
  const std::string hiding = R"(
    #macro Inner() #local X = 7; X #end
    #macro Outer() #local X = 1; #local Y = Inner(); X + 10 * Y #end)";
  EXPECT_DOUBLE_EQ(eval(hiding, "Outer()"), 71);
  // The parameter stays bound for the rest of the body: a loop may change it many times.
  EXPECT_DOUBLE_EQ(eval("#macro Count(P) #local I = 0; #while (I < 3) #local P = P * 2; #local I = I + 1; #end #end "
                        "#declare A = 1; Count(A)",
                        "A"),
                   8);
}

TEST(ParserDirectives, MacroRecursion) {
  const std::string prelude = "#macro Fact(N) #if (N <= 1) 1 #else N * Fact(N - 1) #end #end";
  EXPECT_DOUBLE_EQ(eval(prelude, "Fact(10)"), 3628800);
  const auto scene = parse(R"(
    #macro Row(N) #if (N > 0) sphere { <N, 0, 0>, 0.1 } Row(N - 1) #end #end
    Row(20))");
  EXPECT_EQ(scene.objects.size(), 20u);
}

TEST(ParserDirectives, MacroEmitsObjectsAndModifiers) {
  const auto scene = parse(R"(
    #macro Ball(P) sphere { P, 1 Shiny() } #end
    #macro Shiny() finish { phong 0.9 } #end
    Ball(<1, 2, 3>))");
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_DOUBLE_EQ(scene.objects[0].texture->finish.phong, 0.9);
}

TEST(ParserDirectives, Version) {
  EXPECT_DOUBLE_EQ(parse("sphere { 0, 1 }").language_version, 3.62);
  EXPECT_DOUBLE_EQ(parse("#version 3.7;").language_version, 3.7);
  EXPECT_DOUBLE_EQ(parse("#version 3.6; #version 3.5;").language_version, 3.5);
  EXPECT_DOUBLE_EQ(eval("version"), 3.7);  // what `version` reads when never set
  EXPECT_DOUBLE_EQ(eval("#version 3.5;", "version"), 3.5);
}

TEST(ParserDirectives, WarningAndDebug) {
  const auto scene = parse("#debug \"\"\n#warning concat(\"look \", str(2, 0, 0))\n");
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_EQ(scene.warnings[0], "test.pov:2:1: warning: look 2\n  #warning concat(\"look \", str(2, 0, 0))\n  ^\n");
}

// ---- include files ---------------------------------------------------------------------

TEST(ParserInclude, ColorsIncGivesRedAndVersion37) {
  const auto scene = parse("#include \"colors.inc\"\nbackground { Red }\nsphere { 0, 1 pigment { color Gray50 } }");
  EXPECT_EQ(scene.background, (ColorFT{Color(1, 0, 0), 0, 0}));
  EXPECT_EQ(scene.objects[0].texture->pigment.colors[0], (ColorFT{Color(0.5), 0, 0}));
  // colors.inc saves `version` (3.7), switches to 3.5 and restores it: that counts as set.
  EXPECT_DOUBLE_EQ(scene.language_version, 3.7);
  EXPECT_TRUE(scene.warnings.empty()) << scene.warnings[0];
}

TEST(ParserInclude, ColorsIncMacros) {
  const auto c = eval_color("#include \"colors.inc\"", "CHSV2RGB(<120, 1, 1>)");
  EXPECT_NEAR(c.rgb.r, 0, 1e-12);
  EXPECT_NEAR(c.rgb.g, 1, 1e-12);
  EXPECT_NEAR(c.rgb.b, 0, 1e-12);
  const auto h = eval_color("#include \"colors.inc\"", "CRGB2HSV(rgb <0, 0, 1>)");
  EXPECT_NEAR(h.rgb.r, 240, 1e-9);
}

// height_field { png "file" … }: the samples with the image's top row at z = 1 (an 8-bit
// colour PNG: red the high byte, green the low one), smooth, water_level and hierarchy;
// the function form; a missing or broken file is an error at the file name; other file types
// leave the object out with a warning.
TEST(ParserShapes, HeightFields) {
  TempDir dir;
  Image image;
  image.width = 3;
  image.height = 2;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x)
      for (int c = 0; c < 3; ++c) image.samples.push_back(static_cast<std::uint16_t>(c == 2 ? 0 : 10 * x + 100 * y + c));
  write_image(image, dir.path() / "hf.png", ImageFormat::png);
  dir.write("broken.png", "not a PNG at all");
  dir.write("hf.pgm", std::string("P5 2 2 255\n") + "\x01\x02\x03\x04");
  const fs::path scene = dir.write("scene.pov",
                                   "height_field { png \"hf.png\" smooth water_level 0.2 hierarchy off translate y }\n"
                                   "height_field { \"hf.png\" hierarchy }\n"
                                   "height_field { hdr \"hf.hdr\" }\n"
                                   "height_field { function 5, 3 { x * 2 - 0.5 } smooth scale 2 }\n"
                                   "height_field { function 2, 2 { pigment { rgb <0.2, 0.5, 0.9> } } }\n"
                                   "height_field { pgm \"hf.pgm\" }\n");
  const auto parsed = parse_scene_file(scene, {});
  ASSERT_EQ(parsed.objects.size(), 5u);
  // A PGM: exactly 257 v (bottom row first).
  EXPECT_DOUBLE_EQ(std::get<HeightFieldDesc>(parsed.objects[4].primitive).data->at(1, 0), 257 * 4 / 65536.0);
  // function W, H: f(i/(W−1), (H−1−j)/(H−1), 0)·65535 truncated and wrapped to 16 bits, as in
  // POV-Ray (−0.5 wraps to 32769); a pigment gives its grey (0.4565 here).
  const auto& function = *std::get<HeightFieldDesc>(parsed.objects[2].primitive).data;
  EXPECT_EQ(function.width, 5);
  EXPECT_EQ(function.depth, 3);
  EXPECT_DOUBLE_EQ(function.at(0, 1), 32769 / 65536.0);
  EXPECT_DOUBLE_EQ(function.at(2, 2), 32767 / 65536.0);
  EXPECT_DOUBLE_EQ(function.at(3, 0), 65535 / 65536.0);
  EXPECT_NEAR(std::get<HeightFieldDesc>(parsed.objects[3].primitive).data->at(1, 1), 0.4565 * 65535 / 65536, 1 / 65536.0);
  const auto& first = std::get<HeightFieldDesc>(parsed.objects[0].primitive);
  ASSERT_TRUE(first.data);
  EXPECT_EQ(first.data->width, 3);
  EXPECT_EQ(first.data->depth, 2);
  EXPECT_TRUE(first.data->smooth);
  EXPECT_DOUBLE_EQ(first.data->water_level, 0.2);
  // Sample (i, j) is the pixel (i, 1 − j): red 10 i + 100 (1 − j), green one more.
  EXPECT_DOUBLE_EQ(first.data->at(2, 0), (256 * 120 + 121) / 65536.0);
  EXPECT_DOUBLE_EQ(first.data->at(0, 1), (256 * 0 + 1) / 65536.0);
  EXPECT_FALSE(std::get<HeightFieldDesc>(parsed.objects[1].primitive).data->smooth);
  std::string all;
  for (const auto& w : parsed.warnings) all += w + "\n";
  EXPECT_TRUE(contains(all, "scene.pov:3:16: warning: a height_field from a 'hdr' file is not supported yet")) << all;
  auto error_of = [&](const std::string& text) -> std::string {
    try {
      parse_scene_file(dir.write("bad.pov", text), {});
    } catch (const InputError& e) {
      return format_error(e);
    }
    return "no error";
  };
  const std::string missing = error_of("\n  height_field { png \"nothere.png\" }");
  EXPECT_TRUE(contains(missing, "bad.pov:2:22: error: cannot find the height_field file \"nothere.png\"")) << missing;
  const std::string broken = error_of("height_field { png \"broken.png\" }");
  EXPECT_TRUE(contains(broken, "bad.pov:1:20: error: height_field: ")) << broken;
}

// A GIF of palette indices (a grey palette of 256 entries), its LZW data written with a clear
// code every 254 codes so that every code is 9 bits: enough for height-field tests.
std::string tiny_gif(int width, int height, const std::vector<int>& indices) {
  std::string g = "GIF89a";
  auto word = [&](int v) { g += static_cast<char>(v & 0xff), g += static_cast<char>(v >> 8); };
  word(width), word(height);
  g += "\xf7";  // a global table of 256 entries
  g += std::string(2, '\0');
  for (int i = 0; i < 256; ++i) g += std::string(3, static_cast<char>(i));
  g += ",";
  word(0), word(0), word(width), word(height);
  g += '\0';
  g += '\x08';  // LZW minimum code size 8: 9-bit codes, clear 256, end 257
  std::vector<int> codes = {256};
  for (std::size_t i = 0; i < indices.size(); ++i) {
    if (i % 254 == 253) codes.push_back(256);
    codes.push_back(indices[i]);
  }
  codes.push_back(257);
  std::string data;
  unsigned acc = 0;
  int bits = 0;
  for (int c : codes) {
    acc |= static_cast<unsigned>(c) << bits;
    for (bits += 9; bits >= 8; bits -= 8, acc >>= 8) data += static_cast<char>(acc & 0xff);
  }
  if (bits) data += static_cast<char>(acc & 0xff);
  for (std::size_t i = 0; i < data.size(); i += 255) {
    const std::size_t n = std::min<std::size_t>(255, data.size() - i);
    g += static_cast<char>(n);
    g += data.substr(i, n);
  }
  g += '\0';
  g += ';';
  return g;
}

// height_field from a GIF (256 · index, as a palette PNG) and a POT (POV-Ray's 16-bit GIF:
// the left half the high bytes, the right half the low bytes), both measured against
// POV-Ray 3.7's trace(); a POT too narrow to split is an error at the name.
TEST(ParserShapes, HeightFieldsFromGifAndPot) {
  TempDir dir;
  dir.write("hf.gif", tiny_gif(3, 2, {0, 10, 20, 30, 40, 255}));
  dir.write("hf.pot", tiny_gif(6, 2, {1, 2, 3, 0x10, 0x20, 0x30, 4, 5, 6, 0x40, 0x50, 0xff}));
  dir.write("narrow.pot", tiny_gif(2, 2, {1, 2, 3, 4}));
  const fs::path scene = dir.write("scene.pov", "height_field { gif \"hf.gif\" }\nheight_field { \"hf.pot\" }\n");
  const auto parsed = parse_scene_file(scene, {});
  ASSERT_EQ(parsed.objects.size(), 2u);
  EXPECT_TRUE(parsed.warnings.empty());
  const auto& gif = *std::get<HeightFieldDesc>(parsed.objects[0].primitive).data;
  EXPECT_EQ(gif.width, 3);
  // Sample (i, j) is pixel (i, 1 − j).
  EXPECT_DOUBLE_EQ(gif.at(1, 0), 256 * 40 / 65536.0);
  EXPECT_DOUBLE_EQ(gif.at(2, 1), 256 * 20 / 65536.0);
  const auto& pot = *std::get<HeightFieldDesc>(parsed.objects[1].primitive).data;
  EXPECT_EQ(pot.width, 3);
  EXPECT_EQ(pot.depth, 2);
  EXPECT_DOUBLE_EQ(pot.at(0, 1), (1 * 256 + 0x10) / 65536.0);
  EXPECT_DOUBLE_EQ(pot.at(2, 0), (6 * 256 + 0xff) / 65536.0);
  try {
    parse_scene_file(dir.write("bad.pov", "height_field { pot \"narrow.pot\" }"), {});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_TRUE(contains(format_error(e), "bad.pov:1:20: error: height_field: ")) << format_error(e);
  }
}

// A warning met in an include file's declaration waits until the scene uses the
// identifier, and is given there (once) with a note at the declaration.
TEST(ParserInclude, UnsupportedDeclarationsWarnWhereUsed) {
  TempDir dir;
  dir.write("tiles.inc", "#declare Tiles =\n  pigment { tiling 25 }\n");
  const fs::path scene_file = dir.write("scene.pov", R"(#include "tiles.inc"
sphere { 0, 1 pigment { Tiles } }
sphere { 0, 1 pigment { Tiles } })");
  const auto scene = parse_scene_file(scene_file, {});
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_TRUE(contains(scene.warnings[0], "scene.pov:2:25: warning: 'tiling 25' is not supported yet")) << scene.warnings[0];
  EXPECT_TRUE(contains(scene.warnings[0], "tiles.inc:2:20: note: in 'Tiles', declared here")) << scene.warnings[0];
}

TEST(ParserInclude, SearchOrderAndErrors) {
  TempDir dir;
  dir.write("scene.pov", "#include \"part.inc\"\nsphere { 0, R }");
  dir.write("part.inc", "#declare R = 2;");
  dir.write("lib/part.inc", "#declare R = 3;");
  dir.write("lib/only.inc", "#declare R = 4;");
  ParseOptions options;
  options.library_paths = {dir.path() / "lib"};
  // The including file's folder comes first.
  auto scene = parse_scene_file(dir.path() / "scene.pov", options);
  EXPECT_DOUBLE_EQ(std::get<SphereDesc>(scene.objects[0].primitive).radius, 2);
  dir.write("scene2.pov", "#include \"only.inc\"\nsphere { 0, R }");
  scene = parse_scene_file(dir.path() / "scene2.pov", options);
  EXPECT_DOUBLE_EQ(std::get<SphereDesc>(scene.objects[0].primitive).radius, 4);

  dir.write("scene3.pov", "\n  #include \"missing.inc\"");
  try {
    parse_scene_file(dir.path() / "scene3.pov", options);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 2u);
    EXPECT_EQ(e.loc().column, 3u);
    EXPECT_TRUE(contains(e.what(), "cannot find include file \"missing.inc\"")) << e.what();
    EXPECT_TRUE(contains(e.what(), (dir.path() / "lib").string())) << e.what();
    EXPECT_TRUE(contains(e.what(), "/usr/share/povray-3.7/include")) << e.what();
  }
}

TEST(ParserInclude, ErrorsInIncludedFilesCarryNotes) {
  TempDir dir;
  dir.write("bad.inc", "#declare A = 1;\n#declare B = A / 0;\n");
  const fs::path scene = dir.write("scene.pov", "// scene\n#include \"bad.inc\"\n");
  try {
    parse_scene_file(scene, {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "division by zero");
    EXPECT_EQ(e.loc().file->path, (dir.path() / "bad.inc").string());
    EXPECT_EQ(e.loc().line, 2u);
    EXPECT_EQ(e.loc().column, 16u);
    ASSERT_EQ(e.notes().size(), 1u);
    EXPECT_EQ(e.notes()[0].text, "included from here");
    EXPECT_EQ(e.notes()[0].loc.line, 2u);
    EXPECT_EQ(format_error(e), (dir.path() / "bad.inc").string() +
                                   ":2:16: error: division by zero\n"
                                   "  #declare B = A / 0;\n"
                                   "                 ^\n" +
                                   scene.string() + ":2:1: note: included from here\n");
  }
}

// ---- scene statements ------------------------------------------------------------------

TEST(ParserScene, Camera) {
  const auto scene = parse(R"(
    camera {
      location <0, 2, -5>
      look_at <0, 1, 0>
      right x * 4/3
      up y
      direction z
      sky <0, 1, 0.1>
      angle 50
      vertical_angle 40
      translate <1, 0, 0>
    })");
  ASSERT_TRUE(scene.camera);
  const CameraDesc& c = *scene.camera;
  expect_vec(c.location, 0, 2, -5);
  ASSERT_TRUE(c.look_at);
  expect_vec(*c.look_at, 0, 1, 0);
  expect_vec(c.right, 4.0 / 3.0, 0, 0);
  expect_vec(c.sky, 0, 1, 0.1);
  EXPECT_EQ(c.angle, 50);
  EXPECT_EQ(c.vertical_angle, 40);
  expect_vec(c.transform.point({0, 0, 0}), 1, 0, 0);
  EXPECT_EQ(c.loc.line, 2u);
  EXPECT_EQ(c.loc.column, 5u);
}

TEST(ParserScene, OrthographicCamera) {
  // orthographic is supported (no warning); whether right and up were written is kept, for
  // POV-Ray's rule that sizes an orthographic view without them from the look_at distance.
  auto scene = parse("camera { orthographic location <0, 0, -5> look_at 0 right 8*x }");
  ASSERT_TRUE(scene.camera);
  EXPECT_TRUE(scene.camera->orthographic);
  EXPECT_FALSE(scene.camera->type);
  EXPECT_TRUE(scene.camera->had_right);
  EXPECT_FALSE(scene.camera->had_up);
  EXPECT_TRUE(scene.warnings.empty()) << scene.warnings[0];
  scene = parse("camera { orthographic perspective }");
  EXPECT_FALSE(scene.camera->orthographic);
  scene = parse("camera { orthographic fisheye }");
  EXPECT_FALSE(scene.camera->orthographic);
  EXPECT_EQ(scene.camera->type, "fisheye");
}

TEST(ParserScene, CameraDefaultsAndDeclared) {
  const auto scene = parse("#declare Cam = camera { location <1, 2, 3> }\ncamera { Cam angle 30 }");
  const CameraDesc& c = *scene.camera;
  expect_vec(c.location, 1, 2, 3);
  expect_vec(c.right, 1.33, 0, 0);
  EXPECT_FALSE(c.look_at);
  EXPECT_EQ(c.angle, 30);
  EXPECT_FALSE(parse("").camera);
}

TEST(ParserScene, LightSources) {
  const auto scene = parse(R"(
    light_source { <1, 2, 3>, rgb <1, 0.5, 0.25> }
    light_source { <0, 0, 0> color red 1 shadowless translate <0, 10, 0> })");
  ASSERT_EQ(scene.lights.size(), 2u);
  expect_vec(scene.lights[0].position, 1, 2, 3);
  EXPECT_EQ(scene.lights[0].color, Color(1, 0.5, 0.25));
  EXPECT_FALSE(scene.lights[0].shadowless);
  expect_vec(scene.lights[1].position, 0, 10, 0);
  EXPECT_EQ(scene.lights[1].color, Color(1, 0, 0));
  EXPECT_TRUE(scene.lights[1].shadowless);
}

TEST(ParserScene, BackgroundAndGlobalSettings) {
  const auto scene = parse(R"(
    background { color rgb <0.1, 0.2, 0.3> }
    global_settings { assumed_gamma 1.0 ambient_light rgb <0.5, 0.5, 0.5> max_trace_level 10
                      adc_bailout 0.01 radiosity { count 100 } photons { count 100 } })");
  EXPECT_EQ(scene.background, (ColorFT{Color(0.1, 0.2, 0.3), 0, 0}));
  EXPECT_EQ(scene.assumed_gamma, 1.0);
  EXPECT_EQ(scene.ambient_light, Color(0.5));
  EXPECT_EQ(scene.max_trace_level, 10);
  EXPECT_EQ(scene.adc_bailout, 0.01);
  ASSERT_TRUE(scene.radiosity);  // parser_radiosity_test.cpp tests its settings
  EXPECT_EQ(scene.radiosity->count, 100);
  ASSERT_TRUE(scene.photons);  // parser_photons_test.cpp tests its settings
  EXPECT_EQ(scene.photons->count, 100);
  EXPECT_TRUE(scene.warnings.empty());
}

// POV-Ray 3.7 ignores hf_gray_16 (with or without its boolean) and says where grey output is
// asked for; charset utf8 is how solidray reads strings anyway, the others are warned about.
TEST(ParserScene, HfGray16AndCharset) {
  auto scene = parse("global_settings { hf_gray_16 assumed_gamma 1 }\nglobal_settings { hf_gray_16 off }");
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_NE(scene.warnings[0].find("'hf_gray_16' is ignored, as in POV-Ray 3.7"), std::string::npos) << scene.warnings[0];
  EXPECT_NE(scene.warnings[0].find("+FNg"), std::string::npos);
  EXPECT_EQ(scene.assumed_gamma, 1.0);
  EXPECT_TRUE(parse("global_settings { charset utf8 }").warnings.empty());
  scene = parse("global_settings { charset ascii }");
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_NE(scene.warnings[0].find("strings are read as UTF-8"), std::string::npos) << scene.warnings[0];
  EXPECT_NE(std::string(parse_error("global_settings { charset latin }").what()).find("expected utf8, ascii or sys"),
            std::string::npos);
}

TEST(ParserScene, SphereAndPlane) {
  const auto scene = parse("sphere { <1, 2, 3>, 0.5 no_shadow }\nplane { y, -1 inverse }");
  ASSERT_EQ(scene.objects.size(), 2u);
  const auto& s = std::get<SphereDesc>(scene.objects[0].primitive);
  expect_vec(s.centre, 1, 2, 3);
  EXPECT_EQ(s.radius, 0.5);
  EXPECT_TRUE(scene.objects[0].no_shadow);
  EXPECT_FALSE(scene.objects[0].texture);
  EXPECT_EQ(scene.objects[0].loc.line, 1u);
  const auto& p = std::get<PlaneDesc>(scene.objects[1].primitive);
  expect_vec(p.normal, 0, 1, 0);
  EXPECT_EQ(p.distance, -1);
  EXPECT_TRUE(scene.objects[1].inverse);
  EXPECT_EQ(scene.objects[1].loc.line, 2u);
}

TEST(ParserScene, Transforms) {
  const auto scene = parse(R"(
    sphere { 0, 1 scale 2 rotate <0, 0, 90> translate <1, 0, 0> }
    sphere { 0, 1 matrix <1,0,0, 0,1,0, 0,0,1, 4,5,6> }
    #declare T = transform { translate x scale 3 }
    sphere { 0, 1 transform T transform { T inverse } scale <1, 0, 1> })");
  // x → scale 2 → (2,0,0) → rotate z 90 → (0,2,0) → translate → (1,2,0)
  expect_vec(scene.objects[0].world_from_object.point({1, 0, 0}), 1, 2, 0);
  expect_vec(scene.objects[1].world_from_object.point({1, 1, 1}), 5, 6, 7);
  expect_vec(scene.objects[2].world_from_object.point({1, 2, 3}), 1, 2, 3);
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_TRUE(contains(scene.warnings[0], "scale with a zero component"));
}

// `pigment { average pigment_map { [w P] … } }`: weights optional (1), kept in their order
// (no "not in increasing order" warning); the weightless form is the one POV-Ray's gamma
// macros write (`[function {…} color_map {…}]`).
TEST(ParserScene, AveragePigments) {
  const auto scene = parse(
      "sphere { 0, 1 pigment { average pigment_map { [3 rgb 1] [1 rgb 0] [gradient x color_map { [0 rgb 0] [1 rgb 1] }] } } }");
  const Pigment& p = scene.objects.at(0).texture->pigment;
  ASSERT_EQ(p.kind, PatternKind::average);
  EXPECT_EQ(p.pigment_map.values, (std::vector<double>{3, 1, 1}));
  EXPECT_NEAR(p.at({0.5, 0, 0}).rgb.g, (3 + 0.5) / 5, 1e-12);
  EXPECT_TRUE(scene.warnings.empty()) << scene.warnings.front();
}

TEST(ParserScene, PigmentFinishTexture) {
  const auto scene = parse(R"(
    sphere { 0, 1
      pigment { rgb <1, 0, 0> }
      finish { ambient 0.2 emission rgb <0, 0, 1> diffuse 0.7 brilliance 2 phong 0.5 phong_size 20
               specular 0.3 roughness 0.01 }
    }
    #declare F = finish { ambient <0.1, 0.2, 0.3> }
    #declare P = pigment { checker color rgb 1, color rgb 0 scale 0.5 }
    #declare Tex = texture { pigment { P } finish { F diffuse 0.9 } }
    sphere { 0, 1 texture { Tex } }
    plane { y, 0 pigment { checker } })");
  const Texture& t0 = *scene.objects[0].texture;
  EXPECT_EQ(t0.pigment.kind, Pigment::Kind::solid);
  EXPECT_EQ(t0.pigment.colors[0], (ColorFT{Color(1, 0, 0), 0, 0}));
  EXPECT_EQ(t0.finish.ambient, Color(0.2));
  EXPECT_EQ(t0.finish.emission, Color(0, 0, 1));
  EXPECT_EQ(t0.finish.diffuse, 0.7);
  EXPECT_EQ(t0.finish.brilliance, 2);
  EXPECT_EQ(t0.finish.phong, 0.5);
  EXPECT_EQ(t0.finish.phong_size, 20);
  EXPECT_EQ(t0.finish.specular, 0.3);
  EXPECT_EQ(t0.finish.roughness, 0.01);
  const Texture& t1 = *scene.objects[1].texture;
  EXPECT_EQ(t1.pigment.kind, Pigment::Kind::checker);
  EXPECT_EQ(t1.pigment.colors[0], (ColorFT{Color(1), 0, 0}));
  EXPECT_EQ(t1.pigment.colors[1], (ColorFT{Color(0), 0, 0}));
  expect_vec(t1.pigment.world_from_pattern.point({1, 1, 1}), 0.5, 0.5, 0.5);
  EXPECT_EQ(t1.finish.ambient, Color(0.1, 0.2, 0.3));
  EXPECT_EQ(t1.finish.diffuse, 0.9);
  // Checker's default colours: blue, then green.
  const Pigment& p2 = scene.objects[2].texture->pigment;
  EXPECT_EQ(p2.colors[0], (ColorFT{Color(0, 0, 1), 0, 0}));
  EXPECT_EQ(p2.colors[1], (ColorFT{Color(0, 1, 0), 0, 0}));
  // A pigment written on an object keeps the default finish.
  EXPECT_EQ(scene.objects[2].texture->finish, Finish{});
}

// diffuse [albedo] Front [, Back] and phong albedo, as POV-Ray 3.7 reads them (measured):
// albedo scales by (e+1)/2 once the body is read, with the last brilliance or phong_size and
// on the last amount; a later `diffuse` without ", Back" turns the backside amount off.
TEST(ParserScene, DiffuseBacksideAndAlbedo) {
  const auto scene = parse(R"(
    sphere { 0, 1 finish { diffuse 0.6, 0.3 } }
    sphere { 0, 1 finish { diffuse 0.6, 0.3 diffuse 0.7 } }
    sphere { 0, 1 finish { diffuse albedo 0.6, 0.5 brilliance 2 } }
    sphere { 0, 1 finish { diffuse albedo 0.2 brilliance 3 diffuse 0.4 phong albedo 0.2 phong_size 3 } }
    #declare F = finish { diffuse albedo 0.5 brilliance 3 }
    sphere { 0, 1 finish { F brilliance 1 } })");
  ASSERT_EQ(scene.objects.size(), 5u);
  auto finish = [&](std::size_t i) { return scene.objects[i].texture->finish; };
  EXPECT_EQ(finish(0).diffuse, 0.6);
  EXPECT_EQ(finish(0).diffuse_back, 0.3);
  EXPECT_EQ(finish(1).diffuse, 0.7);
  EXPECT_EQ(finish(1).diffuse_back, 0.0);
  EXPECT_DOUBLE_EQ(finish(2).diffuse, 0.9);
  EXPECT_DOUBLE_EQ(finish(2).diffuse_back, 0.75);
  EXPECT_DOUBLE_EQ(finish(3).diffuse, 0.8);
  EXPECT_DOUBLE_EQ(finish(3).phong, 0.4);
  EXPECT_DOUBLE_EQ(finish(4).diffuse, 1.0);  // scaled once, when F was read
  EXPECT_TRUE(scene.warnings.empty());
}

TEST(ParserScene, TextureMovesWithLaterTransformsOnly) {
  const auto scene = parse(R"(
    sphere { 0, 1 translate <5, 0, 0> pigment { checker } }
    sphere { 0, 1 pigment { checker } translate <5, 0, 0> }
    #declare Ball = sphere { 0, 1 pigment { checker scale 2 } }
    object { Ball translate <0, 3, 0> })");
  // Attached after the transform: not moved.
  expect_vec(scene.objects[0].texture->pigment.world_from_pattern.point({0, 0, 0}), 0, 0, 0);
  expect_vec(scene.objects[0].world_from_object.point({0, 0, 0}), 5, 0, 0);
  // Attached before: moved with the object.
  expect_vec(scene.objects[1].texture->pigment.world_from_pattern.point({0, 0, 0}), 5, 0, 0);
  // A declared object's texture moves with the transforms of its instance.
  expect_vec(scene.objects[2].texture->pigment.world_from_pattern.point({1, 1, 1}), 2, 5, 2);
  expect_vec(scene.objects[2].world_from_object.point({0, 0, 0}), 0, 3, 0);
}

TEST(ParserScene, ObjectsAndLightsCanBeDeclared) {
  const auto scene = parse(R"(
    #declare Lamp = light_source { <0, 5, 0> rgb 1 }
    #declare Ball = sphere { <0, 1, 0>, 1 }
    object { Lamp translate x }
    object { Ball scale 2 pigment { rgb 1 } }
    object { sphere { 0, 2 } })");
  ASSERT_EQ(scene.lights.size(), 1u);
  expect_vec(scene.lights[0].position, 1, 5, 0);
  ASSERT_EQ(scene.objects.size(), 2u);
  expect_vec(scene.objects[0].world_from_object.point(std::get<SphereDesc>(scene.objects[0].primitive).centre), 0, 2,
             0);
  EXPECT_EQ(scene.objects[0].loc.line, 5u);
}

TEST(ParserScene, UnsupportedFeaturesWarnOnceEach) {
  const auto scene = parse(R"(
    sphere { 0, 1
      normal { tiling 25 scale 0.1 }
      interior { ior 1.5 dispersion 1.1 }
      finish { phong 1 reflection { 0.1, 0.5 fresnel on } metallic specular albedo 0.5 }
      pigment { pavement number_of_tiles 4 color_map { [0 rgb 0] [1 rgb 1] } turbulence 0.5 }
      hollow
    }
    sphere { 0, 2 normal { tiling 26 } interior { dispersion 1.2 } finish { diffuse albedo 1 } })");
  ASSERT_EQ(scene.objects.size(), 2u);
  std::vector<std::string> expected = {"'tiling 25'", "'specular albedo'", "'pavement'"};
  ASSERT_EQ(scene.warnings.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_TRUE(contains(scene.warnings[i], expected[i])) << scene.warnings[i];
  EXPECT_TRUE(contains(scene.warnings[0], "test.pov:3:23: warning: ")) << scene.warnings[0];
  EXPECT_EQ(scene.objects[0].texture->finish.phong, 1);
  // pavement with 4 tiles is read (its value 0.5 through the map), its turbulence too.
  EXPECT_EQ(scene.objects[0].texture->pigment.kind, PatternKind::pavement);
  EXPECT_EQ(scene.objects[0].texture->pigment.pavement_tiles, 4);
  EXPECT_EQ(scene.objects[0].interior->ior, 1.5);
}

TEST(ParserScene, PatternsMapsAndNormals) {
  const auto scene = parse(R"(
    #declare M = color_map { [0 rgb 0] [0.5 rgb <1, 0, 0>] [1 rgb 1] }
    #declare N = normal { bumps 0.4 scale 0.2 }
    sphere { 0, 1 pigment { gradient <0, 2, 0> color_map { M } frequency 2 phase 0.1 sine_wave turbulence 0.3 octaves 3 } }
    sphere { 0, 1 pigment { hexagon rgb 1, rgb 0.5 } normal { N bump_size 0.7 } }
    sphere { 0, 1 texture { pigment { brick brick_size <1, 2, 3> mortar 0.1 warp { turbulence 0.5 } } normal { ripples } } }
    sphere { 0, 1 pigment { onion color_map { [0.9 rgb 1] [0.1 rgb 0] } } }
    sphere { 0, 1 normal { gradient x, 5.6 scale 0.24 } })");
  ASSERT_EQ(scene.objects.size(), 5u);
  // A comma may stand between a normal's pattern and its amount.
  EXPECT_EQ(scene.objects[4].texture->normal.kind, PatternKind::gradient);
  EXPECT_EQ(scene.objects[4].texture->normal.amount, 5.6);
  const Pigment& g = scene.objects[0].texture->pigment;
  EXPECT_EQ(g.kind, PatternKind::gradient);
  expect_vec(g.gradient_axis, 0, 1, 0);
  EXPECT_EQ(g.color_map.entries.size(), 3u);
  EXPECT_EQ(g.frequency, 2);
  EXPECT_EQ(g.phase, 0.1);
  EXPECT_EQ(g.wave, WaveType::sine);
  EXPECT_EQ(g.turbulence.amount.x, 0.3);
  EXPECT_EQ(g.turbulence.params.octaves, 3);
  const Texture& h = *scene.objects[1].texture;
  EXPECT_EQ(h.pigment.kind, PatternKind::hexagon);
  EXPECT_EQ(h.pigment.colors[1].rgb, Color(0.5));
  EXPECT_EQ(h.pigment.colors[2].rgb, Color(1, 0, 0));  // the default third colour
  EXPECT_EQ(h.normal.kind, PatternKind::bumps);
  EXPECT_EQ(h.normal.amount, 0.7);
  const Texture& b = *scene.objects[2].texture;
  expect_vec(b.pigment.brick_size, 1, 2, 3);
  EXPECT_EQ(b.pigment.warps.size(), 1u);
  EXPECT_EQ(b.normal.kind, PatternKind::ripples);
  EXPECT_EQ(b.normal.amount, 0.5);  // POV-Ray's default amount
  // Unsorted colour map entries: sorted, with a warning at the map.
  const ColorMap& o = scene.objects[3].texture->pigment.color_map;
  EXPECT_EQ(o.entries[0].value, 0.1);
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_TRUE(contains(scene.warnings[0], "test.pov:7:45: warning: color_map entries are not in increasing order"))
      << scene.warnings[0];
}

TEST(ParserScene, ListEntriesWithoutCommas) {
  // A second rgb starts the next colour; component keywords still modify the one before.
  const auto scene = parse(R"(#version 3.7;
    plane { y, 0 pigment { checker rgb <0.9, 0.9, 0.8> rgb <0.2, 0.3, 0.4> } }
    plane { y, 0 pigment { checker color rgb 1 filter 0.5 color red 0.5 } })");
  const Pigment& a = scene.objects[0].texture->pigment;
  EXPECT_EQ(a.colors[0].rgb, Color(0.9, 0.9, 0.8));
  EXPECT_EQ(a.colors[1].rgb, Color(0.2, 0.3, 0.4));
  const Pigment& b = scene.objects[1].texture->pigment;
  EXPECT_EQ(b.colors[0], (ColorFT{Color(1), 0.5, 0}));
  EXPECT_EQ(b.colors[1].rgb, Color(0.5, 0, 0));
}

TEST(ParserScene, LayeredTextures) {
  const auto scene = parse(R"(
    #declare T = texture { pigment { rgb <1, 0, 0> } } texture { pigment { rgbt <0, 0, 1, 0.5> } };
    sphere { 0, 1 texture { T } }
    sphere { 0, 1 texture { pigment { rgb 1 } } texture { pigment { rgbf <0, 1, 0, 1> } } })");
  ASSERT_EQ(scene.objects.size(), 2u);
  EXPECT_TRUE(scene.warnings.empty());
  const Pigment& t = scene.objects[0].texture->pigment;
  ASSERT_EQ(t.kind, PatternKind::layered);
  // Blue at half transmit over red: 0.5·blue + 0.5·red.
  const ColorFT c = t.at({0, 0, 0});
  EXPECT_NEAR(c.rgb.r, 0.5, 1e-12);
  EXPECT_NEAR(c.rgb.b, 0.5, 1e-12);
  EXPECT_EQ(c.filter + c.transmit, 0);
  // A full green filter over white: green.
  const ColorFT g = scene.objects[1].texture->pigment.at({0, 0, 0});
  EXPECT_NEAR(g.rgb.r, 0, 1e-12);
  EXPECT_NEAR(g.rgb.g, 1, 1e-12);
}

// The finishes of the layers below the top are kept (Texture::lower_finishes), bottom first;
// `finish` is the top layer's, and a finish added to a declared layered texture changes
// the top layer's (as in POV-Ray). The builder drops them where they would light alike.
TEST(ParserScene, LayeredTexturesKeepTheLowerLayersFinishes) {
  const auto scene = parse(R"(
    #declare T = texture { pigment { rgb 1 } finish { phong 1 } } texture { pigment { rgbf <0, 1, 0, 0.5> } };
    sphere { 0, 1 texture { T finish { reflection 0.25 } } }
    sphere { 0, 1 texture { pigment { rgb 1 } } texture { pigment { rgbf <0, 1, 0, 1> } } })");
  const Texture& t = *scene.objects[0].texture;
  ASSERT_EQ(t.lower_finishes.size(), 1u);
  EXPECT_EQ(t.lower_finishes[0].phong, 1.0);
  EXPECT_EQ(t.finish.phong, 0.0);
  EXPECT_EQ(t.finish.reflection_max, Color(0.25));
  Texture settled = t;
  settle_layer_finishes(settled);
  EXPECT_EQ(settled.lower_finishes.size(), 1u);  // the bottom's phong is its own
  Texture alike = *scene.objects[1].texture;
  ASSERT_EQ(alike.lower_finishes.size(), 1u);
  settle_layer_finishes(alike);
  EXPECT_TRUE(alike.lower_finishes.empty());
  Texture replaced = t;  // a later pigment that is no longer the stack of layers
  replaced.pigment = Pigment{};
  settle_layer_finishes(replaced);
  EXPECT_TRUE(replaced.lower_finishes.empty());
}

// The layers' normals are kept too (Texture::lower_normals, beside lower_finishes): `normal`
// is the top layer's, a normal added to a declared layered texture goes to its top layer, and
// a layer without one keeps none (it is lit untilted, not with a neighbour's). The builder
// keeps the layers apart wherever some layer has a normal.
TEST(ParserScene, LayeredTexturesKeepTheLayersNormals) {
  const auto scene = parse(R"(
    #declare T = texture { pigment { rgb 1 } normal { bumps 0.5 } } texture { pigment { rgbf <0, 1, 0, 0.5> } };
    sphere { 0, 1 texture { T } }
    sphere { 0, 1 texture { T normal { waves 0.3 } } }
    sphere { 0, 1 texture { pigment { rgb 1 } } texture { pigment { rgbt 0.5 } normal { dents 0.4 } } })");
  const Texture& t = *scene.objects[0].texture;
  ASSERT_EQ(t.lower_normals.size(), 1u);
  EXPECT_EQ(t.lower_normals[0].kind, PatternKind::bumps);
  EXPECT_FALSE(t.normal.active());
  Texture settled = t;
  settle_layer_finishes(settled);  // the finishes agree, the normals do not
  EXPECT_EQ(settled.lower_finishes.size(), 1u);
  EXPECT_EQ(settled.lower_normals.size(), 1u);
  const Texture& topped = *scene.objects[1].texture;
  EXPECT_EQ(topped.normal.kind, PatternKind::waves);
  EXPECT_EQ(topped.lower_normals[0].kind, PatternKind::bumps);
  Texture top_only = *scene.objects[2].texture;
  EXPECT_EQ(top_only.normal.kind, PatternKind::dents);
  EXPECT_FALSE(top_only.lower_normals[0].active());
  settle_layer_finishes(top_only);
  EXPECT_EQ(top_only.lower_normals.size(), 1u);
  Texture replaced = t;  // a later pigment that is no longer the stack of layers
  replaced.pigment = Pigment{};
  settle_layer_finishes(replaced);
  EXPECT_TRUE(replaced.lower_finishes.empty());
  EXPECT_TRUE(replaced.lower_normals.empty());
}

TEST(ParserScene, BadPatternInput) {
  EXPECT_TRUE(contains(parse_error("sphere { 0, 1 pigment { brick brick_size <1, 0, 1> } }").what(), "brick_size must be positive"));
  EXPECT_TRUE(contains(parse_error("sphere { 0, 1 pigment { bozo color_map { } } }").what(), "at least one entry"));
  EXPECT_TRUE(contains(parse_error("sphere { 0, 1 pigment { bozo color_map { [0 rgb 1 } } }").what(), "expected ']'"));
}

TEST(ParserScene, ReflectionInteriorMaterialAndLights) {
  const auto scene = parse(R"(
    sphere { 0, 1 finish { reflection 0.4 metallic 0.5 } }
    sphere { 0, 1 finish { reflection { 0.1, <0.9, 0.8, 0.7> falloff 2 exponent 0.5 metallic } } }
    sphere { 0, 1 finish { reflection { 0.6 fresnel } } }
    sphere { 0, 1 material { texture { pigment { rgbf <1, 1, 1, 0.9> } }
                             interior { ior 1.33 fade_distance 2 fade_power 1001 fade_color <0.5, 1, 1> } } }
    light_source { <0, 10, 0> color rgb 1 spotlight point_at <0, 0, 1> radius 10 falloff 20 tightness 3
                   fade_distance 5 fade_power 2 translate x }
    light_source { <0, 10, 0> color rgb 1 parallel point_at 0
                   area_light <2, 0, 0>, <0, 0, 2>, 5, 5 adaptive 1 jitter circular orient })");
  ASSERT_EQ(scene.objects.size(), 4u);
  const Finish& plain = scene.objects[0].texture->finish;
  EXPECT_EQ(plain.reflection_min, Color(0.4));
  EXPECT_EQ(plain.reflection_max, Color(0.4));
  EXPECT_EQ(plain.metallic, 0.5);
  const Finish& variable = scene.objects[1].texture->finish;
  EXPECT_EQ(variable.reflection_min, Color(0.1));
  EXPECT_EQ(variable.reflection_max, Color(0.9, 0.8, 0.7));
  EXPECT_EQ(variable.reflection_falloff, 2);
  EXPECT_EQ(variable.reflection_exponent, 0.5);
  EXPECT_EQ(variable.reflection_metallic, 1);
  const Finish& fresnel = scene.objects[2].texture->finish;
  EXPECT_TRUE(fresnel.reflection_fresnel);
  EXPECT_EQ(fresnel.reflection_min, Color(0.0));  // one colour with fresnel: the maximum
  EXPECT_EQ(fresnel.reflection_max, Color(0.6));
  EXPECT_EQ(scene.objects[3].texture->pigment.colors[0].filter, 0.9);
  ASSERT_TRUE(scene.objects[3].interior);
  EXPECT_EQ(scene.objects[3].interior->ior, 1.33);
  EXPECT_EQ(scene.objects[3].interior->fade_power, 1001);
  EXPECT_EQ(scene.objects[3].interior->fade_color, Color(0.5, 1, 1));
  ASSERT_EQ(scene.lights.size(), 2u);
  const LightDesc& spot = scene.lights[0];
  EXPECT_EQ(spot.kind, LightKind::spotlight);
  expect_vec(spot.point_at, 1, 0, 1);  // moved with the light
  EXPECT_EQ(spot.radius, 10);
  EXPECT_EQ(spot.falloff, 20);
  EXPECT_EQ(spot.tightness, 3);
  EXPECT_EQ(spot.fade_distance, 5);
  EXPECT_EQ(spot.fade_power, 2);
  const LightDesc& area = scene.lights[1];
  EXPECT_EQ(area.kind, LightKind::parallel);
  ASSERT_TRUE(area.area);
  EXPECT_EQ(area.area->size1, 5);
  EXPECT_EQ(area.area->size2, 5);
  EXPECT_EQ(area.area->adaptive, 1);
  EXPECT_TRUE(area.area->jitter && area.area->circular && area.area->orient);
  EXPECT_TRUE(scene.warnings.empty()) << scene.warnings[0];
}

TEST(ParserScene, DeclaredInteriorsAndMaterials) {
  const auto scene = parse(R"(
    #declare Water = interior { ior 1.33 }
    #declare Glass = material { texture { pigment { rgbf <1, 1, 1, 0.9> } } interior { ior 1.5 } }
    sphere { 0, 1 interior { Water fade_power 2 caustics 0.8 } }
    sphere { 0, 1 material { Glass } })");
  ASSERT_EQ(scene.objects.size(), 2u);
  EXPECT_EQ(scene.objects[0].interior->ior, 1.33);
  EXPECT_EQ(scene.objects[0].interior->fade_power, 2);
  EXPECT_EQ(scene.objects[0].interior->caustics, 0.8);
  EXPECT_EQ(scene.objects[1].interior->caustics, 0);
  EXPECT_EQ(scene.objects[1].interior->ior, 1.5);
  EXPECT_EQ(scene.objects[1].texture->pigment.colors[0].filter, 0.9);
  EXPECT_TRUE(scene.warnings.empty());
}

TEST(ParserScene, BadInteriorAndAreaLight) {
  EXPECT_THROW(parse("sphere { 0, 1 interior { ior 0 } }"), InputError);
  const InputError caustics = parse_error("sphere { 0, 1 interior { caustics -1 } }");
  EXPECT_EQ(caustics.loc().column, 35u);
  EXPECT_TRUE(contains(caustics.what(), "caustics must not be negative, not -1")) << caustics.what();
  EXPECT_THROW(parse("light_source { 0, 1 area_light x, z, 0, 2 }"), InputError);
  // POV-Ray: "Dispersion samples minimum is 2".
  const InputError samples = parse_error("sphere { 0, 1 interior { dispersion 1.1 dispersion_samples 1 } }");
  EXPECT_EQ(samples.loc().column, 60u);
  EXPECT_TRUE(contains(samples.what(), "dispersion_samples must be from 2 to 65535, not 1")) << samples.what();
  EXPECT_THROW(parse("sphere { 0, 1 interior { dispersion_samples 1e9 } }"), InputError);
  const InputError dispersion = parse_error("sphere { 0, 1 interior { dispersion 0 } }");
  EXPECT_TRUE(contains(dispersion.what(), "dispersion must be positive, not 0")) << dispersion.what();
}

TEST(ParserScene, InteriorDispersion) {
  const auto scene = parse(R"(
    sphere { 0, 1 interior { ior 1.5 dispersion 1.1 } }
    sphere { 0, 1 interior { dispersion_samples 3.7 dispersion 0.9 } })");
  ASSERT_EQ(scene.objects.size(), 2u);
  EXPECT_EQ(scene.objects[0].interior->dispersion, 1.1);
  EXPECT_EQ(scene.objects[0].interior->dispersion_samples, 7);  // POV-Ray's default
  EXPECT_EQ(scene.objects[1].interior->dispersion, 0.9);
  EXPECT_EQ(scene.objects[1].interior->dispersion_samples, 3);  // truncated
  EXPECT_TRUE(scene.warnings.empty());
}

TEST(ParserScene, Superellipsoid) {
  const auto scene = parse("superellipsoid { <0.25, 1.5> scale 2 }\nsuperellipsoid { 0.5 }");
  ASSERT_EQ(scene.objects.size(), 2u);
  const auto& s = std::get<SuperellipsoidDesc>(scene.objects[0].primitive);
  EXPECT_EQ(s.e, 0.25);
  EXPECT_EQ(s.n, 1.5);
  EXPECT_EQ(std::get<SuperellipsoidDesc>(scene.objects[1].primitive).n, 0.5);  // a float is <F, F>
  EXPECT_TRUE(scene.warnings.empty());
  const std::string what = parse_error("superellipsoid { <0, 1> }").what();
  EXPECT_NE(what.find("exponents <e, n> must both be positive"), std::string::npos) << what;
}

TEST(ParserScene, PrimitiveParameters) {
  const auto scene = parse(R"(
    box { <1, 2, 3>, <-1, -2, -3> }
    cylinder { <0, 0, 0>, <0, 2, 0>, 0.5 open }
    cone { 0, 1, <0, 3, 0>, 0.25 }
    disc { <0, 1, 0>, y, 2, 0.5 }
    torus { 2, 0.5 sturm }
    quadric { <1, 2, 3>, <4, 5, 6>, <7, 8, 9>, 10 }
    quadric { matrix <1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, -1> })");
  ASSERT_EQ(scene.objects.size(), 7u);
  const auto& box = std::get<BoxDesc>(scene.objects[0].primitive);
  EXPECT_EQ(box.corner2, Vec3(-1, -2, -3));
  const auto& cyl = std::get<CylinderDesc>(scene.objects[1].primitive);
  EXPECT_EQ(cyl.cap, Vec3(0, 2, 0));
  EXPECT_EQ(cyl.radius, 0.5);
  EXPECT_TRUE(cyl.open);
  const auto& cone = std::get<ConeDesc>(scene.objects[2].primitive);
  EXPECT_EQ(cone.base_radius, 1);
  EXPECT_EQ(cone.cap_radius, 0.25);
  EXPECT_FALSE(cone.open);
  const auto& disc = std::get<DiscDesc>(scene.objects[3].primitive);
  EXPECT_EQ(disc.hole_radius, 0.5);
  EXPECT_TRUE(std::get<TorusDesc>(scene.objects[4].primitive).sturm);
  // A x² + … + D xy + E xz + F yz + G x + H y + I z + J: the mixed and linear terms are split
  // across the symmetric matrix's two halves.
  const auto& q = std::get<QuadricDesc>(scene.objects[5].primitive).q;
  EXPECT_EQ(q[0], 1);
  EXPECT_EQ(q[5], 2);
  EXPECT_EQ(q[10], 3);
  EXPECT_EQ(q[1], 2);   // D / 2 at (0, 1)
  EXPECT_EQ(q[4], 2);   // and (1, 0)
  EXPECT_EQ(q[2], 2.5); // E / 2
  EXPECT_EQ(q[6], 3);   // F / 2
  EXPECT_EQ(q[3], 3.5); // G / 2
  EXPECT_EQ(q[7], 4);   // H / 2
  EXPECT_EQ(q[11], 4.5);
  EXPECT_EQ(q[15], 10);
  EXPECT_EQ(std::get<QuadricDesc>(scene.objects[6].primitive).q[15], -1);
}

TEST(ParserScene, PolynomialsAndTriangles) {
  const auto scene = parse(R"(
    poly { 2, <1, 0, 0, 0, 4, 0, 0, 9, 0, -1> sturm }
    cubic { <0,0,0,1, 0,0,0,0,0,0, 0,0,0,0,0, 0,0,0,0,-2> }
    quartic { <1, 0,0,0,0,0,0,0,0,0, 0,0,0,0,0,0,0,0,0,0, 0,0,0,0,0,0,0,0,0,0, 0,0,0,0, -1> }
    polynomial { 4, xyz(4, 0, 0): 1, xyz(0,0,1):2, xyz(0, 0, 0): -1 }
    triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> }
    smooth_triangle { 0, z, x, z, y, -z }
    mesh { triangle { 0, x, y } smooth_triangle { 0, z, x, z, y, z texture { pigment { rgb 1 } } }
           inside_vector z pigment { rgb 1 } })");
  ASSERT_EQ(scene.objects.size(), 7u);
  const auto& p = std::get<PolyDesc>(scene.objects[0].primitive);
  EXPECT_EQ(p.order, 2);
  EXPECT_TRUE(p.sturm);
  ASSERT_EQ(p.coefficients.size(), 10u);
  EXPECT_EQ(p.coefficients[4], 4);
  const auto& cubic = std::get<PolyDesc>(scene.objects[1].primitive);
  EXPECT_EQ(cubic.order, 3);
  EXPECT_EQ(cubic.coefficients[3], 1);  // x³, x²y, x²z, x², …
  EXPECT_FALSE(cubic.sturm);
  EXPECT_EQ(std::get<PolyDesc>(scene.objects[2].primitive).coefficients.size(), 35u);
  const auto& poly = std::get<PolyDesc>(scene.objects[3].primitive);
  ASSERT_EQ(poly.coefficients.size(), 35u);
  EXPECT_EQ(poly.coefficients[0], 1);
  EXPECT_EQ(poly.coefficients[33], 2);  // z
  EXPECT_EQ(poly.coefficients[34], -1);
  const auto& t = std::get<TriangleDesc>(scene.objects[4].primitive);
  EXPECT_FALSE(t.smooth);
  EXPECT_EQ(t.b, Vec3(1, 0, 0));
  const auto& st = std::get<TriangleDesc>(scene.objects[5].primitive);
  EXPECT_TRUE(st.smooth);
  EXPECT_EQ(st.b, Vec3(1, 0, 0));
  EXPECT_EQ(st.nc, Vec3(0, 0, -1));
  EXPECT_EQ(std::get<MeshDesc>(scene.objects[6].primitive).data->triangle_count(), 2u);
  EXPECT_TRUE(scene.objects[6].texture);
  EXPECT_TRUE(scene.warnings.empty());  // the triangle's texture and inside_vector are supported
  const MeshDesc& mesh = std::get<MeshDesc>(scene.objects[6].primitive);
  ASSERT_TRUE(mesh.textures);
  EXPECT_EQ(mesh.textures->size(), 1u);
  EXPECT_EQ(mesh.data->texture_indices,
            (std::vector<std::uint32_t>{MeshData::own_texture, MeshData::own_texture, MeshData::own_texture, 0, 0, 0}));
}

TEST(ParserScene, BicubicPatch) {
  const auto scene = parse(R"(
    #declare P = <3, 0, 3>;
    bicubic_patch { type 1 flatness 0.01 u_steps 4 v_steps 3 accuracy 0.001
      <0, 0, 0>, <1, 0, 0>, <2, 0, 0>, <3, 0, 0>,
      <0, 0, 1>, <1, 1, 1>, <2, 1, 1>, <3, 0, 1>,
      <0, 0, 2>, <1, 1, 2>, <2, 1, 2>, <3, 0, 2>,
      <0, 0, 3>, <1, 0, 3>, <2, 0, 3>, P
      pigment { rgb 1 } }
    bicubic_patch { type 0 0,0,0,0, 0,0,0,0, 0,0,0,0, 0,0,0,x })");
  ASSERT_EQ(scene.objects.size(), 2u);
  const BicubicPatchDesc& b = *std::get<CopyOnWrite<BicubicPatchDesc>>(scene.objects[0].primitive);
  EXPECT_EQ(b.type, 1);
  EXPECT_EQ(b.u_steps, 4);
  EXPECT_EQ(b.v_steps, 3);
  EXPECT_EQ(b.points[5], Vec3(1, 1, 1));
  EXPECT_EQ(b.points[15], Vec3(3, 0, 3));
  EXPECT_EQ(std::get<CopyOnWrite<BicubicPatchDesc>>(scene.objects[1].primitive)->points[15], Vec3(1, 0, 0));
  EXPECT_TRUE(contains(parse_error("bicubic_patch { type 1 <0, 0, 0>, <1, 0, 0> }").what(), "control point 3 of 16"));
}

TEST(ParserErrors, PolyCoefficientCountAndOrder) {
  EXPECT_EQ(std::string(parse_error("poly { 2, <1, 2, 3> }").what()),
            "the poly coefficients need 10 numbers, but 3 were given");
  EXPECT_EQ(std::string(parse_error("poly { 1, <1, 2, 3, 4> }").what()),
            "the poly order must be a whole number from 2 to 12");
  EXPECT_EQ(std::string(parse_error("polynomial { 2, xyz(2, 1, 0): 1 }").what()),
            "xyz exponents add up to more than the order 2");
  EXPECT_EQ(std::string(parse_error("mesh { pigment { rgb 1 } }").what()), "a mesh needs at least one triangle");
}

TEST(ParserScene, CsgChildrenAndClipping) {
  const auto scene = parse(R"(
    difference {
      box { -1, 1 pigment { rgb <1, 0, 0> } }
      sphere { 0, 1.2 }
      pigment { rgb 1 }
      translate x
    }
    sphere { 0, 1 clipped_by { plane { y, 0 } } bounded_by { box { -1, 1 } } })");
  ASSERT_EQ(scene.objects.size(), 2u);
  const auto& csg = std::get<CsgDesc>(scene.objects[0].primitive);
  EXPECT_EQ(csg.kind, CsgDesc::Kind::difference);
  ASSERT_EQ(csg.children.size(), 2u);
  EXPECT_TRUE(csg.children[0].texture);
  EXPECT_FALSE(csg.children[1].texture);  // inherits the difference's at build time
  // Children are relative to the CSG: the translate is the CSG's, not theirs.
  EXPECT_TRUE(csg.children[0].world_from_object.is_identity());
  EXPECT_EQ(scene.objects[0].world_from_object.point({0, 0, 0}), Vec3(1, 0, 0));
  EXPECT_EQ(scene.objects[1].clipped_by.size(), 1u);
  // bounded_by is kept as read (the builder decides what it does); the clip is not a bound.
  ASSERT_EQ(scene.objects[1].bounded_by.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<BoxDesc>(scene.objects[1].bounded_by[0].primitive));
}

TEST(ParserScene, SplitUnionIsReadOnUnions) {
  const auto scene = parse(R"(
    union { sphere { 0, 1 } sphere { x, 1 } }
    union { sphere { 0, 1 } sphere { x, 1 } split_union off }
    union { sphere { 0, 1 } sphere { x, 1 } split_union })");
  ASSERT_EQ(scene.objects.size(), 3u);
  EXPECT_TRUE(scene.warnings.empty());
  EXPECT_TRUE(std::get<CsgDesc>(scene.objects[0].primitive).split_union);
  EXPECT_FALSE(std::get<CsgDesc>(scene.objects[1].primitive).split_union);
  EXPECT_TRUE(std::get<CsgDesc>(scene.objects[2].primitive).split_union);
}

// POV-Ray 3.7 stops on a textured object in clipped_by or bounded_by ("Illegal texture or
// patch in clip, bound or object pattern"): a pigment, normal, finish, texture or material
// on it, on a CSG child of it or on the declared object named there. An interior, photons
// or no_shadow are allowed, and so is a textured object in an `object` pattern (measured).
TEST(ParserScene, ATexturedObjectInClippedByOrBoundedByIsAnError) {
  for (const char* text : {
           "sphere { 0, 1\n  clipped_by { box { -1, 2 pigment { rgb 1 } } } }",
           "sphere { 0, 1\n  bounded_by { box { -1, 2 finish { ambient 1 } } } }",
           "sphere { 0, 1\n  clipped_by { box { -1, 2 normal { bumps 1 } } } }",
           "sphere { 0, 1\n  clipped_by { box { -1, 2 material { texture { pigment { rgb 1 } } } } } }",
           "sphere { 0, 1\n  clipped_by { union { box { -1, 2 } sphere { 0, 1 texture { pigment { rgb 1 } } } } } }",
           "#declare B = box { -1, 2 pigment { rgb 1 } }\nsphere { 0, 1 clipped_by { object { B } } }",
           "#declare B = box { -1, 2 pigment { rgb 1 } }\nsphere { 0, 1 bounded_by { B } }",
       }) {
    const InputError e = parse_error(text);
    EXPECT_EQ(e.loc().line, 2u) << text;
    EXPECT_TRUE(contains(e.what(), "a texture is not allowed on an object in")) << e.what();
  }
  const auto allowed = parse(
      "sphere { 0, 1 clipped_by { box { -1, 2 interior { ior 1.5 } photons { target } no_shadow } } }\n"
      "sphere { 0, 1 pigment { object { box { -1, 2 pigment { rgb 1 } } rgb 0 rgb 1 } } }");
  EXPECT_EQ(allowed.objects.size(), 2u);
}

// A declared object may be named bare in clipped_by and bounded_by, as POV-Ray 3.7 allows,
// and is then that object, placed as `object { B }` would be.
TEST(ParserScene, ADeclaredObjectNamedBareInClippedBy) {
  const auto scene = parse(
      "#declare B = box { -1, 2 }\n"
      "sphere { 0, 1 clipped_by { B sphere { 0, 0.5 } } }\n"
      "sphere { 0, 1 translate x clipped_by { B } }\n"
      "sphere { 0, 1 bounded_by { B } }");
  ASSERT_EQ(scene.objects.size(), 3u);
  ASSERT_EQ(scene.objects[0].clipped_by.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<BoxDesc>(scene.objects[0].clipped_by[0].primitive));
  EXPECT_TRUE(std::holds_alternative<SphereDesc>(scene.objects[0].clipped_by[1].primitive));
  // Written after the translate: not moved by it.
  const ObjectDesc& clip = scene.objects[1].clipped_by.at(0);
  EXPECT_NEAR(clip.world_from_object.then(scene.objects[1].world_from_object).point({0, 0, 0}).x, 0, 1e-12);
  // A name that is no object is still an error there.
  EXPECT_TRUE(contains(parse_error("#declare F = 1;\nsphere { 0, 1 clipped_by { F } }").what(), "clipped_by"));
}

TEST(ParserScene, CsgNeedsObjects) {
  const auto one = parse("union { sphere { 0, 1 } }");
  ASSERT_EQ(one.warnings.size(), 1u);
  EXPECT_TRUE(contains(one.warnings[0], "test.pov:1:1: warning: 'union' of a single object"));
  // An empty one draws nothing, with a warning, as in POV-Ray 3.7 ("Should have at least 2
  // objects in csg"), declared or not.
  const auto empty = parse("sphere { 0, 1 }\ndifference { pigment { rgb 1 } }\n#declare U = union { }\nobject { U }");
  EXPECT_EQ(empty.objects.size(), 1u);
  ASSERT_EQ(empty.warnings.size(), 2u);
  EXPECT_TRUE(contains(empty.warnings[0], "test.pov:2:1: warning: 'difference' holds no object; ignored"))
      << empty.warnings[0];
  EXPECT_TRUE(contains(empty.warnings[1], "test.pov:3:14: warning: 'union' holds no object; ignored"))
      << empty.warnings[1];
}

// '#' before a keyword that is no directive is read as that keyword, as POV-Ray 3.7 does
// (`#union { … }`); before an unknown word it is an error.
TEST(ParserScene, AHashBeforeAKeywordIsTheKeyword) {
  const auto scene = parse("#union { sphere { 0, 1 } #sphere { 2, 1 } }");
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_EQ(std::string(parse_error("#frobnicate").what()), "unknown directive '#frobnicate'");
}

TEST(ParserScene, TransformBeforeAChildDoesNotMoveIt) {
  // As in POV-Ray, a transform applies to what is attached so far: the clip written after
  // `translate` is not moved by it.
  const auto scene = parse("sphere { 0, 1 translate <5, 0, 0> clipped_by { plane { x, 5 } } }");
  const ObjectDesc& clip = scene.objects[0].clipped_by.at(0);
  const Transform world = clip.world_from_object.then(scene.objects[0].world_from_object);
  EXPECT_NEAR(world.point({0, 0, 0}).x, 0, 1e-12);
}

// ---- errors ----------------------------------------------------------------------------

TEST(ParserErrors, ExpectedBraceWithPositionAndCaret) {
  const InputError e = parse_error("sphere { <0,0,0>, 1\nsphere { 0, 1 }");
  EXPECT_EQ(std::string(e.what()), "expected '}' but found 'sphere'");
  EXPECT_EQ(e.loc().line, 2u);
  EXPECT_EQ(e.loc().column, 1u);
  EXPECT_EQ(format_error(e), "test.pov:2:1: error: expected '}' but found 'sphere'\n  sphere { 0, 1 }\n  ^\n");
}

TEST(ParserErrors, UndefinedIdentifierSuggests) {
  InputError e = parse_error("#include \"colors.inc\"\nsphere { 0, 1 pigment { color Rde } }");
  EXPECT_EQ(std::string(e.what()), "undefined identifier 'Rde'; did you mean 'Red'?");
  EXPECT_EQ(e.loc().line, 2u);
  EXPECT_EQ(e.loc().column, 31u);
  e = parse_error("sphere { 0, 1 }\nspher { 0, 1 }");
  EXPECT_EQ(std::string(e.what()), "undefined identifier 'spher'; did you mean 'sphere'?");
  e = parse_error("sphere { 0, Zork }");
  EXPECT_EQ(std::string(e.what()), "undefined identifier 'Zork'");
}

TEST(ParserErrors, DivisionByZero) {
  const InputError e = parse_error("#declare A = 0;\nsphere { 0, 1 / A }");
  EXPECT_EQ(std::string(e.what()), "division by zero");
  EXPECT_EQ(e.loc().line, 2u);
  EXPECT_EQ(e.loc().column, 15u);
  EXPECT_EQ(std::string(parse_error("sphere { 0, mod(1, 0) }").what()), "division by zero in 'mod'");
}

TEST(ParserErrors, UnmatchedAndMissingEnd) {
  InputError e = parse_error("sphere { 0, 1 }\n#end");
  EXPECT_EQ(std::string(e.what()), "#end without a matching #if, #while, #for, #switch or #macro");
  EXPECT_EQ(e.loc().line, 2u);
  e = parse_error("#if (1)\n sphere { 0, 1 }\n");
  EXPECT_EQ(std::string(e.what()), "missing #end: the #if opened here is never closed");
  EXPECT_EQ(e.loc().line, 1u);
  EXPECT_EQ(e.loc().column, 1u);
  e = parse_error("\n#while (0)\n");
  EXPECT_EQ(std::string(e.what()), "missing #end: the #while opened here is never closed");
  EXPECT_EQ(e.loc().line, 2u);
  e = parse_error("#macro M()\n 1\n");
  EXPECT_EQ(std::string(e.what()), "missing #end: the #macro opened here is never closed");
  e = parse_error("#else\n");
  EXPECT_EQ(std::string(e.what()), "#else without a matching #if");
}

TEST(ParserErrors, ErrorDirective) {
  const InputError e = parse_error("#declare N = 3;\n  #error concat(\"bad N: \", str(N, 0, 0))");
  EXPECT_EQ(std::string(e.what()), "bad N: 3");
  EXPECT_EQ(e.loc().line, 2u);
  EXPECT_EQ(e.loc().column, 3u);
}

TEST(ParserErrors, MacroArgumentCountAndNotes) {
  InputError e = parse_error("#macro Two(A, B) A + B #end\nsphere { 0, Two(1) }");
  EXPECT_EQ(std::string(e.what()), "macro 'Two' takes 2 arguments but 1 was given");
  EXPECT_EQ(e.loc().line, 2u);
  EXPECT_EQ(e.loc().column, 13u);
  ASSERT_EQ(e.notes().size(), 1u);
  EXPECT_EQ(e.notes()[0].text, "macro 'Two' is defined here");
  EXPECT_EQ(e.notes()[0].loc.line, 1u);

  e = parse_error("#macro Inner() 1 / 0 #end\n#macro Outer() Inner() #end\nsphere { 0, Outer() }");
  EXPECT_EQ(std::string(e.what()), "division by zero");
  EXPECT_EQ(e.loc().line, 1u);
  EXPECT_EQ(e.loc().column, 18u);
  ASSERT_EQ(e.notes().size(), 2u);
  EXPECT_EQ(e.notes()[0].text, "in macro 'Inner' called here");
  EXPECT_EQ(e.notes()[0].loc.line, 2u);
  EXPECT_EQ(e.notes()[0].loc.column, 16u);
  EXPECT_EQ(e.notes()[1].text, "in macro 'Outer' called here");
  EXPECT_EQ(e.notes()[1].loc.line, 3u);
  EXPECT_EQ(format_error(e),
            "test.pov:1:18: error: division by zero\n"
            "  #macro Inner() 1 / 0 #end\n"
            "                   ^\n"
            "test.pov:2:16: note: in macro 'Inner' called here\n"
            "test.pov:3:13: note: in macro 'Outer' called here\n");
}

TEST(ParserErrors, EndlessMacroRecursionIsStopped) {
  const InputError e = parse_error("#macro Deep(N) Deep(N + 1) #end\nDeep(0)");
  EXPECT_TRUE(contains(e.what(), "nested more than 1000 deep")) << e.what();
  // The 999 calls from inside the body are one note and a count, then the outer call.
  ASSERT_EQ(e.notes().size(), 3u);
  EXPECT_EQ(e.notes()[0].text, "in macro 'Deep' called here");
  EXPECT_EQ(e.notes()[1].text, "… and 998 more calls from the same place");
  EXPECT_EQ(e.notes()[2].loc.line, 2);
}

TEST(ParserErrors, DeepNestingIsAnErrorNotACrash) {
  const std::string deep = std::string(3000, '(') + "1" + std::string(3000, ')');
  EXPECT_EQ(std::string(parse_error("sphere { 0, " + deep + " }").what()), "nested more than 2000 levels deep");
  // Recursion through parentheses stays within the limits.
  EXPECT_DOUBLE_EQ(eval("#macro F(N) #if (N > 0) (1 + F(N - 1)) #else 0 #end #end", "F(900)"), 900);
}

TEST(ParserErrors, LexicalErrorInIncludedFile) {
  TempDir dir;
  dir.write("bad.inc", "#declare S = \"open;\n");
  const fs::path scene = dir.write("scene.pov", "#include \"bad.inc\"\n");
  try {
    parse_scene_file(scene, {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_TRUE(contains(e.what(), "unterminated string"));
    EXPECT_EQ(e.loc().line, 1u);
    EXPECT_EQ(e.loc().column, 14u);
    ASSERT_EQ(e.notes().size(), 1u);
    EXPECT_EQ(e.notes()[0].loc.file->path, scene.string());
  }
}

TEST(ParserErrors, MissingBraceAtEndOfFile) {
  const InputError e = parse_error("sphere { 0, 1\n  pigment { rgb 1 }\n");
  EXPECT_EQ(std::string(e.what()), "expected an object modifier or '}' but found end of file");
  EXPECT_EQ(e.loc().line, 3u);
}

TEST(ParserErrors, TypeErrors) {
  EXPECT_EQ(std::string(parse_error("#declare P = pigment { rgb 1 }\nsphere { 0, P }").what()),
            "expected a float for the sphere radius but found a pigment");
  EXPECT_EQ(std::string(parse_error("sphere { 0, <1, 2> }").what()),
            "expected a float for the sphere radius but found a vector");
  EXPECT_EQ(std::string(parse_error("sphere { <1, 2, 3, 4, 5, 6>, 1 }").what()), "a vector has at most 5 components");
  EXPECT_EQ(std::string(parse_error("#declare sphere = 1;").what()),
            "'sphere' is a reserved word and cannot be declared");
  EXPECT_EQ(std::string(parse_error("#frobnicate").what()), "unknown directive '#frobnicate'");
  EXPECT_EQ(std::string(parse_error("translate x").what()),
            "'translate' cannot start a statement; expected an object, light_source, camera, background or "
            "global_settings");
  EXPECT_EQ(std::string(parse_error("sphere { 0, sqrt(-1) }").what()), "argument of 'sqrt' out of its domain");
}

TEST(ParserKeywords, ReservedWordsAreSortedForBinarySearch) {
  const auto words = reserved_words();
  EXPECT_TRUE(std::is_sorted(words.begin(), words.end()));
  EXPECT_TRUE(is_reserved_word("sphere"));
  EXPECT_TRUE(is_reserved_word("vertical_angle"));
  EXPECT_FALSE(is_reserved_word("Sphere"));
}

// POV-Ray 3.7.0's reserved words that solidray had missed (each is an error to #declare in
// POV-Ray): a scene using one of them as a setting or pattern got "undefined identifier"
// (subsurface/subsurface.pov's mm_per_unit, textures/patterns/tiling.pov's tiling).
TEST(ParserKeywords, PovRaysLaterKeywordsAreReservedAndSkippedWithAWarning) {
  for (const char* w : {"mm_per_unit", "subsurface", "tiling", "pavement", "square", "triangular", "gamma",
                        "premultiplied", "albedo", "translucency", "uint8", "sint16be"})
    EXPECT_TRUE(is_reserved_word(w)) << w;
  const auto scene = parse("global_settings { mm_per_unit 40 subsurface { samples 400, 40 } }\n"
                           "sphere { 0, 1 pigment { tiling 3 color_map { [0 rgb 1] [1 rgb 0] } } }");
  EXPECT_EQ(scene.objects.size(), 1u);
  EXPECT_TRUE(contains(parse_error("#declare tiling = 1;").what(), "tiling"));
}

// is_reserved_word rejects names that do not start with a lower-case letter before hashing:
// every listed word must still be found, and near misses must not be.
TEST(ParserKeywords, EveryReservedWordIsFoundAndNoOtherName) {
  for (std::string_view w : reserved_words()) {
    EXPECT_TRUE(is_reserved_word(w)) << w;
    std::string capital(w);
    capital[0] = static_cast<char>(capital[0] - 'a' + 'A');
    EXPECT_FALSE(is_reserved_word(capital)) << capital;
    EXPECT_FALSE(is_reserved_word(std::string(w) + "_")) << w;
  }
  for (const char* name : {"", "I", "_sphere", "1", "{", "mySphere", "spheres", "sphere "})
    EXPECT_FALSE(is_reserved_word(name)) << '"' << name << '"';
}

// ---- the language reference ------------------------------------------------------------

TEST(ParserDocs, EveryExampleInSceneLanguageMdParses) {
  const fs::path doc = fs::path(SOLIDRAY_SOURCE_DIR) / "docs" / "scene-language.md";
  std::ifstream in(doc);
  ASSERT_TRUE(in) << doc;
  std::stringstream text;
  text << in.rdbuf();
  const std::string md = text.str();
  const std::regex fence("```pov\n([\\s\\S]*?)```");
  int examples = 0;
  TempDir dir;  // each example is a scene in it: the files an example writes land there
  for (auto it = std::sregex_iterator(md.begin(), md.end(), fence); it != std::sregex_iterator(); ++it) {
    ++examples;
    const std::string source = (*it)[1].str();
    try {
      parse_scene_file(dir.write("scene-language.md example " + std::to_string(examples) + ".pov", source), {});
    } catch (const InputError& e) {
      ADD_FAILURE() << "example " << examples << " failed:\n" << format_error(e) << "\n" << source;
    }
  }
  EXPECT_GE(examples, 5);
}

}  // namespace
}  // namespace solidray

namespace solidray {
namespace {

TEST(ParserLimits, RunawayLoopStopsWithAnErrorAtTheLoop) {
  ParseOptions options;
  options.max_iterations = 1000;
  const InputError e = parse_error("#declare I = 0;\n#while (1)\n  #declare I = I + 1;\n#end\n", options);
  EXPECT_EQ(e.loc().line, 2u);
  EXPECT_NE(std::string(e.what()).find("more than 1000 loop iterations"), std::string::npos);
  // #for loops count too, and a loop within the limit is fine.
  EXPECT_NO_THROW(parse("#for (I, 1, 999) #end", options));
  EXPECT_THROW(parse("#for (I, 1, 2000) #end", options), InputError);
}

TEST(ParserFileAccess, IncludesOutsideTheAllowedFoldersAreRefused) {
  // The scene (text, so its folder is the current one) may not read /etc/hostname-like files.
  const InputError e = parse_error("#include \"/etc/passwd\"\n");
  EXPECT_NE(std::string(e.what()).find("is not allowed"), std::string::npos);
  EXPECT_EQ(e.loc().line, 1u);
  // file_exists does not reveal files outside them either.
  auto scene = parse("#if (file_exists(\"/etc/passwd\")) sphere { 0, 1 } #end");
  EXPECT_TRUE(scene.objects.empty());
  // --allow-path opens a folder.
  ParseOptions options;
  options.allowed_paths = {"/etc"};
  scene = parse("#if (file_exists(\"/etc/passwd\")) sphere { 0, 1 } #end", options);
  EXPECT_EQ(scene.objects.size(), 1u);
}

TEST(ParserFileAccess, RelativeEscapesAreRefused) {
  // A relative path that climbs out of the scene's folder is outside it too.
  const std::string up = "../../../../../../../../etc/passwd";
  const InputError e = parse_error("#include \"" + up + "\"\n");
  EXPECT_NE(std::string(e.what()).find("is not allowed"), std::string::npos);
}

}  // namespace
}  // namespace solidray

namespace solidray {
namespace {

TEST(ParserLimits, IncludeNestingDeeperThan100IsAnError) {
  // A file that includes itself: stopped at depth 100 with an error at the #include.
  const auto dir = std::filesystem::temp_directory_path() / "solidray_include_depth_test";
  std::filesystem::create_directories(dir);
  const auto self = dir / "self.inc";
  { std::ofstream(self) << "#include \"self.inc\"\n"; }
  ParseOptions options;
  options.library_paths = {dir};
  options.allowed_paths = {dir};
  const InputError e = parse_error("#include \"self.inc\"\n", options);
  EXPECT_NE(std::string(e.what()).find("#include nested more than 100 deep"), std::string::npos) << e.what();
  EXPECT_EQ(e.loc().line, 1u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace solidray

namespace solidray {
namespace {

// blob { … }: its components (sphere, cylinder, POV-Ray 1's component), strengths with or
// without the keyword, a component's own transforms, threshold and sturm; a component's
// texture is its own (moved by the transformations after it, not by those before); wrong
// values are errors where they stand.
TEST(ParserShapes, Blobs) {
  const auto scene = parse(
      "blob { threshold 0.6\n"
      "  sphere { <1, 2, 3>, 0.5, 1 }\n"
      "  sphere { 0, 1, strength -2 scale 2 translate x pigment { rgb 1 } }\n"
      "  cylinder { -x, x, 0.3, 0.7 }\n"
      "  component 1.5, 0.4, <0, 1, 0>\n"
      "  sturm\n"
      "  pigment { rgb <1, 0, 0> } translate y }");
  ASSERT_EQ(scene.objects.size(), 1u);
  const auto& b = std::get<BlobDesc>(scene.objects[0].primitive);
  EXPECT_DOUBLE_EQ(b.threshold, 0.6);
  EXPECT_TRUE(b.sturm);
  ASSERT_EQ(b.components.size(), 4u);
  EXPECT_EQ(b.components[0].a, Vec3(1, 2, 3));
  EXPECT_DOUBLE_EQ(b.components[0].radius, 0.5);
  EXPECT_DOUBLE_EQ(b.components[1].strength, -2);
  EXPECT_EQ(b.components[1].placement.point({1, 0, 0}), Vec3(3, 0, 0));
  EXPECT_TRUE(b.components[2].cylinder);
  EXPECT_EQ(b.components[2].b, Vec3(1, 0, 0));
  EXPECT_DOUBLE_EQ(b.components[3].strength, 1.5);
  EXPECT_EQ(b.components[3].a, Vec3(0, 1, 0));
  EXPECT_TRUE(scene.warnings.empty());
  // Only the second component has a texture: its pigment, moved by neither transformation
  // (both come before it).
  ASSERT_EQ(b.textures.size(), 2u);
  EXPECT_FALSE(b.textures[0]);
  ASSERT_TRUE(b.textures[1]);
  EXPECT_NEAR(b.textures[1]->pigment.at({5, 0, 0}).rgb.r, 1, 1e-12);
  const auto moved = parse(
      "blob { sphere { 0, 1, 1 pigment { gradient x } translate 0.25 * x finish { ambient 0.5 } }\n"
      "  sphere { x, 1, 1 } pigment { rgb <0, 0, 1> } }");
  const auto& m = std::get<BlobDesc>(moved.objects[0].primitive);
  ASSERT_EQ(m.textures.size(), 1u);  // the untextured last component: beyond the end
  ASSERT_TRUE(m.textures[0]);
  // gradient x moved by 0.25: 0.5 at x = 0.75; the finish written after it is the component's.
  EXPECT_NEAR(m.textures[0]->pigment.at({0.75, 0, 0}).rgb.g, 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(m.textures[0]->finish.ambient.r, 0.5);
  EXPECT_TRUE(contains(parse_error("blob { threshold 0 sphere { 0, 1, 1 } }").what(), "threshold must be positive"));
  EXPECT_TRUE(contains(parse_error("blob { sphere { 0, -1, 1 } }").what(), "radius of a blob sphere must be positive"));
  EXPECT_TRUE(contains(parse_error("blob { cylinder { x, x, 1, 1 } }").what(), "two ends are the same point"));
  EXPECT_TRUE(contains(parse_error("blob { sphere { 0, 1, 1 bogus } }").what(), "a transformation, texture or '}' in the blob's sphere"));
}

// polygon { … }: sub-polygons closed by repeating their first point (the last closed by
// itself, with POV-Ray's warning), 2-D points with z = 0, at least three points; points off
// one plane are an error at the statement, points on one line a warning.
TEST(ParserShapes, Polygons) {
  auto scene = parse(
      "polygon { 10, <0, 0>, <4, 0>, <4, 4>, <0, 4>, <0, 0>, <1, 1>, <3, 1>, <3, 3>, <1, 3>, <1, 1> }\n"
      "polygon { 4 <0, 0, 1>, <1, 0, 1>, <1, 1, 1>, <0, 1, 1> pigment { rgb 1 } }");
  ASSERT_EQ(scene.objects.size(), 2u);
  const auto& frame = std::get<PolygonDesc>(scene.objects[0].primitive);
  ASSERT_EQ(frame.loops.size(), 2u);
  EXPECT_EQ(frame.loops[0].size(), 4u);
  EXPECT_EQ(frame.loops[1][0], Vec3(1, 1, 0));
  const auto& open = std::get<PolygonDesc>(scene.objects[1].primitive);
  ASSERT_EQ(open.loops.size(), 1u);
  EXPECT_EQ(open.loops[0].size(), 4u);
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_TRUE(contains(scene.warnings[0], "test.pov:2:11: warning: the polygon is not closed")) << scene.warnings[0];
  EXPECT_TRUE(contains(parse_error("polygon { 2, <0, 0>, <1, 0> }").what(), "at least 3"));
  EXPECT_TRUE(contains(parse_error("polygon { 3.5, <0, 0>, <1, 0>, <1, 1> }").what(), "whole number"));
}

// lathe { … }: linear, quadratic (between the second and the last point), cubic (between
// the second and the last-but-one point) and Bézier profiles; counts and point kinds are
// checked.
TEST(ParserShapes, Lathes) {
  auto scene = parse(
      "lathe { 3 <0, 0>, <1, 0>, <0, 1> }\n"
      "lathe { cubic_spline 5, <0, 0>, <1, 0>, <1, 1>, <0, 2>, <0, 3> sturm }\n"
      "lathe { bezier_spline 4, <0, 0>, <1, 0>, <1, 1>, <0, 1> }\n"
      "lathe { quadratic_spline 3, <0, 0>, <1, 0>, <0, 1> }");
  ASSERT_EQ(scene.objects.size(), 4u);
  EXPECT_EQ(std::get<LatheDesc>(scene.objects[0].primitive).segments.size(), 2u);
  EXPECT_EQ(std::get<LatheDesc>(scene.objects[1].primitive).segments.size(), 2u);
  EXPECT_EQ(std::get<LatheDesc>(scene.objects[2].primitive).segments.size(), 1u);
  EXPECT_EQ(std::get<LatheDesc>(scene.objects[3].primitive).segments.size(), 1u);
  EXPECT_TRUE(contains(parse_error("lathe { cubic_spline 3, <0, 0>, <1, 0>, <0, 1> }").what(), "at least 4"));
  EXPECT_TRUE(contains(parse_error("lathe { bezier_spline 5, <0, 0>, <1, 0>, <1, 1>, <0, 1>, <0, 2> }").what(),
                       "multiple of 4"));
  EXPECT_TRUE(contains(parse_error("lathe { 2, 1, 2 }").what(), "2-D vectors"));
}

// prism { … }: linear sub-prisms closed by repeating their first point (the last closed by
// itself, with POV-Ray's warning), Bézier segments of 4 points, quadratic and cubic splines
// with their control points, the sweep kinds, open.
TEST(ParserShapes, Prisms) {
  auto scene = parse(
      "prism { linear_spline 0, 1, 9, <0, 0>, <2, 0>, <2, 2>, <0, 0>, <1, 1>, <1.5, 1>, <1.5, 1.5>, <1, 1>, <3, 3> }\n"
      "prism { bezier_spline conic_sweep 0.2, 1, 4, <1, 0>, <1, 1>, <0, 1>, <1, 0> open }\n"
      "prism { quadratic_spline 0, 1, 5, <-1, 0>, <0, 0>, <1, 0>, <1, 1>, <0, 0> }\n"
      "prism { -1, 1, 3, <0, 0>, <1, 0>, <0, 1> }\n"
      "prism { -0.5, 0.5, 4 <-1, -0.3>, <1, 0>, <-1, 0.3>, <-1, -0.3> }\n"  // no comma after the count
      "prism { cubic_spline 0, 1, 14, <1, -1>, <0, 0>, <1, 0>, <0, 1>, <0, 0>, <1, 1>,\n"
      "                                <3, 2>, <2, 2>, <3, 2.5>, <3, 3>, <2, 2>, <3, 4>, <9, 9>, <8, 8> }");  // not closed
  ASSERT_EQ(scene.objects.size(), 6u);
  EXPECT_EQ(std::get<PrismDesc>(scene.objects[3].primitive).segments.size(), 3u);
  const auto& cubic = std::get<PrismDesc>(scene.objects[5].primitive);
  ASSERT_EQ(cubic.segments.size(), 6u);  // two sub-prisms of 3 pieces, each a Bézier
  EXPECT_EQ(cubic.segments[0].size(), 4u);
  const auto& linear = std::get<PrismDesc>(scene.objects[0].primitive);
  EXPECT_EQ(linear.segments.size(), 6u);  // two triangles; the lone <3, 3> encloses nothing
  EXPECT_FALSE(linear.conic);
  const auto& bezier = std::get<PrismDesc>(scene.objects[1].primitive);
  ASSERT_EQ(bezier.segments.size(), 1u);
  EXPECT_EQ(bezier.segments[0].size(), 4u);
  EXPECT_TRUE(bezier.conic);
  EXPECT_TRUE(bezier.open);
  EXPECT_EQ(std::get<PrismDesc>(scene.objects[2].primitive).segments.size(), 3u);  // closed by itself
  std::string all;
  for (const auto& w : scene.warnings) all += w + "\n";
  EXPECT_TRUE(contains(all, "the prism's last sub-prism is not closed")) << all;
  EXPECT_TRUE(contains(all, "the cubic_spline prism's sub-prism from point 14 does not close")) << all;
  EXPECT_TRUE(contains(parse_error("prism { quadratic_spline 0, 1, 4, <0, 0>, <1, 0>, <1, 1>, <2, 2> }").what(),
                       "enclose nothing"));  // never closed
  EXPECT_TRUE(contains(parse_error("prism { bezier_spline 0, 1, 3, <0, 0>, <1, 0>, <0, 1> }").what(), "multiple of 4"));
  EXPECT_TRUE(contains(parse_error("prism { 1, 1, 3, <0, 0>, <1, 0>, <0, 1> }").what(), "two heights must differ"));
  EXPECT_TRUE(contains(parse_error("prism { 0, 1, 3, 1, 2, 3 }").what(), "2-D vectors"));
}

// Quadratic and cubic spline prisms and quadratic lathes meet the points POV-Ray 3.7's
// trace() found on them (the prisms: rays at y = 0.5 towards <3, 0.5, 4> from 30 units out,
// every 5° — five of them here; the lathe: horizontal rays from −x, POV-Ray with `sturm`,
// whose default solver misses parts of this profile).
TEST(ParserShapes, SplinePrismsAndLathesMeetPovRaysTracePoints) {
  const std::string prisms =
      "#declare Q = prism { quadratic_spline 0, 1, 6, <1,-1>, <0,0>, <6,0>, <6,8>, <0,8>, <0,0> }\n"
      "#declare C = prism { cubic_spline 0, 1, 7, <1,-1>, <0,0>, <6,0>, <6,8>, <0,8>, <0,0>, <-1,1> }\n"
      "#macro Hit(O, Degrees) #local D = -<cos(radians(Degrees)), 0, sin(radians(Degrees))>;\n"
      "  trace(O, <3, 0.5, 4> - 30 * D, D) #end\n";
  const struct {
    int degrees;
    double qx, qz, cx, cz;
  } cases[] = {{0, 6.708203932, 4.0, 6.75, 4.0},
               {70, 4.768754770, 8.859613792, 4.734132570, 8.764490077},
               {145, -0.612475800, 6.529482787, -0.397123124, 6.378691219},
               {220, -0.287365606, 1.241572733, -0.058332809, 1.433754068},
               {295, 4.839162973, 0.055902276, 5.094488322, -0.491644702}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.degrees);
    const Vec3 q = eval_vector(prisms, fmt::format("Hit(Q, {})", c.degrees));
    EXPECT_NEAR(q.x, c.qx, 1e-8);
    EXPECT_NEAR(q.z, c.qz, 1e-8);
    const Vec3 k = eval_vector(prisms, fmt::format("Hit(C, {})", c.degrees));
    EXPECT_NEAR(k.x, c.cx, 1e-8);
    EXPECT_NEAR(k.z, c.cz, 1e-8);
  }
  const std::string lathe = "#declare L = lathe { quadratic_spline 5, <1,0>, <1.5,1>, <1,2>, <1.8,3.2>, <1.2,4> }\n";
  const std::pair<double, double> radii[] = {
      {1.22, 1.4758}, {1.77, 1.20355}, {2.32, 1.094817523}, {2.87, 1.468045431}, {3.145, 1.739623998}};
  for (const auto& [y, r] : radii) {
    SCOPED_TRACE(y);
    EXPECT_NEAR(eval_vector(lathe, fmt::format("trace(L, <-10, {}, 0>, x)", y)).x, -r, 1e-7);
  }
}

// sor { n, <r, y>, … [open] [sturm] }: POV-Ray's checks — at least 4 points, 2-D, radii not
// negative, the points the curve passes through rising (the first and last may lie anywhere).
TEST(ParserShapes, SurfacesOfRevolution) {
  const auto scene = parse("sor { 5 <0.3, 5>, <0.7, -0.8>, <0.5, 0>, <0.7, 0.8>, <0.3, -3> open sturm }");
  const auto& d = std::get<SorDesc>(scene.objects.at(0).primitive);
  ASSERT_EQ(d.points.size(), 5u);
  EXPECT_DOUBLE_EQ(d.points[1].r, 0.7);
  EXPECT_DOUBLE_EQ(d.points[1].y, -0.8);
  EXPECT_TRUE(d.open);
  EXPECT_TRUE(d.sturm);
  EXPECT_TRUE(contains(parse_error("sor { 3, <0, 0>, <1, 1>, <0, 2> }").what(), "at least 4"));
  EXPECT_TRUE(contains(parse_error("sor { 5, <0.3, -1>, <0.7, -0.8>, <0.5, -0.9>, <0.7, 0.8>, <0.3, 1> }").what(),
                       "a sor's points must rise"));
  EXPECT_TRUE(contains(parse_error("sor { 4, <0, 0>, <-1, 1>, <1, 2>, <0, 3> }").what(), "must not be negative"));
  EXPECT_TRUE(contains(parse_error("sor { 4, 0, 1, 2, 3 }").what(), "2-D vectors"));
}

// sphere_sweep { kind N, <c>, r, … [tolerance T] }: POV-Ray's minimum counts (2 linear, 4 for
// the splines), a fractional count truncated, commas optional, negative radii accepted.
TEST(ParserShapes, SphereSweeps) {
  const auto scene = parse(
      "sphere_sweep { b_spline 4.7, <0, 0, 0>, 0.5 <1, 0, 0> 0.25, <2, 1, 0>, -0.5, <3, 0, 0>, 1 tolerance 1e-4 "
      "pigment { rgb 1 } }\n"
      "sphere_sweep { linear_spline 2, <0, 0, 0>, 1, <1, 0, 0>, 1 scale 2 }");
  ASSERT_EQ(scene.objects.size(), 2u);
  const auto& d = std::get<SphereSweepDesc>(scene.objects[0].primitive);
  EXPECT_EQ(d.kind, SphereSweep::Kind::b_spline);
  ASSERT_EQ(d.spheres.size(), 4u);
  EXPECT_DOUBLE_EQ(d.spheres[1].radius, 0.25);
  EXPECT_DOUBLE_EQ(d.spheres[2].radius, -0.5);
  EXPECT_DOUBLE_EQ(d.spheres[2].centre.y, 1);
  EXPECT_DOUBLE_EQ(d.tolerance, 1e-4);
  EXPECT_TRUE(scene.warnings.empty());
  const auto error = parse_error("sphere_sweep { cubic_spline 3, <0, 0, 0>, 1, <1, 0, 0>, 1, <2, 0, 0>, 1 }");
  EXPECT_TRUE(contains(error.what(), "too few spheres for a cubic_spline sphere_sweep: 3 given, at least 4"))
      << error.what();
  EXPECT_TRUE(contains(parse_error("sphere_sweep { linear_spline 1, <0, 0, 0>, 1 }").what(), "at least 2"));
  EXPECT_TRUE(contains(parse_error("sphere_sweep { 2, <0, 0, 0>, 1, <1, 0, 0>, 1 }").what(),
                       "linear_spline, b_spline or cubic_spline"));
  EXPECT_TRUE(contains(parse_error("sphere_sweep { linear_spline 2, <0, 0, 0>, 1 }").what(), "expected"));
}

// ovus { bottom_radius, top_radius }: two floats, then the object modifiers.
TEST(ParserShapes, Ovus) {
  const auto scene = parse("ovus { 1, 0.6 pigment { rgb 1 } translate y }\novus { 0.5 2 }");
  ASSERT_EQ(scene.objects.size(), 2u);
  const auto& d = std::get<OvusDesc>(scene.objects[0].primitive);
  EXPECT_DOUBLE_EQ(d.bottom_radius, 1);
  EXPECT_DOUBLE_EQ(d.top_radius, 0.6);
  EXPECT_DOUBLE_EQ(std::get<OvusDesc>(scene.objects[1].primitive).top_radius, 2);
  EXPECT_TRUE(scene.warnings.empty());
}

// lemon { <base>, base_radius, <cap>, cap_radius, inner_radius [open] [sturm] } (POV-Ray 3.7.1).
TEST(ParserShapes, Lemon) {
  const auto scene = parse("lemon { <0, -1, 0>, 0.5, <0, 1, 0>, 0, 3 open sturm pigment { rgb 1 } }");
  ASSERT_EQ(scene.objects.size(), 1u);
  const auto& d = std::get<LemonDesc>(scene.objects[0].primitive);
  EXPECT_DOUBLE_EQ(d.base.y, -1);
  EXPECT_DOUBLE_EQ(d.base_radius, 0.5);
  EXPECT_DOUBLE_EQ(d.cap_radius, 0);
  EXPECT_DOUBLE_EQ(d.inner_radius, 3);
  EXPECT_TRUE(d.open);
  EXPECT_TRUE(scene.warnings.empty());
}

}  // namespace
}  // namespace solidray
