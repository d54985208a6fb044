// functions.inc's internal functions against POV-Ray 3.7: the values it printed (#debug) at
// random points and parameter sets, drawn and measured by tools/probe-internal-functions
// (internal_functions_probes.inc), each matched to 1e-9 relative.

#include "scene/internal_functions.hpp"

#include <gtest/gtest.h>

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
  EXPECT_GE(seen.size(), 50u);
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

}  // namespace
}  // namespace solidray
