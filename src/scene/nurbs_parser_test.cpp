// nurbs_patch { … }: the syntax, its defaults, and every bad input as an error at the place
// where the wrong value stands.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "scene/parser.hpp"
#include "scene/scene.hpp"
#include "scene/parser_test_support.hpp"

namespace solidray {
namespace {

const NurbsSurface& surface_of(const SceneDescription& s, std::size_t i) {
  return std::get<NurbsPatchDesc>(s.objects.at(i).primitive).surface;
}

TEST(ParserNurbs, DegreesSizeKnotsWeightedPointsAndModifiers) {
  const auto scene = parse(R"(
    #declare W = sqrt(2) / 2;
    #declare Corner = <1, 1, 0, W>;
    nurbs_patch {
      degree <2, 1>
      size <3, 2>
      u_knots { 0, 0, 0, 1, 1, 1 }
      v_knots { 0, 0, 2, 2 }
      points {
        <1, 0, 0>, Corner, <0, 1, 0, 1>,
        <1, 0, 2>, <1, 1, 2, W>, <0, 1, 2>
      }
      pigment { rgb 1 } translate x
    })");
  ASSERT_EQ(scene.objects.size(), 1u);
  const NurbsSurface& s = surface_of(scene, 0);
  EXPECT_EQ(s.u_degree, 2);
  EXPECT_EQ(s.v_degree, 1);
  EXPECT_EQ(s.u_count, 3);
  EXPECT_EQ(s.v_count, 2);
  EXPECT_EQ(s.v_knots, (std::vector<double>{0, 0, 2, 2}));
  ASSERT_EQ(s.points.size(), 6u);
  EXPECT_EQ(s.points[0].w, 1);
  EXPECT_EQ(s.points[1].p, Vec3(1, 1, 0));
  EXPECT_NEAR(s.points[1].w, std::sqrt(0.5), 1e-15);
  EXPECT_EQ(s.points[5].p, Vec3(0, 1, 2));
  EXPECT_EQ(scene.objects[0].world_from_object.point({0, 0, 0}), Vec3(1, 0, 0));

  // It builds into a shape the scene draws: a ray down the quarter cylinder's axis side hits it
  // at radius 1 (the object is moved by x: the axis is x = 1, y = 0).
  const Scene built = build_scene(scene);
  ASSERT_TRUE(built.accel);
  const Ray ray{{1 + 5 * std::sqrt(0.5), 5 * std::sqrt(0.5), 1}, {-1, -1, 0}};
  const auto hit = built.accel->closest_hit(ray, 0, 1e30);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, (5 - 1) / std::sqrt(2.0), 1e-9);
}

TEST(ParserNurbs, KnotsDefaultToClampedUniformAndOneNumberServesBothDirections) {
  const auto scene = parse(R"(
    nurbs_patch { degree 2 size 4
      points { <0, 0, 0>, <1, 0, 0>, <2, 0, 0>, <3, 0, 0>,
               <0, 0, 1>, <1, 1, 1>, <2, 1, 1>, <3, 0, 1>,
               <0, 0, 2>, <1, 1, 2>, <2, 1, 2>, <3, 0, 2>,
               <0, 0, 3>, <1, 0, 3>, <2, 0, 3>, <3, 0, 3> } })");
  const NurbsSurface& s = surface_of(scene, 0);
  EXPECT_EQ(s.u_degree, 2);
  EXPECT_EQ(s.v_degree, 2);
  EXPECT_EQ(s.u_count, 4);
  EXPECT_EQ(s.u_knots, (std::vector<double>{0, 0, 0, 0.5, 1, 1, 1}));
  EXPECT_EQ(s.v_knots, s.u_knots);
  const NurbsPatch patch(s);
  EXPECT_EQ(patch.point(0, 0), Vec3(0, 0, 0));  // clamped: through the corners
  EXPECT_EQ(patch.point(1, 1), Vec3(3, 0, 3));
}

// Each error names what is wrong and points at it (line and column of the value).
TEST(ParserNurbs, BadInputIsAnErrorAtItsPlace) {
  const std::string head = "nurbs_patch {\n  degree <1, 1> size <2, 2>\n";
  const std::string points = "  points { <0, 0, 0>, <1, 0, 0>, <0, 0, 1>, <1, 0, 1> }\n}";
  struct Case {
    std::string text, message;
    unsigned line, column;
  };
  const Case cases[] = {
      {head + "  u_knots { 0, 0, 1 }\n" + points,
       "the u_knots need 4 knots (2 points + degree 1 + 1), but 3 were given", 3, 21},
      {head + "  u_knots { 0, 0.5, 0.2, 1 }\n" + points, "must not decrease, but knot 3 (0.2) is less than knot 2", 3,
       21},
      {head + "  v_knots { 0, 1, 1, 2 }\n" + points, "leave an empty parameter range", 3, 24},
      {head + "  points { <0, 0, 0>, <1, 0, 0>, <0, 0, 1> }\n}", "needs 4 control points, but has 3", 3, 44},
      {head + "  points { <0, 0, 0>, <1, 0, 0, 0>, <0, 0, 1>, <1, 0, 1> }\n}",
       "the weight of control point 2 must be positive, not 0", 3, 23},
      {head + "  points { <0, 0, 0>, <1, 0, 0, -2>, <0, 0, 1>, <1, 0, 1> }\n}", "must be positive, not -2", 3, 23},
      {head + "  points { <0, 0, 0>, <1, 0>, <0, 0, 1>, <1, 0, 1> }\n}", "must be <x, y, z> or <x, y, z, weight>", 3,
       23},
      {"nurbs_patch {\n  degree <0, 1> size <2, 2>\n" + points, "whole numbers from 1 to 7, not 0", 2, 10},
      {"nurbs_patch {\n  degree <1.5, 1> size <2, 2>\n" + points, "whole numbers from 1 to 7, not 1.5", 2, 10},
      {"nurbs_patch {\n  degree <3, 1> size <2, 2>\n" + points, "needs at least 4 control points in u, not 2", 2, 22},
      {"nurbs_patch {\n  size <2, 2>\n" + points, "needs its degree", 4, 1},
      {"nurbs_patch {\n  degree 1\n" + points, "size <u, v> must come before its points", 3, 10},
      {head + "}", "needs its control points", 3, 1},
      {head + "  points { <0, 0, 0>, <1, 0, 0>, <0, 0, 1>, <1, 0, 1>, <1, 1, 1> }\n}", "this is one more", 3, 56},
      {"nurbs_patch {\n  degree 1 size <1000, 1001>\n" + points, "at most 1000000 control points", 2, 17},
      {"nurbs_patch {\n  degree 1 size 2 degree 2\n" + points, "the nurbs_patch degree is given twice", 2, 19},
      {head + "  points { <0, 0, 0>, <1, 0, 0>, <0, 0, 1>, <1e300, 0, 1, 1e300> }\n}",
       "control point 4 times its weight", 3, 45},
  };
  for (const Case& c : cases) {
    const InputError e = parse_error(c.text);
    EXPECT_TRUE(contains(e.what(), c.message)) << e.what() << "\nfor:\n" << c.text;
    EXPECT_EQ(e.loc().line, c.line) << e.what() << "\nfor:\n" << c.text;
    EXPECT_EQ(e.loc().column, c.column) << e.what() << "\nfor:\n" << c.text;
  }
}

}  // namespace
}  // namespace solidray
