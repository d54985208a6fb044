#include "render/optics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace solidray {
namespace {

TEST(Optics, FresnelAtNormalIncidenceGrazingAndTotalInternalReflection) {
  // Head on: ((n − 1)/(n + 1))², 0.04 for glass.
  EXPECT_NEAR(fresnel_reflectance(1.0, 1.5), 0.04, 1e-12);
  EXPECT_NEAR(fresnel_reflectance(1.0, 1.0 / 1.5), 0.04, 1e-12);
  EXPECT_NEAR(fresnel_reflectance(1.0, 1.0), 0.0, 1e-12);
  EXPECT_EQ(fresnel_reflectance(0.0, 1.0), 0.0);  // grazing with no boundary: not 0/0
  // Grazing incidence reflects everything.
  EXPECT_NEAR(fresnel_reflectance(0.0, 1.5), 1.0, 1e-12);
  // Beyond the critical angle (41.8° from glass to air) all light is reflected.
  EXPECT_EQ(fresnel_reflectance(std::cos(50 * M_PI / 180), 1.0 / 1.5), 1.0);
  // At 45° into glass: the mean of the s and p reflectances from Snell's law.
  const double ci = std::cos(M_PI / 4), st = std::sin(M_PI / 4) / 1.5, ct = std::sqrt(1 - st * st);
  const double rs = (ci - 1.5 * ct) / (ci + 1.5 * ct), rp = (ct - 1.5 * ci) / (ct + 1.5 * ci);
  EXPECT_NEAR(fresnel_reflectance(ci, 1.5), 0.5 * (rs * rs + rp * rp), 1e-12);
}

TEST(Optics, RefractionFollowsSnellsLaw) {
  const double theta = 30 * M_PI / 180;
  const Vec3 d{std::sin(theta), -std::cos(theta), 0};
  const Vec3 n{0, 1, 0};
  const double eta = 1.0 / 1.5;
  const auto t = refract_direction(d, n, eta);
  ASSERT_TRUE(t);
  EXPECT_NEAR(length(*t), 1.0, 1e-12);
  EXPECT_NEAR(t->x, eta * std::sin(theta), 1e-12);  // sin θt = η sin θi
  EXPECT_LT(t->y, 0);
  EXPECT_NEAR(t->z, 0, 1e-15);
  // Head on it goes straight through.
  const auto straight = refract_direction({0, -1, 0}, n, eta);
  EXPECT_NEAR(straight->y, -1, 1e-12);
}

TEST(Optics, TotalInternalReflectionBeyondTheCriticalAngle) {
  const Vec3 n{0, 1, 0};
  const double critical = std::asin(1 / 1.5);
  auto dir = [](double a) { return Vec3{std::sin(a), -std::cos(a), 0}; };
  EXPECT_TRUE(refract_direction(dir(critical - 1e-6), n, 1.5));
  EXPECT_FALSE(refract_direction(dir(critical + 1e-6), n, 1.5));
}

// Mirror rays under a tilted normal, in the plane of incidence (y up, the eye looking
// down at elevation a along +z; a tilt of b turns the normal towards −z, away from the eye
// for b < 0). POV-Ray's renders give the mirror ray's elevation a + 2b while it stays above
// the surface, −(a + 2b) where it would dip below while the normal still faces the eye
// (−a < b), and the untilted mirror's a once the normal faces away (b < −a).
TEST(Optics, MirrorRaysStayAboveTheSurface) {
  const double a = 20 * M_PI / 180;
  const Vec3 d(0, -std::sin(a), std::cos(a));
  const Vec3 g(0, 1, 0);
  auto elevation = [&](double b_degrees) {
    const double b = b_degrees * M_PI / 180;
    const Vec3 n(0, std::cos(b), -std::sin(b));
    const Vec3 r = mirror_direction(d, n, g);
    EXPECT_NEAR(length(r), 1.0, 1e-12);
    EXPECT_NEAR(r.x, 0.0, 1e-12);
    return std::asin(r.y) * 180 / M_PI;
  };
  EXPECT_NEAR(elevation(0), 20, 1e-9);
  EXPECT_NEAR(elevation(7), 34, 1e-9);     // towards the eye: the plain mirror
  EXPECT_NEAR(elevation(-5), 10, 1e-9);    // away, still above the surface
  EXPECT_NEAR(elevation(-15), 10, 1e-9);   // would dip 10° below: mirrored about the surface
  EXPECT_NEAR(elevation(-19), 18, 1e-9);
  EXPECT_NEAR(elevation(-25), 20, 1e-9);   // the normal faces away: the untilted mirror
  EXPECT_NEAR(elevation(-60), 20, 1e-9);
  // Untilted, it is the plain mirror whatever the direction.
  const Vec3 r = mirror_direction(normalize(Vec3(0.3, -0.5, 0.8)), g, g);
  EXPECT_NEAR(r.y, 0.5 / length(Vec3(0.3, -0.5, 0.8)), 1e-12);
}

// A ray refracts by the tilted normal turned to face it: a tilt away from the eye past the
// view's grazing angle bends the ray back out of the surface (POV-Ray's renders: a slab of
// ior 1.33 under an 11.3° tilt, seen 9.3° below the horizon, sends the ray up at 30°).
TEST(Optics, RefractionByATiltedNormalThatFacesAway) {
  const double a = 9.3 * M_PI / 180, b = std::atan(0.2);
  const Vec3 d(0, -std::sin(a), std::cos(a));
  const Vec3 n(0, std::cos(b), std::sin(b));  // tilted away: it faces along d
  ASSERT_GT(dot(d, n), 0);
  EXPECT_EQ(refraction_normal(d, n), -n);
  EXPECT_EQ(refraction_normal(d, -n), -n);
  const std::optional<Vec3> dir = refract_direction(d, refraction_normal(d, n), 1 / 1.33);
  ASSERT_TRUE(dir);
  EXPECT_NEAR(std::asin(dir->y) * 180 / M_PI, 30.0, 0.1);
}

// Where refracted rays and photons start (refracted_start_side): behind the surface for an
// ordinary refraction, along the new direction where a tilted normal bent it back out or the
// surface's normal is interpolated.
TEST(Optics, RefractedRaysStartBehindTheSurfaceUnlessTheyHeadBackOut) {
  const Vec3 n(0, 1, 0);  // the side the ray arrives from
  const Vec3 d = normalize(Vec3(1, -1, 0));
  const std::optional<Vec3> bent = refract_direction(d, n, 1 / 1.5);
  ASSERT_TRUE(bent);
  EXPECT_EQ(refracted_start_side(*bent, n, false), -n);
  EXPECT_EQ(refracted_start_side(d, n, false), -n);  // straight on (equal iors)
  const Vec3 grazing = normalize(Vec3(1, -1e-12, 0));
  EXPECT_EQ(refracted_start_side(grazing, n, false), -n);
  const Vec3 back_out = normalize(Vec3(1, 0.3, 0));  // refraction_normal turned it back above
  EXPECT_EQ(refracted_start_side(back_out, n, false), back_out);
  EXPECT_EQ(refracted_start_side(*bent, n, true), *bent);  // smooth: along its own direction
  EXPECT_EQ(refracted_start_side(back_out, n, true), back_out);
}

TEST(Optics, InteriorFadePolynomialAndExponential) {
  Interior i;
  EXPECT_EQ(interior_fade(i, 5.0), Color(1.0));  // no fade_power: no fade
  i.fade_distance = 2;
  i.fade_power = 2;
  i.fade_color = Color(0.2, 0.5, 1.0);
  // fade_color + (1 − fade_color) / (1 + (d/D)^P); at d = D half the way to fade_color.
  const Color at_d = interior_fade(i, 2.0);
  EXPECT_NEAR(at_d.r, 0.2 + 0.8 / 2, 1e-12);
  EXPECT_NEAR(at_d.g, 0.5 + 0.5 / 2, 1e-12);
  EXPECT_NEAR(at_d.b, 1.0, 1e-12);
  EXPECT_NEAR(interior_fade(i, 4.0).r, 0.2 + 0.8 / 5, 1e-12);
  i.fade_power = 1001;  // exponential: exp(−(1 − fade_color)·d/D)
  EXPECT_NEAR(interior_fade(i, 3.0).r, std::exp(-0.8 * 1.5), 1e-12);
  EXPECT_NEAR(interior_fade(i, 3.0).b, 1.0, 1e-12);
}

// A fade_distance without a fade_power halves what leaves the interior (towards fade_color),
// whatever the distance, as POV-Ray 3.7 renders it; interior_fade (shadow rays, photons)
// does not fade then.
TEST(Optics, ExitFadeWithFadePowerZeroIsHalfWayToFadeColor) {
  Interior i;
  EXPECT_EQ(interior_exit_fade(i, 5.0), Color(1.0));  // no fade_distance: no fade
  i.fade_distance = 1;
  i.fade_color = Color(1, 0.5, 0);
  for (double d : {0.01, 1.0, 100.0}) {
    const Color c = interior_exit_fade(i, d);
    EXPECT_NEAR(c.r, 1.0, 1e-12);
    EXPECT_NEAR(c.g, 0.75, 1e-12);
    EXPECT_NEAR(c.b, 0.5, 1e-12);
  }
  EXPECT_EQ(interior_fade(i, 1.0), Color(1.0));
  i.fade_power = 2;
  EXPECT_EQ(interior_exit_fade(i, 1.0), interior_fade(i, 1.0));
}

TEST(Optics, LightFade) {
  Light l;
  EXPECT_EQ(light_fade(l, 100), 1.0);
  l.fade_distance = 2;
  l.fade_power = 2;
  EXPECT_NEAR(light_fade(l, 2), 1.0, 1e-12);  // 2 / (1 + 1)
  EXPECT_NEAR(light_fade(l, 0), 2.0, 1e-12);
  EXPECT_NEAR(light_fade(l, 4), 2.0 / 5, 1e-12);
}

TEST(Optics, SpotlightHotspotSmoothEdgeAndOutside) {
  Light l;
  l.kind = LightKind::spotlight;
  l.axis = {0, -1, 0};
  l.cos_radius = std::cos(10 * M_PI / 180);
  l.cos_falloff = std::cos(20 * M_PI / 180);
  auto at = [](double deg) { return Vec3{std::sin(deg * M_PI / 180), -std::cos(deg * M_PI / 180), 0}; };
  EXPECT_NEAR(spotlight_factor(l, at(0)), 1.0, 1e-12);
  EXPECT_NEAR(spotlight_factor(l, at(9)), 1.0, 1e-12);
  EXPECT_EQ(spotlight_factor(l, at(21)), 0.0);
  const double c = std::cos(15 * M_PI / 180);
  const double u = (c - l.cos_falloff) / (l.cos_radius - l.cos_falloff);
  EXPECT_NEAR(spotlight_factor(l, at(15)), 3 * u * u - 2 * u * u * u, 1e-12);
  l.tightness = 10;  // cos φ^tightness inside the hotspot too
  EXPECT_NEAR(spotlight_factor(l, at(5)), std::pow(std::cos(5 * M_PI / 180), 10), 1e-12);
}

// The weight each lightlet gets in the mean, from a sample that is 1 at one lightlet.
double lightlet_weight(int n1, int n2, int adaptive, int u0, int v0) {
  return area_light_mean(n1, n2, adaptive, [&](int u, int v) { return Color(u == u0 && v == v0 ? 1.0 : 0.0); }).r;
}

TEST(Optics, CylinderLightBeam) {
  Light light;
  light.kind = LightKind::cylinder;
  light.beam_radius = 1;
  light.beam_falloff = 3;
  EXPECT_EQ(cylinder_factor(light, 5, 0), 1.0);    // on the axis
  EXPECT_EQ(cylinder_factor(light, 5, 0.99), 1.0);  // inside the hotspot (tightness 0)
  EXPECT_NEAR(cylinder_factor(light, 5, 2), 0.5, 1e-12);  // halfway: smoothstep(½) = ½
  EXPECT_EQ(cylinder_factor(light, 5, 3), 0.0);
  EXPECT_EQ(cylinder_factor(light, -1, 0), 0.0);  // behind the light
  light.tightness = 2;
  EXPECT_NEAR(cylinder_factor(light, 5, 0.6), 0.8 * 0.8, 1e-12);  // (1 − 0.6/3)²
  EXPECT_NEAR(cylinder_factor(light, 5, 2), (1.0 / 9) * 0.5, 1e-12);
  EXPECT_EQ(cylinder_factor(light, 5, std::nan("")), 0.0);
}

TEST(Optics, AreaLightWeightsAreUniformForPowersOfTwo) {
  for (int u = 0; u < 4; ++u)
    for (int v = 0; v < 4; ++v) EXPECT_NEAR(lightlet_weight(4, 4, 100, u, v), 1.0 / 16, 1e-12);
  EXPECT_NEAR(lightlet_weight(2, 1, 100, 0, 0), 0.5, 1e-12);
}

TEST(Optics, AreaLightSplitsOddGridsUnevenly) {
  // 3 × 1: the blocks [0,1] and [1,2] share the middle lightlet, which counts twice:
  // weights ¼, ½, ¼.
  EXPECT_NEAR(lightlet_weight(3, 1, 100, 0, 0), 0.25, 1e-12);
  EXPECT_NEAR(lightlet_weight(3, 1, 100, 1, 0), 0.5, 1e-12);
  EXPECT_NEAR(lightlet_weight(3, 1, 100, 2, 0), 0.25, 1e-12);
}

TEST(Optics, AdaptiveAreaLightSamplesOnlyCornersWhereTheyAgree) {
  int calls = 0;
  const Color c = area_light_mean(8, 8, 0, [&](int, int) {
    ++calls;
    return Color(0.5);
  });
  EXPECT_EQ(calls, 4);  // adaptive 0 and equal corners: no subdivision
  EXPECT_NEAR(c.r, 0.5, 1e-12);
  calls = 0;
  area_light_mean(8, 8, 0, [&](int u, int) {
    ++calls;
    return Color(u < 4 ? 0.0 : 1.0);
  });
  EXPECT_GT(calls, 4);  // the corners differ: the grid is refined
}

TEST(Optics, MetallicTint) {
  // Face on, F(0) ≈ 0: the highlight takes the pigment's colour in proportion to m.
  const Color c = metallic_tint(1.0, 1.0, Color(1, 0.5, 0));
  const double f0 = metallic_curve(0);
  EXPECT_NEAR(c.r, 1.0, 1e-12);
  EXPECT_NEAR(c.g, 1 + (1 - f0) * (0.5 - 1), 1e-12);
  EXPECT_NEAR(metallic_curve(1.0), 1.0, 1e-6);   // grazing: F clamps to 1, no tint
  EXPECT_EQ(metallic_tint(0.0, 0.3, Color(0.2)), Color(1.0));
}

}  // namespace
}  // namespace solidray
