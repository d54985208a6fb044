// functions.inc's internal functions against POV-Ray 3.7: the values it printed (#debug) at
// random points and parameter sets, drawn and measured by tools/probe-internal-functions
// (internal_functions_probes.inc), each matched to 1e-9 relative.

#include "scene/internal_functions.hpp"
#include "scene/noise.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

namespace solidray {
namespace {

struct Probe {
  int number;
  std::vector<double> args;  // x, y, z, P0, …
  double povray;
};

const Probe probes[] = {
#include "scene/internal_functions_probes.inc"
};

TEST(InternalFunctions, GivePovRaysValues) {
  std::set<int> seen;
  for (const Probe& p : probes) {
    const InternalFunction* f = internal_function(p.number);
    ASSERT_NE(f, nullptr) << "internal(" << p.number << ")";
    ASSERT_EQ(static_cast<std::size_t>(f->parameters), p.args.size()) << f->name;
    seen.insert(p.number);
    const double got = f->evaluate(p.args.data());
    const double tolerance = 1e-9 * std::max(std::abs(p.povray), 1e-300);
    std::string at;
    for (double a : p.args) at += std::to_string(a) + " ";
    EXPECT_NEAR(got, p.povray, tolerance) << f->name << "(" << at << ")";
  }
  EXPECT_GE(seen.size(), 66u);
}

// Edge cases random points do not reach, at POV-Ray 3.7's printed values: f_comma on the y
// axis (where POV-Ray takes x as 10⁻⁴), f_enneper each side of |z| = 0.2 (inside, the z of
// its denominators is held at 0.2; −0.2 itself is outside) and at z = 0, f_polytubes with a
// fractional count (2.5: two tubes 144° apart, the point 106° from the nearer),
// f_dupin_cyclid at its clamp, and f_helical_torus with 0 loops (it gave NaN; the first point
// lies on the ring, where the loop term wins).
TEST(InternalFunctions, GivePovRaysValuesAtTheirEdges) {
  const Probe edges[] = {
      {9, {0, 0.5, 0, 1}, 0.207036074044316},
      {9, {0, 0, 0, 2}, -9.9999999999989e-05},
      {18, {0.3, 0.7, -0.19, 1}, 0.475739748906656},
      {18, {0.3, 0.7, -0.2, 1}, 2.47356966803841},
      {18, {0.3, 0.2, 0, 1}, 0.025390625},
      {52, {-0.469846, 0, -0.17101, 2.5, 0.5, 0, 0, 0, 0}, 0.798635234169236},
      {16, {3, 0, 0, 1, 1, 0.25, 0, 0, 1}, -10},
      {24, {2, 0, 0, 1, 0, 0.1, 0.1, 1, 1, 0.2, 1, 1, 0}, 0.334714798897738},
      {24, {1, 0.2, 0.3, 1, 0, 0.1, 0.1, 1, 1, 0.2, 1, 1, 0}, 0.044030650891055},
      {24, {-1.2, 0.3, 0.7, 1.1, 0, -1.3, 0.2, 0.05, 0.3, 1.4, 2.5, 0.7, 0.4}, 0.863698301597709},
      {24, {0.4, -0.2, 1.3, 1.0, 0, 1.7, 0.15, 0.02, 0.25, 0.6, 1.5, 1.2, -0.3}, 0.352453413913310},
  };
  for (const Probe& p : edges) {
    const InternalFunction* f = internal_function(p.number);
    ASSERT_NE(f, nullptr) << p.number;
    EXPECT_NEAR(f->evaluate(p.args.data()), p.povray, 1e-9 * std::abs(p.povray)) << f->name;
  }
}

// f_ridge's arrangement, which POV-Ray 3.7 showed against its own noise (f_noise_generator at
// the octaves' points), here against solidray's: one octave with offset 1 and ridge 1 is
// −n; the fold about `ridge` is 1 − |n − ridge| / max(ridge, 1 − ridge); the offset shifts
// and scales; octaves are the ω-weighted mean at frequencies λⁱ, a fractional last octave
// counting with its share of the weight; fewer than one octave count as one.
TEST(InternalFunctions, RidgeFoldsAndAveragesNoiseOctaves) {
  const InternalFunction* f = internal_function(58);
  ASSERT_NE(f, nullptr);
  const Vec3 p(1.3, -2.1, 0.7);
  const double n0 = noise(p), n1 = noise(p * 3), n2 = noise(p * 9);
  auto ridge = [&](double lambda, double octaves, double omega, double offset, double fold) {
    const double a[] = {p.x, p.y, p.z, lambda, octaves, omega, offset, fold, 2};
    return f->evaluate(a);
  };
  EXPECT_NEAR(ridge(3, 1, 0.5, 1, 1), -n0, 1e-12);
  EXPECT_NEAR(ridge(3, 0, 0.5, 1, 1), -n0, 1e-12);
  EXPECT_NEAR(ridge(3, 1, 0.5, 1, 0.3), -(1 - std::abs(n0 - 0.3) / 0.7), 1e-12);
  EXPECT_NEAR(ridge(3, 1, 0.5, 1, 2), -n0 / 2, 1e-12);
  EXPECT_NEAR(ridge(3, 1, 0.5, 0.3, 1), (0.7 - n0) / 0.7, 1e-12);
  EXPECT_NEAR(ridge(3, 1, 0.5, 1.5, 1), (-0.5 - n0) / 1.5, 1e-12);
  EXPECT_NEAR(ridge(3, 2, 0.5, 1, 1), -(n0 + 0.5 * n1) / 1.5, 1e-12);
  EXPECT_NEAR(ridge(3, 2.5, 0.5, 1, 1), -(n0 + 0.5 * n1 + 0.125 * n2) / 1.625, 1e-12);
}

// The "_2d" curves: with the SOR switch off they are extruded along z (z does not matter);
// with it on, swept about y (the azimuth does not matter).
TEST(InternalFunctions, TwoDimensionalCurvesExtrudeOrSweep) {
  for (const int number : {0, 1, 2, 3, 15, 21, 34, 39, 50, 67, 75}) {
    const InternalFunction* f = internal_function(number);
    ASSERT_NE(f, nullptr) << number;
    std::vector<double> a(f->parameters, 0.7);
    a[1] = 5;  // the field limit of f_algbr_cyl*, harmless elsewhere
    const int sor = f->parameters - 3;
    a[0] = 0.4, a[1] = 0.3, a[2] = 0.2;
    a[sor] = 0;
    const double extruded = f->evaluate(a.data());
    a[2] = -0.9;
    EXPECT_DOUBLE_EQ(f->evaluate(a.data()), extruded) << f->name;
    a[sor] = 1;
    a[0] = 0.5, a[2] = 0;
    const double swept = f->evaluate(a.data());
    a[0] = 0.3, a[2] = 0.4;  // the same distance from the y axis
    EXPECT_NEAR(f->evaluate(a.data()), swept, 1e-12) << f->name;
  }
}

// The fractal noises run on solidray's noise, so only their character is POV-Ray's: the
// mean, spread and range over 2000 points in [−20, 20]³ near those POV-Ray 3.7 gives at 400
// (advanced/benchmark's f_ridged_mf: mean 0.126, sd 0.115, in [0, 0.476]; f_hetero_mf
// (0.5, 2, 6, 0.5, 0.5): mean 1.37, sd 0.74, in [−0.83, 3.44]; f_ridge with noise generator
// 2, whose spread solidray's noise has (the sd's are 0.076, 0.171 and 0.147, the means
// −0.504, −0.590 and 0.003 in the order of the cases below)).
TEST(InternalFunctions, FractalNoisesHavePovRaysCharacter) {
  struct Case {
    int number;
    std::vector<double> parameters;
    double mean_low, mean_high, sd_low, sd_high, low, high;
  };
  const Case cases[] = {
      {59, {0.07, 2.2, 7, 0.6, 0.9, 1}, 0.08, 0.25, 0.08, 0.16, 0, 0.6},
      {59, {0.1, 3.1, 8, 0.7, 0.8, 2}, 0.25, 0.42, 0.12, 0.22, 0, 0.85},
      {29, {0.5, 2, 6, 0.5, 0.5, 1}, 1.0, 1.7, 0.5, 0.9, -1.5, 5},
      {58, {2, 6, 0.5, 1, 1, 2}, -0.56, -0.45, 0.06, 0.09, -1, 0},
      {58, {2, 6, 0.5, 0.5, 0.5, 2}, -0.65, -0.53, 0.14, 0.2, -1, 0.3},
      {58, {3, 3, 0.7, 0.3, 0.3, 2}, -0.06, 0.06, 0.12, 0.17, -0.6, 0.7},
  };
  for (const Case& c : cases) {
    const InternalFunction* f = internal_function(c.number);
    ASSERT_NE(f, nullptr);
    double sum = 0, sum2 = 0;
    const int n = 2000;
    for (int i = 0; i < n; ++i) {
      // A fixed scatter of points (a Weyl sequence), so the test is the same every run.
      std::vector<double> a = {40 * std::fmod(i * 0.7548776662, 1.0) - 20, 40 * std::fmod(i * 0.5698402910, 1.0) - 20,
                               40 * std::fmod(i * 0.3176, 1.0) - 20};
      a.insert(a.end(), c.parameters.begin(), c.parameters.end());
      const double v = f->evaluate(a.data());
      EXPECT_EQ(v, f->evaluate(a.data()));
      EXPECT_GE(v, c.low) << f->name;
      EXPECT_LE(v, c.high) << f->name;
      sum += v;
      sum2 += v * v;
    }
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    EXPECT_GT(mean, c.mean_low) << f->name;
    EXPECT_LT(mean, c.mean_high) << f->name;
    EXPECT_GT(sd, c.sd_low) << f->name;
    EXPECT_LT(sd, c.sd_high) << f->name;
  }
}

// Musgrave's multifractals as written in the book, octave by octave with λ^(−iH) from pow:
// the functions (which keep a running product of λ^(−H) instead) agree to 1e-12.
TEST(InternalFunctions, FractalNoisesAreMusgravesSums) {
  const auto snoise = [](const Vec3& p) { return 2 * noise(p) - 1; };
  const InternalFunction* ridged = internal_function(59);
  const InternalFunction* hetero = internal_function(29);
  ASSERT_NE(ridged, nullptr);
  ASSERT_NE(hetero, nullptr);
  for (int i = 0; i < 200; ++i) {
    const Vec3 p0(10 * std::fmod(i * 0.7548776662, 1.0) - 5, 10 * std::fmod(i * 0.5698402910, 1.0) - 5,
                  10 * std::fmod(i * 0.3176, 1.0) - 5);
    {
      const double H = 0.1, lacunarity = 3.1, offset = 0.7, gain = 0.8;
      const int octaves = 8;
      double signal = offset - std::abs(snoise(p0));
      signal *= signal;
      double expected = signal;
      for (int k = 1; k < octaves; ++k) {
        const double weight = std::clamp(signal * gain, 0.0, 1.0);
        signal = offset - std::abs(snoise(p0 * std::pow(lacunarity, k)));
        signal *= signal * weight;
        expected += signal * std::pow(lacunarity, -k * H);
      }
      const double a[] = {p0.x, p0.y, p0.z, H, lacunarity, double(octaves), offset, gain, 1};
      EXPECT_NEAR(ridged->evaluate(a), expected, 1e-12) << i;
    }
    {
      const double H = 0.5, lacunarity = 2, octaves = 5.5, offset = 0.5;
      double value = offset + snoise(p0);
      for (int k = 1; k <= 5; ++k) {
        const double increment = (snoise(p0 * std::pow(lacunarity, k)) + offset) * std::pow(lacunarity, -k * H) * value;
        value += k < 5 ? increment : 0.5 * increment;
      }
      const double a[] = {p0.x, p0.y, p0.z, H, lacunarity, octaves, offset, 0.5, 1};
      EXPECT_NEAR(hetero->evaluate(a), value, 1e-12) << i;
    }
  }
}

}  // namespace
}  // namespace solidray
