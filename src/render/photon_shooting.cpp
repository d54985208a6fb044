#include "render/photon_shooting.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>

#include "core/mix64.hpp"
#include "render/dispersion.hpp"
#include "render/interior_iors.hpp"
#include "render/optics.hpp"
#include "render/shading.hpp"

namespace solidray {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

// A number in [−0.5, 0.5) that depends only on its arguments: a photon's jitter.
double hashed_offset(std::uint64_t a, std::uint64_t b, std::uint64_t c, std::uint64_t d) {
  std::uint64_t h = mix64(a ^ 0x70686f746f6e73ull);
  h = mix64(h ^ b);
  h = mix64(h ^ c);
  h = mix64(h ^ d);
  return static_cast<double>(h >> 11) * 0x1.0p-53 - 0.5;
}

// Two unit vectors that make a right-handed frame with the unit vector w.
void frame_around(const Vec3& w, Vec3& u, Vec3& v) {
  const Vec3 helper = std::abs(w.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  u = normalize(cross(helper, w));
  v = cross(w, u);
}

// The solid angle of the cone of directions from `light` that holds the sphere (the whole
// sphere of directions when the light is inside it), and its half-angle.
double cone_half_angle(const Vec3& light, const Scene::PhotonTarget& target) {
  const double d = length(target.centre - light);
  return d <= target.radius ? M_PI : std::asin(target.radius / d);
}

bool is_parallel(const Light& light) { return light.kind == LightKind::parallel || light.kind == LightKind::cylinder; }

class Shooter {
 public:
  Shooter(const Scene& scene, const PhotonSettings& settings)
      : scene_(scene),
        settings_(settings),
        max_level_(settings.max_trace_level > 0 ? settings.max_trace_level : scene.max_trace_level),
        bailout_(settings.adc_bailout >= 0 ? settings.adc_bailout : scene.adc_bailout) {}

  // The spacing `count` asks for (PhotonSettings::count), or the one given — raised where
  // it would shoot more than max_shot photons.
  double spacing() const {
    double sum = 0;  // Σ photons × spacing²
    for (const Light& light : scene_.lights) {
      if (!(light.photon_reflection || light.photon_refraction)) continue;
      for (const Scene::PhotonTarget& t : scene_.photon_targets) {
        const double m2 = t.spacing_multiplier * t.spacing_multiplier;
        if (is_parallel(light)) {
          sum += M_PI * t.radius * t.radius / m2;
        } else {
          const double d = length(t.centre - light.position);
          sum += 2 * M_PI * (1 - std::cos(cone_half_angle(light.position, t))) * d * d / m2;
        }
      }
    }
    if (!(sum > 0)) return settings_.spacing > 0 ? settings_.spacing : 1.0;
    const double wanted = settings_.spacing > 0 ? settings_.spacing : std::sqrt(sum / settings_.count);
    return std::max(wanted, std::sqrt(sum / max_shot));
  }

  // The most photons shot, photon segments followed (each split adds one) and photons
  // stored (40 bytes each): a tiny spacing, or surfaces that reflect and pass all their
  // light, end in bounded time and memory.
  static constexpr double max_shot = 5e6;
  static constexpr std::size_t max_segments = 50'000'000;
  static constexpr std::size_t max_stored = 10'000'000;

  std::size_t shoot_all(double spacing) {
    std::size_t shot = 0;
    for (std::size_t li = 0; li < scene_.lights.size(); ++li) {
      light_ = &scene_.lights[li];
      if (!(light_->photon_reflection || light_->photon_refraction)) continue;
      peak_ = max_component(light_->color);
      if (!(peak_ > 0)) continue;
      for (std::size_t ti = 0; ti < scene_.photon_targets.size(); ++ti) {
        const Scene::PhotonTarget& target = scene_.photon_targets[ti];
        aimed_at_ = &target;
        const double step = spacing * target.spacing_multiplier;
        shot += is_parallel(*light_) ? shoot_parallel(li, ti, target, step) : shoot_point(li, ti, target, step);
      }
    }
    return shot;
  }

  std::vector<Photon> photons;
  std::vector<float> spacings;  // √(A) of each stored photon
  std::vector<Photon> media_photons;  // stored along paths through media (deposit_in_media)

 private:
  std::size_t shoot_point(std::size_t li, std::size_t ti, const Scene::PhotonTarget& target, double step) {
    const Light& light = *light_;
    const Vec3 toward = target.centre - light.position;
    const double d = length(toward);
    if (!(d > 0) && !(target.radius > 0)) return 0;
    const double dtheta = std::min(step / std::max(d, target.radius), M_PI / 2);
    const double alpha = cone_half_angle(light.position, target);
    Vec3 w = d > 0 ? toward / d : Vec3(0, 0, 1), u, v;
    frame_around(w, u, v);
    std::size_t shot = 0;
    for (int ring = 0; ring * dtheta <= alpha + 0.5 * dtheta && ring * dtheta <= M_PI; ++ring) {
      const double theta0 = ring * dtheta;
      const int count = ring == 0 ? 1 : std::max(1, int(std::lround(2 * M_PI * std::sin(theta0) / dtheta)));
      // The solid angle of the ring's band [θ − Δθ/2, θ + Δθ/2], shared by its photons.
      const double lo = std::max(0.0, theta0 - 0.5 * dtheta), hi = std::min(M_PI, theta0 + 0.5 * dtheta);
      const double omega = 2 * M_PI * (std::cos(lo) - std::cos(hi)) / count;
      for (int j = 0; j < count; ++j) {
        const double a = hashed_offset(li, ti, std::uint64_t(ring), 2 * std::uint64_t(j));
        const double b = hashed_offset(li, ti, std::uint64_t(ring), 2 * std::uint64_t(j) + 1);
        const double theta = ring == 0 ? settings_.jitter * (a + 0.5) * 0.5 * dtheta
                                       : std::clamp(theta0 + settings_.jitter * a * dtheta, 0.0, M_PI);
        const double phi = 2 * M_PI * (j + 0.5 + settings_.jitter * b) / count;
        const Vec3 dir = w * std::cos(theta) + (u * std::cos(phi) + v * std::sin(phi)) * std::sin(theta);
        Color colour = light.color;
        if (light.kind == LightKind::spotlight) {
          const double k = spotlight_factor(light, dir);
          if (!(k > 0)) continue;
          colour *= k;
        }
        // projected_through: only the photons that cross the light's object leave it (POV-Ray
        // shows no caustic of a target the object does not cover).
        if (light.projected_through && !light.projected_through->intersect(Ray{light.position, dir}, 0.0, infinity))
          continue;
        ++shot;
        omega_ = omega;
        follow(light.position, dir, colour, 0.0, 1, false, InteriorStack{});
      }
    }
    return shot;
  }

  std::size_t shoot_parallel(std::size_t li, std::size_t ti, const Scene::PhotonTarget& target, double step) {
    const Light& light = *light_;
    const Vec3 w = light.axis;
    Vec3 u, v;
    frame_around(w, u, v);
    // The photons leave the plane through the light square to the axis, over the disc the
    // sphere casts on it.
    const Vec3 centre = target.centre - w * dot(target.centre - light.position, w);
    const int half = int(std::ceil(target.radius / step));
    std::size_t shot = 0;
    for (int i = -half; i <= half; ++i)
      for (int j = -half; j <= half; ++j) {
        const double a = hashed_offset(li, ti, std::uint64_t(i + half), 2 * std::uint64_t(j + half));
        const double b = hashed_offset(li, ti, std::uint64_t(i + half), 2 * std::uint64_t(j + half) + 1);
        const double x = (i + settings_.jitter * a) * step, y = (j + settings_.jitter * b) * step;
        if (x * x + y * y > target.radius * target.radius) continue;
        const Vec3 from = centre + u * x + v * y;
        Color colour = light.color;
        if (light.kind == LightKind::cylinder) {
          const double k =
              cylinder_factor(light, dot(target.centre - light.position, w), length(from - light.position));
          if (!(k > 0)) continue;
          colour *= k;
        }
        if (light.projected_through && !light.projected_through->intersect(Ray{from, w}, 0.0, infinity)) continue;
        ++shot;
        omega_ = -step * step;  // negative: an area, not a solid angle (patch_area)
        follow(from, w, colour, 0.0, 1, false, InteriorStack{});
      }
    return shot;
  }

  // The patch of surface a photon stands for after a path of `travelled` (photon_map.hpp),
  // before the 1/cos θ of where it lands.
  double patch_area(double travelled) const { return omega_ < 0 ? -omega_ : omega_ * travelled * travelled; }

  // One photon from `origin` along the unit `dir`; `band` as RayState::spectral_band (0:
  // white, else the band of the spectrum a dispersive refraction split it into).
  void follow(const Vec3& origin, const Vec3& dir, Color colour, double travelled, int level, bool bounced,
              const InteriorStack& inside_before, std::uint16_t band = 0) {
    if (++segments_ > max_segments) return;
    // The interiors at the hit: those at the start, and those of the pass_through objects
    // passed on the way entered or left — POV-Ray's photons keep them in their list
    // (measured: slabs inside a pass_through sphere of ior 1.3 refract their photons as
    // entering from 1.3; tests/scenes/photons_pass_through.pov).
    InteriorStack inside = inside_before;
    const Ray ray{origin, dir};
    std::optional<Hit> hit;
    double t_min = 0;
    // pass_through objects let photons by until their first bounce (at most 64 of them).
    for (int skipped = 0;; ++skipped) {
      hit = scene_.accel->closest_hit(ray, t_min, infinity, EmbreeScene::HitFilter::all, EmbreeScene::camera_rays);
      if (!hit) return;
      if (bounced || !(hit->shape->attributes.photons & photon_flags::pass_through)) break;
      if (skipped >= 64) return;
      const std::uint32_t crossed = scene_.material_interior[hit->shape->attributes.material];
      if (inside.contains(crossed)) inside.remove(crossed);
      else inside.push(crossed);
      t_min = EmbreeScene::next_t_min(ray, hit->t);
    }
    // A photon aimed at a target goes on only where the first surface it meets is part of
    // that target (POV-Ray 3.7's rule, measured): where targets overlap as seen from the
    // light each direction carries one photon, the one aimed at the target it meets first,
    // and a target behind another object gets no photons through it (docs/scene-language.md,
    // "Photons").
    if (!bounced) {
      const std::uint32_t id = hit->shape->attributes.photon_target;  // no_photon_target: past any last_id
      if (id < aimed_at_->first_id || id > aimed_at_->last_id) return;
    }
    const std::uint8_t flags = hit->shape->attributes.photons;
    const Vec3 p = ray.at(hit->t);
    const double path = travelled + hit->t;
    if (settings_.media_steps > 0 && bounced && inside.size > 0) [[unlikely]]
      deposit_in_media(origin, dir, hit->t, colour, travelled, inside);
    // The fade of the interior the segment started in (the pass_through ones entered on the
    // way fade nothing on it, as before they were kept).
    if (inside_before.size > 0)
      colour *= interior_fade(scene_.interiors[inside_before.ids[inside_before.size - 1]], hit->t);
    Vec3 n = surface_normal(ray, *hit);
    if (dot(n, dir) > 0) n = -n;  // the side the photon arrives on
    if (bounced && (flags & photon_flags::collect)) store(p, dir, n, colour, path);
    const bool reflect = (flags & photon_flags::reflection) && light_->photon_reflection;
    const bool refract = (flags & photon_flags::refraction) && light_->photon_refraction;
    if (!(reflect || refract) || level >= max_level_) return;

    const std::uint32_t material = hit->shape->attributes.material;
    const Texture* texture = &scene_.materials[material];
    // A texture_map's photons take the entry that weighs most at the point.
    while (texture->mapped()) {
      const Texture::Blend blend = texture->blend_at(p, n);
      texture = blend.t <= 0.5 ? blend.first : blend.second;
    }
    const Finish& finish = texture->finish;
    const Vec3 ns = texture->normal.active() ? texture->normal.perturb(n, p) : n;
    const ColorFT pigment = texture->pigment.at(p, ns);

    // The ior stack, as shading keeps it (render/shading.cpp).
    const std::uint32_t interior = scene_.material_interior[material];
    const bool leaving = inside.contains(interior);
    double ior_from, ior_to;
    iors_across(scene_, inside, interior, leaving, ior_from, ior_to);
    // Dispersion as for rays (render/shading.cpp): a band refracts at its band's iors, a
    // white photon that crosses a dispersive interior's surface splits into bands.
    std::int64_t split = -1;  // the dispersive interior whose dispersion_samples split it
    // For Fresnel, as for rays: the nominal iors, POV-Ray's ratio (fresnel_ior_ratio; measured,
    // a Fresnel slab in a pass_through sphere of ior 1 casts the caustic of a slab that loses
    // nothing where its photons leave it).
    const double fresnel_ratio = fresnel_ior_ratio(inside, interior, leaving, ior_from, ior_to);
    if (scene_.any_dispersion) [[unlikely]] {
      const auto [from, to] = interiors_across(inside, interior, leaving);
      auto disperses = [&](std::int64_t id) { return id >= 0 && scene_.interiors[id].disperses(); };
      if (band != 0) {
        const double x = spectral_position(band);
        if (disperses(from)) ior_from = dispersed_ior(ior_from, scene_.interiors[from].dispersion, x);
        if (disperses(to)) ior_to = dispersed_ior(ior_to, scene_.interiors[to].dispersion, x);
      } else if (disperses(to) || disperses(from)) {
        split = disperses(to) ? to : from;
      }
    }
    const double cos_i = std::min(1.0, -dot(dir, ns));
    Color refl(0.0);
    if (finish.reflects()) {
      refl = mirror_share(finish, std::max(cos_i, 0.0), fresnel_ratio);
      if (finish.reflection_metallic > 0) refl *= metallic_tint(finish.reflection_metallic, cos_i, pigment.rgb);
    }
    Color filtered = pigment.rgb * pigment.filter + Color(pigment.transmit);
    if (finish.conserve_energy && finish.reflects())
      filtered *= Color(std::max(0.0, 1 - refl.r), std::max(0.0, 1 - refl.g), std::max(0.0, 1 - refl.b));
    const Vec3 mirrored = mirror_direction(dir, ns, n);  // as the mirror rays of shading
    const double least = bailout_ * peak_;

    bool total_internal = false;
    if (refract) {
      const Color through = colour * filtered;
      if (max_component(through) > least) {
        InteriorStack beyond = inside;
        if (leaving)
          beyond.remove(interior);
        else
          beyond.push(interior);
        const double eta = ior_from / ior_to;
        const bool smooth = hit->shape->attributes.smooth_normals;  // where it leaves: refracted_start_side
        if (split >= 0) [[unlikely]] {
          // One photon per band, its power tinted by the band's colour; the finish's
          // reflection below is left out where the nominal ior reflects totally.
          total_internal = eta != 1.0 && !refract_direction(dir, refraction_normal(dir, ns), eta);
          disperse(p, n, smooth, ns, dir, mirrored, colour, through, path, level, inside, beyond, interior, leaving,
                   scene_.interiors[split].dispersion_samples);
        } else if (const std::optional<Vec3> bent =
                       eta == 1.0 ? std::optional<Vec3>(dir) : refract_direction(dir, refraction_normal(dir, ns), eta)) {
          follow(offset_from_surface(p, refracted_start_side(*bent, n, smooth)), normalize(*bent), through, path, level + 1,
                 true, beyond, band);
        } else {
          total_internal = true;
          follow(offset_from_surface(p, n), mirrored, colour, path, level + 1, true, inside, band);
        }
      }
    }
    if (reflect && !total_internal) {
      const Color bounced_colour = colour * refl;
      if (max_component(bounced_colour) > least)
        follow(offset_from_surface(p, n), mirrored, bounced_colour, path, level + 1, true, inside, band);
    }
  }

  // A white photon's refraction through a dispersive surface: `bands` photons, band k
  // refracted at its own iors (or reflected totally) with the power tinted by its colour.
  [[gnu::noinline]] void disperse(const Vec3& p, const Vec3& n, bool smooth, const Vec3& ns, const Vec3& dir, const Vec3& mirrored,
                                  const Color& colour, const Color& through, double path, int level,
                                  const InteriorStack& inside, const InteriorStack& beyond, std::uint32_t interior,
                                  bool leaving, int bands) {
    const auto [from, to] = interiors_across(inside, interior, leaving);
    auto ior_of = [&](std::int64_t id, double x) {
      if (id < 0) return 1.0;
      const Interior& i = scene_.interiors[id];
      return i.disperses() ? dispersed_ior(i.ior, i.dispersion, x) : i.ior;
    };
    for (int k = 0; k < bands; ++k) {
      const std::uint16_t band = spectral_band(k, bands);
      const double x = spectral_position(band);
      const double eta = ior_of(from, x) / ior_of(to, x);
      const Color hue = dispersion_hue(k, bands);
      const std::optional<Vec3> bent = eta == 1.0 ? std::optional<Vec3>(dir) : refract_direction(dir, refraction_normal(dir, ns), eta);
      if (bent)
        follow(offset_from_surface(p, refracted_start_side(*bent, n, smooth)), normalize(*bent), through * hue, path,
               level + 1, true, beyond, band);
      else
        follow(offset_from_surface(p, n), mirrored, colour * hue, path, level + 1, true, inside, band);
    }
  }

  // Media photons (media.hpp's rule for which media a ray sees: those of the interiors it is
  // in, when all of them are hollow). Along the segment origin + s·dir, s in [0, length], of
  // a photon that has bounced (a refraction counts): n = min(media_steps, ⌈length / Δ⌉)
  // photons, one per step of length / n, at (k + ½ + jitter/…)·step, where Δ = media_factor ×
  // the photon's unfocused spacing √(A) at the segment's start. Each stands for its step's
  // slice of the beam, the volume A·step with A the patch the photon's share of directions
  // covers where it lies, so that
  //     power = colour · A · step · (path / start)
  // (a uniform field of them has density 1 / (A·step): Σ power / volume gives back the
  // light's colour, as a surface's Σ power / area does, photon_map.hpp), where a point
  // light's or spotlight's photons brighten along the segment as their path over their path
  // at its start (1 for parallel lights: as if the beam did not widen within the segment).
  // That factor, and what follows, are POV-Ray 3.7's, measured (docs/scene-language.md,
  // "Media photons"): a beam reflected by a mirror 5, 10 or 20 units from the light into a
  // fog box 1 or 5.3 units further, refracted into a box 11 from the light, or focused by a
  // glass ball into one: this model gives 0.94 to 0.98 of POV-Ray's light, with the same
  // profile along the beam (without the factor the beam would fade along its length where
  // POV-Ray's does not). The
  // photons are not dimmed along their path by the media's extinction (POV-Ray's beam in a
  // fog with extinction is dimmed only along the camera's rays: measured the same share all
  // along a 6-unit beam), and they are stored only in scattering media. Where the
  // scattering density is 0 no photon is stored.
  [[gnu::noinline]] void deposit_in_media(const Vec3& origin, const Vec3& dir, double length, const Color& colour,
                                          double travelled, const InteriorStack& inside) {
    std::array<const Media*, 16> media;
    std::size_t count = 0;
    for (int i = 0; i < inside.size; ++i) {
      const std::uint32_t id = inside.ids[i];
      if (id >= scene_.interior_hollow.size() || !scene_.interior_hollow[id]) return;
      bool seen = false;  // a CSG's children share their interior
      for (int j = 0; j < i; ++j) seen |= inside.ids[j] == id;
      if (seen) continue;
      for (const auto& m : scene_.interiors[id].media)
        if (m->scatters() && count < media.size()) media[count++] = m.get();
    }
    if (count == 0 || !(length > 0) || !std::isfinite(length)) return;
    const double spacing = settings_.media_factor * std::sqrt(patch_area(std::max(travelled, 1e-9)));
    const double wanted = spacing > 0 ? std::ceil(length / spacing) : double(settings_.media_steps);
    const int n = int(std::clamp(wanted, 1.0, double(settings_.media_steps)));
    const double step = length / n;
    for (int k = 0; k < n; ++k) {
      const double jitter = settings_.jitter * hashed_offset(0x6d65646961ull, media_photons.size(), segments_, std::uint64_t(k));
      const double s = std::clamp((k + 0.5 + jitter) * step, 0.0, length);
      const Vec3 q = origin + dir * s;
      Color density(0.0);  // the scattering media's summed density here: none, no photon
      for (std::size_t i = 0; i < count; ++i)
        density += media[i]->densities.empty() ? Color(1.0) : media[i]->density_at(q);
      if (max_component(density) <= 0) continue;
      if (media_photons.size() >= max_stored) return;
      Color power = colour * (patch_area(travelled + s) * step * brightening(travelled + s, travelled));
      if (light_->fade_power > 0) power *= light_fade(*light_, travelled + s);
      Photon photon;
      photon.position[0] = float(q.x), photon.position[1] = float(q.y), photon.position[2] = float(q.z);
      photon.direction[0] = float(dir.x), photon.direction[1] = float(dir.y), photon.direction[2] = float(dir.z);
      photon.power[0] = float(power.r), photon.power[1] = float(power.g), photon.power[2] = float(power.b);
      media_photons.push_back(photon);
    }
  }

  void store(const Vec3& p, const Vec3& dir, const Vec3& n, Color colour, double path) {
    if (photons.size() >= max_stored) return;
    if (light_->fade_power > 0) colour *= light_fade(*light_, path);
    // Grazing photons stand for long patches; 1/cos is capped at 100 (below 0.6°).
    const double cos_theta = std::max(-dot(dir, n), 0.01);
    const double area = patch_area(path) / cos_theta;
    const Color power = colour * area;
    Photon photon;
    photon.position[0] = float(p.x), photon.position[1] = float(p.y), photon.position[2] = float(p.z);
    photon.direction[0] = float(dir.x), photon.direction[1] = float(dir.y), photon.direction[2] = float(dir.z);
    photon.power[0] = float(power.r), photon.power[1] = float(power.g), photon.power[2] = float(power.b);
    photons.push_back(photon);
    spacings.push_back(float(std::sqrt(area)));
  }

  const Scene& scene_;
  const PhotonSettings& settings_;
  int max_level_;
  double bailout_;
  const Light* light_ = nullptr;
  const Scene::PhotonTarget* aimed_at_ = nullptr;  // the target the photons being shot aim at
  double peak_ = 1;
  double omega_ = 0;  // the photon being followed: its solid angle (< 0: minus its area)

  // POV-Ray's media photons from a point light or spotlight brighten along a segment through
  // media as their path over their path at the segment's start (measured, see
  // deposit_in_media); a parallel light's do not.
  double brightening(double path, double start) const { return omega_ < 0 ? 1.0 : path / std::max(start, 1e-9); }
  std::size_t segments_ = 0;
};

}  // namespace

PhotonLighting shoot_photons(const Scene& scene) {
  const PhotonSettings& settings = *scene.photons;
  Shooter shooter(scene, settings);
  PhotonLighting lighting;
  lighting.shot = shooter.shoot_all(shooter.spacing());
  double radius = settings.radius;
  if (!(radius > 0)) {
    if (shooter.spacings.empty()) {
      radius = 1;
    } else {
      std::vector<float>& s = shooter.spacings;
      std::nth_element(s.begin(), s.begin() + std::ptrdiff_t(s.size() / 2), s.end());
      radius = 4.4 * s[s.size() / 2];
    }
  }
  lighting.gather.radius = radius * settings.radius_multiplier;
  lighting.gather.gather_min = std::min(settings.gather_min, PhotonMap::max_gather);
  lighting.gather.gather_max = std::min(settings.gather_max, PhotonMap::max_gather);
  lighting.gather.expand_increase = settings.expand_increase;
  lighting.gather.expand_min = settings.expand_min;
  lighting.map = PhotonMap(std::move(shooter.photons));
  if (!shooter.media_photons.empty()) {
    lighting.media_gather = lighting.gather;
    lighting.media_gather.radius =
        (settings.media_radius > 0 ? settings.media_radius : lighting.gather.radius) * settings.media_radius_multiplier;
    lighting.media_map = PhotonMap(std::move(shooter.media_photons));
  }
  return lighting;
}

}  // namespace solidray
