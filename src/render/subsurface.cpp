#include "render/subsurface.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <numbers>

#include "core/mix64.hpp"
#include "render/optics.hpp"
#include "render/shading.hpp"
#include "render/subsurface_profile.hpp"

namespace solidray {
namespace {

// The mean free path 1/σt' per mm of `translucency`: fitted to POV-Ray 3.7's renders (a slab
// 0.1 thick lit from behind with translucency 0.5 mm at mm_per_unit 10: 0.418 in both; the
// darkening towards a shadow's edge within 5 % of POV-Ray's), which its documentation does
// not give.
constexpr double kMeanFreePathPerMm = 0.7;

double& channel_of(Color& c, int i) { return i == 0 ? c.r : i == 1 ? c.g : c.b; }
double channel_of(const Color& c, int i) { return i == 0 ? c.r : i == 1 ? c.g : c.b; }

// A number in [0, 1) from the point, the sample and the dimension.
double hashed_uniform(const Vec3& p, std::uint64_t key) {
  std::uint64_t h = mix64(std::bit_cast<std::uint64_t>(p.x) ^ 0x5551u);
  h = mix64(h ^ std::bit_cast<std::uint64_t>(p.y));
  h = mix64(h ^ std::bit_cast<std::uint64_t>(p.z));
  h = mix64(h ^ key);
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

// An orthonormal basis around the unit vector a (Duff et al.'s branchless construction).
void basis_around(const Vec3& a, Vec3& u, Vec3& v) {
  const double sign = std::copysign(1.0, a.z);
  const double k = -1.0 / (sign + a.z);
  const double m = a.x * a.y * k;
  u = Vec3{1.0 + sign * a.x * a.x * k, sign * m, -sign * a.x};
  v = Vec3{m, sign + a.y * a.y * k, -a.y};
}

// What a light brings to the surface point x with outward normal n_x: its colour with spot,
// cylinder and fade factors, times n_x·l, where its shadow ray from x passes (the shape
// itself may shadow x: light that meets the far side of a convex part enters there).
struct LightAtPoint {
  Vec3 l;
  double distance;
  Vec3 target;
};

LightAtPoint light_towards(const Light& light, const Vec3& x) {
  LightAtPoint a;
  if (light.kind == LightKind::parallel || light.kind == LightKind::cylinder) {
    a.l = -light.axis;
    a.distance = dot(light.position - x, a.l);
    a.target = x + a.l * a.distance;
  } else {
    const Vec3 to_light = light.position - x;
    a.distance = length(to_light);
    a.l = to_light / a.distance;
    a.target = light.position;
  }
  return a;
}

double light_factor(const Light& light, const Vec3& x, const LightAtPoint& a) {
  double k = 1.0;
  if (light.kind == LightKind::spotlight) k *= spotlight_factor(light, -a.l);
  if (light.kind == LightKind::cylinder) {
    const Vec3 from_light = x - light.position;
    const double along = dot(from_light, light.axis);
    k *= cylinder_factor(light, along, length(from_light - light.axis * along));
  }
  if (light.fade_power > 0) k *= light_fade(light, a.distance);
  return k;
}

// A subsurface finish on the texture or an entry of its texture_map or list pattern.
bool has_subsurface(const Texture& texture) {
  if (texture.finish.subsurface) return true;
  return std::any_of(texture.map_textures.begin(), texture.map_textures.end(), has_subsurface);
}

// Whether an opaque shadow caster without a subsurface finish lies between x and the light:
// POV-Ray's subsurface light is gated so (measured: no light bleeds into the shadow of an
// ordinary object, while a slab lit from behind glows, and a translucent sphere behind a
// translucent slab is lit through it).
bool blocked_by_others(const Scene& scene, const Vec3& x, const LightAtPoint& a) {
  const Ray ray{x, a.l};
  double t_min = 1e-6 * std::max(1.0, max_component(abs(x)));
  const double t_max = a.distance - t_min;
  for (int guard = 0; guard < 64; ++guard) {
    const std::optional<Hit> hit = scene.accel->closest_hit(ray, t_min, t_max);
    if (!hit) return false;
    const ObjectAttributes& blocker = hit->shape->attributes;
    if (blocker.casts_shadow && !blocker.transmits_light && !has_subsurface(scene.materials[blocker.material]))
      return true;
    t_min = EmbreeScene::next_t_min(ray, hit->t);
  }
  return false;
}

}  // namespace

Color subsurface_diffusion(const Scene& scene, const Shape& shape, const Vec3& p, const Vec3& n,
                           const Color& surface, const Finish& finish, double eta) {
  // The medium per channel: translucency gives the mean free path 1/σt' (kMeanFreePathPerMm);
  // the reduced albedo is the one whose dipole reflects the pigment's share of the light, so
  // an evenly lit slab keeps the pigment's colour (POV-Ray's rule, measured).
  const double a = boundary_reflection(eta);
  std::array<DipoleMedium, 3> medium{};
  std::array<double, 3> sigma_tr{};
  std::array<double, 3> sigma_near{};  // σt'
  std::array<bool, 3> active{};
  int active_count = 0;
  double widest = 0;  // the largest 1/σtr: the probe sphere's scale
  for (int c = 0; c < 3; ++c) {
    const double length_units = kMeanFreePathPerMm * channel_of(finish.translucency, c) / scene.subsurface.mm_per_unit;
    const double reflectance = std::clamp(channel_of(surface, c), 0.0, 0.999);
    if (!(length_units > 0) || !(reflectance > 0)) continue;
    const double sigma_t = 1 / length_units;
    const double albedo = reduced_albedo_for(reflectance, a);
    medium[c] = DipoleMedium{albedo * sigma_t, (1 - albedo) * sigma_t, eta};
    sigma_tr[c] = std::sqrt(3 * medium[c].sigma_a * sigma_t);
    sigma_near[c] = sigma_t;
    if (!(sigma_tr[c] > 0)) sigma_tr[c] = 1e-3 * sigma_t;  // no absorption: keep the probe finite
    active[c] = true;
    ++active_count;
    widest = std::max(widest, 1 / sigma_tr[c]);
  }
  if (active_count == 0) return Color(0.0);
  // Beyond 12/σtr the radial density σ²r·e^(−σr) has left 1e-4 of its mass.
  const double r_max = 12 * widest;

  // The lights that reach p past the ordinary objects (the first 32 of the scene's).
  std::array<const Light*, 32> gated{};
  std::size_t gated_count = 0;
  for (const Light& light : scene.lights) {
    if (gated_count == gated.size()) break;
    if (scene.any_light_groups && !light.reaches(shape.attributes)) continue;
    const LightAtPoint at_p = light_towards(light, p);
    if ((light.kind == LightKind::parallel || light.kind == LightKind::cylinder) && at_p.distance <= 0) continue;
    if (!light.shadowless && blocked_by_others(scene, p, at_p)) continue;
    gated[gated_count++] = &light;
  }
  if (gated_count == 0) return Color(0.0);

  // Probe axes: the normal (half the samples) and two tangents (a quarter each), so that a
  // point on a side face or the far side is found by some axis (the chord through the probe
  // sphere along the axis, every crossing of the shape on it).
  std::array<Vec3, 3> axis{n, Vec3{}, Vec3{}};
  basis_around(n, axis[1], axis[2]);
  constexpr std::array<double, 3> axis_share{0.5, 0.25, 0.25};

  const int samples = std::max(1, scene.subsurface.diffuse_samples);
  // The samples' six numbers: Roberts' R6 sequence (a Kronecker lattice on the powers of the
  // root of x⁷ = x + 1, evenly spread in all six dimensions at any count), shifted by a hash
  // of p so that neighbouring pixels do not repeat one pattern.
  std::array<double, 6> shift;
  for (int k = 0; k < 6; ++k) shift[k] = hashed_uniform(p, std::uint64_t(k));
  auto kronecker = [](double shift_k, int s, int k) {
    constexpr double phi6 = 1.1127756842787055;
    const double alpha = 1 / std::pow(phi6, k + 1);
    const double x = shift_k + alpha * (s + 1);
    return x - std::floor(x);
  };
  Color sum(0.0);
  for (int s = 0; s < samples; ++s) {
    std::array<double, 6> u;
    for (int k = 0; k < 6; ++k) u[k] = kronecker(shift[k], s, k);
    const double u_axis = u[0], u_channel = u[1], u_r1 = u[2], u_r2 = u[3], u_phi = u[4], u_pick = u[5];
    const int k_axis = u_axis < 0.5 ? 0 : u_axis < 0.75 ? 1 : 2;
    int channel = std::min(active_count - 1, int(u_channel * active_count));
    for (int c = 0; c < 3; ++c) {
      if (!active[c]) continue;
      if (channel-- == 0) {
        channel = c;
        break;
      }
    }
    // r from a Gamma(2, σ) density σ²r·e^(−σr), whose area density over the disc is
    // σ²e^(−σr)/(2π), with σ = σtr (the profile's exponential tail) or σt' (its peak, the
    // real source's depth 1/σt' under the surface), half the samples each.
    const bool near = u_pick < 0.5;
    const double u_choose = near ? 2 * u_pick : 2 * u_pick - 1;
    const double scale = near ? sigma_near[channel] : sigma_tr[channel];
    const double r = -std::log((1 - u_r1) * (1 - u_r2)) / scale;
    if (!(r < r_max)) continue;
    const double phi = 2 * std::numbers::pi * u_phi;
    const Vec3& along = axis[k_axis];
    const Vec3& e1 = axis[(k_axis + 1) % 3];
    const Vec3& e2 = axis[(k_axis + 2) % 3];
    const Vec3 disc_point = p + e1 * (r * std::cos(phi)) + e2 * (r * std::sin(phi));
    const double half_chord = std::sqrt(r_max * r_max - r * r);
    const Ray probe{disc_point + along * half_chord, -along};
    std::array<Hit, 8> crossings;
    std::size_t count = 0;
    double t_min = 0;
    while (count < crossings.size()) {
      const std::optional<Hit> hit = shape.intersect(probe, t_min, 2 * half_chord);
      if (!hit) break;
      crossings[count++] = *hit;
      t_min = EmbreeScene::next_t_min(probe, hit->t);
    }
    if (count == 0) continue;
    const Hit& chosen = crossings[std::min(count - 1, std::size_t(u_choose * count))];
    const Vec3 x = probe.at(chosen.t);
    const Vec3 n_x = normalize(surface_normal(probe, chosen));
    // The density of x over the surface: every axis and channel could have proposed it.
    const Vec3 offset = x - p;
    double density = 0;
    for (int k = 0; k < 3; ++k) {
      const double along_k = dot(offset, axis[k]);
      const double r_k = std::sqrt(std::max(0.0, dot(offset, offset) - along_k * along_k));
      if (!(r_k < r_max)) continue;
      double channels = 0;
      for (int c = 0; c < 3; ++c) {
        if (!active[c]) continue;
        for (const double sigma : {sigma_tr[c], sigma_near[c]})
          channels += 0.5 * sigma * sigma * std::exp(-sigma * r_k) / (2 * std::numbers::pi);
      }
      density += axis_share[k] * std::abs(dot(n_x, axis[k])) * channels / active_count;
    }
    density /= double(count);  // one crossing of `count` kept
    if (!(density > 0)) continue;

    // The light arriving at x from the gated lights.
    Color irradiance(0.0);
    const Vec3 leave = offset_from_surface(x, n_x);
    for (std::size_t i = 0; i < gated_count; ++i) {
      const Light& light = *gated[i];
      const LightAtPoint at_x = light_towards(light, x);
      const double cos_x = dot(n_x, at_x.l);
      if (!(cos_x > 0)) continue;
      const double k = light_factor(light, x, at_x);
      if (!(k > 0)) continue;
      if (!light.shadowless) {
        const double t0 = 1e-6 * std::max(1.0, max_component(abs(x)));
        if (scene.accel->occluded(Ray{leave, at_x.l}, t0, at_x.distance - t0)) continue;
      }
      irradiance += light.color * (k * cos_x);
    }
    if (max_component(irradiance) <= 0) continue;
    const double distance = length(offset);
    for (int c = 0; c < 3; ++c)
      if (active[c]) channel_of(sum, c) += dipole_profile(medium[c], distance) * channel_of(irradiance, c) / density;
  }
  return sum * (finish.diffuse / samples);
}

}  // namespace solidray
