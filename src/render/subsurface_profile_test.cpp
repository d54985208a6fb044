// The dipole diffusion profile (render/subsurface_profile.hpp): its integral against the
// closed form (energy), its limits, and the inversion from a reflectance to an albedo.
#include "render/subsurface_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace solidray {
namespace {

// 2π∫R_d(r) r dr by the trapezoid rule on r = u/(1 − u) (u in [0, 1)), which maps the
// half line to a finite interval and packs the samples near r = 0, where the profile peaks.
double integrated_profile(const DipoleMedium& m) {
  const int n = 200000;
  double sum = 0;
  for (int i = 1; i < n; ++i) {
    const double u = double(i) / n;
    const double r = u / (1 - u);
    const double dr_du = 1 / ((1 - u) * (1 - u));
    sum += dipole_profile(m, r) * r * dr_du;
  }
  return 2 * std::numbers::pi * sum / n;
}

TEST(SubsurfaceProfile, IntegratesToTheClosedFormTotalReflectance) {
  for (const double eta : {1.0, 1.3, 1.5}) {
    for (const double albedo : {0.2, 0.8, 0.99, 0.9999}) {
      const DipoleMedium m{albedo * 2.0, (1 - albedo) * 2.0, eta};  // σt' = 2 per unit
      const double closed = dipole_total_reflectance(albedo, boundary_reflection(eta));
      EXPECT_NEAR(integrated_profile(m), closed, 2e-4 * closed) << "eta " << eta << " albedo " << albedo;
    }
  }
}

TEST(SubsurfaceProfile, EnergyLimits) {
  const double a = boundary_reflection(1.3);
  // Nothing absorbed: everything comes back out; all absorbed: nothing does; in between the
  // share rises with the albedo and stays below 1.
  EXPECT_NEAR(dipole_total_reflectance(1, a), 1.0, 1e-15);
  EXPECT_EQ(dipole_total_reflectance(0, a), 0.0);
  double previous = 0;
  for (double albedo = 0.01; albedo <= 1.0; albedo += 0.01) {
    const double rd = dipole_total_reflectance(albedo, a);
    EXPECT_GT(rd, previous);
    EXPECT_LE(rd, 1.0 + 1e-12);
    previous = rd;
  }
  // A matched boundary reflects nothing back in (A = 1); a denser medium more (A > 1), so
  // less light leaves at the same albedo.
  EXPECT_NEAR(boundary_reflection(1.0), 1.0, 5e-3);  // the fit gives F_dr(1) = 0.0016
  EXPECT_GT(boundary_reflection(1.5), boundary_reflection(1.3));
  EXPECT_LT(dipole_total_reflectance(0.9, boundary_reflection(1.5)), dipole_total_reflectance(0.9, 1.0));
}

TEST(SubsurfaceProfile, FallsWithDistanceAndScalesWithTheMedium) {
  const DipoleMedium m{1.5, 0.05, 1.3};
  double previous = dipole_profile(m, 0);
  EXPECT_TRUE(std::isfinite(previous));
  for (double r = 0.05; r < 20; r *= 1.5) {
    const double v = dipole_profile(m, r);
    EXPECT_LT(v, previous) << r;
    previous = v;
  }
  // A medium k times denser is the same profile shrunk k times: R_d'(r) = k²·R_d(k·r).
  const double k = 3;
  const DipoleMedium dense{m.sigma_s_reduced * k, m.sigma_a * k, m.eta};
  for (const double r : {0.0, 0.1, 1.0, 4.0})
    EXPECT_NEAR(dipole_profile(dense, r / k), k * k * dipole_profile(m, r), 1e-12 * k * k * dipole_profile(m, 0));
  // Far away the light decays as e^(−σtr r) (times powers of r, a 2% correction at r = 200).
  const double sigma_tr = std::sqrt(3 * m.sigma_a * (m.sigma_s_reduced + m.sigma_a));
  const double r = 200;
  EXPECT_NEAR(std::log(dipole_profile(m, r) / dipole_profile(m, r + 1)), sigma_tr, 0.03 * sigma_tr);
}

TEST(SubsurfaceProfile, ReducedAlbedoInvertsTheTotalReflectance) {
  const double a = boundary_reflection(1.5);
  for (const double rd : {0.01, 0.1, 0.5, 0.8, 0.95}) {
    const double albedo = reduced_albedo_for(rd, a);
    EXPECT_GT(albedo, 0);
    EXPECT_LT(albedo, 1);
    EXPECT_NEAR(dipole_total_reflectance(albedo, a), rd, 1e-12);
  }
  EXPECT_EQ(reduced_albedo_for(0, a), 0.0);
  EXPECT_EQ(reduced_albedo_for(-1, a), 0.0);
  EXPECT_EQ(reduced_albedo_for(1.2, a), 1.0);
}

}  // namespace
}  // namespace solidray
