#include "render/shading.hpp"

#include <cmath>

namespace solidray {

Vec3 offset_from_surface(const Vec3& p, const Vec3& side) {
  // A hit point computed in double precision lies within a few ulps of its coordinates'
  // magnitude from the true surface (the root solvers are stable); 1e-9 of that magnitude
  // is a million ulps — far beyond the error, far below any detail a scene models.
  const double scale = std::max(1.0, max_component(abs(p)));
  return p + side * (1e-9 * scale);
}

namespace {

// Whether the segment from a surface point towards a light is blocked. The shadow ray's
// direction is the unnormalised vector to the light, so the light sits at t = 1.
bool in_shadow(const Scene& scene, const Vec3& from, const Vec3& light_position, RayCounters& counters) {
  ++counters.shadow;
  const Ray shadow_ray{from, light_position - from};
  return scene.accel->occluded(shadow_ray, 0.0, 1.0);
}

}  // namespace

Color shade_hit(const Scene& scene, const Ray& ray, const Hit& hit, RayCounters& counters) {
  const Shape& shape = *hit.shape;
  const Texture& texture = scene.materials[shape.attributes.material];
  const Finish& finish = texture.finish;
  const Vec3 p = ray.at(hit.t);
  const Vec3 d = normalize(ray.direction);
  Vec3 n = surface_normal(ray, hit);
  if (dot(n, d) > 0) n = -n;  // shade the side the ray sees

  const ColorFT pigment = texture.pigment.at(p);
  // POV-Ray 3.7: the share of light the surface itself scatters; the rest is filtered or
  // transmitted (older scenes weight the filter by the brightest channel).
  const double att = scene.language_version >= 3.7
                         ? 1.0 - pigment.filter - pigment.transmit
                         : 1.0 - (pigment.filter * max_component(pigment.rgb) + pigment.transmit);
  const Color surface = pigment.rgb * att;

  Color result = surface * finish.ambient * scene.ambient_light + surface * finish.emission;
  const Vec3 from = offset_from_surface(p, n);
  const Vec3 reflected = d - 2.0 * dot(d, n) * n;  // the mirror direction of the eye ray
  for (const PointLight& light : scene.lights) {
    const Vec3 to_light = light.position - p;
    const Vec3 l = normalize(to_light);
    const double n_dot_l = dot(n, l);
    if (!(n_dot_l > 1e-10)) continue;  // the light is behind the surface
    if (!light.shadowless && in_shadow(scene, from, light.position, counters)) continue;

    const double diffuse = finish.diffuse * (finish.brilliance == 1.0 ? n_dot_l : std::pow(n_dot_l, finish.brilliance));
    result += diffuse * surface * light.color;
    if (light.shadowless) continue;  // fill lights make no highlights

    // Highlights are the light's colour, not the pigment's (no metallic yet).
    if (finish.phong > 0) {
      const double r_dot_l = dot(reflected, l);
      if (r_dot_l > 0) result += finish.phong * std::pow(r_dot_l, finish.phong_size) * light.color;
    }
    if (finish.specular > 0) {
      const Vec3 h = normalize(l - d);  // Blinn's half vector between the light and the eye
      const double n_dot_h = dot(n, h);
      if (n_dot_h > 0) result += finish.specular * std::pow(n_dot_h, 1.0 / finish.roughness) * light.color;
    }
  }
  return result;
}

Color trace(const Scene& scene, const Ray& ray, RayCounters& counters) {
  ++counters.camera;
  const auto hit = scene.accel->closest_hit(ray, 0.0, std::numeric_limits<double>::infinity());
  if (!hit) return scene.background.rgb;
  return shade_hit(scene, ray, *hit, counters);
}

}  // namespace solidray
