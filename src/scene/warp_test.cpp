// The warps against POV-Ray 3.7: each expected point is what POV-Ray's
// `function { pattern { gradient x|y|z scale 1000 translate -500*x|y|z warp { … } } }` gave
// (read back as coordinates) at the point, printed with #debug at parse time.

#include "scene/warp.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace solidray {
namespace {

struct Case {
  Vec3 p, q;
};

void expect_near(const Vec3& a, const Vec3& b, double tolerance, const Vec3& at) {
  EXPECT_NEAR(a.x, b.x, tolerance) << at.x << ' ' << at.y << ' ' << at.z;
  EXPECT_NEAR(a.y, b.y, tolerance) << at.x << ' ' << at.y << ' ' << at.z;
  EXPECT_NEAR(a.z, b.z, tolerance) << at.x << ' ' << at.y << ' ' << at.z;
}

TEST(RepeatWarp, OffsetAndFlipMatchPovRay) {
  // warp { repeat 2*x offset <0.1, 0.2, 0.3> flip <1, 0, 1> }
  RepeatWarp w;
  w.axis = 0;
  w.width = 2;
  w.offset = {0.1, 0.2, 0.3};
  w.flip[0] = w.flip[2] = true;
  const std::vector<Case> cases = {{{0.3, 0.2, 0.1}, {0.3, 0.2, 0.1}},  {{2.3, 0.2, 0.1}, {1.8, 0.4, 0.2}},
                                   {{3.3, 0.2, 0.1}, {0.8, 0.4, 0.2}},  {{-0.7, 0.2, 0.1}, {0.6, 0, -0.4}},
                                   {{-1.7, 0.2, 0.1}, {1.6, 0, -0.4}},  {{2.0, 0.5, 0.5}, {2.1, 0.7, -0.2}},
                                   {{1.99, 0.5, 0.5}, {1.99, 0.5, 0.5}}, {{-2.0, 0.5, 0.5}, {1.9, 0.3, -0.8}}};
  for (const Case& c : cases) expect_near(repeat_warp(w, c.p), c.q, 1e-6, c.p);
}

TEST(RepeatWarp, NegativeWidth) {
  // warp { repeat -2*y flip y }
  RepeatWarp w;
  w.axis = 1;
  w.width = -2;
  w.flip[1] = true;
  const std::vector<Case> cases = {{{0.1, 0.5, 0.2}, {0.1, -0.5, 0.2}},
                                   {{0.1, -0.5, 0.2}, {0.1, -0.5, 0.2}},
                                   {{0.1, -2.5, 0.2}, {0.1, -1.5, 0.2}},
                                   {{0.1, 2.5, 0.2}, {0.1, -1.5, 0.2}}};
  for (const Case& c : cases) expect_near(repeat_warp(w, c.p), c.q, 1e-6, c.p);
}

TEST(BlackHoleWarp, FalloffStrengthAndInverseMatchPovRay) {
  BlackHoleWarp w;  // black_hole <0, 0, 0>, 1
  const std::vector<Case> plain = {{{0.1, 0, 0}, {0.181, 0, 0}},         {{0.5, 0, 0}, {0.625, 0, 0}},
                                   {{0.75, 0, 0}, {0.796875, 0, 0}},     {{1.1, 0, 0}, {1.1, 0, 0}},
                                   {{0.3, 0.4, 0}, {0.375, 0.5, 0}},     {{0.2, 0.2, 0.2}, {0.285436, 0.285436, 0.285436}},
                                   {{0, 0, 0}, {0, 0, 0}}};
  for (const Case& c : plain) expect_near(black_hole_warp(w, c.p), c.q, 1e-6, c.p);
  w.strength = 2;  // the move is capped at the distance to the centre
  expect_near(black_hole_warp(w, {0.1, 0, 0}), {0.2, 0, 0}, 1e-6, {0.1, 0, 0});
  expect_near(black_hole_warp(w, {0.75, 0, 0}), {0.84375, 0, 0}, 1e-6, {0.75, 0, 0});
  w.strength = 1;
  w.inverse = true;
  expect_near(black_hole_warp(w, {0.25, 0, 0}), {0.109375, 0, 0}, 1e-6, {0.25, 0, 0});
  expect_near(black_hole_warp(w, {0.3, 0.4, 0}), {0.225, 0.3, 0}, 1e-6, {0.3, 0.4, 0});
  w.strength = 3;
  w.falloff = 1;
  expect_near(black_hole_warp(w, {0.75, 0, 0}), {0.1875, 0, 0}, 1e-6, {0.75, 0, 0});
  expect_near(black_hole_warp(w, {0.5, 0, 0}), {0, 0, 0}, 1e-6, {0.5, 0, 0});
  BlackHoleWarp off;  // black_hole <1, 2, 3>, 1
  off.centre = {1, 2, 3};
  expect_near(black_hole_warp(off, {1, 2.3, 3.4}), {1, 2.375, 3.5}, 1e-6, {1, 2.3, 3.4});
}

TEST(BlackHoleWarp, RepeatCopiesTheHoleIntoEveryBox) {
  // black_hole <0.5, 0.5, 0>, 0.4 repeat <1, 1, 0>
  BlackHoleWarp w;
  w.centre = {0.5, 0.5, 0};
  w.radius = 0.4;
  w.repeat = {1, 1, 0};
  const std::vector<Case> cases = {{{0.7, 0.5, 0.3}, {0.701945, 0.5, 0.302917}},
                                   {{1.7, 0.5, 0.3}, {1.701945, 0.5, 0.302917}},
                                   {{-0.3, 0.5, 0.3}, {-0.298055, 0.5, 0.302917}},
                                   {{2.7, -1.5, 0.3}, {2.701945, -1.5, 0.302917}},
                                   {{0.7, 0.5, 5}, {0.7, 0.5, 5}}};
  for (const Case& c : cases) expect_near(black_hole_warp(w, c.p), c.q, 1e-6, c.p);
}

TEST(BlackHoleWarp, TurbulenceMovesEachCopyWithinItsBox) {
  // POV-Ray's jitter comes from its random table, solidray's from its hash: only the rule is
  // checked — each box's hole moves by turbulence ⊙ [0, 1)³, the same way every time.
  BlackHoleWarp w;
  w.centre = {0.5, 0.5, 0};
  w.radius = 0.3;
  w.repeat = {2, 2, 0};
  w.jitter = {0.5, 0.5, 0};
  int moved = 0;
  for (int box = 0; box < 20; ++box) {
    // The warp is the identity exactly outside the hole: find where the hole went by probing
    // points of the box at the un-jittered centre and around it.
    const Vec3 at(2.0 * box + 0.5, 0.5, 0);
    const Vec3 q = black_hole_warp(w, at);
    EXPECT_EQ(q, black_hole_warp(w, at));  // deterministic
    if (!(q == at)) ++moved;
    // Far from any possible centre (the box's corner region) nothing moves.
    const Vec3 far(2.0 * box + 1.95, 1.95, 0);
    EXPECT_EQ(black_hole_warp(w, far), far);
  }
  EXPECT_GT(moved, 0);
}

TEST(MappingWarps, MatchPovRay) {
  const Vec3 p1(0.3, 0.2, 0.1), p2(1.3, -0.7, 2.5), p3(-2, 1.5, -0.5);
  MappingWarp m;
  // planar: default, and planar <1, 2, 3>, 1 and planar y, 0.5
  expect_near(mapping_warp(WarpKind::planar, m, p2), {1.3, -0.7, 0}, 1e-6, p2);
  m.orientation = normalize(Vec3(1, 2, 3));
  m.distance = 1;
  expect_near(mapping_warp(WarpKind::planar, m, {1, 0, 0}), {1.603567, -0.534522, 0.534522}, 1e-6, {1, 0, 0});
  expect_near(mapping_warp(WarpKind::planar, m, {0, 1, 0}), {0.267261, 0.534522, 1.336306}, 1e-6, {0, 1, 0});
  m.orientation = {0, 1, 0};
  m.distance = 0.5;
  expect_near(mapping_warp(WarpKind::planar, m, p1), {0.3, -0.5, 0.2}, 1e-6, p1);
  m.orientation = normalize(Vec3(1, 1, 0));
  m.distance = 1;
  expect_near(mapping_warp(WarpKind::planar, m, p1), {0.919239, -0.565685, -0.070711}, 1e-6, p1);
  // cylindrical: default, dist_exp 1, orientation y dist_exp 2
  m = {};
  expect_near(mapping_warp(WarpKind::cylindrical, m, p1), {0.051208, 0.2, 0.316228}, 1e-6, p1);
  expect_near(mapping_warp(WarpKind::cylindrical, m, p3), {0.538990, 1.5, 2.061553}, 1e-6, p3);
  m.dist_exp = 1;
  expect_near(mapping_warp(WarpKind::cylindrical, m, p2), {0.489402, -0.7, 2.817801}, 1e-6, p2);
  m.orientation = {0, 1, 0};
  m.dist_exp = 2;
  expect_near(mapping_warp(WarpKind::cylindrical, m, p3), {2.290706, -2.061553, 1.5}, 1e-6, p3);
  // spherical: default, orientation y dist_exp 1
  m = {};
  expect_near(mapping_warp(WarpKind::spherical, m, p1), {0.051208, 0.679509, 0.374166}, 1e-6, p1);
  expect_near(mapping_warp(WarpKind::spherical, m, p2), {0.173682, 0.422494, 2.903446}, 1e-6, p2);
  m.orientation = {0, 1, 0};
  m.dist_exp = 1;
  expect_near(mapping_warp(WarpKind::spherical, m, p3), {1.374159, -2.549510, 1.785222}, 1e-6, p3);
  // toroidal: default, orientation y dist_exp 1 major_radius 2
  m = {};
  expect_near(mapping_warp(WarpKind::toroidal, m, p1), {0.051208, 0.954711, 0.712422}, 1e-6, p1);
  expect_near(mapping_warp(WarpKind::toroidal, m, p2), {0.173682, 0.441498, 1.947922}, 1e-6, p2);
  m.orientation = {0, 1, 0};
  m.dist_exp = 1;
  m.major_radius = 2;
  expect_near(mapping_warp(WarpKind::toroidal, m, p1), {0.086829, -1.695609, 1.663703}, 1e-6, p1);
  expect_near(mapping_warp(WarpKind::toroidal, m, {0.5, -3, -2}), {2.367467, -3.000631, 0.759955}, 1e-6, {0.5, -3, -2});
}

TEST(PatternWarp, ActsInsideTheTransformationsWrittenBeforeIt) {
  // pattern { … scale 2 warp { repeat x } }: the repeat is of width 1 in the scaled space,
  // i.e. 0.5 in the pattern's own.
  PatternWarp w;
  w.kind = WarpKind::repeat;
  w.repeat.axis = 0;
  w.repeat.width = 1;
  w.warp_from_pattern = Transform::scale({2, 2, 2});
  expect_near(w.apply({0.7, 0.1, 0.1}), {0.2, 0.1, 0.1}, 1e-12, {0.7, 0.1, 0.1});
}

// warp { cubic }: POV-Ray's (u, v, max |p|) on its box uv net, read back through gradient
// x, y and z (the values in [0, 1), so the pattern's own wrapping does not show); the last
// five are ties between faces, which POV-Ray settles in the order +x, +y, −x, −y, +z, −z.
TEST(CubicWarp, MatchesPovRay) {
  const std::vector<Case> cases = {
      {{0.3, 0.2, 0.1}, {0.5833333, 0.6111111, 0.3}},   {{-0.3, 0.2, 0.1}, {0.1666667, 0.6111111, 0.3}},
      {{0.1, 0.3, 0.2}, {0.4166667, 0.7222222, 0.3}},   {{0.1, -0.3, 0.2}, {0.4166667, 0.2777778, 0.3}},
      {{0.2, 0.1, 0.3}, {0.4583333, 0.5555556, 0.3}},   {{0.2, 0.1, -0.3}, {0.7916667, 0.5555556, 0.3}},
      {{-0.6, -0.4, 0.2}, {0.1666667, 0.3888889, 0.6}}, {{0.5, 0.25, -0.1}, {0.65, 0.5833333, 0.5}},
      {{0.25, -0.1, 0.5}, {0.4375, 0.4666667, 0.5}},    {{0.5, 0.5, 0.2}, {0.575, 0.6666667, 0.5}},
      {{-0.5, 0.5, 0.1}, {0.25, 0.8, 0.5}},             {{0.2, -0.5, -0.5}, {0.425, 0, 0.5}},
      {{-0.5, -0.5, 0.2}, {0.175, 0.3333333, 0.5}},     {{0.5, -0.5, 0.1}, {0.6, 0.3333333, 0.5}}};
  for (const Case& c : cases) expect_near(cubic_warp(c.p), c.q, 1e-6, c.p);
  expect_near(cubic_warp({0, 0, 0}), {0, 0, 0}, 0, {0, 0, 0});
}

}  // namespace
}  // namespace solidray
