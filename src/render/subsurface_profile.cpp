#include "render/subsurface_profile.hpp"

#include <cmath>
#include <numbers>

namespace solidray {

double diffuse_fresnel_reflectance(double eta) {
  if (eta >= 1) return -1.440 / (eta * eta) + 0.710 / eta + 0.668 + 0.0636 * eta;
  // Light leaving a denser medium outwards: Egan and Hilgeman's fit for η < 1.
  return -0.4399 + 0.7099 / eta - 0.3319 / (eta * eta) + 0.0636 / (eta * eta * eta);
}

double boundary_reflection(double eta) {
  const double f = diffuse_fresnel_reflectance(eta);
  return (1 + f) / (1 - f);
}

double dipole_profile(const DipoleMedium& m, double r) {
  const double sigma_t = m.sigma_s_reduced + m.sigma_a;
  if (!(sigma_t > 0)) return 0.0;
  const double alpha = m.sigma_s_reduced / sigma_t;
  const double sigma_tr = std::sqrt(3 * m.sigma_a * sigma_t);
  const double a = boundary_reflection(m.eta);
  const double z_r = 1 / sigma_t;
  const double z_v = z_r * (1 + 4 * a / 3);
  const double d_r = std::sqrt(r * r + z_r * z_r);
  const double d_v = std::sqrt(r * r + z_v * z_v);
  auto source = [&](double z, double d) { return z * (1 + sigma_tr * d) * std::exp(-sigma_tr * d) / (d * d * d); };
  return alpha / (4 * std::numbers::pi) * (source(z_r, d_r) + source(z_v, d_v));
}

double dipole_total_reflectance(double reduced_albedo, double a) {
  const double s = std::sqrt(3 * (1 - reduced_albedo));
  return reduced_albedo / 2 * (1 + std::exp(-4.0 / 3.0 * a * s)) * std::exp(-s);
}

double reduced_albedo_for(double reflectance, double a) {
  if (!(reflectance > 0)) return 0.0;
  if (reflectance >= dipole_total_reflectance(1, a)) return 1.0;
  // The closed form rises monotonically from 0 at α' = 0 to 1 at α' = 1; 60 halvings reach
  // the double's resolution.
  double lo = 0, hi = 1;
  for (int i = 0; i < 60; ++i) {
    const double mid = (lo + hi) / 2;
    (dipole_total_reflectance(mid, a) < reflectance ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

}  // namespace solidray
