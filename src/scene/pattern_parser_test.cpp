// Parsing slope, quilted, cells, the object pattern, tiles textures and the warps: the values
// the parsed pigments give, and the errors for bad input.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "scene/parser.hpp"
#include "scene/parser_test_support.hpp"

namespace solidray {
namespace {

const Texture& first_texture(const SceneDescription& d) {
  EXPECT_FALSE(d.objects.empty());
  EXPECT_TRUE(d.objects.at(0).texture);
  return *d.objects.at(0).texture;
}

const Pigment& first_pigment(const std::string& pigment) {
  static SceneDescription d;
  d = parse("sphere { 0, 1 pigment { " + pigment + " } }");
  return first_texture(d).pigment;
}

TEST(PatternParser, SlopeTakesTheNormal) {
  const Pigment& p = first_pigment("slope { y } color_map { [0 rgb 0] [1 rgb 1] }");
  EXPECT_EQ(p.kind, PatternKind::slope);
  EXPECT_NEAR(p.at({0, 1, 0}, {0, 1, 0}).rgb.r, 1.0, 1e-4);  // the map's end (1.00001 wrap)
  EXPECT_NEAR(p.at({1, 0, 0}, {1, 0, 0}).rgb.r, 0.5, 1e-9);
  const Pigment& q = first_pigment("slope { -y*2, 0, 0.5 altitude x*3, -1, 1 }");
  EXPECT_EQ(q.slope->direction_length, 2);
  EXPECT_EQ(q.slope->altitude_length, 3);
  EXPECT_EQ(q.slope->alt_lo, -1);
  EXPECT_EQ(q.slope->hi, 0.5);
  const Pigment& r = first_pigment("slope { point_at <1, 2, 3>, 0.1, 0.9 }");
  EXPECT_TRUE(r.slope->point_at);
  EXPECT_EQ(r.slope->point, Vec3(1, 2, 3));
  // POV-Ray 3.5's form without braces, which 3.7 still reads (advanced/balcony/terrain.inc).
  const Pigment& old = first_pigment("slope -z*2 color_map { [0 rgb 0] [1 rgb 1] }");
  EXPECT_EQ(old.kind, PatternKind::slope);
  EXPECT_EQ(old.slope->direction, Vec3(0, 0, -1));
  EXPECT_EQ(old.slope->direction_length, 2);
}

TEST(PatternParser, SlopeChoosesTexturesByTheNormal) {
  // A slope texture_map (checked against POV-Ray's render: identical pixels).
  const auto d = parse(
      "sphere { 0, 1 texture { slope { y, 0.5, 1 } texture_map { [0 finish { phong 0.1 }] [1 finish { phong 0.9 }] } } }");
  const Texture& t = first_texture(d);
  EXPECT_EQ(t.blend_at({0, 1, 0}, {0, 1, 0}).first->finish.phong, 0.9);   // facing up: the last entry
  EXPECT_EQ(t.blend_at({1, 0, 0}, {1, 0, 0}).first->finish.phong, 0.1);   // across: slope ½, stretched to 0
  EXPECT_NEAR(t.blend_at({0, 0, 0}, normalize(Vec3(1, 1, 0))).t, 0.5, 1e-9);  // 45°: slope ¾ → ½
}

TEST(PatternParser, QuiltedControlsAndCells) {
  const Pigment& p = first_pigment("quilted control0 0 control1 0");
  EXPECT_EQ(p.kind, PatternKind::quilted);
  EXPECT_NEAR(p.value({0, 0, 0}), 0.375, 1e-9);  // POV-Ray's corner value for these controls
  EXPECT_EQ(first_pigment("cells").kind, PatternKind::cells);
  const auto d = parse("sphere { 0, 1 texture { cells texture_map { [0 finish { phong 0 }] [1 finish { phong 1 }] } } }");
  const Texture::Blend b = first_texture(d).blend_at({0.5, 0.5, 0.5});
  EXPECT_EQ(b.t, first_texture(d).blend_at({0.9, 0.1, 0.2}).t);  // one value per unit cube
}

TEST(PatternParser, QuiltedNormalTiltsAsPovRays) {
  // POV-Ray 3.7's perturbed normals of `plane { y, 0.3 normal { quilted 1 } }`, read back from
  // 16-bit renders of slope x, y and z pigments on it.
  const auto d = parse("plane { y, 0.3 normal { quilted 1 } }\nplane { y, 0.3 normal { quilted 1 scale 0.5 } }");
  const Normal& n = d.objects.at(0).texture->normal;
  struct Case {
    Vec3 p, n;
  };
  const Case cases[] = {{{0.828, 0.3, 0.828}, {0.3597, 0.8609, 0.3597}},
                        {{0.047, 0.3, 0.047}, {-0.4783, 0.7366, -0.4783}},
                        {{0.359, 0.3, 0.516}, {-0.1059, 0.9943, 0.0118}}};
  for (const Case& c : cases) {
    const Vec3 got = n.perturb({0, 1, 0}, c.p);
    EXPECT_NEAR(got.x, c.n.x, 2e-3) << c.p.x << ' ' << c.p.z;
    EXPECT_NEAR(got.y, c.n.y, 2e-3) << c.p.x << ' ' << c.p.z;
    EXPECT_NEAR(got.z, c.n.z, 2e-3) << c.p.x << ' ' << c.p.z;
  }
  // The tilt does not depend on the pattern's (uniform) scale, as in POV-Ray.
  const Normal& half = d.objects.at(1).texture->normal;
  const Vec3 a = n.perturb({0, 1, 0}, {0.828, 0.3, 0.828}), b = half.perturb({0, 1, 0}, {0.414, 0.15, 0.414});
  EXPECT_NEAR(a.x, b.x, 1e-12);
  EXPECT_NEAR(a.y, b.y, 1e-12);
}

TEST(PatternParser, ObjectPatternIsInsideOrOutside) {
  const auto d = parse(
      "#declare S = sphere { <1, 0, 0>, 0.5 }\n"
      "box { -2, 2 pigment { object { S color rgb <1, 0, 0> color rgb <0, 0, 1> } translate y } }\n"
      "box { -2, 2 pigment { object { box { 0, 1 } } } }\n");
  const Pigment& p = d.objects.at(0).texture->pigment;
  EXPECT_EQ(p.kind, PatternKind::object);
  EXPECT_EQ(p.at({1, 1, 0}).rgb, Color(0, 0, 1));  // inside the moved sphere
  EXPECT_EQ(p.at({1, 0, 0}).rgb, Color(1, 0, 0));
  const Pigment& q = d.objects.at(1).texture->pigment;  // POV-Ray's default list: blue, green
  EXPECT_EQ(q.at({0.5, 0.5, 0.5}).rgb, Color(0, 1, 0));
  EXPECT_EQ(q.at({1.5, 0.5, 0.5}).rgb, Color(0, 0, 1));
}

TEST(PatternParser, ObjectAndTilesTextures) {
  const auto d = parse(
      "box { -2, 2 texture { object { sphere { 0, 1 } texture { finish { phong 1 } }, texture { finish { phong 0.5 } } } } }\n"
      "box { -2, 2 texture { tiles { texture { finish { phong 1 } } tile2 texture { finish { phong 0.5 } } } } }\n");
  const Texture& t = first_texture(d);
  ASSERT_TRUE(t.mapped());
  EXPECT_EQ(t.blend_at({0, 0, 0}).first->finish.phong, 0.5);  // inside
  EXPECT_EQ(t.blend_at({1.5, 0, 0}).first->finish.phong, 1);
  const Texture& tiles = *d.objects.at(1).texture;
  // The first texture where ⌊x⌋ + ⌊y⌋ + ⌊z⌋ is odd (POV-Ray's renders), tile2 where even.
  EXPECT_EQ(tiles.blend_at({1.5, 0.5, 0.5}).first->finish.phong, 1);
  EXPECT_EQ(tiles.blend_at({0.5, 0.5, 0.5}).first->finish.phong, 0.5);
}

TEST(PatternParser, WarpsInOrder) {
  const Pigment& p = first_pigment(
      "gradient x scale 2 warp { repeat x offset y flip x } warp { black_hole 0, 1 strength 0.5 falloff 1 inverse } "
      "warp { planar z, 1 } warp { cylindrical orientation y dist_exp 1 } warp { spherical } "
      "warp { toroidal major_radius 2 } warp { turbulence 0.5 }");
  ASSERT_EQ(p.warps.size(), 7u);
  EXPECT_EQ(p.warps[0].kind, WarpKind::repeat);
  EXPECT_TRUE(p.warps[0].repeat.flip[0]);
  EXPECT_EQ(p.warps[1].black_hole.strength, 0.5);
  EXPECT_TRUE(p.warps[1].black_hole.inverse);
  EXPECT_EQ(p.warps[2].mapping.distance, 1);
  EXPECT_EQ(p.warps[3].mapping.orientation, Vec3(0, 1, 0));
  EXPECT_EQ(p.warps[4].kind, WarpKind::spherical);
  EXPECT_EQ(p.warps[5].mapping.major_radius, 2);
  EXPECT_EQ(p.warps[6].kind, WarpKind::turbulence);
  // The repeat acts in the space scaled by 2: at x = 3 the pattern looks up x = 1 (the slab
  // [0, 2) of the scaled pattern), i.e. gradient value 0.5... of the first copy.
  const Pigment& r = first_pigment("gradient x scale 2 warp { repeat 2*x }");
  EXPECT_NEAR(r.value({3, 0, 0}), 0.5, 1e-9);
}

TEST(PatternParser, AnAveragesWarpsMoveItsEntries) {
  // As in POV-Ray's blkhole.pov, whose black holes act on an average pigment.
  const Pigment& p = first_pigment("average pigment_map { [1 gradient x] [1 gradient x] } warp { repeat 0.5 * x }");
  EXPECT_NEAR(p.at({0.7, 0, 0}).rgb.r, 0.2, 1e-9);
}

TEST(PatternParser, BlackHoleRepeatIsWidenedToFitTheHole) {
  const auto d = parse("sphere { 0, 1 pigment { bozo warp { black_hole <0.2, 0.5, 0>, 0.4 repeat <0.5, 1, 0> } } }");
  const BlackHoleWarp& b = d.objects.at(0).texture->pigment.warps.at(0).black_hole;
  EXPECT_EQ(b.centre.x, 0.4);        // moved to one radius in, as POV-Ray does
  EXPECT_NEAR(b.repeat.x, 0.8, 1e-12);  // widened to centre + radius
  EXPECT_EQ(b.repeat.y, 1);
  EXPECT_FALSE(d.warnings.empty());
}

TEST(PatternParser, BadWarpsAndPatternsAreErrors) {
  EXPECT_TRUE(contains(parse_error("sphere { 0, 1 pigment { bozo warp { repeat <1, 1, 0> } } }").what(), "one axis"));
  EXPECT_TRUE(contains(parse_error("sphere { 0, 1 pigment { bozo warp { black_hole 0, -1 } } }").what(), "positive"));
  EXPECT_TRUE(contains(parse_error("sphere { 0, 1 pigment { bozo warp { spherical major_radius 2 } } }").what(),
                       "orientation, dist_exp or '}'"));
  EXPECT_TRUE(contains(parse_error("sphere { 0, 1 pigment { slope { 0 } } }").what(), "zero vector"));
  EXPECT_TRUE(contains(parse_error("sphere { 0, 1 pigment { object { Nothing } } }").what(), "Nothing"));
  EXPECT_TRUE(contains(parse_error("sphere { 0, 1 texture { tiles { texture { } } } }").what(), "tile2"));
  const InputError e = parse_error("sphere { 0, 1 pigment { bozo warp { planar y } } }");
  EXPECT_TRUE(contains(e.what(), "after the planar warp's normal")) << e.what();
  EXPECT_EQ(e.loc().line, 1u);
  EXPECT_EQ(e.loc().column, 46u);  // the '}' where ", distance" should be
}

}  // namespace
}  // namespace solidray
