#include "render/media.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace solidray {
namespace {

// POV-Ray 3.7's own values come from 16-bit renders written with File_Gamma=1.0 (within
// 1/65535 of the linear value): an orthographic camera looking along +z through a hollow box
// of depth d filled with the medium, over black (emission) or a white ambient plane
// (transmittance).
constexpr double pov = 2.5e-5;

// As the POV-Ray scenes measured wrote it: `samples 1, 1` (not the default).
Media constant_media(double emission, double absorption) {
  Media m;
  m.samples_min = m.samples_max = 1;
  m.emission = Color(emission);
  m.absorption = Color(absorption);
  return m;
}

// density z over the box's depth 0 … 1 (gradient z with a grey ramp), as a pigment.
Pigment linear_density_along_z() {
  Pigment d;
  d.kind = PatternKind::gradient;
  d.gradient_axis = {0, 0, 1};
  d.world_from_pattern = Transform::scale({2, 2, 2});
  d.color_map = ColorMap{{{0, ColorFT{Color(0.0)}}, {0.5, ColorFT{Color(1.0)}}}};
  return d;
}

MediaSegment along_z(const Media& m, double depth) {
  const Media* list[] = {&m};
  return integrate_media(list, {0, 0, 0}, {0, 0, 1}, depth, 1234, nullptr);
}

TEST(Media, ConstantAbsorptionPassesExactlyExpOfTheOpticalDepth) {
  for (double sigma : {0.5, 1.0, 2.0})
    for (double d : {1.0, 2.0, 3.7}) {
      const MediaSegment s = along_z(constant_media(0, sigma), d);
      EXPECT_NEAR(s.transmittance.r, std::exp(-sigma * d), 1e-12);
      EXPECT_EQ(s.added.g, 0.0);
    }
  // POV-Ray: exp(−2) = 0.13533, exp(−4) = 0.01831 for depth 2.
  EXPECT_NEAR(along_z(constant_media(0, 1), 2).transmittance.r, 0.13533, pov);
  EXPECT_NEAR(along_z(constant_media(0, 2), 2).transmittance.r, 0.01831, pov);
}

TEST(Media, ConstantEmissionIsTheStepSumAndTendsToTheClosedForm) {
  // Emission alone: e·d, whatever the sampling.
  EXPECT_NEAR(along_z(constant_media(0.5, 0), 1).added.r, 0.5, 1e-12);
  // With absorption: e·L·Σₖ exp(−σ·k·L) over Q = max(2, ⌊N/2⌋ + 1) steps, POV-Ray's values.
  const struct {
    double e, sigma, d;
    int samples;
    double pov_value;
  } cases[] = {{0.1, 0.5, 1, 1, 0.08894}, {0.1, 1, 1, 1, 0.08032}, {0.1, 2, 1, 1, 0.06839}, {0.1, 0.5, 2, 1, 0.16065},
               {0.1, 1, 2, 1, 0.13678},   {0.1, 2, 2, 1, 0.11353},  {0.1, 1, 2, 5, 0.11847},  {1, 2, 1, 4, 0.59234},
               {1, 2, 1, 6, 0.54939},     {1, 2, 1, 9, 0.52454},    {1, 2, 1, 10, 0.50838},   {1, 2, 1, 17, 0.48215},
               {1, 2, 1, 33, 0.45826},    {1, 2, 1, 100, 0.44086}};
  for (const auto& c : cases) {
    Media m = constant_media(c.e, c.sigma);
    m.samples_min = m.samples_max = c.samples;
    EXPECT_NEAR(along_z(m, c.d).added.r, c.pov_value, pov) << c.sigma << " " << c.d << " " << c.samples;
  }
  // Many samples: the closed form e·(1 − exp(−σd))/σ.
  Media m = constant_media(1, 2);
  m.samples_min = m.samples_max = 10000;
  EXPECT_NEAR(along_z(m, 1).added.r, (1 - std::exp(-2.0)) / 2, 1e-3);
}

TEST(Media, TheDefaultSamplesAreTen) {
  // POV-Ray without a `samples` statement: 0.10167 for emission 0.1, absorption 1 over depth
  // 2, and 0.09386 with `density { rgb 0.85 }` — six steps, as samples 10 gives.
  Media m;
  m.emission = Color(0.1);
  m.absorption = Color(1.0);
  EXPECT_NEAR(along_z(m, 2).added.r, 0.10167, pov);
  Pigment thin;
  thin.colors = {ColorFT{Color(0.85)}};
  m.densities = {thin};
  EXPECT_NEAR(along_z(m, 2).added.r, 0.09386, pov);
}

TEST(Media, IntervalsCountOnlyWithADensity) {
  // POV-Ray: a medium without a density block gives the same for intervals 1, 2 and 3; with
  // `density { rgb 1 }` (the same medium) 0.13678, 0.10988 and 0.10167.
  const double with_density[] = {0.13678, 0.10988, 0.10167};
  for (int intervals : {1, 2, 3}) {
    Media m = constant_media(0.1, 1);
    m.intervals = intervals;
    EXPECT_NEAR(along_z(m, 2).added.r, 0.13678, pov);
    Pigment one;
    one.colors = {ColorFT{Color(1.0)}};
    m.densities = {one};
    EXPECT_NEAR(along_z(m, 2).added.r, with_density[intervals - 1], pov) << intervals;
  }
}

TEST(Media, DensitySamplesSitWherePovRaySamples) {
  // A linear density z over depth 1, emission 1: POV-Ray's values for these samples and
  // intervals (the exact integral is 0.5).
  const struct {
    int samples, intervals;
    double e, sigma, pov_value, pov_transmittance;
  } cases[] = {{1, 1, 1, 0, 0.33333, 1},         {4, 1, 1, 0, 0.37501, 1},         {6, 1, 1, 0, 0.40000, 1},
               {100, 1, 1, 0, 0.49038, 1},       {1, 2, 1, 0, 0.41666, 1},         {1, 5, 1, 0, 0.46667, 1},
               {4, 3, 1, 0, 0.45834, 1},         {1, 1, 0, 2, 0, 0.51342},         {1, 1, 1, 2, 0.29496, 0.51342},
               {4, 1, 1, 2, 0.30594, 0.4723666}, {1, 2, 1, 2, 0.32279, 0.43459},  {4, 3, 1, 2, 0.31966, 0.39985},
               {1, 3, 1, 2, 0.32319, 0.41111}};
  for (const auto& c : cases) {
    Media m = constant_media(c.e, c.sigma);
    m.samples_min = m.samples_max = c.samples;
    m.intervals = c.intervals;
    m.densities = {linear_density_along_z()};
    const MediaSegment s = along_z(m, 1);
    EXPECT_NEAR(s.added.r, c.pov_value, pov) << c.samples << " " << c.intervals;
    EXPECT_NEAR(s.transmittance.r, c.pov_transmittance, pov) << c.samples << " " << c.intervals;
  }
}

TEST(Media, TransmittanceAloneMatchesTheIntegrator) {
  Media m = constant_media(0.3, 1.5);
  m.densities = {linear_density_along_z()};
  m.samples_min = 7;
  const Media* list[] = {&m};
  EXPECT_DOUBLE_EQ(media_transmittance(list, {0, 0, 0}, {0, 0, 1}, 1, 1234).g,
                   along_z(m, 1).transmittance.g);
}

TEST(Media, SeveralMediaAdd) {
  const Media a = constant_media(0.2, 0), b = constant_media(0.3, 0.5);
  const Media* list[] = {&a, &b};
  const MediaSegment s = integrate_media(list, {0, 0, 0}, {1, 0, 0}, 1, 0, nullptr);
  const MediaSegment alone = along_z(constant_media(0.5, 0.5), 1);
  EXPECT_DOUBLE_EQ(s.added.r, alone.added.r);
  EXPECT_DOUBLE_EQ(s.transmittance.r, alone.transmittance.r);
}

TEST(Media, JitterDependsOnlyOnTheSeed) {
  Media m = constant_media(1, 0);
  m.densities = {linear_density_along_z()};
  m.jitter = 1;
  const double a = along_z(m, 1).added.r;
  EXPECT_EQ(a, along_z(m, 1).added.r);
  const Media* list[] = {&m};
  const double b = integrate_media(list, {0, 0, 0}, {0, 0, 1}, 1, 99, nullptr).added.r;
  EXPECT_NE(a, b);
  EXPECT_NEAR(a, 1.0 / 3, 0.1);  // near the unjittered samples' 1/3
}

// The mean of a phase function over the sphere, ½∫₋₁¹ p(c) dc (midpoint rule).
double mean_over_sphere(ScatteringType type, double g) {
  const int n = 200000;
  double sum = 0;
  for (int i = 0; i < n; ++i) sum += media_phase(type, g, -1 + (i + 0.5) * 2.0 / n);
  return sum / n;
}

TEST(Media, IsotropicAndHenyeyGreensteinPhasesAverageOne) {
  EXPECT_NEAR(mean_over_sphere(ScatteringType::isotropic, 0), 1, 1e-9);
  for (double g : {-0.7, -0.3, 0.0, 0.5, 0.9}) EXPECT_NEAR(mean_over_sphere(ScatteringType::henyey_greenstein, g), 1, 1e-4) << g;
}

TEST(Media, PhasesMatchPovRay) {
  // POV-Ray, scattering 0.1 over depth 1 with a light straight behind (cos θ ≈ 1), in front
  // (≈ −1) or beside (≈ 0): 10·value.
  EXPECT_NEAR(media_phase(ScatteringType::henyey_greenstein, 0.5, 1), 5.9942, 0.01);
  EXPECT_NEAR(media_phase(ScatteringType::henyey_greenstein, 0.5, -1), 0.2222, 0.001);
  EXPECT_NEAR(media_phase(ScatteringType::mie_haze, 0, 1), 5.7632, 0.01);
  EXPECT_NEAR(media_phase(ScatteringType::mie_haze, 0, -1), 0.5766, 0.001);
  EXPECT_NEAR(media_phase(ScatteringType::mie_murky, 0, -1), 0.4958, 0.001);
  EXPECT_NEAR(media_phase(ScatteringType::rayleigh, 0, 1), 1.5985, 0.003);
  EXPECT_NEAR(media_phase(ScatteringType::rayleigh, 0, 0), 0.7996, 0.002);
  // Mie haze and murky, Rayleigh: POV-Ray's scale, not normalised.
  EXPECT_NEAR(mean_over_sphere(ScatteringType::mie_haze, 0), 2 * 0.5766, 1e-3);
  EXPECT_NEAR(mean_over_sphere(ScatteringType::rayleigh, 0), 4.0 / 3 * 0.7992, 1e-3);
}

// In-scattering from one light of colour 1 straight behind the medium.
class OneLight final : public MediaLights {
 public:
  std::size_t count() const override { return 1; }
  Color incoming(std::size_t, const Vec3&, Vec3& to_light) override {
    to_light = {0, 0, 1};
    return Color(1.0);
  }
};

TEST(Media, ScatteringAddsPhaseTimesLightAndExtinguishes) {
  Media m;
  m.scattering_type = ScatteringType::isotropic;
  m.scattering = Color(0.1);
  m.extinction = 0;
  OneLight light;
  const Media* list[] = {&m};
  MediaSegment s = integrate_media(list, {0, 0, 0}, {0, 0, 1}, 1, 0, &light);
  EXPECT_NEAR(s.added.r, 0.10001, pov);  // POV-Ray's isotropic value
  EXPECT_EQ(s.transmittance.r, 1.0);
  m.extinction = 1;
  s = integrate_media(list, {0, 0, 0}, {0, 0, 1}, 1, 0, &light);
  EXPECT_NEAR(s.transmittance.r, std::exp(-0.1), 1e-12);
  EXPECT_LT(s.added.r, 0.1);
}

}  // namespace
}  // namespace solidray

namespace solidray {
namespace {

// A spotlight straight down onto the ray's path at z = 50, its falloff cone 3° wide (radius
// = falloff: a hard edge), as POV-Ray's probe: a box 100 deep seen along z at x = −0.25,
// y = 0.25, isotropic scattering 0.01 with extinction 0 — POV-Ray gives 0.00891 = 0.01 ×
// the chord, for any samples.
Light probe_spotlight() {
  Light light;
  light.kind = LightKind::spotlight;
  light.position = {0, 10, 50};
  light.axis = {0, -1, 0};
  light.cos_radius = light.cos_falloff = std::cos(3 * M_PI / 180);
  return light;
}

class SpotOnly final : public MediaLights {
 public:
  explicit SpotOnly(const Light& light) : light_(light) {}
  std::size_t count() const override { return 1; }
  Color incoming(std::size_t, const Vec3& p, Vec3& to_light) override {
    const Vec3 v = light_.position - p;
    to_light = v / length(v);
    const double cos_phi = dot(light_.axis, -to_light);
    return Color(cos_phi > light_.cos_falloff ? 1.0 : 0.0);
  }

 private:
  const Light& light_;
};

TEST(Media, ABeamIsSampledOnItsOwnChord) {
  const Light light = probe_spotlight();
  const Vec3 origin(-0.25, 0.25, 0), dir(0, 0, 1);
  double cuts[2];
  ASSERT_EQ(light_boundaries(light, origin, dir, 100, cuts), 2);
  const double half_width = std::tan(3 * M_PI / 180) * 9.75;
  const double half_chord = std::sqrt(half_width * half_width - 0.0625);
  EXPECT_NEAR(std::min(cuts[0], cuts[1]), 50 - half_chord, 1e-3);
  EXPECT_NEAR(std::max(cuts[0], cuts[1]), 50 + half_chord, 1e-3);
  Media m;
  m.scattering_type = ScatteringType::isotropic;
  m.scattering = Color(0.01);
  m.extinction = 0;
  SpotOnly lights(light);
  const Media* list[] = {&m};
  for (int samples : {1, 4, 20}) {
    m.samples_min = m.samples_max = samples;
    const MediaSegment s = integrate_media(list, origin, dir, 100, 0, &lights, cuts);
    EXPECT_NEAR(s.added.r, 0.00891, 2.5e-5) << samples;
  }
  // Uncut, the one sample of six that falls in the beam (at z = 50) stands for 100/6 units.
  m.samples_min = m.samples_max = 1;
  EXPECT_NEAR(integrate_media(list, origin, dir, 100, 0, &lights).added.r, 0.01 * 100 / 6, 1e-12);
  // A point light has no boundaries; a ray that misses the cone has none either.
  Light point;
  EXPECT_EQ(light_boundaries(point, origin, dir, 100, cuts), 0);
  EXPECT_EQ(light_boundaries(light, Vec3(5, 0.25, 0), dir, 100, cuts), 0);
}

}  // namespace
}  // namespace solidray
