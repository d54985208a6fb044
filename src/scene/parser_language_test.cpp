// The scene language beyond the first slice: POV-Ray's random numbers, arrays, string
// functions, the standard include files and the deferral of their warnings.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/error.hpp"
#include "scene/parser.hpp"
#include "scene/parser_test_support.hpp"
#include "scene/source_reader.hpp"

namespace solidray {
namespace {

namespace fs = std::filesystem;

// A float through a sphere radius.
double eval(const std::string& prelude, const std::string& expr) {
  const auto scene = parse(prelude + "\nsphere { 0, " + expr + " }");
  return std::get<SphereDesc>(scene.objects.at(0).primitive).radius;
}

// A string, through the message of #error.
std::string eval_string(const std::string& prelude, const std::string& expr) {
  return parse_error(prelude + "\n#error " + expr).what();
}

// ---- rand / seed ---------------------------------------------------------------------------

// The digits POV-Ray 3.7.0.10 (Debian 12) printed with str(rand(S), 0, 10) for these seeds.
TEST(ParserRandom, SequencesEqualPovRays) {
  struct Case {
    const char* seed;
    std::vector<double> values;
  };
  const Case cases[] = {
      {"0", {0.0000028743, 0.4665636845, 0.2490702288}},
      {"12345", {0.4665636845, 0.2490702288, 0.9658760421, 0.6365040330}},
      {"-7", {0.0460728682, 0.3226610886}},
      {"3.7", {0.2659728770, 0.5282362256}},  // the seed is truncated to an integer
      {"3e9", {0.5000028744}},                // beyond a 32-bit int: POV-Ray (on x86) gets 0x80000000
      {"-2147483648", {0.5000028744}},
  };
  for (const auto& c : cases) {
    std::string prelude = std::string("#declare S = seed(") + c.seed + ");\n";
    for (std::size_t i = 0; i < c.values.size(); ++i) prelude += fmt::format("#declare R{} = rand(S);\n", i);
    for (std::size_t i = 0; i < c.values.size(); ++i)
      EXPECT_NEAR(eval(prelude, fmt::format("R{}", i)), c.values[i], 6e-11) << "seed " << c.seed << " #" << i;
    // And through str(), digit for digit.
    EXPECT_EQ(eval_string(std::string("#declare S = seed(") + c.seed + ");", "str(rand(S), 0, 10)"),
              fmt::format("{:.10f}", c.values[0]));
  }
}

TEST(ParserRandom, StreamsAreIndependentAndCopiesShareState) {
  // POV-Ray: a copy of a stream identifier draws from the same stream.
  EXPECT_NEAR(eval("#declare S = seed(0); #declare T = S; #declare A = rand(S);", "rand(T)"), 0.4665636845, 6e-11);
  EXPECT_NEAR(eval("#declare S = seed(0); #declare U = seed(0); #declare A = rand(S);", "rand(U)"), 0.0000028743,
              6e-11);
  const InputError e = parse_error("#declare S = seed(1);\nsphere { 0, rand(S + 5) }");
  EXPECT_TRUE(contains(e.what(), "not a random stream")) << e.what();
  EXPECT_EQ(e.loc().line, 2u);
  EXPECT_EQ(e.loc().column, 18u);
}

// ---- arrays ------------------------------------------------------------------------------

TEST(ParserArrays, InitialisersElementsAndDimensions) {
  const std::string prelude = R"(
    #declare A = array[3] { 1, 2, 3 }
    #declare M = array[2][3] { { 1, 2, 3 }, { 4, 5, 6 }, }
    #declare E = array[4];
    #declare E[2] = 7;
    #declare V = array[2] { <1, 2, 3>, x }
    #declare I = 1;)";
  EXPECT_EQ(eval(prelude, "A[0] + A[2]"), 4);
  EXPECT_EQ(eval(prelude, "M[1][2] + M[0][1] * 10"), 26);
  EXPECT_EQ(eval(prelude, "M[I][I + 1]"), 6);
  EXPECT_EQ(eval(prelude, "E[2]"), 7);
  EXPECT_EQ(eval(prelude, "V[0].y + V[1].x"), 3);
  EXPECT_EQ(eval(prelude, "dimensions(M) * 10 + dimensions(A)"), 21);
  EXPECT_EQ(eval(prelude, "dimension_size(M, 1) * 10 + dimension_size(M, 2)"), 23);
  EXPECT_EQ(eval(prelude, "A[2.9]"), 3);  // indices are truncated
  EXPECT_EQ(eval(prelude, "(defined(E[2]) ? 1 : 0) + (defined(E[1]) ? 10 : 0)"), 1);
  EXPECT_EQ(eval(prelude + "\n#ifdef (E[1]) #declare R = 1; #else #declare R = 2; #end", "R"), 2);
}

TEST(ParserArrays, ElementsInLoopsAndOfEveryType) {
  const auto scene = parse(R"(
    #declare Objects = array[3] { sphere { 0, 1 }, box { 0, 1 }, sphere { x, 2 } }
    #declare Textures = array[2] { texture { pigment { rgb <1, 0, 0> } }, texture { pigment { rgb <0, 0, 1> } } }
    #declare Names = array[2] { "a", "bc" }
    #declare Sizes = array[3];
    #for (I, 0, 2) #declare Sizes[I] = I * 2; #end
    #for (I, 0, 2)
      object { Objects[I] texture { Textures[mod(I, 2)] } translate Sizes[I] * y }
    #end
    #if (strlen(concat(Names[1], Names[0])) != 3) #error "strings" #end)");
  ASSERT_EQ(scene.objects.size(), 3u);
  EXPECT_EQ(scene.objects[2].texture->pigment.colors[0].rgb, Color(1, 0, 0));
  EXPECT_EQ(scene.objects[1].texture->pigment.colors[0].rgb, Color(0, 0, 1));
  EXPECT_NEAR(scene.objects[2].world_from_object.point({0, 0, 0}).y, 4, 1e-12);
}

TEST(ParserArrays, CopiesAreValuesAndMacrosTakeThemByReference) {
  const std::string prelude = R"(
    #declare A = array[2] { 1, 2 }
    #declare B = A;
    #declare B[0] = 9;
    #macro Set(Arr, N) #declare Arr[1] = N; #end
    Set(A, 7))";
  EXPECT_EQ(eval(prelude, "A[0]"), 1);
  EXPECT_EQ(eval(prelude, "B[0]"), 9);
  EXPECT_EQ(eval(prelude, "A[1]"), 7);
  EXPECT_EQ(eval(prelude, "B[1]"), 2);
}

TEST(ParserArrays, ErrorsNameThePlace) {
  struct Case {
    const char* text;
    unsigned line, column;
    const char* message;
  };
  const Case cases[] = {
      {"#declare A = array[3];\nsphere { 0, A[1] }", 2, 13, "array element A[1] is used before it is given a value"},
      {"#declare A = array[3];\n#declare A[3] = 1;", 2, 12, "index 3 is out of range for 'A'"},
      {"#declare A = array[2] { 1, 2 }\nsphere { 0, A[-1] }", 2, 15, "index -1 is out of range"},
      {"#declare A = array[2][2];\nsphere { 0, A[1] }", 2, 18, "'A' has 2 dimensions"},
      {"#declare A = array[3] { 1, 2 }", 1, 30, "the array initialiser has 2 elements where dimension 1 has size 3"},
      {"#declare A = array[1] { 1, 2 }", 1, 28, "more than 1 element"},
      {"#declare A = array[2] { 1, \"s\" }", 1, 28, "an array of floats: it cannot hold a string"},
      {"#declare A = array[2];\n#declare A[0] = 1;\n#declare A[1] = \"s\";", 3, 10, "A[1] is an array of floats"},
      {"#declare N = 1;\n#declare N[0] = 1;", 2, 10, "'N' is a float, not an array"},
      {"#declare A = array[0];", 1, 20, "an array size must be at least 1"},
      // A size beyond int's range is refused before it is converted (the fuzzer's UBSan find).
      {"#declare A = array[3e75][3];", 1, 20, "more than 10000000 elements"},
      {"#declare A = array[20000][20000];", 1, 27, "more than 10000000 elements"},
      // 86.7 million elements (5.5 GB): the fuzzer's out-of-memory find.
      {"#declare Grid = array[28888888][3]", 1, 23, "more than 10000000 elements"},
      {"#declare A = array[2] { 1, 2 }\nsphere { 0, dimension_size(A, 2) }", 2, 31, "the array has 1 dimension, not 2"},
  };
  for (const auto& c : cases) {
    const InputError e = parse_error(c.text);
    EXPECT_TRUE(contains(e.what(), c.message)) << c.text << "\n -> " << e.what();
    EXPECT_EQ(e.loc().line, c.line) << c.text;
    EXPECT_EQ(e.loc().column, c.column) << c.text;
  }
}

// ---- strings and other functions -----------------------------------------------------------

TEST(ParserStrings, FunctionsMatchPovRay) {
  // Each expected string is what POV-Ray 3.7 printed for the same expression.
  const std::pair<const char*, const char*> cases[] = {
      {"str(3.14159, 8, 2)", "    3.14"},
      {"str(3.14159, -8, 2)", "00003.14"},
      {"str(2, 0, -1)", "2.000000"},
      {"str(-2.5, -8, 3)", "-002.500"},
      {"str(1.5, 0, 0)", "2"},
      {"str(123.456, 5, 1)", "123.5"},
      {"str(0.000012345, 0, -1)", "0.000012"},
      {"vstr(3, <1, 2, 3>, \", \", 0, 1)", "1.0, 2.0, 3.0"},
      {"vstr(2, <1, 2>, \",\", 0, -1)", "1.000000,2.000000"},
      {"substr(\"hello\", 2, 3)", "ell"},
      {"strupr(\"abc\")", "ABC"},
      {"strlwr(\"AbC\")", "abc"},
      {"chr(65)", "A"},
      {"concat(\"a\", \"b\", str(asc(\"A\"), 0, 0))", "ab65"},
      {"str(val(\"12.5e1\"), 0, 3)", "125.000"},
      {"str(strcmp(\"a\", \"b\"), 0, 0)", "-1"},
      {"str(bitwise_and(12, 10), 0, 0)", "8"},
      {"str(bitwise_or(12, 10), 0, 0)", "14"},
      {"str(bitwise_xor(12, 10), 0, 0)", "6"},
      {"str(mod(-7, 3), 0, 3)", "-1.000"},
      {"str(div(-7, 2), 0, 3)", "-3.000"},
      {"str(strlen(\"two\nlines\"), 0, 0)", "9"},  // a string may run over lines
  };
  for (const auto& [expr, expected] : cases) EXPECT_EQ(eval_string("", expr), expected) << expr;
  EXPECT_EQ(eval("", "file_exists(\"colors.inc\") + 2 * file_exists(\"no such file.inc\")"),
            fs::is_directory("/usr/share/povray-3.7/include") ? 1 : 0);
}

TEST(ParserStrings, MacroParameterCommasAreOptional) {
  // shapes3.inc writes both forms.
  EXPECT_EQ(eval("#macro F(A B, C,) (A + B * C) #end", "F(1, 2, 3)"), 7);
}

// A macro's arguments need no commas between them (POV-Ray's incdemo/shapes.pov relies on it
// after an object argument); each value ends where the next cannot continue it.
TEST(ParserStrings, MacroArgumentCommasAreOptional) {
  EXPECT_DOUBLE_EQ(eval("#macro M(a, b) b #end", "M(1 2)"), 2);
  EXPECT_DOUBLE_EQ(eval("#macro M(a, b) b #end", "M(sphere { 0, 1 } -2) + 3"), 1);
  EXPECT_DOUBLE_EQ(eval("#macro M(a, b) b #end", "M(\"s\" 3)"), 3);
  EXPECT_DOUBLE_EQ(eval("#macro M(a, b) b #end", "M(<1, 2, 3> 3)"), 3);
  // `1 -2` is one argument, 1 − 2, as in POV-Ray.
  EXPECT_TRUE(contains(parse_error("#macro M(a, b) b #end #declare A = M(1 -2);").what(), "takes 2 arguments but 1"));
  EXPECT_TRUE(contains(parse_error("#macro M(a) a #end #declare A = M(1 };").what(), "expected ')'"));
  // A comma may follow the last argument (POV-Ray 3.7: M(1, 2,) is 12); it stands for no
  // argument of its own.
  EXPECT_DOUBLE_EQ(eval("#macro M(a, b) (a * 10 + b) #end", "M(1, 2,)"), 12);
  EXPECT_DOUBLE_EQ(eval("#declare X = 3; #declare Y = 4; #macro M(a, b) (a * 10 + b) #end", "M(X, Y , )"), 34);
  EXPECT_TRUE(contains(parse_error("#macro M(a, b) b #end #declare A = M(1,);").what(), "takes 2 arguments but 1"));
}

// After a float, vector or colour declaration POV-Ray 3.7 reads up to two semicolons, so a
// macro whose body ends in `value;` can be called as `#local P = M();` (meshmaker.inc's
// FindPoint), inside an object too; a third, or a second after a string, is an error.
TEST(ParserExamples, ANumericDeclarationTakesUpToTwoSemicolons) {
  EXPECT_DOUBLE_EQ(eval("#declare A = 1;; #local V = <1, 2, 3>;;", "A + V.z"), 4);
  EXPECT_DOUBLE_EQ(eval("#macro M() 5; #end #declare A = M();", "A"), 5);
  EXPECT_DOUBLE_EQ(eval("#declare R = array[2]; #declare R[0] = 2;;", "R[0]"), 2);
  const auto scene = parse("#macro M() 5; #end\nobject { #local A = M(); sphere { 0, A } }");
  EXPECT_DOUBLE_EQ(std::get<SphereDesc>(scene.objects.at(0).primitive).radius, 5);
  EXPECT_TRUE(contains(parse_error("#declare A = 1;;; sphere { 0, 1 }").what(), "but found ';'"));
  EXPECT_TRUE(contains(parse_error("#declare S = \"a\";; sphere { 0, 1 }").what(), "but found ';'"));
}

// Looking for a declaration's optional ';' must not run the directive after it: each
// statement ran inside the one before, one level of calls deeper per statement, and a loop
// of 300,000 declarations overflowed the stack (a crash in the Release build; under
// AddressSanitizer 100,000 did, in a meshmaker.inc loop). Declarations without ';' and a
// macro call after one keep working.
TEST(ParserExamples, LongRunsOfDeclarationsDoNotNest) {
  EXPECT_DOUBLE_EQ(eval("#declare I = 0; #while (I < 300000) #declare I = I + 1; #end", "I"), 300000);
  EXPECT_DOUBLE_EQ(eval("#declare I = 0; #while (I < 1000) #declare I = I + 1 #declare J = I #end", "J"), 1000);
  EXPECT_DOUBLE_EQ(eval("#macro Twice(X) #declare T = 2 * X; #end #declare A = 3; Twice(A)", "T"), 6);
  EXPECT_DOUBLE_EQ(eval("#declare R = array[1]; #declare R[0] = 0; #while (R[0] < 300000) #declare R[0] = R[0] + 1; #end",
                        "R[0]"),
                   300000);
}

TEST(ParserDefault, ChangesTheTextureLaterObjectsStartFrom) {
  const auto scene = parse(R"(
    sphere { 0, 1 pigment { rgb 1 } }
    #default { finish { ambient 0.3 phong 0.7 } pigment { rgb <0, 1, 0> } }
    sphere { 0, 1 pigment { rgb <1, 0, 0> } }
    sphere { 0, 1 translate x }
    #declare T = texture { pigment { rgb 0.5 } }
    sphere { 0, 1 texture { T } }
    #default { texture { finish { phong 0.2 } } })");
  ASSERT_EQ(scene.objects.size(), 4u);
  EXPECT_EQ(scene.objects[0].texture->finish.phong, 0);
  EXPECT_EQ(scene.objects[1].texture->finish.phong, 0.7);
  EXPECT_EQ(scene.objects[1].texture->pigment.colors[0].rgb, Color(1, 0, 0));
  EXPECT_EQ(scene.objects[3].texture->finish.phong, 0.7);  // a declared texture starts from it too
  EXPECT_EQ(scene.objects[3].texture->finish.ambient, Color(0.3));
  EXPECT_TRUE(scene.warnings.empty()) << scene.warnings.at(0);
  // The next parse starts from POV-Ray's default again.
  EXPECT_EQ(parse("sphere { 0, 1 pigment { rgb 1 } }").objects[0].texture->finish.phong, 0);
}

// POV-Ray 3.7 gives an object without a texture the #default in force where the object is
// added to the scene, not where it was declared (checked with POV-Ray: a sphere declared
// under a white default and used under a red one is red); CSG children without a texture
// take their parent's. These objects had been left with the stock black pigment.
TEST(ParserDefault, ObjectsWithoutATextureTakeTheDefaultWhereTheyAreUsed) {
  const auto scene = parse(R"(
    sphere { 0, 1 }
    #default { pigment { rgb 1 } finish { phong 0.4 } }
    sphere { 0, 1 }
    #declare S = sphere { 0, 1 }
    #declare U = union { sphere { 0, 1 } sphere { 0, 1 pigment { rgb <0, 0, 1> } } }
    #default { pigment { rgb <1, 0, 0> } }
    object { S }
    object { U })");
  ASSERT_EQ(scene.objects.size(), 4u);
  EXPECT_FALSE(scene.objects[0].texture);  // before any #default: the stock texture
  ASSERT_TRUE(scene.objects[1].texture);
  EXPECT_EQ(scene.objects[1].texture->pigment.colors[0].rgb, Color(1));
  EXPECT_EQ(scene.objects[1].texture->finish.phong, 0.4);
  ASSERT_TRUE(scene.objects[2].texture);
  EXPECT_EQ(scene.objects[2].texture->pigment.colors[0].rgb, Color(1, 0, 0));
  EXPECT_EQ(scene.objects[2].texture->finish.phong, 0.4);  // #default keeps what it does not change
  ASSERT_TRUE(scene.objects[3].texture);  // the union's, which its untextured child inherits
  EXPECT_EQ(scene.objects[3].texture->pigment.colors[0].rgb, Color(1, 0, 0));
  // The untextured objects share one texture.
  EXPECT_TRUE(scene.objects[2].texture.shares_with(scene.objects[3].texture));
}

// ---- the standard include files ----------------------------------------------------------

constexpr const char* standard_includes = "/usr/share/povray-3.7/include";

TEST(ParserStandardIncludes, EachParsesWithoutErrorsOrWarnings) {
  if (!fs::is_directory(standard_includes)) GTEST_SKIP() << standard_includes << " is not installed";
  // shapes2.inc uses shapes.inc, and stones1.inc uses colors.inc, without including them;
  // POV-Ray fails on them alone as well.
  const std::pair<const char*, const char*> files[] = {
      {"colors.inc", ""},
      {"shapes.inc", ""},
      {"shapes2.inc", "shapes.inc"},
      {"shapes3.inc", ""},
      {"textures.inc", ""},
      {"finish.inc", ""},
      {"metals.inc", ""},
      {"glass.inc", ""},
      {"golds.inc", ""},
      {"woods.inc", ""},
      {"stones.inc", "colors.inc"},
      {"skies.inc", "colors.inc"},  // its cloud colour maps use Clear, as POV-Ray also requires
      {"math.inc", ""},
      {"transforms.inc", ""},
      {"functions.inc", ""},
      {"consts.inc", ""},
      {"strings.inc", ""},
      {"arrays.inc", ""},
      {"rand.inc", ""},
      {"stdinc.inc", ""},
  };
  for (const auto& [file, needs] : files) {
    std::string text = "#version 3.7;\nglobal_settings { assumed_gamma 1 }\n";
    if (*needs) text += fmt::format("#include \"{}\"\n", needs);
    text += fmt::format("#include \"{}\"\n", file);
    try {
      const auto scene = parse(text);
      // What they declare but solidray cannot draw is warned about only where it is used.
      EXPECT_TRUE(scene.warnings.empty()) << file << ": " << scene.warnings.at(0);
    } catch (const InputError& e) {
      ADD_FAILURE() << file << ": " << format_error(e);
    }
  }
}

TEST(ParserStandardIncludes, RandIncAndArraysIncMacrosGivePovRaysNumbers) {
  if (!fs::is_directory(standard_includes)) GTEST_SKIP() << standard_includes << " is not installed";
  // POV-Ray 3.7 printed these lines for the same scene.
  const std::string prelude = R"(#version 3.7;
#include "arrays.inc"
#include "rand.inc"
#include "strings.inc"
#declare S = seed(7);
#declare A = array[6];
#for (I, 0, 5) #declare A[I] = RRand(0, 10, S); #end
Sort_Array(A)
#declare Out = "";
#for (I, 0, 5) #declare Out = concat(Out, str(A[I], 0, 6), " "); #end
#declare V = VRand_In_Sphere(S);
#declare Out = concat(Out, "| ", vstr(3, V, ",", 0, 6));
#declare Out = concat(Out, " | ", vstr(3, VRand_On_Sphere(S), ",", 0, 6), " ", str(Rand_Normal(0, 1, S), 0, 6),
                      " ", str(Rand_Gauss(0, 1, S), 0, 6));
#declare Out = concat(Out, " | ", Str(3.25), " ", VStr(<1, 2, 3>), " ", CRGBStr(<0.1, 0.2, 0.3>, 0, 2));)";
  EXPECT_EQ(eval_string(prelude, "Out"),
            "0.348671 1.668521 3.829758 6.104663 7.393466 9.539329 | 0.189713,-0.563139,0.511525 | "
            "0.158257,-0.539496,-0.826982 1.038388 -2.990199 | 3.250000 <1.000000,2.000000,3.000000> "
            "color rgb <   0.10, 0.20, 0.30>");
}

TEST(ParserStandardIncludes, GlassIncDispersion) {
  if (!fs::is_directory(standard_includes)) GTEST_SKIP() << standard_includes << " is not installed";
  const auto scene = parse(R"(#version 3.7;
global_settings { assumed_gamma 1 }
#include "glass.inc"
sphere { 0, 1 interior { I_Glass_Dispersion1 } }
sphere { 0, 1 interior { I_Glass_Dispersion2 dispersion_samples 12 } })");
  EXPECT_TRUE(scene.warnings.empty()) << scene.warnings[0];
  ASSERT_EQ(scene.objects.size(), 2u);
  EXPECT_DOUBLE_EQ(scene.objects[0].interior->ior, 1.5);
  EXPECT_DOUBLE_EQ(scene.objects[0].interior->dispersion, 1.02);
  EXPECT_EQ(scene.objects[0].interior->dispersion_samples, 7);
  EXPECT_DOUBLE_EQ(scene.objects[1].interior->dispersion, 1.15);
  EXPECT_EQ(scene.objects[1].interior->dispersion_samples, 12);
}

TEST(ParserStandardIncludes, MisspeltColourNamesGetSuggestions) {
  if (!fs::is_directory(standard_includes)) GTEST_SKIP() << standard_includes << " is not installed";
  const InputError e = parse_error("#include \"colors.inc\"\nsphere { 0, 1 pigment { MediumAquamarin } }");
  EXPECT_TRUE(contains(e.what(), "did you mean 'MediumAquamarine'?")) << e.what();
}


// ---- what the povray-examples scenes need (tests/povray_examples.sh) -------------------------

// A #declare without ';' ends where the next directive or macro call starts: the value is
// stored before that runs (POV-Ray's portfolio scenes rely on it).
TEST(ParserExamples, DeclareWithoutSemicolonIsStoredBeforeTheNextDirective) {
  EXPECT_DOUBLE_EQ(eval("#declare A = 2\n#declare B = A + 1\n#declare C = 3", "B"), 3);
  EXPECT_EQ(eval_string("#declare S = \"ab\"\n#macro M(X) concat(X, S) #end\n#declare T = \"\"\n#declare U = M(\"c\")",
                        "U"),
            "cab");
  // An array element likewise, in a loop that redeclares the array.
  EXPECT_DOUBLE_EQ(eval("#declare I = 0;\n#while (I < 2)\n#local A = array[2]\n#local A[I] = I + 1\n"
                        "#declare R = A[I]\n#declare I = I + 1;\n#end",
                        "R"),
                   2);
  // A macro's value is computed before its #end closes the macro's scope.
  EXPECT_DOUBLE_EQ(eval("#macro Two() #local T = 2; T #end\n#macro F() #local V = Two() V #end", "F()"), 2);
}

// parse_expression returns a lone number at once when a plain , ) } ] or ; follows it; any
// other next token — an operator, a directive, a macro call, the end of a macro body or of
// an include file — must still be read by the full expression grammar.
TEST(ParserExpressions, LoneNumbersAndWhatMayFollowThem) {
  EXPECT_DOUBLE_EQ(eval("", "mod(7, 3)"), 1);
  EXPECT_DOUBLE_EQ(eval("", "max(1, 2, 3)"), 3);
  EXPECT_DOUBLE_EQ(eval("#declare A = array[3] {4, 5, 6};", "A[1]"), 5);
  EXPECT_DOUBLE_EQ(eval("#declare A = 2;", "A"), 2);
  EXPECT_DOUBLE_EQ(eval("", "2 + 3"), 5);
  EXPECT_DOUBLE_EQ(eval("", "2 * 3 - 1"), 5);
  EXPECT_DOUBLE_EQ(eval("", "(2 > 1) + (1 < 2)"), 2);
  EXPECT_DOUBLE_EQ(eval("", "1 ? 4 : 5"), 4);
  EXPECT_DOUBLE_EQ(eval("", "0 | 1"), 1);
  EXPECT_DOUBLE_EQ(eval("", "1 = 1"), 1);
  EXPECT_DOUBLE_EQ(eval("#declare V = <1, 2, 3>;", "V.y"), 2);
  // A directive after the number: the value ends there and is stored before it runs.
  EXPECT_DOUBLE_EQ(eval("#declare A = 1\n#declare B = A\n#declare A = 7;", "B"), 1);
  // The number ends a macro body: the caller's operator continues the expression.
  EXPECT_DOUBLE_EQ(eval("#macro Five() 5 #end", "Five() + 1"), 6);
  EXPECT_DOUBLE_EQ(eval("#macro Five() 5 #end", "mod(7, Five())"), 2);
  // A number followed by a macro call in a list: two values.
  EXPECT_DOUBLE_EQ(eval("#macro One() 1 #end #declare A = array[2] {3 One()};", "A[0] + A[1]"), 4);
  EXPECT_TRUE(contains(parse_error("#declare A = 1 +;").what(), "expected an expression"));
}

// The operators' errors name the operand and point where it starts, and a '<' that does not
// compare ends the whole expression (the messages and columns are those of the descent with
// one function per precedence level, which precedence climbing replaced).
TEST(ParserExpressions, OperandErrorsPointWhereTheOperandStarts) {
  auto expect_error = [](const std::string& expr, unsigned column, const std::string& message) {
    const InputError e = parse_error("sphere { 0, " + expr + " }");
    EXPECT_EQ(e.loc().column, column) << expr;
    EXPECT_TRUE(contains(e.what(), message)) << expr << ": " << e.what();
  };
  expect_error("1 + \"a\"", 17, "expected a number after '+' but found a string");
  expect_error("\"a\" * 2", 13, "expected a number before '*' but found a string");
  expect_error("1 + 2 * \"s\"", 21, "expected a number after '*' but found a string");
  expect_error("(\"s\" + 1 = 2)", 14, "expected a number before '+' but found a string");
  expect_error("2 - - \"x\"", 19, "expected a number after '-' but found a string");
  expect_error("(1 & \"s\")", 18, "expected a float operand of a logical operator but found a string");
  expect_error("(1 | <1,2,3> < 5)", 18, "expected a float operand of a logical operator but found a vector");
  expect_error("(1 < <1,2>)", 16, "'<' compares floats, not vectors or colours");
  expect_error("1 / (2 - 2)", 15, "division by zero");
  // '<' after a string or a vector is not a comparison, even in parentheses.
  expect_error("(\"s\" < 1)", 18, "expected ')' after a parenthesised expression but found '<'");
  expect_error("(\"a\" < \"b\")", 18, "expected ')' after a parenthesised expression but found '<'");
  expect_error("(<1,2> < 1)", 20, "expected ')' after a parenthesised expression but found '<'");
  EXPECT_DOUBLE_EQ(eval("", "(2 < 3 < 4) + (1 & 1 | 0) + (4 - 2 - 1 = 1)"), 3);
  EXPECT_DOUBLE_EQ(eval("", "(\"a\" = \"a\") + (\"a\" != \"b\") + (1 ? 2 : 3) * 2"), 6);
  EXPECT_DOUBLE_EQ(eval("", "-2 * 3 + 8 / 2 / 2 - 1 - 1"), -6);
}

// Commas are optional between vector components, vectors, array elements and texture items.
TEST(ParserExamples, OptionalCommas) {
  auto scene = parse("box { <-1, -1, -1> <1 2 3,> }");
  const auto& box = std::get<BoxDesc>(scene.objects.at(0).primitive);
  EXPECT_DOUBLE_EQ(box.corner1.x, -1);
  EXPECT_DOUBLE_EQ(box.corner2.z, 3);
  // `<1 -1>` is one component: the '-' subtracts, as in POV-Ray.
  EXPECT_TRUE(contains(parse_error("sphere { <1 -1>, 1 }").what(), "at least 2 components"));
  scene = parse("box { <0, 0, 0> <1, 2, 3> }");
  EXPECT_DOUBLE_EQ(std::get<BoxDesc>(scene.objects.at(0).primitive).corner2.y, 2);
  EXPECT_DOUBLE_EQ(eval("#declare A = array[3] { 1 2, 3 }", "A[1] + A[2]"), 5);
  EXPECT_EQ(eval_string("#declare A = array[2] { \"a\" \"b\" }", "A[1]"), "b");
  scene = parse("sphere { 0, 1 finish { diffuse 0.7, 0.2 } }");
  EXPECT_DOUBLE_EQ(scene.objects.at(0).texture->finish.diffuse, 0.7);
  EXPECT_NO_THROW(parse("poly { 2 <1, 0, 0, 0, 1, 0, 0, 1, 0, -1> }"));      // the order, then '<'
  EXPECT_NO_THROW(parse("quartic { <1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 1> }"));
  // A '<' after a vector starts the next vector; it still compares floats.
  EXPECT_DOUBLE_EQ(eval("", "(1 < 2) + 1"), 2);
}

// Outside parentheses '<' after a float starts the next value, as in POV-Ray, whose
// comparisons need parentheses: objects/mesh2.pov writes `vertex_vectors { 14 <-1, …> … }`.
TEST(ParserExpressions, LessAfterAFloatComparesOnlyInParentheses) {
  auto scene = parse("mesh2 { vertex_vectors { 3 <0, 0, 0>, <1, 0, 0>, <0, 1, 0> } face_indices { 1 <0, 1, 2> } }");
  EXPECT_EQ(std::get<MeshDesc>(scene.objects.at(0).primitive).data->indices.size(), 3u);  // one triangle
  EXPECT_DOUBLE_EQ(eval("#declare A = array[2] { 14 <-1, 2, 3> };", "A[0] + A[1].z"), 17);
  // Where '<' compares: parentheses, a directive's condition, a function's arguments and body.
  EXPECT_DOUBLE_EQ(eval("", "2 * (1 < 3)"), 2);
  EXPECT_DOUBLE_EQ(eval("", "(1 + (2 < 1 ? 5 : 6))"), 7);
  EXPECT_DOUBLE_EQ(eval("#declare A = 0; #if (1 < 2) #declare A = 1; #end", "A"), 1);
  EXPECT_DOUBLE_EQ(eval("", "abs(1 < 2)"), 1);
  EXPECT_DOUBLE_EQ(eval("#declare F = function(x) { x < 1 }", "F(0) + F(0 < 1)"), 1);
  EXPECT_DOUBLE_EQ(eval("#macro M(a) a #end", "M(2 < 3)"), 1);
  // Inside parentheses an object's values are top-level again.
  EXPECT_DOUBLE_EQ(eval("#macro N(o) 1 #end", "(N(mesh2 { vertex_vectors { 3 <0, 0, 0>, <1, 0, 0>, <0, 1, 0> } "
                                              "face_indices { 1 <0, 1, 2> } }))"),
                   1);
  // A comparison outside parentheses is an error, as in POV-Ray, that says what to write.
  EXPECT_TRUE(contains(parse_error("#declare A = 14 < 20;").what(), "a comparison needs parentheses"));
  // The other operators still work anywhere (no other reading of them exists).
  EXPECT_DOUBLE_EQ(eval("", "2 > 1"), 1);
}

// POV-Ray's scene expressions take floats within 1e-10 as equal, for =, != and for the
// "or equal" of <= and >=; < and > are strict. So a #while loop stepping by a fraction runs
// its last step where the sum lands a hair past the end, as meshmaker.inc's Coons macro needs
// (its array is sized for 51 points a row). Values and counts printed by POV-Ray 3.7.
TEST(ParserExpressions, ComparisonsTakeFloatsWithin1e10AsEqual) {
  EXPECT_DOUBLE_EQ(eval("", "((1 + 0.9e-10) <= 1) + 2 * ((1 + 1.1e-10) <= 1) + 4 * ((1 - 0.9e-10) >= 1)"
                           " + 8 * ((1 - 1.1e-10) >= 1) + 16 * ((1 - 0.5e-10) < 1) + 32 * ((1 + 0.5e-10) > 1)"
                           " + 64 * ((1 - 0.9e-10) = 1) + 128 * ((1 - 1.1e-10) = 1) + 256 * ((1 + 0.5e-10) != 1)"),
                   1 + 4 + 16 + 32 + 64);
  EXPECT_DOUBLE_EQ(eval("", "((0.1 + 0.2) <= 0.3) + 2 * ((0.1 + 0.2) >= 0.3) + 4 * ((0.1 + 0.2) = 0.3)"), 7);
  EXPECT_DOUBLE_EQ(eval("#declare J = 0; #declare N = 0;\n"
                        "#while (J <= 1) #declare J = J + 1 / 50; #declare N = N + 1; #end",
                        "N"),
                   51);
  EXPECT_DOUBLE_EQ(eval("#declare K = 1; #declare M = 0;\n"
                        "#while (K >= 0) #declare K = K - 0.1; #declare M = M + 1; #end",
                        "M"),
                   11);
  EXPECT_DOUBLE_EQ(eval("#declare J = 0; #declare N = 0;\n"
                        "#while (J <= 1) #declare J = J + 1 / 49; #declare N = N + 1; #end",
                        "N"),
                   50);
}

TEST(ParserExamples, StringComparisons) {
  EXPECT_DOUBLE_EQ(eval("#declare S = \"abc\";", "(S = \"abc\") + (S != \"\") + (S = \"ab\") + 1"), 3);
  EXPECT_TRUE(contains(parse_error("#if (\"a\" = 1) #end").what(), "expected a string after '='"));
}

// User-defined float functions are evaluated; every expected value is POV-Ray 3.7's, printed
// with #debug. A function keeps the values its body's identifiers had where it was declared.
TEST(ParserExamples, UserFunctionsGivePovRaysValues) {
  const std::string functions =
      "#declare A = 2;\n"
      "#declare F = function(a, b) { a * b + 1 }\n"
      "#declare G = function { x * x + y * y + z * z }\n"  // x, y, z: the parameters, not vectors
      "#declare H = function(x) { F(x, 2) + G(x, 0, 1) }\n"
      "#declare E = function(n) { select(n, -1, 0, 1) }\n"
      "#declare Q = function(q) { A * q }\n"
      "#declare A = 5;\n"
      "#declare K = function { x + 10 * y + 100 * z }\n"
      "#declare M = function(a) { max(a, 1) + mod(a, 3) + select(a - 2, 0, 0, 1) + pi }\n";
  EXPECT_DOUBLE_EQ(eval(functions, "F(3, 4)"), 13);
  EXPECT_DOUBLE_EQ(eval(functions, "G(1, 2, 3)"), 14);
  EXPECT_DOUBLE_EQ(eval(functions, "H(2)"), 10);
  EXPECT_DOUBLE_EQ(eval(functions, "E(-5) + 10 * E(0) + 100 * E(5) + 1000"), 1099);
  EXPECT_DOUBLE_EQ(eval(functions, "Q(3)"), 6);  // A was 2 at the declaration
  EXPECT_DOUBLE_EQ(eval(functions, "K(1, 2, 3)"), 321);
  EXPECT_NEAR(eval(functions, "M(4)"), 9.141593, 5e-7);
  EXPECT_EQ(eval_string(functions, "vstr(3, <F(1, 1), G(1, 1, 1), 2>, \",\", 0, 2)"), "2.00,3.00,2.00");
  // math.inc's functions, as scenes use them.
  EXPECT_DOUBLE_EQ(eval("#include \"math.inc\"", "even(4) + adj_range(0.5, 2, 4)"), 4);
}

TEST(ParserExamples, UserFunctionErrorsNameTheFunction) {
  const std::string f = "#declare F = function(a, b) { a * b }\n";
  InputError e = parse_error(f + "#declare V = F(1);");
  EXPECT_TRUE(contains(e.what(), "function 'F' takes 2 arguments but 1 was given")) << e.what();
  ASSERT_EQ(e.notes().size(), 1u);
  EXPECT_EQ(e.notes()[0].loc.line, 1);
  EXPECT_TRUE(contains(e.notes()[0].text, "function 'F' is defined here"));
  e = parse_error(f + "#declare V = F(<1, 2, 3>, 1);");
  EXPECT_TRUE(contains(e.what(), "expected a float argument of function 'F' but found a vector")) << e.what();
  e = parse_error("#declare B = function(a) { a + Undefined }\n#declare V = B(1);");
  EXPECT_TRUE(contains(e.what(), "Undefined")) << e.what();
  EXPECT_EQ(e.loc().line, 1);  // in the body, where the identifier is
  ASSERT_FALSE(e.notes().empty());
  EXPECT_TRUE(contains(e.notes()[0].text, "in function 'B' called here"));
  EXPECT_EQ(e.notes()[0].loc.line, 2);
  e = parse_error("#declare T = function(a) { a 2 }\n#declare V = T(1);");
  EXPECT_TRUE(contains(e.what(), "the body of function 'T'")) << e.what();
  e = parse_error("#declare R = function(a) { R(a) }\n#declare V = R(1);");
  EXPECT_TRUE(contains(e.what(), "function 'R': calls nested more than")) << e.what();
  // Exponential work — each function calls the one before twice — stops at the budget.
  std::string chain = "#declare F0 = function(a) { a + 1 }\n";
  for (int i = 1; i <= 30; ++i) chain += fmt::format("#declare F{} = function(a) {{ F{}(a) + F{}(a) }}\n", i, i - 1, i - 1);
  ParseOptions small;
  small.max_iterations = 1000;
  e = parse_error(chain + "#declare V = F30(1);", small);
  EXPECT_TRUE(contains(e.what(), "more than 1000 function calls in all")) << e.what();
  EXPECT_DOUBLE_EQ(eval(chain, "F5(1)"), 64);  // 2⁵ calls of F0, each 1 + 1
  e = parse_error("#declare D = function(a, a) { a }");
  EXPECT_TRUE(contains(e.what(), "two parameters named 'a'")) << e.what();
}

// Internal functions solidray lacks are parsed; their calls return placeholder zeros, with a
// warning.
TEST(ParserExamples, FunctionKindsNotEvaluatedArePlaceholders) {
  auto scene = parse(
      "#declare I = function { internal(999) }\n"
      "#declare V = <0, 0, 0> + I(1, 2, 3);\n"
      "sphere { V, 1 }");
  const auto& s = std::get<SphereDesc>(scene.objects.at(0).primitive);
  EXPECT_DOUBLE_EQ(s.centre.x, 0);
  std::string all;
  for (const auto& w : scene.warnings) all += w + "\n";
  EXPECT_TRUE(contains(all, "this internal function is not supported yet")) << all;
  EXPECT_TRUE(contains(all, "calling the user-defined function 'I' is not supported yet; it returns 0")) << all;
}

// Splines give POV-Ray 3.7's values (printed with #debug): the four kinds at non-uniform
// parameters, inside and beyond the ends; points given out of order, without commas, as
// floats (<V, V>) or 2-D; a parameter given twice keeps its first value; a copy with another
// kind; a call with the kind as a second argument.
TEST(ParserExamples, SplinesGivePovRaysValues) {
  const std::string splines =
      "#declare L = spline { linear_spline 0, <0,0,0>, 1, <1,2,0>, 3, <2,0,4>, 4, <5,1,1> }\n"
      "#declare Q = spline { quadratic_spline 0, <0,0,0>, 1, <1,2,0>, 3, <2,0,4>, 4, <5,1,1> }\n"
      "#declare C = spline { cubic_spline 0, <0,0,0>, 1, <1,2,0>, 3, <2,0,4>, 4, <5,1,1>, 6, <0,3,2> }\n"
      "#declare N = spline { natural_spline 0, <0,0,0>, 1, <1,2,0>, 3, <2,0,4>, 4, <5,1,1> }\n"
      "#declare U = spline { linear_spline 1, <1,0,0>, 0, <0,0,0>, 2, <4,4,4> }\n"
      "#declare F = spline { 0, 1, 1, 3 }\n"
      "#declare W = spline { 0, <0,0,0> 1, <1,1,1> 2 <3,3,3> }\n"
      "#declare K = spline { cubic_spline 0, <0,0,0>, 1, <1,1,1>, 2, <3,3,3>, 3, <0,0,0> }\n"
      "#declare KL = spline { K linear_spline }\n"
      "#declare D = spline { linear_spline 0, <0,0,0>, 1, <1,1,1>, 1, <5,5,5>, 2, <2,2,2> }\n"
      "#declare P2 = spline { 0, <0,0>, 1, <1,2> }\n";
  auto v = [&](const std::string& call) { return eval_string(splines, "vstr(3, " + call + ", \",\", 0, 6)"); };
  EXPECT_EQ(v("L(-1)"), "0.000000,0.000000,0.000000");
  EXPECT_EQ(v("L(1.5)"), "1.250000,1.500000,1.000000");
  EXPECT_EQ(v("L(9)"), "5.000000,1.000000,1.000000");
  EXPECT_EQ(v("Q(0.5)"), "0.541667,1.250000,-0.166667");
  EXPECT_EQ(v("Q(2)"), "1.666667,2.000000,1.333333");
  EXPECT_EQ(v("Q(3.5)"), "3.291667,0.333333,2.916667");
  EXPECT_EQ(v("C(0.5)"), "1.000000,2.000000,0.000000");  // before the second point: the second
  EXPECT_EQ(v("C(1.5)"), "1.203125,1.828125,0.953125");
  EXPECT_EQ(v("C(2.5)"), "1.421875,0.359375,3.609375");
  EXPECT_EQ(v("C(3.5)"), "3.687500,0.375000,2.593750");
  EXPECT_EQ(v("C(5)"), "5.000000,1.000000,1.000000");
  EXPECT_EQ(v("N(0.5)"), "0.593750,1.257812,-0.257812");
  EXPECT_EQ(v("N(2)"), "1.125000,1.187500,2.562500");
  EXPECT_EQ(v("N(3.5)"), "3.312500,0.289062,2.898438");
  EXPECT_EQ(v("U(1.5)"), "2.500000,2.000000,2.000000");
  EXPECT_EQ(v("F(0.5)"), "2.000000,2.000000,0.000000");
  EXPECT_EQ(v("W(1.5)"), "2.000000,2.000000,2.000000");
  EXPECT_EQ(v("K(1.5)"), "2.250000,2.250000,2.250000");
  EXPECT_EQ(v("K(1.5, linear_spline)"), "2.000000,2.000000,2.000000");
  EXPECT_EQ(v("KL(1.5)"), "2.000000,2.000000,2.000000");
  EXPECT_EQ(v("D(1)"), "1.000000,1.000000,1.000000");
  EXPECT_EQ(v("D(1.5)"), "1.500000,1.500000,1.500000");
  EXPECT_EQ(eval_string(splines, "vstr(2, P2(0.5), \",\", 0, 4)"), "0.5000,1.0000");
  EXPECT_TRUE(contains(parse_error("#declare S = spline { }").what(), "a spline needs at least one point"));
  EXPECT_TRUE(contains(parse_error(splines + "#declare V = L(1, bezier_spline);").what(),
                       "linear_spline, quadratic_spline, cubic_spline or natural_spline"));
}

// trace(), inside(), min_extent() and max_extent() ask the object's geometry, placed as at
// the top level. Every expected value is POV-Ray 3.7's, printed with #debug (they were
// placeholder zeros before).
TEST(ParserExamples, TraceInsideAndExtentsUseTheObjectsGeometry) {
  const std::string objects =
      "#declare S = sphere { 0, 1 scale <2, 1, 1> translate y }\n"
      "#declare D = difference { box { -1, 1 } sphere { y, 0.5 } }\n"
      "#declare B = box { -1, 1 normal { bumps 1 scale 0.1 } rotate 30 * z }\n"
      "#declare U = union { sphere { 0, 1 } sphere { 0.5 * y, 1 } }\n"
      "#declare M = merge { sphere { 0, 1 } sphere { 0.5 * y, 1 } }\n"
      "#declare IS = sphere { 0, 1 inverse }\n#declare Pl = plane { y, 0 }\n";
  auto v = [&](const std::string& e) { return eval_string(objects, "vstr(3, " + e + ", \",\", 0, 4)"); };
  auto normal = [&](const std::string& call) {
    return eval_string(objects + "#declare P = " + call + ";\n", "vstr(3, N, \",\", 0, 4)");
  };
  EXPECT_EQ(v("trace(S, <0, 5, 0>, -y, N)"), "0.0000,2.0000,0.0000");
  EXPECT_EQ(normal("trace(S, <0, 5, 0>, -y, N)"), "0.0000,1.0000,0.0000");
  EXPECT_EQ(v("trace(S, <0, 5, 0>, y, N)"), "0.0000,0.0000,0.0000");  // a miss
  EXPECT_EQ(normal("trace(S, <0, 5, 0>, y, N)"), "0.0000,0.0000,0.0000");
  EXPECT_EQ(normal("trace(S, <0, 1, 0>, x, N)"), "1.0000,0.0000,0.0000");  // from inside: not turned
  EXPECT_EQ(v("trace(D, <0, 5, 0>, <0, -3, 0>)"), "0.0000,0.5000,0.0000");  // the hole's floor
  EXPECT_EQ(normal("trace(D, <0, 5, 0>, <0, -3, 0>, N)"), "-0.0000,1.0000,-0.0000");
  EXPECT_EQ(v("trace(B, <0, 5, 0.1>, -y, N)"), "0.0000,1.1547,0.1000");
  EXPECT_EQ(normal("trace(B, <0, 5, 0.1>, -y, N)"), "-0.5000,0.8660,0.0000");  // not perturbed
  EXPECT_EQ(normal("trace(Pl, <0, -5, 0>, y, N)"), "0.0000,1.0000,0.0000");
  EXPECT_EQ(v("trace(S, <0, 5, 0>, <0, 0, 0>)"), "0.0000,0.0000,0.0000");  // no direction
  EXPECT_EQ(v("trace(U, <0, 0, 0>, -y)"), "0.0000,-0.5000,0.0000");  // a union's inner surface
  EXPECT_EQ(v("trace(M, <0, 0, 0>, -y)"), "0.0000,-1.0000,0.0000");  // a merge has none
  EXPECT_EQ(normal("trace(IS, <0, 5, 0>, -y, N)"), "-0.0000,-1.0000,-0.0000");
  EXPECT_EQ(eval_string(objects, "concat(str(inside(S, <0, 1, 0>), 0, 0), str(inside(S, <0, 3, 0>), 0, 0), "
                                 "str(inside(D, <0, 0.9, 0>), 0, 0), str(inside(Pl, <0, -1, 0>), 0, 0))"),
            "1001");
  EXPECT_EQ(v("min_extent(S)"), "-2.0000,0.0000,-1.0000");
  EXPECT_EQ(v("max_extent(S)"), "2.0000,2.0000,1.0000");
  EXPECT_EQ(v("min_extent(D)"), "-1.0000,-1.0000,-1.0000");
  EXPECT_EQ(v("max_extent(Pl)"), "10000000000.0000,10000000000.0000,10000000000.0000");
  EXPECT_EQ(v("min_extent(intersection { sphere { 0, 1 } box { <0.5, -2, -2>, 2 } })"), "0.5000,-1.0000,-1.0000");
  // Not an object.
  EXPECT_TRUE(contains(parse_error("#declare V = trace(1, 0, y);").what(), "expected an object")) << "";
  // A parametric surface is traced like any object: the plane z = 0 over the unit square.
  auto scene = parse(
      "#declare T = parametric { function { u } function { v } function { 0 } <0, 0>, <1, 1> }\n"
      "#declare V = trace(T, <0.25, 0.5, -3>, z);\nsphere { V, 1 }");
  EXPECT_TRUE(scene.warnings.empty());
  const Vec3 hit = std::get<SphereDesc>(scene.objects.at(0).primitive).centre;
  EXPECT_NEAR(hit.x, 0.25, 1e-9);
  EXPECT_NEAR(hit.y, 0.5, 1e-9);
  EXPECT_NEAR(hit.z, 0, 1e-9);
}

// trace() misses what lies beyond a primitive's reach, as POV-Ray 3.7 does: each case is a
// ray from <0, 0, -D> along +z to a surface at z = 0 (so at distance D), and the expected
// answers are POV-Ray's (probed by bisection on D): a sphere is hit up to 1e7 exclusive, a
// plane or triangle up to 1e7 inclusive, in world units whatever the direction's length or
// the object's scale; a box or poly has no limit; a cylinder's limit is 1e7 in its own unit
// space (radius 0.01 seen from the side: 1e5); CSG keeps its primitives' limits.
TEST(ParserExamples, TraceMissesWhatLiesBeyondThePrimitivesReach) {
  auto hits = [](const std::string& object, const std::string& d, const std::string& direction = "z") {
    return eval_string("#declare N = <0, 0, 0>;\n#declare O = " + object + ";\n#declare P = trace(O, <0, 0, -" + d + ">, " + direction + ", N);\n",
                       "str((vlength(N) > 0), 0, 0)") == "1";
  };
  const std::string sphere = "sphere { z, 1 }";
  EXPECT_TRUE(hits(sphere, "9999999.99999"));
  EXPECT_FALSE(hits(sphere, "10000000"));
  EXPECT_FALSE(hits(sphere, "10000000", "5 * z"));     // the direction's length does not count
  EXPECT_FALSE(hits(sphere, "10000000", "0.001 * z"));
  EXPECT_TRUE(hits(sphere, "9999999.99", "0.001 * z"));
  EXPECT_FALSE(hits("sphere { 0.01 * z, 0.01 scale 100 }", "10000000"));  // world units
  EXPECT_TRUE(hits("sphere { 100 * z, 100 scale 0.01 }", "9999999.99"));
  EXPECT_FALSE(hits("sphere { 100 * z, 100 scale 0.01 }", "10000000.01"));
  EXPECT_TRUE(hits("plane { z, 0 }", "10000000"));  // a plane is still hit at exactly 1e7
  EXPECT_FALSE(hits("plane { z, 0 }", "10000000.01"));
  EXPECT_TRUE(hits("triangle { <-1, -1, 0>, <1, -1, 0>, <0, 1, 0> }", "10000000"));
  EXPECT_FALSE(hits("triangle { <-1, -1, 0>, <1, -1, 0>, <0, 1, 0> }", "10000000.01"));
  EXPECT_FALSE(hits("torus { 1, 0.5 rotate 90 * x translate <-1, 0, 0.5> }", "10000000.01"));
  EXPECT_TRUE(hits("box { <-1, -1, 0>, <1, 1, 2> }", "1e9"));  // no limit
  EXPECT_TRUE(hits("poly { 2, <1, 0, 0, 0, 1, 0, 0, 1, -2, 0> }", "1e9"));
  EXPECT_TRUE(hits("cylinder { 0, 2 * z, 1 }", "19999999.99"));  // its cap: 1e7 lengths
  EXPECT_FALSE(hits("cylinder { 0, 2 * z, 1 }", "20000000.01"));
  EXPECT_TRUE(hits("cylinder { 0, 2 * z, 0.01 rotate 90 * x translate 0.01 * z }", "99999.99"));
  EXPECT_FALSE(hits("cylinder { 0, 2 * z, 0.01 rotate 90 * x translate 0.01 * z }", "100000.01"));
  EXPECT_TRUE(hits("cone { 0, 1, 2 * z, 0.5 }", "39999999.9"));  // its cap: 1e7 apex distances
  EXPECT_FALSE(hits("cone { 0, 1, 2 * z, 0.5 }", "40000000.1"));
  // CSG: a far sphere is dropped, a box behind it in a union still seen, a box-only CSG unlimited.
  EXPECT_TRUE(hits("union { sphere { z, 1 } box { <-1, -1, 5>, <1, 1, 6> } }", "1e9"));
  EXPECT_FALSE(hits("union { sphere { z, 1 } sphere { 5 * z, 1 } }", "1e9"));
  EXPECT_FALSE(hits("intersection { sphere { z, 1 } box { <-1, -1, 0>, <1, 1, 2> } }", "10000000.01"));
  EXPECT_TRUE(hits("difference { box { <-1, -1, 0>, <1, 1, 2> } sphere { 3 * z, 0.5 } }", "1e9"));
  // inside() has no limit.
  EXPECT_EQ(eval_string("", "str(inside(sphere { <0, 0, 2e7>, 1 }, <0, 0, 2e7>), 0, 0)"), "1");
}

TEST(ParserExamples, UnsupportedObjectsInCsgCamerasAndDefault) {
  // An empty union is ignored with a warning, as in POV-Ray (ParserScene.CsgNeedsObjects).
  EXPECT_TRUE(parse("union { }").objects.empty());
  // Every projection is drawn: a fisheye's angle may be 360, a spherical camera has two
  // angles, and a cylinder's type is truncated as POV-Ray truncates it (the mesh camera's
  // own tests are in mesh_camera_test.cpp).
  auto scene = parse(
      "camera { fisheye location <0, 0, -5> angle 360 look_at 0 }\ncamera { omnimax angle 200 }\n"
      "camera { mesh_camera { 1 0 mesh { triangle { 0, x, y } } } }\ncamera { cylinder 2.7 angle 90 }");
  ASSERT_TRUE(scene.camera && scene.camera->type);
  EXPECT_EQ(*scene.camera->type, "cylinder");
  EXPECT_EQ(scene.camera->cylinder_type, 2);
  EXPECT_TRUE(scene.warnings.empty());
  scene = parse("camera { omnimax angle 200 }");
  ASSERT_TRUE(scene.camera && scene.camera->type);
  EXPECT_EQ(*scene.camera->type, "omnimax");
  EXPECT_TRUE(scene.warnings.empty());
  scene = parse("camera { spherical angle 360, 180 }");
  ASSERT_TRUE(scene.camera && scene.camera->type);
  EXPECT_EQ(*scene.camera->type, "spherical");
  ASSERT_TRUE(scene.camera->angle2);
  EXPECT_EQ(*scene.camera->angle2, 180);
  EXPECT_TRUE(contains(parse_error("camera { cylinder 5 }").what(), "no cylinder camera type 5"));
  EXPECT_TRUE(contains(parse_error("camera { cylinder 0.5 }").what(), "no cylinder camera type"));
  // `default { }` without '#', and light_source { DeclaredLight }.
  scene = parse("default { finish { ambient 0 } }\n#declare L = light_source { <1, 2, 3> rgb 1 }\n"
                "light_source { L translate x }");
  ASSERT_EQ(scene.lights.size(), 1u);
  EXPECT_DOUBLE_EQ(scene.lights[0].position.x, 2);
}

// An unsupported global setting written as a function, `function(a, b) { … }`, is skipped
// with a warning; its parameter list never closed is an error at the end of the file (it
// used to loop there forever: found by the render fuzzer).
TEST(ParserExamples, UnsupportedFunctionSettingsAreSkippedOrAnErrorAtTheEnd) {
  const auto scene = parse("global_settings { function(x, y) { x + y } assumed_gamma 1 }\nsphere { 0, 1 }");
  EXPECT_EQ(scene.objects.size(), 1u);
  ASSERT_EQ(scene.warnings.size(), 1u);
  const InputError e = parse_error("global_settings { assumed_gamma 1 function(x, y\n");
  EXPECT_TRUE(contains(e.what(), "expected ')' to close the function's parameters but found end of file")) << e.what();
  EXPECT_EQ(e.loc().line, 2u);
}

// ---- #fopen, #read, #write, #fclose ------------------------------------------------------
// Each test's scene lies in its own temporary folder, where relative names are written.

// The text of a file, or "(missing)".
std::string file_text(const fs::path& path) {
  auto text = read_whole_file(path);
  return text ? *text : "(missing)";
}

// Parses `text` as DIR/scene.pov; the error it raises, or an empty message when it parses.
std::string parse_in(const TempDir& dir, const std::string& text, const ParseOptions& options = {}) {
  try {
    parse_scene_file(dir.write("scene.pov", text), options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The bytes POV-Ray 3.7.0.10 (Debian 12) wrote for this #write: floats as %g, vectors as
// <x,y,z> and a space, strings as they are (escapes already read by the string literal).
TEST(ParserFileIo, WriteCreatesTheFileWithPovRaysBytes) {
  TempDir dir;
  EXPECT_EQ(parse_in(dir, "#fopen F \"fmt.txt\" write\n"
                          "#write (F, 0, \"|\", -0, \"|\", 1, \"|\", -2.5, \"|\", 1e6, \"|\", 1234567, \"|\", 12345678, "
                          "\"|\", 1e-5, \"|\", 0.0001, \"|\", 1/3, \"|\", 2/3, \"|\", 1e100, \"|\", -1e-100, \"|\", pi, "
                          "\"\\n\")\n"
                          "#write (F, <1,2>, \"|\", <1,2,3>, \"|\", <1,2,3,4>, \"|\", <1,2,3,4,5>, \"|\", "
                          "<1/3,-2.5,1e7>, \"|\")\n"
                          "#write (F, \"\\n\")\n"
                          "#write (F, \"tab\\tq\\\"b\\\\s\", \"\\n\")\n"
                          "#write (F, 1, 2, \"x\" 3 \"\\n\")\n"
                          "#fclose F\n"),
            "");
  EXPECT_EQ(file_text(dir.path() / "fmt.txt"),
            "0|-0|1|-2.5|1e+06|1.23457e+06|1.23457e+07|1e-05|0.0001|0.333333|0.666667|1e+100|-1e-100|3.14159\n"
            "<1,2> |<1,2,3> |<1,2,3,4> |<1,2,3,4,5> |<0.333333,-2.5,1e+07> |\n"
            "tab\tq\"b\\s\n"
            "12x3\n");
  // A colour is refused, as by POV-Ray ("Expected 'string', colour identifier found").
  EXPECT_TRUE(contains(parse_in(dir, "#fopen F \"c.txt\" write\n#write (F, rgb <1, 0.5, 0>)\n"), "not a colour"));
}

// Binary values: rounded (halves up), clamped to the type, in its byte order; the bytes
// POV-Ray 3.7 wrote for the same #write.
TEST(ParserFileIo, WriteBinaryTypesWithPovRaysBytes) {
  TempDir dir;
  EXPECT_EQ(parse_in(dir, "#fopen F \"bin.dat\" write\n"
                          "#write (F, uint8 <65,66>, \"|\", uint8 300, uint8 -1, uint8 1.7, uint8 1.5, uint8 2.5, "
                          "uint8 -0.6, \"|\")\n"
                          "#write (F, sint8 -1, sint8 200, sint8 -1.5, sint8 -200, \"|\", uint16be <1,258>, "
                          "uint16le 258, sint16be -2, sint16le -2, \"|\")\n"
                          "#write (F, uint16be 70000, uint16be -5, \"|\", sint32be -2, sint32le 16909060, \"|\", "
                          "sint32be 3e9, \"|\")\n"),
            "");
  using namespace std::string_literals;  // the bytes hold NULs
  const std::string expected = "AB|\xff\x00\x02\x02\x03\x00|\xff\x7f\xff\x80|\x00\x01\x01\x02\x02\x01\xff\xfe\xfe\xff|"s +
                               "\xff\xff\x00\x00|\xff\xff\xff\xfe\x04\x03\x02\x01|\x7f\xff\xff\xff|"s;
  EXPECT_EQ(file_text(dir.path() / "bin.dat"), expected);
  EXPECT_TRUE(contains(parse_in(dir, "#fopen F \"b.dat\" write\n#write (F, uint8 \"A\")\n"), "a float or vector"));
}

// `write` empties an existing file; `append` adds to it and creates a missing one. Each
// parse (each frame of an animation) does the same again: appended lines accumulate.
TEST(ParserFileIo, WriteEmptiesAndAppendAdds) {
  TempDir dir;
  dir.write("w.txt", "old text\n");
  dir.write("a.txt", "old\n");
  const std::string scene =
      "#fopen W \"w.txt\" write\n#write (W, \"new\\n\")\n#fclose W\n"
      "#fopen A \"a.txt\" append\n#write (A, \"line\\n\")\n#fclose A\n"
      "#fopen N \"n.txt\" append\n#write (N, \"first\\n\")\n#fclose N\n";
  EXPECT_EQ(parse_in(dir, scene), "");
  EXPECT_EQ(parse_in(dir, scene), "");
  EXPECT_EQ(file_text(dir.path() / "w.txt"), "new\n");
  EXPECT_EQ(file_text(dir.path() / "a.txt"), "old\nline\nline\n");
  EXPECT_EQ(file_text(dir.path() / "n.txt"), "first\nfirst\n");
}

// What a parse wrote is read back by #read, #include and file_exists: from the scene's
// folder, from an include file in a subfolder (by the name written), before its #fclose.
TEST(ParserFileIo, WrittenFilesReadBack) {
  TempDir dir;
  dir.write("lib/reader.inc", "#fopen In \"data.txt\" read\n#read (In, S, N, V)\n#fclose In\n");
  const std::string message = parse_in(
      dir,
      "#fopen F \"data.txt\" write\n#write (F, \"\\\"s\\\",\", 5 \",\", <1, 2, 3>, \"\\n\")\n#fclose F\n"
      "#fopen F \"data.txt\" read\n#read (F, S, N, V)\n#read (F, X)\n"
      "#declare First = concat(S, str(N, 0, 0), str(V.z, 0, 0), str(defined(F), 0, 0), str(defined(X), 0, 0));\n"
      "#include \"lib/reader.inc\"\n"
      "#fopen G \"open.txt\" write\n#write (G, \"7,\")\n#fopen R \"open.txt\" read\n#read (R, Open)\n"
      "#error concat(First, \" \", S, str(N + Open, 0, 0), \" \", str(file_exists(\"data.txt\"), 0, 0))\n");
  // The second #read met the end: F and X undefined.
  EXPECT_EQ(message, "s5300 s12 1");
  EXPECT_EQ(file_text(dir.path() / "data.txt"), "\"s\",5,<1,2,3> \n");
  // A #read that meets the end of its file without a ')' before the scene's end: an error
  // (it waited for the ')' for ever; found by the fuzzer).
  EXPECT_TRUE(contains(parse_in(dir, "#fopen F \"data.txt\" write\n#write (F, \"1\")\n#fclose F\n"
                                     "#fopen F \"data.txt\" read\n#read (F, A, B, C }"),
                       "this #read is never closed"));
  EXPECT_TRUE(contains(parse_in(dir, "#fopen F \"/etc/passwd\" read"), "not allowed"));
}

// strings.inc's Parse_String writes a file and includes it, each call with a new text: the
// #include reads the file again after each write.
TEST(ParserFileIo, ParseStringIncludesWhatWasJustWritten) {
  TempDir dir;
  const std::string message = parse_in(dir,
                                       "#include \"strings.inc\"\n"
                                       "Parse_String(\"#declare A = 1;\")\nParse_String(\"#declare B = 20;\")\n"
                                       "#error str(A + B, 0, 0)\n");
  EXPECT_EQ(message, "21");
  EXPECT_EQ(file_text(dir.path() / "parse_string.tmp"), "#declare B = 20;");
}

// The bytes reach the disk by the end of the parse, also when the scene never closes the
// file and when the parse stops with an error after the #write (POV-Ray 3.7 leaves both
// files complete); a file is created at its #fopen.
TEST(ParserFileIo, BytesReachTheDiskAtCloseAtTheEndAndAtAnError) {
  TempDir dir;
  EXPECT_EQ(parse_in(dir, "#fopen F \"unclosed.txt\" write\n#write (F, \"never closed\\n\")\n"), "");
  EXPECT_EQ(file_text(dir.path() / "unclosed.txt"), "never closed\n");
  EXPECT_TRUE(contains(parse_in(dir, "#fopen F \"err.txt\" write\n#write (F, \"before\\n\")\n"
                                     "#fopen E \"empty.txt\" write\nsphere { 0, 1 pigment { rgb 1 }\nfoo\n"),
                       "undefined identifier 'foo'"));
  EXPECT_EQ(file_text(dir.path() / "err.txt"), "before\n");
  // An error inside a #write: the values before it are in the file.
  EXPECT_TRUE(contains(parse_in(dir, "#fopen F \"mid.txt\" write\n#write (F, \"a\", 1, Undefined)\n"), "Undefined"));
  EXPECT_EQ(file_text(dir.path() / "mid.txt"), "a1");
  EXPECT_EQ(file_text(dir.path() / "empty.txt"), "");
}

// A scene writes only below its own folder and the --allow-path folders: an absolute path
// elsewhere, a '..' that leaves the folder, a symbolic link out of it are errors at the
// name, and no file appears.
TEST(ParserFileIo, WritingOutsideTheAllowedFoldersIsAnError) {
  TempDir dir;
  const fs::path scene = dir.write("scene/scene.pov", "");
  const fs::path out = dir.path() / "out";
  fs::create_directories(out);
  auto attempt = [&](const std::string& name, const ParseOptions& options = {}) {
    std::ofstream(scene) << "#version 3.7;\n  #fopen F \"" << name << "\" write\n#write (F, \"x\")\n";
    try {
      parse_scene_file(scene, options);
    } catch (const InputError& e) {
      EXPECT_EQ(e.loc().line, 2u);
      EXPECT_EQ(e.loc().column, 12u);  // the name
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_TRUE(contains(attempt((out / "abs.txt").string()), "is not allowed: a scene writes files only in its own folder"));
  EXPECT_TRUE(contains(attempt("../out/up.txt"), "is not allowed"));
  EXPECT_TRUE(contains(attempt("sub/../../out/up.txt"), "is not allowed"));
  std::error_code ec;
  fs::create_directory_symlink(out, dir.path() / "scene/link", ec);
  if (!ec) {
    EXPECT_TRUE(contains(attempt("link/linked.txt"), "is not allowed"));
  }
  EXPECT_TRUE(fs::is_empty(out));
  // --allow-path: that folder too; and the scene's subfolders.
  ParseOptions allowed;
  allowed.allowed_paths = {out};
  EXPECT_EQ(attempt("../out/up.txt", allowed), "");
  EXPECT_EQ(file_text(out / "up.txt"), "x");
  fs::create_directories(dir.path() / "scene/sub");
  EXPECT_EQ(attempt("sub/deep.txt"), "");
  EXPECT_EQ(file_text(dir.path() / "scene/sub/deep.txt"), "x");
  // A folder, a missing folder: errors that say so.
  EXPECT_TRUE(contains(attempt("sub"), "cannot write"));
  EXPECT_TRUE(contains(attempt("sub"), "it is a folder"));
  EXPECT_TRUE(contains(attempt("missing/x.txt"), "No such file or directory"));
  EXPECT_TRUE(contains(attempt(""), "needs a file name"));
  // Not the scene file itself (POV-Ray would empty it).
  EXPECT_TRUE(contains(attempt("scene.pov"), "would overwrite the scene file being parsed"));
  EXPECT_TRUE(contains(attempt("sub/../scene.pov"), "would overwrite the scene file"));
  EXPECT_TRUE(contains(file_text(scene), "#fopen F \"sub/../scene.pov\" write"));
}

}  // namespace
}  // namespace solidray
