// ripples and waves around POV-Ray's measured wave sources: the values and tilts at probe
// points against numbers read from POV-Ray 3.7, and number_of_waves.
#include "scene/wave_sources.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scene/noise_patterns.hpp"
#include "scene/parser_test_support.hpp"

namespace solidray {
namespace {

TEST(WaveSources, LieOnTheUnitSphere) {
  for (const WaveSource& s : measured_wave_sources) {
    EXPECT_NEAR(length(s.centre), 1, 1e-6);
    EXPECT_GT(s.frequency, 0.1);
    EXPECT_LT(s.frequency, 1.0);
  }
  // Past the table: solidray's own points, still on the unit sphere.
  const int past = static_cast<int>(measured_wave_sources.size());
  EXPECT_NEAR(length(wave_source(past).centre), 1, 1e-12);
  EXPECT_NEAR(length(wave_source(past + 7).centre), 1, 1e-12);
}

// POV-Ray's parse-time values of function { pattern { ripples } } and … { waves } (printed
// with 15 digits by #debug; at parse time POV-Ray always uses the first ten sources).
TEST(WaveSources, TenSourcesMatchPovRaysParseTimeValues) {
  struct Probe {
    Vec3 p;
    double ripples, waves;
  };
  const Probe probes[] = {
      {{0.3, -0.2, 0.1}, 0.696257227506916, 0.646666054845916},
      {{2.5, 1.25, -0.75}, 0.731393288269357, 0.578210988582089},
      {{-1.7, 0.4, 3.1}, 0.647442156764917, 0.388697931601622},
      {{10, -20, 5}, 0.591511735352047, 0.611157748651456},
      {{0.737410, 1.450722, 1.771161}, 0.739172196449243, 0.522184439019927},
      {{2.654702, 1.439391, 2.533950}, 0.246537446613208, 0.459775772113082},
  };
  for (const Probe& q : probes) {
    EXPECT_NEAR(ripples_value(q.p, 1, 0, 10), q.ripples, 1e-12);
    EXPECT_NEAR(waves_value(q.p, 1, 0, 10), q.waves, 1e-12);
  }
}

// frequency and phase act inside the waves and then again on the value: POV-Ray's
// function { pattern { ripples frequency 2 phase 0.3 } } and { waves frequency 0.6 phase 0.45 }.
// POV-Ray holds a pattern's frequency and phase in single precision: with them rounded so
// the values agree to 10⁻¹³; solidray keeps the doubles written, 10⁻⁷ away.
TEST(WaveSources, FrequencyAndPhaseActTwiceAsInPovRay) {
  const auto d = parse(
      "#declare R = pigment { ripples frequency 2 phase 0.3 }\n"
      "#declare W = pigment { waves frequency 0.6 phase 0.45 }\n"
      "sphere { 0, 1 pigment { R } }\n"
      "sphere { 0, 1 pigment { W } }\n");
  ASSERT_EQ(d.objects.size(), 2u);
  Pigment r = d.objects[0].texture->pigment;
  Pigment w = d.objects[1].texture->pigment;
  struct Probe {
    Vec3 p;
    double ripples, waves;
  };
  const Probe probes[] = {
      {{0.3, -0.2, 0.1}, 0.212698057103027, 0.634806295413006},
      {{2.5, 1.25, -0.75}, 0.311424284411741, 0.736712054858469},
      {{-1.7, 0.4, 3.1}, 0.001892913387787, 0.746764580225297},
      {{10, -20, 5}, 0.390098504312353, 0.646994810345208},
  };
  const Vec3 n{0, 1, 0};
  for (const Probe& q : probes) {
    EXPECT_NEAR(r.value(q.p, n), q.ripples, 1e-7);
    EXPECT_NEAR(w.value(q.p, n), q.waves, 1e-7);
  }
  // 0.3, 0.6 and 0.45 in single precision.
  r.phase = 0.30000001192092896;
  w.frequency = 0.6000000238418579;
  w.phase = 0.44999998807907104;
  for (const Probe& q : probes) {
    EXPECT_NEAR(r.value(q.p, n), q.ripples, 1e-13);
    EXPECT_NEAR(w.value(q.p, n), q.waves, 1e-13);
  }
}

// number_of_waves n uses the first n sources, whatever n is: pixels of POV-Ray's 16-bit
// linear renders of a ripples (waves) pigment with a grey ramp on the planes z = 0 and 0.7.
TEST(WaveSources, NumberOfWavesTakesTheFirstSourcesAsPovRayDoes) {
  struct Probe {
    bool waves;
    int count;
    Vec3 p;
    double value;
  };
  const Probe probes[] = {
      {false, 1, {-2.50, -2.06, 0.0}, 0.999054},  {false, 1, {0.82, 2.38, 0.0}, 0.664637},
      {false, 3, {-2.50, -2.06, 0.7}, 0.725002},  {false, 3, {0.82, 2.38, 0.7}, 0.632746},
      {true, 2, {-2.50, -2.06, 0.0}, 0.394797},   {true, 2, {0.82, 2.38, 0.0}, 0.573922},
      {true, 10, {-2.50, -2.06, 0.7}, 0.379873},  {true, 10, {0.82, 2.38, 0.7}, 0.574060},
      {false, 12, {-2.50, -2.06, 0.0}, 0.521492}, {false, 12, {0.82, 2.38, 0.0}, 0.692180},
      {true, 12, {-2.50, -2.06, 0.0}, 0.347356},  {true, 12, {0.82, 2.38, 0.0}, 0.547280},
  };
  for (const Probe& q : probes) {
    const double v = q.waves ? waves_value(q.p, 1, 0, q.count) : ripples_value(q.p, 1, 0, q.count);
    // 16-bit pixels: within half a step (7.6·10⁻⁶) and the tables' rounding.
    EXPECT_NEAR(v, q.value, 1.5e-5) << (q.waves ? "waves " : "ripples ") << q.count;
  }
}

TEST(WaveSources, NumberOfWavesIsReadTruncatedAndAtLeastOne) {
  const auto d = parse(
      "global_settings { number_of_waves 2.7 }\n"
      "sphere { 0, 1 pigment { ripples } normal { waves 0.5 } }\n"
      "global_settings { number_of_waves 0 }\n"
      "sphere { 0, 1 pigment { waves } }\n");
  ASSERT_EQ(d.objects.size(), 2u);
  EXPECT_EQ(d.objects[0].texture->pigment.wave_count, 2);
  EXPECT_EQ(d.objects[0].texture->normal.wave_count, 2);
  EXPECT_EQ(d.objects[1].texture->pigment.wave_count, 1);
  // 0 is taken as 1, and a count changed after patterns that use one is warned about.
  ASSERT_EQ(d.warnings.size(), 2u);
  EXPECT_TRUE(contains(d.warnings[0], "test.pov:3:35: warning: number_of_waves 0 is taken as 1")) << d.warnings[0];
  EXPECT_TRUE(contains(d.warnings[1], "test.pov:3:19: warning: number_of_waves after a ripples or waves pattern"))
      << d.warnings[1];
  // Past the measured sources: a warning.
  const auto many = parse("global_settings { number_of_waves 40 }");
  ASSERT_EQ(many.warnings.size(), 1u);
  EXPECT_TRUE(contains(many.warnings[0], "number_of_waves 40: the sources past POV-Ray's first 16"))
      << many.warnings[0];
  const InputError huge = parse_error("global_settings {\n  number_of_waves 1e12 }");
  EXPECT_EQ(huge.loc().line, 2u);
  EXPECT_EQ(huge.loc().column, 19u);
  EXPECT_TRUE(contains(huge.what(), "number_of_waves must be below 2³¹")) << huge.what();
  // The default is POV-Ray's 10.
  EXPECT_EQ(parse("sphere { 0, 1 pigment { ripples } }").objects[0].texture->pigment.wave_count, 10);
}

// The tilts, from POV-Ray's normals read back through slope pigments (value 0.5 + asin(n·d)/π
// for slope d): a plane facing −z at (x, y, 0), its normal after the perturbation.
TEST(WaveSources, NormalsTiltAsPovRays) {
  auto tilted = [](const Vec3& slope, double amount) { return normalize(Vec3{0, 0, -1} + slope * amount); };
  // The formulas themselves: one source, so each term can be checked by hand.
  const Vec3 p{0.82, 2.38, 0};
  const WaveSource s0 = measured_wave_sources[0];
  const Vec3 r = p - s0.centre;
  const double d = length(r);
  const Vec3 ripples = ripples_slope(p, 1.5, 0.25, 1);
  const Vec3 expected = r * (std::sin(2 * std::numbers::pi * (d * 1.5 + 0.25)) / d);
  EXPECT_NEAR(length(ripples - expected), 0, 1e-12);
  const Vec3 waves = waves_slope(p, 1.5, 0.2, 1);
  const Vec3 expected_waves =
      r * (std::sin(2 * std::numbers::pi * (d * 1.5 * s0.frequency + 0.2)) / (d * s0.frequency));
  EXPECT_NEAR(length(waves - expected_waves), 0, 1e-12);
  // POV-Ray's normal { waves 0.5 frequency 1.5 phase 0.2 }, number_of_waves 1, at
  // (−3.96, 3.96, 0) and (0.04, −0.04, 0) (slope pigments along x, y and z).
  struct Probe {
    Vec3 p, slope_values;
  };
  const Probe probes[] = {
      {{-3.96, 3.96, 0}, {0.560372, 0.437583, 0.087388}},
      {{0.04, -0.04, 0}, {0.436042, 0.552697, 0.083330}},
  };
  for (const Probe& q : probes) {
    const Vec3 n = tilted(waves_slope(q.p, 1.5, 0.2, 1), 0.5);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(n[k], std::sin(std::numbers::pi * (q.slope_values[k] - 0.5)), 5e-5) << k;
  }
}

}  // namespace
}  // namespace solidray
