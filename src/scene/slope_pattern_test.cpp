// slope against POV-Ray 3.7: values read from its 16-bit renders of a unit sphere at the
// origin lit flat (ambient 1, diffuse 0, grey colour map, File_Gamma 1), at the pixels whose
// normals are given (orthographic camera from −z).

#include "scene/slope_pattern.hpp"

#include <gtest/gtest.h>

namespace solidray {
namespace {

SlopeParams along(const Vec3& d) {
  SlopeParams s;
  s.direction = normalize(d);
  s.direction_length = length(d);
  return s;
}

TEST(Slope, LinearInTheAngleToTheDirection) {
  const SlopeParams s = along({0, 1, 0});
  const Vec3 n1(-0.223, 0.911, -0.347), n2(-0.052, 0.395, -0.917), n3(-0.052, -0.808, -0.587);
  EXPECT_NEAR(slope_value(s, n1, n1, normalize(n1)), 0.86464, 2e-3);
  EXPECT_NEAR(slope_value(s, n2, n2, normalize(n2)), 0.62936, 2e-3);
  EXPECT_NEAR(slope_value(s, n3, n3, normalize(n3)), 0.20066, 2e-3);
  EXPECT_DOUBLE_EQ(slope_value(s, {}, {}, {0, 1, 0}), 1.0);
  EXPECT_DOUBLE_EQ(slope_value(s, {}, {}, {0, -1, 0}), 0.0);
  EXPECT_DOUBLE_EQ(slope_value(s, {}, {}, {1, 0, 0}), 0.5);
  EXPECT_DOUBLE_EQ(slope_value(s, {}, {}, {0, 0, 0}), 0.5);  // no normal known
}

TEST(Slope, LowAndHighStretchTheSlope) {
  SlopeParams s = along({0, 1, 0});
  s.lo = 0.2;
  s.hi = 0.7;
  // POV-Ray: 0.85873 (0.629 stretched); 1.329 unwrapped where it gave 0.32927 after the wave.
  const Vec3 n2(-0.052, 0.395, -0.917), n1(-0.223, 0.911, -0.347);
  EXPECT_NEAR(slope_value(s, n2, n2, normalize(n2)), 0.85873, 3e-3);
  EXPECT_NEAR(slope_value(s, n1, n1, normalize(n1)) - 1, 0.32927, 3e-3);
}

TEST(Slope, AltitudeIsAWeightedMeanWithTheHeight) {
  // slope { y*2 altitude x, -1, 1 }: (2·slope + (x + 1)/2) / 3; POV-Ray 0.70585.
  SlopeParams s = along({0, 2, 0});
  s.altitude = true;
  s.altitude_direction = {1, 0, 0};
  s.altitude_length = 1;
  s.alt_lo = -1;
  s.alt_hi = 1;
  const Vec3 n(-0.223, 0.911, -0.347);
  EXPECT_NEAR(slope_value(s, n, n, normalize(n)), 0.70585, 2e-3);
  // The altitude is of the pattern-space point: POV-Ray's `slope { y altitude x } translate
  // x*0.5 scale 2` gave 0.0624 at (−0.189, 0.636, −0.748).
  SlopeParams t = along({0, 1, 0});
  t.altitude = true;
  t.altitude_direction = {1, 0, 0};
  t.altitude_length = 1;
  const Vec3 w(-0.189, 0.636, -0.748);
  EXPECT_NEAR(slope_value(t, Vec3(w.x / 2 - 0.5, w.y / 2, w.z / 2), w, normalize(w)), 0.0624, 2e-3);
}

TEST(Slope, PointAtFacesAWorldPoint) {
  // slope { point_at <0, 5, −5> }: POV-Ray 0.82535 and 0.40690.
  SlopeParams s;
  s.point_at = true;
  s.point = {0, 5, -5};
  const Vec3 a(-0.223, 0.911, -0.347), b(-0.052, -0.808, -0.587);
  EXPECT_NEAR(slope_value(s, a, a, normalize(a)), 0.82535, 2e-3);
  EXPECT_NEAR(slope_value(s, b, b, normalize(b)), 0.40690, 2e-3);
}

}  // namespace
}  // namespace solidray
