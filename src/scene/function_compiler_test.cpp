// Functions compiled for the render (parser_function_compiler.cpp) and the isosurface
// statement: a compiled program gives the values a parse-time call of the same function
// gives (those are POV-Ray's, tested in parser_language_test.cpp); internal functions give
// POV-Ray's values; what cannot be compiled drops the object with a warning.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "parser_test_support.hpp"
#include "scene/scene.hpp"

namespace solidray {
namespace {

double eval(const std::string& prelude, const std::string& expr) {
  const auto scene = parse(prelude + "\nsphere { 0, " + expr + " }");
  return std::get<SphereDesc>(scene.objects.at(0).primitive).radius;
}

// The isosurface's compiled function, from `function { body }` after the prelude.
std::shared_ptr<const FunctionProgram> compiled(const std::string& prelude, const std::string& body) {
  const auto scene = parse(prelude + "\nisosurface { function { " + body + " } }");
  return std::get<IsosurfaceDesc>(scene.objects.at(0).primitive).settings.function;
}

TEST(FunctionCompiler, GivesTheParseTimeValues) {
  const std::string prelude =
      "#declare A = 2;\n"
      "#declare V = <0.5, -2, 3>;\n"
      "#declare F = function(a, b) { a * b + 1 }\n"
      "#declare G = function { x * x + y * y + z * z }\n"
      "#declare H = function(x) { F(x, 2) + G(x, 0, 1) }\n"
      "#declare E = function(n) { select(n, -1, 0, 1) + 10 * select(n, 1, 2) }\n"
      "#declare Q = function(q) { A * q + V.y - V.z }\n"
      "#declare A = 5;\n"
      "#declare L = function(a, b) { (a < b) + 2 * (a <= b) + 4 * (a = b) + 8 * (a != b) + 16 * (a > b | a >= 3)"
      " + 32 * (a & !b) }\n"
      "#declare T = function(a) { a > 1 ? a * a : -a }\n"
      "#declare M = function(a, b) { max(a, b, 1) + min(a, 2 * b, 7) + mod(a, 3) + pow(b, 2) + atan2(a, b) }\n"
      "#declare U = function(a) { abs(a) + floor(a) + ceil(a) + int(a) + exp(a / 4) + ln(a * a + 1) + log(9 + a)"
      " + sin(a) + cos(a) + tan(a / 3) + degrees(a) + radians(a) + sinh(a / 3) + cosh(a / 3) + tanh(a) }\n"
      "#declare S = function(n) { sum(i, 1, n, i * i) + prod(j, 1, 4, j + n) }\n";
  struct Case {
    const char* call;  // at parse time
    const char* body;  // the same, compiled, with x, y, z bound below
    double x, y, z;
  };
  const Case cases[] = {
      {"F(3, 4)", "F(x, y)", 3, 4, 0},
      {"H(2)", "H(x)", 2, 0, 0},
      {"E(-5) + E(0) * 100 + E(5) * 10000", "E(x) + E(y) * 100 + E(z) * 10000", -5, 0, 5},
      {"Q(3)", "Q(x)", 3, 0, 0},
      {"L(1, 2)", "L(x, y)", 1, 2, 0},
      {"L(3, 3)", "L(x, y)", 3, 3, 0},
      {"L(4, 0)", "L(x, y)", 4, 0, 0},
      {"T(4) + T(-3)", "T(x) + T(y)", 4, -3, 0},
      {"M(5, -2)", "M(x, y)", 5, -2, 0},
      {"U(-1.3)", "U(x)", -1.3, 0, 0},
      {"U(2.7)", "U(x)", 2.7, 0, 0},
      {"G(1, 2, 3) + pi", "G(x, y, z) + pi", 1, 2, 3},
      {"-(2 - 5) * 3 / 4 + +1", "-(y - x) * z / 4 + +1", 5, 2, 3},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.call);
    const double expected = eval(prelude, c.call);
    const auto program = compiled(prelude, c.body);
    ASSERT_TRUE(program);
    EXPECT_DOUBLE_EQ((*program)(c.x, c.y, c.z), expected);
  }
  // Loops stop after FunctionProgram::max_loop_iterations in one evaluation.
  EXPECT_DOUBLE_EQ((*compiled(prelude, "sum(i, 1, 1e9, sum(j, 1, 1e9, 1))"))(0, 0, 0), 1e7);
  // sum() and prod() (evaluated only when compiled): 1 + 4 + 9 and 4·5·6·7.
  EXPECT_DOUBLE_EQ((*compiled(prelude, "S(x)"))(3, 0, 0), 14 + 840);
  // Constants fold, and a function named alone takes x, y, z.
  EXPECT_DOUBLE_EQ((*compiled(prelude, "G"))(1, 2, 3), 14);
  EXPECT_DOUBLE_EQ((*compiled(prelude, "u + 10 * v"))(1, 2, 3), 21);
}

// functions.inc's internal functions: the values POV-Ray 3.7 printed with #debug at these
// points (9 digits).
TEST(FunctionCompiler, InternalFunctionsGivePovRaysValues) {
  const std::string inc = "#include \"functions.inc\"\n";
  struct Case {
    const char* call;
    double povray;
  };
  const Case cases[] = {
      {"f_sphere(0.3, 0.4, 0.5, 0.7)", 0.007106781},
      {"f_torus(-1.2, 0.7, 0.1, 1.1, 0.3)", 0.407706996},
      {"f_r(0.05, -0.9, -0.6)", 1.082820391},
      {"f_th(0.05, -0.9, -0.6)", 3.058451422},
      {"f_ph(2, 1, -3)", 1.300246564},
      {"f_rounded_box(-1.2, 0.7, 0.1, 0.2, 0.8, 0.6, 0.4)", 0.470819393},
      {"f_rounded_box(2, 1, -3, 0.2, 0.8, 0.6, 0.4)", 2.987474490},
      {"f_ellipsoid(0.3, 0.4, 0.5, 1.5, 2, 0.5)", 0.951314880},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.call);
    EXPECT_NEAR(eval(inc, c.call), c.povray, 1e-9);
    // The same through a compiled body (the point passed as constants).
    EXPECT_NEAR((*compiled(inc, c.call))(0, 0, 0), c.povray, 1e-9);
  }
  // f_noise3d is solidray's noise: in [0, 1], as POV-Ray's.
  const auto noise = compiled(inc, "f_snoise3d(x, y, z)");
  for (int i = 0; i < 50; ++i) {
    const double v = (*noise)(0.37 * i, 0.11 * i, -0.23 * i);
    EXPECT_GE(v, -1);
    EXPECT_LE(v, 1);
  }
}

// Pattern functions give their pattern's value (list patterns their entry's number),
// pigment functions their pigment's colour, spline and transform functions their vectors,
// at parse time and compiled; the values are POV-Ray 3.7's (#debug).
TEST(FunctionCompiler, PatternAndPigmentFunctions) {
  const std::string prelude =
      "#declare P = function { pattern { checker } }\n"
      "#declare Q = function { pattern { gradient x } }\n"
      "#declare H = function { pattern { hexagon } }\n"
      "#declare C = function { pigment { rgb <0.2, 0.4, 0.6> } }\n"
      "#declare G = function { pigment { gradient x color_map { [0 rgb 0] [1 rgb <1, 0.5, 0>] } } }\n"
      "#declare S = function { spline { cubic_spline 0, <0,0,0>, 1, <1,2,0>, 3, <2,0,4>, 4, <5,1,1>, 6, <0,3,2> } }\n"
      "#declare T = function { transform { rotate <0, 90, 0> translate <1, 2, 3> } }\n"
      "#declare L = spline { linear_spline 0, <0, 1>, 2, <4, 5> }\n"
      "#declare F = function { spline { L } }\n";
  struct Case {
    const char* expr;
    double povray;
  };
  const Case cases[] = {
      {"P(0.5, 0.5, 0.5)", 0},    {"P(1.5, 0.5, 0.5)", 1},       {"Q(0.25, 0, 0)", 0.25},
      {"Q(1.25, 0, 0)", 0.25},    {"Q(-0.25, 0, 0)", 0.75},      {"H(0.5, 0, 1)", 1},
      {"H(2.1, 0, 0.3)", 2},      {"C(0, 0, 0).red", 0.2},       {"C(0, 0, 0).gray", 0.3634},
      {"C(0, 0, 0).green", 0.4},  {"G(0.5, 0, 0).green", 0.25},
      // Spline and transform functions, one component (POV-Ray: S(2) = <1.25, 1.125, 2.375>,
      // T(1, 0, 0) = <1, 2, 2>, F(1) = <2, 3>).
      {"S(2).x", 1.25},           {"S(2).y", 1.125},             {"S(2).z", 2.375},
      {"T(1, 0, 0).z", 2},        {"F(1).y", 3},                 {"S(2).y + T(2, 0, 0).z", 2.125},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.expr);
    EXPECT_NEAR(eval(prelude, c.expr), c.povray, 1e-4);
    EXPECT_NEAR((*compiled(prelude, c.expr))(0, 0, 0), c.povray, 1e-4);
  }
  // A pigment { function { … } }: the value wraps into [0, 1) through the colour map.
  const auto scene = parse("sphere { 0, 1 pigment { function { x * 2 } color_map { [0 rgb 0] [1 rgb 1] } } }");
  const Pigment& pigment = scene.objects.at(0).texture->pigment;
  ASSERT_EQ(pigment.kind, PatternKind::function);
  EXPECT_NEAR(pigment.at({0.1, 0, 0}).rgb.r, 0.2, 1e-4);
  EXPECT_NEAR(pigment.at({0.6, 0, 0}).rgb.r, 0.2, 1e-3);
  EXPECT_NEAR(pigment.at({-0.1, 0, 0}).rgb.r, 0.8, 1e-3);
  // A normal's function pattern is a value pattern (wrapped as the pigment's), its amount
  // read after it; no warning.
  const auto normal = parse("sphere { 0, 1 normal { function { x * y } 0.8 scale 0.3 } }");
  EXPECT_TRUE(normal.warnings.empty()) << normal.warnings.front();
  const Normal& n = normal.objects.at(0).texture->normal;
  ASSERT_EQ(n.kind, PatternKind::function);
  EXPECT_EQ(n.amount, 0.8);
  EXPECT_NEAR(n.value({0.3 * 2, 0.3 * 0.25, 0}), 0.5, 1e-12);  // (x/0.3)(y/0.3) = 2 · 0.25
  EXPECT_NEAR(n.value({0.3 * 3, 0.3 * 0.5, 0}), 1.5 - 1.00001, 1e-12);  // wrapped as POV-Ray does
  EXPECT_EQ(parse("sphere { 0, 1 normal { function { x } } }").objects.at(0).texture->normal.amount, 0.5);
  // A pigment function used whole in a compiled function is an error: it is a colour.
  InputError e = parse_error(prelude + "isosurface { function { C(x, y, z) } }");
  EXPECT_TRUE(contains(e.what(), "'C' gives a colour: a function needs one of its components")) << e.what();
  e = parse_error(prelude + "isosurface { function { F(x).z } }");
  EXPECT_TRUE(contains(e.what(), "a vector has no component '.z'")) << e.what();
}

// What POV-Ray 3.7 allows in a function's body, compiled and at parse time alike, with its
// values (#debug): x is u and y is v whatever the parameters are called, and a coordinate
// name that is no parameter is 0; spline, pigment and transform functions give one component
// through any of its names (.x .u .red, .y .v .green, .z .blue, .t .filter, .transmit,
// .gray); comparisons are exact, unlike the scene's (parser_language_test.cpp).
TEST(FunctionCompiler, CoordinateNamesComponentsAndExactComparisons) {
  const std::string prelude =
      "#declare F1 = function(x, y) { u * 10 + v }\n"
      "#declare F2 = function(u, v) { x * 10 + y }\n"
      "#declare F3 = function(y, x) { u * 10 + v }\n"
      "#declare F4 = function(a, x) { u }\n"
      "#declare F5 = function(a, b) { x + y + z + u + v + a }\n"
      "#declare Sp = spline { linear_spline 0, <1, 2, 3>, 1, <3, 4, 5> }\n"
      "#declare S = function { spline { Sp } }\n"
      "#declare F6 = function(x) { S(x).x + S(x).y * 10 + S(x).z * 100 }\n"
      "#declare F7 = function(x) { S(x).u + S(x).v * 10 }\n"
      "#declare P = function { pigment { rgbft <0.1, 0.2, 0.3, 0.4, 0.5> } }\n"
      "#declare F8 = function { P(x, y, z).red + P(x, y, z).green * 10 + P(x, y, z).blue * 100"
      " + P(x, y, z).filter * 1000 + P(x, y, z).transmit * 10000 }\n"
      "#declare F9 = function { P(x, y, z).x + P(x, y, z).y * 10 + P(x, y, z).z * 100 + P(x, y, z).t * 1000 }\n"
      "#declare T = function { transform { translate <1, 2, 3> } }\n"
      "#declare F10 = function { T(x, y, z).v }\n"
      "#declare Lathe = function(x, y) { S(u).x * sin(v) / 2 }\n"  // meshmaker.inc's p_Lathe
      "#declare EQ = function(a, b) { a = b }\n"
      "#declare NE = function(a, b) { a != b }\n"
      "#declare LE = function(a, b) { a <= b }\n"
      "#declare GE = function(a, b) { a >= b }\n";
  struct Case {
    const char* call;  // at parse time
    const char* body;  // compiled, with x, y, z bound below
    double x, y, z;
    double povray;
  };
  const Case cases[] = {
      {"F1(2, 3)", "F1(x, y)", 2, 3, 0, 23},
      {"F2(2, 3)", "F2(x, y)", 2, 3, 0, 23},
      {"F3(2, 3)", "F3(x, y)", 2, 3, 0, 32},
      {"F4(2, 3)", "F4(x, y)", 2, 3, 0, 3},
      {"F5(2, 3)", "F5(x, y)", 2, 3, 0, 2},
      {"F6(0.5)", "F6(x)", 0.5, 0, 0, 432},
      {"F7(0.5)", "F7(x)", 0.5, 0, 0, 32},
      {"F8(0, 0, 0)", "F8(x, y, z)", 0, 0, 0, 5432.1},
      {"F9(0, 0, 0)", "F9(x, y, z)", 0, 0, 0, 432.1},
      {"P(0, 0, 0).gray", "P(x, y, z).gray", 0, 0, 0, 0.1817},
      {"F10(1, 1, 1)", "F10(x, y, z)", 1, 1, 1, 3},
      {"Lathe(0.5, pi / 2)", "Lathe(x, y)", 0.5, std::numbers::pi / 2, 0, 1},
      {"EQ(1 - 0.5e-10, 1) + 10 * NE(1 - 0.5e-10, 1)", "EQ(x, y) + 10 * NE(x, y)", 1 - 0.5e-10, 1, 0, 10},
      {"LE(1 + 0.5e-10, 1) + 10 * GE(1 - 0.5e-10, 1)", "LE(x, y) + 10 * GE(z, y)", 1 + 0.5e-10, 1, 1 - 0.5e-10, 0},
      {"EQ(2, 2) + 10 * LE(2, 2) + 100 * GE(2, 2)", "EQ(x, x) + 10 * LE(x, x) + 100 * GE(x, x)", 2, 0, 0, 111},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.call);
    EXPECT_NEAR(eval(prelude, c.call), c.povray, 1e-4);
    const auto program = compiled(prelude, c.body);
    ASSERT_TRUE(program);
    EXPECT_NEAR((*program)(c.x, c.y, c.z), c.povray, 1e-4);
  }
  // A vector function without a component is an error in POV-Ray too ("Expected '.'").
  InputError e = parse_error(prelude + "#declare V = F1(S(0), 1);");
  EXPECT_TRUE(contains(e.what(), "expected a float argument of function 'F1' but found a vector")) << e.what();
  e = parse_error(prelude + "isosurface { function { S(x) } }");
  EXPECT_TRUE(contains(e.what(), "'S' gives a vector: a function needs one of its components")) << e.what();
}

TEST(FunctionCompiler, Errors) {
  InputError e = parse_error("isosurface { function { vlength(x) } }");
  EXPECT_TRUE(contains(e.what(), "'vlength' cannot be used in a function")) << e.what();
  e = parse_error("isosurface { function { x + Nowhere } }");
  EXPECT_TRUE(contains(e.what(), "Nowhere")) << e.what();
  EXPECT_EQ(e.loc().column, 29);
  e = parse_error("#declare V = <1, 2, 3>;\nisosurface { function { V * x } }");
  EXPECT_TRUE(contains(e.what(), "'V' is a vector: a function needs a float")) << e.what();
  e = parse_error("#declare F = function(a, b) { a }\nisosurface { function { F(x) } }");
  EXPECT_TRUE(contains(e.what(), "function 'F' takes 2 arguments but 1 was given")) << e.what();
  e = parse_error("#declare B = function(a) { a + Undefined }\nisosurface { function { B(x) } }");
  EXPECT_TRUE(contains(e.what(), "Undefined")) << e.what();
  EXPECT_EQ(e.loc().line, 1);  // in the body, where the identifier is
  e = parse_error("isosurface { function { x } accuracy 0 }");
  EXPECT_TRUE(contains(e.what(), "accuracy must be positive")) << e.what();
  e = parse_error("isosurface { function { x } contained_by { sphere { 0, -1 } } }");
  EXPECT_TRUE(contains(e.what(), "radius must be positive")) << e.what();
  // The evaluator recurses: a tree deeper than FunctionProgram::max_depth is refused.
  std::string deep = "x";
  for (int i = 0; i < 1200; ++i) deep += " + x";
  e = parse_error("isosurface { function { " + deep + " } }");
  EXPECT_TRUE(contains(e.what(), "nests more than 1000 operations deep")) << e.what();
  e = parse_error("isosurface { function { sin(x, y) } }");
  EXPECT_TRUE(contains(e.what(), "'sin' takes 1 argument(s), not 2")) << e.what();
}

// An internal function solidray lacks cannot be compiled yet: the isosurface is left out,
// with a warning, and the scene goes on.
TEST(FunctionCompiler, WhatCannotBeCompiledDropsTheObject) {
  const auto scene = parse(
      "#declare C = function { internal(999) }\n"
      "isosurface { function { C(x, y, z, 1, 1, 1, 1, 1) - 0.5 } pigment { rgb 1 } }\n"
      "isosurface { function { C(x, y, z, 1, 1, 1, 1, 1) } }\n"
      "sphere { 0, 1 }");
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<SphereDesc>(scene.objects[0].primitive));
  std::string all;
  for (const auto& w : scene.warnings) all += w + "\n";
  EXPECT_TRUE(contains(all, "cannot be compiled for the render yet; this isosurface is left out")) << all;
}

TEST(FunctionCompiler, IsosurfaceSettings) {
  const auto scene = parse(
      "isosurface { function { x * x + y * y + z * z } contained_by { sphere { <1, 2, 3>, 2 } }\n"
      "  threshold 0.5 accuracy 0.01 max_gradient 4 open max_trace 3 pigment { rgb 1 } }\n"
      "isosurface { function { x } contained_by { box { <1, 1, 1>, <-1, -2, -3> } } evaluate 2, 1.5, 0.7\n"
      "  all_intersections }");
  ASSERT_EQ(scene.objects.size(), 2u);
  const auto& a = std::get<IsosurfaceDesc>(scene.objects[0].primitive).settings;
  EXPECT_TRUE(a.sphere_container);
  EXPECT_EQ(a.centre, Vec3(1, 2, 3));
  EXPECT_DOUBLE_EQ(a.radius, 2);
  EXPECT_DOUBLE_EQ(a.threshold, 0.5);
  EXPECT_DOUBLE_EQ(a.accuracy, 0.01);
  EXPECT_DOUBLE_EQ(a.max_gradient, 4);
  EXPECT_TRUE(a.open);
  const auto& b = std::get<IsosurfaceDesc>(scene.objects[1].primitive).settings;
  EXPECT_FALSE(b.sphere_container);
  EXPECT_EQ(b.box_lo, Vec3(1, 1, 1));  // as written; the shape orders the corners
  EXPECT_DOUBLE_EQ(b.max_gradient, 3);
  EXPECT_FALSE(b.open);
  std::string all;
  for (const auto& w : scene.warnings) all += w + "\n";
  EXPECT_TRUE(contains(all, "'evaluate' is approximated")) << all;
}

// parametric { … }: three functions of u and v (x and y inside them), the range, the
// container and POV-Ray's tuning items, in any order; bad input is an error at its place.
TEST(FunctionCompiler, ParametricSettings) {
  const auto scene = parse(
      "parametric { function { u * 2 } function { v + x } function { y } <0, -1>, <3, 1>\n"
      "  contained_by { sphere { <1, 0, 0>, 3 } } max_gradient 5 accuracy 0.01 precompute 12, x, y, z pigment { rgb 1 } }\n"
      "parametric { function { u }, function { v }, function { 0 } <0, 0>, <1, 1> }");
  ASSERT_EQ(scene.objects.size(), 2u);
  EXPECT_TRUE(scene.warnings.empty());
  const auto& a = std::get<CopyOnWrite<ParametricDesc>>(scene.objects[0].primitive)->settings;
  EXPECT_EQ((*a.functions[0])(1.5, 0.25, 0), 3.0);
  EXPECT_EQ((*a.functions[1])(1.5, 0.25, 0), 1.75);  // v + x = v + u
  EXPECT_EQ((*a.functions[2])(1.5, 0.25, 0), 0.25);  // y = v
  EXPECT_EQ(a.u1, 0);
  EXPECT_EQ(a.v1, -1);
  EXPECT_EQ(a.u2, 3);
  EXPECT_EQ(a.v2, 1);
  EXPECT_TRUE(a.sphere_container);
  EXPECT_EQ(a.centre, Vec3(1, 0, 0));
  EXPECT_DOUBLE_EQ(a.radius, 3);
  EXPECT_DOUBLE_EQ(a.max_gradient, 5);
  EXPECT_DOUBLE_EQ(a.accuracy, 0.01);
  const auto& b = std::get<CopyOnWrite<ParametricDesc>>(scene.objects[1].primitive)->settings;
  EXPECT_FALSE(b.sphere_container);
  EXPECT_EQ(b.box_lo, Vec3(-1, -1, -1));  // POV-Ray's default container
  auto error_of = [](const std::string& text) {
    try {
      parse(text);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string f3 = "function { u } function { v } function { 0 } ";
  EXPECT_TRUE(contains(error_of("parametric { " + f3 + "<1, 0>, <1, 1> }"), "range <1, 0>, <1, 1> is empty"));
  EXPECT_TRUE(contains(error_of("parametric { function { u } function { v } <0, 0>, <1, 1> }"), "(3 of 3)"));
  EXPECT_TRUE(contains(error_of("parametric { " + f3 + "<0, 0>, <1, 1> accuracy 0 }"), "accuracy must be positive"));
  EXPECT_TRUE(contains(error_of("parametric { " + f3 + "<0, 0>, <1, 1> precompute 30 x }"), "depth must be 0 to 20"));
}

// In CSG an isosurface is a solid like any other: a sphere minus the isosurface of a
// cylinder is the sphere minus the cylinder (POV-Ray itself shades the isosurface's hole
// walls differently — it finds a shadow ray's own start inside an isosurface; research note
// in docs/scene-language.md).
TEST(FunctionCompiler, IsosurfacesCutLikeTheirPrimitive) {
  const std::string common = "#include \"functions.inc\"\ndifference { sphere { 0, 0.6 } ";
  const Scene iso =
      build_scene(parse(common + "isosurface { function { f_r(x, 0, z) - 0.3 } contained_by { box { -1, 1 } } } }"));
  const Scene exact = build_scene(parse(common + "cylinder { -y, y, 0.3 } }"));
  constexpr double inf = std::numeric_limits<double>::infinity();
  int hits = 0;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) {
      const Ray ray{{-0.7 + 0.035 * i, 2, -0.7 + 0.035 * j}, {0.1, -1, 0.2}};
      const auto a = iso.accel->closest_hit(ray, 0, inf), b = exact.accel->closest_hit(ray, 0, inf);
      ASSERT_EQ(a.has_value(), b.has_value()) << i << " " << j;
      if (!a) continue;
      ++hits;
      EXPECT_NEAR(a->t, b->t, 1e-8);
    }
  EXPECT_GT(hits, 300);
}

}  // namespace
}  // namespace solidray
