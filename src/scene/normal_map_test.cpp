// normal_map: the entries a pattern value selects, the blend of their perturbed normals, and
// parsing (declared entries, sorting, transformations, bad input); list patterns of normals.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "scene/parser.hpp"
#include "scene/parser_test_support.hpp"

namespace solidray {
namespace {

// gradient x normal_map { [0.2 gradient y 1] [0.6 gradient z 1] }, built by hand.
Normal two_gradients() {
  Normal a, b, m;
  a.kind = PatternKind::gradient;
  a.gradient_axis = {0, 1, 0};
  a.amount = 1;
  b = a;
  b.gradient_axis = {0, 0, 1};
  m.kind = PatternKind::gradient;  // v = x
  m.map_values = {0.2, 0.6};
  m.map_normals = {a, b};
  return m;
}

void expect_near(const Vec3& a, const Vec3& b) {
  EXPECT_NEAR(a.x, b.x, 1e-9);
  EXPECT_NEAR(a.y, b.y, 1e-9);
  EXPECT_NEAR(a.z, b.z, 1e-9);
}

TEST(NormalMap, OneEntryDecidesAtAndBeyondItsValue) {
  const Normal m = two_gradients();
  ASSERT_TRUE(m.active());  // the outer amount (0) does not switch a map off
  const Vec3 n = normalize(Vec3{1, 1, 1});
  // Below the first value and at it: the first entry alone; at and above the last: the last.
  for (double x : {0.05, 0.2}) {
    const Vec3 p{x, 0.3, 0.7};
    expect_near(m.perturb(n, p), m.map_normals[0].perturb(n, p));
  }
  for (double x : {0.6, 0.9}) {
    const Vec3 p{x, 0.3, 0.7};
    expect_near(m.perturb(n, p), m.map_normals[1].perturb(n, p));
  }
  // The two entries do tilt differently (else the test above proves nothing).
  const Vec3 p{0.4, 0.3, 0.7};
  EXPECT_GT(length(m.map_normals[0].perturb(n, p) - m.map_normals[1].perturb(n, p)), 0.1);
}

TEST(NormalMap, BetweenTwoEntriesTheirNormalsBlendLinearly) {
  const Normal m = two_gradients();
  const Vec3 n{1, 0, 0};
  // x = 0.3 is a quarter of the way from 0.2 to 0.6.
  const Vec3 p{0.3, 0.1, 0.1};
  const Vec3 a = m.map_normals[0].perturb(n, p), b = m.map_normals[1].perturb(n, p);
  expect_near(m.perturb(n, p), normalize(a * 0.75 + b * 0.25));
  // gradient y tilts against +y by 2/15: a = (1, −2/15, 0)/|…|, b = (1, 0, −2/15)/|…|.
  expect_near(a, normalize(Vec3{1, -2.0 / 15, 0}));
  const Vec3 mid = m.perturb(n, {0.4, 0.1, 0.1});
  EXPECT_NEAR(mid.y, mid.z, 1e-9);
  EXPECT_LT(mid.y, 0);
  EXPECT_NEAR(length(mid), 1, 1e-12);
}

TEST(NormalMap, TransformationsMoveThePatternAndTheEntries) {
  Normal m = two_gradients();
  const Normal original = m;
  m.transform(Transform::translate({1, 0, 0}));
  const Vec3 n = normalize(Vec3{0, 1, 1});
  expect_near(m.perturb(n, {1.3, 0.2, 0.5}), original.perturb(n, {0.3, 0.2, 0.5}));
}

TEST(NormalMap, ParsesEntriesDeclaredNormalsAndSorts) {
  const auto d = parse(
      "#declare W = normal { waves 0.8 }\n"
      "sphere { 0, 1 normal { gradient x normal_map {\n"
      "  [1 W]\n"
      "  [0 ripples 0.5 scale 2] } translate y } }");
  ASSERT_EQ(d.objects.size(), 1u);
  const Normal& n = d.objects[0].texture->normal;
  ASSERT_TRUE(n.mapped());
  EXPECT_EQ(n.kind, PatternKind::gradient);
  EXPECT_EQ(n.map_values, (std::vector<double>{0, 1}));
  EXPECT_EQ(n.map_normals[0].kind, PatternKind::ripples);
  EXPECT_EQ(n.map_normals[0].amount, 0.5);
  EXPECT_EQ(n.map_normals[1].kind, PatternKind::waves);
  EXPECT_EQ(n.map_normals[1].amount, 0.8);
  // `translate y` after the map moved the entries too (the ripples' own scale 2 first).
  const Vec3 p = n.map_normals[0].world_from_pattern.point({0, 0, 0});
  EXPECT_NEAR(p.y, 1, 1e-12);
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_NE(d.warnings[0].find("test.pov:2:46: warning: normal_map entries are not in increasing order"),
            std::string::npos)
      << d.warnings[0];
}

TEST(NormalMap, BadInputIsAnErrorAtItsPlace) {
  struct Case {
    const char* text;
    unsigned column;
  };
  for (const Case& c : {Case{"sphere { 0, 1 normal { bozo normal_map { } } }", 40},
                        Case{"sphere { 0, 1 normal { bozo normal_map { 0.5 bumps } } }", 42},
                        Case{"sphere { 0, 1 normal { bozo normal_map { [0.5 bumps } } }", 53},
                        Case{"sphere { 0, 1 normal { bozo normal_map { [0.5 undeclared_thing] } } }", 47}}) {
    try {
      parse(c.text);
      ADD_FAILURE() << "no error: " << c.text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.loc().line, 1u) << c.text;
      EXPECT_EQ(e.loc().column, c.column) << c.text << ": " << e.what();
    }
  }
}

TEST(NormalMap, WithoutAPatternItIsIgnoredWithAWarning) {
  const auto d = parse("sphere { 0, 1 normal { normal_map { [0 bumps] [1 dents] } } }");
  EXPECT_FALSE(d.objects[0].texture->normal.mapped());
  EXPECT_FALSE(d.objects[0].texture->normal.active());
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_NE(d.warnings[0].find("normal_map without a pattern"), std::string::npos) << d.warnings[0];
}

}  // namespace
}  // namespace solidray

namespace solidray {
namespace {

TEST(NormalList, TheSelectedEntryPerturbsAlone) {
  const auto d = parse(
      "#declare A = normal { gradient y 1 }\n"
      "sphere { 0, 1 normal { checker normal { A } normal { gradient z 1 } translate x } }\n"
      "sphere { 0, 1 normal { hexagon normal { A } } }\n"
      "sphere { 0, 1 normal { checker 0.5 } }");
  const Normal& c = d.objects[0].texture->normal;
  ASSERT_EQ(c.kind, PatternKind::checker);
  ASSERT_EQ(c.map_normals.size(), 2u);
  EXPECT_TRUE(c.map_values.empty());
  const Vec3 n{1, 0, 0};
  // p and q lie in neighbouring cells of the checker, so they select different entries.
  const Vec3 p{1.5, 0.5, 0.5}, q{0.5, 0.5, 0.5};
  const Vec3 a = c.perturb(n, p), b = c.perturb(n, q);
  EXPECT_NEAR(a.x, b.x, 1e-9);
  EXPECT_GT(length(a - b), 0.1);  // different entries
  const Vec3 ea = c.map_normals[0].perturb(n, p), eb = c.map_normals[1].perturb(n, p);
  EXPECT_TRUE(length(a - ea) < 1e-12 || length(a - eb) < 1e-12);
  // hexagon: three entries, the missing ones the default normal (smooth).
  const Normal& h = d.objects[1].texture->normal;
  ASSERT_EQ(h.map_normals.size(), 3u);
  EXPECT_FALSE(h.map_normals[2].active());
  // checker with an amount instead of entries: a value pattern (below), no warning.
  EXPECT_TRUE(d.objects[2].texture->normal.active());
  EXPECT_FALSE(d.objects[2].texture->normal.mapped());
  EXPECT_EQ(d.objects[2].texture->normal.amount, 0.5);
  EXPECT_TRUE(d.warnings.empty());
  EXPECT_THROW(parse("sphere { 0, 1 normal { checker normal { bumps } normal_map { [0 bumps] } } }"), InputError);
}

}  // namespace
}  // namespace solidray

namespace solidray {
namespace {

// average normal_map { [w N] … }: Σ wᵢ·Nᵢ(n) / Σ wᵢ, normalised; the weights are optional
// (1), kept in the order written (not sorted), and declared normals may be entries.
TEST(NormalMap, AverageWeighsTheEntriesPerturbedNormals) {
  const auto d = parse(
      "#declare N = normal { gradient y 1 }\n"
      "sphere { 0, 1 normal { average normal_map { [3 gradient x 1] [N] [0.5 gradient z 2] } } }");
  ASSERT_EQ(d.objects.size(), 1u);
  const Normal& m = d.objects[0].texture->normal;
  ASSERT_EQ(m.kind, PatternKind::average);
  ASSERT_EQ(m.map_values, (std::vector<double>{3, 1, 0.5}));
  ASSERT_TRUE(m.active());
  EXPECT_TRUE(d.warnings.empty());
  const Vec3 n = normalize(Vec3{1, -2, 0.5});
  const Vec3 p{0.3, 0.45, 0.8};
  const Vec3 sum = m.map_normals[0].perturb(n, p) * 3 + m.map_normals[1].perturb(n, p) + m.map_normals[2].perturb(n, p) * 0.5;
  const Vec3 got = m.perturb(n, p);
  EXPECT_NEAR(got.x, normalize(sum).x, 1e-12);
  EXPECT_NEAR(got.y, normalize(sum).y, 1e-12);
  EXPECT_NEAR(got.z, normalize(sum).z, 1e-12);
  EXPECT_NEAR(length(got), 1, 1e-12);
  // One entry: that entry's normal.
  const auto one = parse("sphere { 0, 1 normal { average normal_map { [2 gradient x 1] } } }");
  const Normal& o = one.objects[0].texture->normal;
  const Vec3 a = o.perturb(n, p), b = o.map_normals[0].perturb(n, p);
  EXPECT_NEAR(a.x, b.x, 1e-12);
  EXPECT_NEAR(a.y, b.y, 1e-12);
}

// A list pattern with a bump amount: its entry number differentiated numerically, so the
// surface is flat inside the cells and tilts within the slope's step of an edge. POV-Ray's
// normals of `plane { y, 0 normal { hexagon 1.6 } }` (read back through slope pigments,
// 16-bit); its renders of checker, brick, square, triangular and hexagon normals, scaled and
// rotated, with an accuracy and without an amount, were the same as solidray's to 5·10⁻⁵.
TEST(NormalList, WithABumpAmountTheEntryNumberIsDifferentiated) {
  const auto d = parse("plane { y, 0 normal { hexagon 1.6 } }\nplane { y, 0 normal { brick, 0.7 } }");
  const Normal& h = d.objects[0].texture->normal;
  EXPECT_EQ(h.kind, PatternKind::hexagon);
  EXPECT_EQ(h.amount, 1.6);
  const Vec3 up{0, 1, 0};
  struct Probe {
    Vec3 p, n;
  };
  const Probe probes[] = {
      {{1.995, 0, -0.005}, {0.86351, 0.07631, -0.49855}},  // near an edge
      {{1.945, 0, -0.005}, {0.44968, 0.43722, -0.77887}},
      {{0.995, 0, 0.995}, {0, 1, 0}},  // inside a cell
  };
  for (const Probe& q : probes) {
    const Vec3 got = h.perturb(up, q.p);
    EXPECT_NEAR(length(got - q.n), 0, 5e-5) << q.p.x << " " << q.p.z;
  }
  EXPECT_EQ(d.objects[1].texture->normal.kind, PatternKind::brick);
  EXPECT_EQ(d.objects[1].texture->normal.amount, 0.7);
}

}  // namespace
}  // namespace solidray
