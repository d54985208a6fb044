#include "render/shading.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>

#include "core/mix64.hpp"
#include "render/dispersion.hpp"
#include "render/interior_iors.hpp"
#include "render/fog.hpp"
#include "render/rainbow.hpp"
#include "render/highlight_power.hpp"
#include "render/iridescence.hpp"
#include "render/media.hpp"
#include "render/optics.hpp"
#include "render/photon_shooting.hpp"
#include "render/shadow_ray.hpp"
#include "render/sky.hpp"
#include "render/subsurface.hpp"
#include "scene/photon_target_flag.hpp"

namespace solidray {

Vec3 offset_from_surface(const Vec3& p, const Vec3& side) {
  // A hit point computed in double precision lies within a few ulps of its coordinates'
  // magnitude from the true surface (the root solvers are stable); 1e-9 of that magnitude
  // is a million ulps — far beyond the error, far below any detail a scene models.
  const double scale = std::max(1.0, max_component(abs(p)));
  return p + side * (1e-9 * scale);
}

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

// A number in [−0.5, 0.5) that depends only on the shaded point and the sample: area-light
// jitter that is the same for any thread count or tile order.
double jitter_offset(const Vec3& p, std::uint64_t sample) {
  std::uint64_t h = mix64(std::bit_cast<std::uint64_t>(p.x));
  h = mix64(h ^ std::bit_cast<std::uint64_t>(p.y));
  h = mix64(h ^ std::bit_cast<std::uint64_t>(p.z));
  h = mix64(h ^ sample);
  return static_cast<double>(h >> 11) * 0x1.0p-53 - 0.5;
}

// Shirley's concentric map of the square [−½, ½]² onto the disc of diameter 1 (area_light
// circular).
void square_to_disc(double& su, double& sv) {
  const double a = 2 * su, b = 2 * sv;
  if (a == 0 && b == 0) return;
  double r, phi;
  if (std::abs(a) > std::abs(b)) {
    r = a;
    phi = (M_PI / 4) * (b / a);
  } else {
    r = b;
    phi = M_PI / 2 - (M_PI / 4) * (a / b);
  }
  su = 0.5 * r * std::cos(phi);
  sv = 0.5 * r * std::sin(phi);
}

// The layers of a layered texture below its top one, as POV-Ray lights them (measured on
// two-layer planes: a filtering top layer over an opaque one). Layer i's colour adds
// sᵢ = rgbᵢ·(1 − fᵢ − tᵢ)·Tᵢ, Tᵢ the filter/transmit colour of the layers above it, lit
// with its own ambient, diffuse and brilliance; its highlights add Tᵢ·(phong + specular)
// of its own finish; its reflection adds in full, unweighted by Tᵢ, wherever the mirror
// ray passes the bailout test weighted by Tᵢ's grey (a bottom `reflection 0.5` under a
// top layer with filter 0.02 still adds half the sky). The composite pigment already
// holds Σ sᵢ lit with the top finish, so only each layer's difference is added.
// Each layer's diffuse light, highlights and mirror ray take its own normal: its normal
// pattern's tilt, or the unperturbed normal where it has none (measured with gradient
// normals on one, two or three layers: a layer without a normal is lit as an untilted
// surface whatever the layers around it have; two reflecting layers with different
// normals add two mirror rays, each at its own angle and falloff).
struct LowerLayer {
  const Finish* finish;
  Color surface;  // sᵢ
  Color above;    // Tᵢ
  Color rgb;      // the layer's own colour (metallic tints)
  Vec3 n;         // the layer's unit shading normal
};
// The layers nearest the top that get their own finish; further down they take the top's.
constexpr std::size_t max_lower_layers = 8;
struct LowerLayers {
  std::array<LowerLayer, max_lower_layers> layer;
  std::size_t count = 0;
  bool any_diffuse_back = false;  // a lower layer's finish has `diffuse Front, Back`
};

// The lower layers' shares at a point, top down, until the layers above let nothing pass.
// `n` is the top layer's normal (the pigments' slope input, as for the composite),
// `geometric_n` the untilted one; the pigments are evaluated at `at`, a layer's normal
// pattern at `uv` where it is uv-mapped (and kUvMapped), else at the hit point `p`.
template <bool kUvMapped>
LowerLayers lower_layers_at(const Texture& texture, const Vec3& at, const Vec3& p, const Vec3& uv, const Vec3& n,
                            const Vec3& geometric_n) {
  LowerLayers out;
  const std::vector<Pigment>& stack = texture.pigment.list_pigments;
  const ColorFT top = stack.back().at(at, n);
  Color above = top.rgb * top.filter + Color(top.transmit);
  for (std::size_t i = stack.size() - 1; i-- > 0 && out.count < max_lower_layers;) {
    if (max_component(above) <= 0) break;
    const ColorFT c = stack[i].at(at, n);
    const Normal& normal = texture.lower_normals[i];
    const Vec3 own_n =
        normal.active() ? normal.perturb(geometric_n, kUvMapped && normal.uv_mapping ? uv : p) : geometric_n;
    out.layer[out.count++] = {&texture.lower_finishes[i], above * c.rgb * (1 - c.filter - c.transmit), above, c.rgb,
                              own_n};
    out.any_diffuse_back = out.any_diffuse_back || texture.lower_finishes[i].diffuse_back != 0;
    above *= c.rgb * c.filter + Color(c.transmit);
  }
  return out;
}

// The geometry of a hit that shading starts from, computed once per hit: texture_map
// entries share it, and a camera packet computes it ahead, for the shadow rays it traces
// before shading (trace_found_packet).
struct HitFrame {
  Vec3 p;     // the hit point
  Vec3 d;     // the unit ray direction
  Vec3 n;     // the unit normal on the side the ray sees, before `normal { … }`
  Vec3 from;  // where rays leave that side: p moved just off the surface along n
  // n is interpolated (ObjectAttributes::smooth_normals): a light n faces, or the mirror or
  // refracted ray n gives, may lie beyond the true surface, so those rays leave from p moved
  // along their own direction (shadow_origin).
  bool smooth;
};

// Where the shadow ray towards a light in the unit direction l leaves. POV-Ray lights a
// smooth surface from every light its shading normal faces, also one on the far side of the
// true surface (a steep mesh seen edge-on): the surface never shadows itself. Moving along l
// leaves on the light's side of whichever side that is; elsewhere n's side is the light's.
[[gnu::always_inline]] inline Vec3 shadow_origin(const HitFrame& f, const Vec3& l) {
  return f.smooth ? offset_from_surface(f.p, l) : f.from;
}

[[gnu::always_inline]] inline HitFrame frame_of(const Ray& ray, const Hit& hit) {
  HitFrame f;
  f.p = ray.at(hit.t);
  f.d = normalize(ray.direction);
  f.n = surface_normal(ray, hit);
  if (dot(f.n, f.d) > 0) f.n = -f.n;  // shade the side the ray sees
  f.from = offset_from_surface(f.p, f.n);
  f.smooth = hit.shape->attributes.smooth_normals;
  return f;
}

// The answers a camera packet found ahead for one hit's shadow rays, from frame.from to
// point lights (trace_camera_shadows).
struct KnownShadows {
  static constexpr std::size_t lights = 32;
  std::uint32_t traced = 0;   // bit L: the ray to light L was traced
  std::uint32_t blocked = 0;  // bit L: an opaque shadow caster blocks it
};

class Tracer {
 public:
  Tracer(const Scene& scene, RayCounters& counters, ShadowHints* hints = nullptr, IndirectLighting radiosity = {})
      : scene_(scene), counters_(counters), hints_(hints), radiosity_(radiosity.pass),
        new_samples_(radiosity.new_samples), photons_(radiosity.photons),
        indirect_(radiosity.pass != nullptr || radiosity.photons != nullptr),
        plain_(scene.plain_lighting && !indirect_), point_lit_(plain_ && scene.point_lights_only) {}

  // Alpha output (+UA): from here on every trace also leaves its ray's background share in
  // background_share() (see there). Without it no ray pays more than a test of the flag.
  void carry_background_shares() { alpha_ = true; }
  // After trace() or shade_found() with alpha output: the share of the returned colour that
  // is background — the ray's transmittance to it, POV-Ray's transmit channel of the pixel.
  // Only the camera ray and the rays it sends straight on or refracted through surfaces can
  // see past the scene this way (background_with_share says what they see there). Each surface
  // passes on its transmitted ray's share times greyscale(rgb·filter + transmit) — a scalar,
  // whatever the filter's hue (measured: rgb <1, 0.5, 0> filter 0.5 leaves 0.5·0.5915 of it
  // per surface, 0.5915 the greyscale of the rgb) — and fades, media and fogs dim it as they
  // dim that ray's colour. Reflected rays, total internal reflection and radiosity's rays
  // see the background's colour as without alpha, and their share is 0 (POV-Ray's mirror
  // shows the background colour, opaque).
  double background_share() const { return share_; }

  // The colour along a ray (not counted here: the caller counts it by kind). An interior's
  // fade dims only what a ray carries out of it (shade_with's transmitted ray), not what
  // the surfaces met inside add themselves.
  Color trace(const Ray& ray, const RayState& state) {
    const std::uint32_t seen_by = state.reflected ? EmbreeScene::reflected_rays : EmbreeScene::camera_rays;
    const std::optional<Hit> hit = scene_.accel->closest_hit(ray, 0.0, infinity, EmbreeScene::HitFilter::all, seen_by);
    if (alpha_) [[unlikely]]
      return shade_found<true>(ray, hit, state);
    return shade_found(ray, hit, state);
  }

  // trace() once the nearest hit is known; `frame` and `known`, if given, are the hit's as a
  // camera packet found them ahead (trace_camera_shadows). kAlpha: with alpha output (the
  // caller knows; a camera packet's loop is compiled without it).
  template <bool kAlpha = false>
  [[gnu::always_inline]] Color shade_found(const Ray& ray, const std::optional<Hit>& hit, const RayState& state,
                    const HitFrame* frame = nullptr, const KnownShadows* known = nullptr) {
    if (!hit) {
      if constexpr (kAlpha) return background_with_share(ray, state);
      Color sky = sky_colour(scene_, ray.direction);
      if (scene_.any_media && sees_media(state)) [[unlikely]]
        sky = through_media(sky, ray, infinity, state);
      return scene_.fog_or_rainbow ? fogged(sky, ray, infinity, state) : sky;
    }
    Color c = frame ? shade_parts(ray, *hit, *frame, state, known) : shade(ray, *hit, state);
    if constexpr (kAlpha) return seen_with_share(c, share_, ray, hit->t, state);
    if (scene_.any_media && sees_media(state)) [[unlikely]]
      c = through_media(c, ray, hit->t, state);
    if (scene_.fog_or_rainbow) [[unlikely]]
      c = fogged(c, ray, hit->t, state);
    return c;
  }

  Color shade(const Ray& ray, const Hit& hit, const RayState& state) {
    return shade_parts(ray, hit, frame_of(ray, hit), state, nullptr);
  }

  // shade_found()'s miss with alpha output, for a ray that can see past the scene (see
  // background_share()): in a #version 3.7 scene the sky and the background are layers of
  // colour with their own filter and transmit, and what they let through is clear
  // (sky_colour_with_share; the default background is clear black); in an older scene the
  // sky and the background add nothing and are all clear (POV-Ray 3.7 renders the two so,
  // measured: `background { rgb c }` is opaque c with #version 3.7, clear without). Then
  // media and fogs in front of it. Any other ray sees the sky's colour, share 0.
  [[gnu::noinline]] Color background_with_share(const Ray& ray, const RayState& state) {
    const bool sees_past = !state.reflected && state.radiosity_depth == 0;
    if (!sees_past) {
      share_ = 0;
      Color sky = sky_colour(scene_, ray.direction);
      if (scene_.any_media && sees_media(state)) sky = through_media(sky, ray, infinity, state);
      return scene_.fog_or_rainbow ? fogged(sky, ray, infinity, state) : sky;
    }
    if (scene_.language_version < 3.7) return seen_with_share(Color(0.0), 1.0, ray, infinity, state);
    double clear = 1.0;
    const Color sky = sky_colour_with_share(scene_, ray.direction, clear);
    return seen_with_share(sky, clear, ray, infinity, state);
  }

  // The colour c with background share `share` at ray.at(t) as the ray sees it (media,
  // fogs: shade_found's steps), the share dimmed by the same steps: by the greyscale of what
  // each multiplies the colour behind by. share_ is set.
  [[gnu::noinline]] Color seen_with_share(Color c, double share, const Ray& ray, double t, const RayState& state) {
    if (scene_.any_media && sees_media(state)) {
      Color passed(1.0);
      c = through_media(c, ray, t, state, &passed);
      share *= greyscale(passed);
    }
    if (scene_.fog_or_rainbow) {
      // Fogs and rainbows are affine in the colour behind, c' = A·c + B: A's greyscale dims
      // the share.
      const Color behind_factor = fogged(Color(1.0), ray, t, state) - fogged(Color(0.0), ray, t, state);
      c = fogged(c, ray, t, state);
      share *= greyscale(behind_factor);
    }
    share_ = share;
    return c;
  }

  // The frames of the lanes' camera hits (rays[i], hits[i]) into frames[i], and their shadow
  // rays towards each point light, traced as one packet per light, into known[i].
  void trace_camera_shadows(std::span<const Ray> rays, std::span<const std::optional<Hit>> hits,
                            std::span<HitFrame> frames, std::span<KnownShadows> known);

 private:
  const Texture& texture_of(const Hit& hit) const { return scene_.materials[hit.shape->attributes.material]; }
  // Radiosity's gathering rays pass media by unless `radiosity { media on }` (POV-Ray 3.7:
  // emitting media light other objects only then); the other rays see them.
  bool sees_media(const RayState& state) const {
    return state.radiosity_depth == 0 || (radiosity_ && radiosity_->settings->media);
  }

  // shade_with() the hit's texture. Scenes with uv_mapping or per-part materials take the
  // out-of-line shade_surface_extras(); the others pay one test of a scene flag.
  Color shade_parts(const Ray& ray, const Hit& hit, const HitFrame& frame, const RayState& state,
                    const KnownShadows* known) {
    if (!scene_.uv_or_part_materials) [[likely]] {
      const std::uint32_t m = hit.shape->attributes.material;
      if (plain_ && m < scene_.plain_materials.size() && scene_.plain_materials[m]) {
        if (point_lit_ && scene_.plain_materials[m] == Scene::plain_simple)
          return shade_with<false, false, true, true>(ray, hit, frame, state, scene_.materials[m], known, frame.p);
        return shade_with<false, false, true>(ray, hit, frame, state, scene_.materials[m], known, frame.p);
      }
      return shade_with<false>(ray, hit, frame, state, scene_.materials[m], known, frame.p);
    }
    return shade_surface_extras(ray, hit, frame, state, known);
  }
  // The material shown where the ray meets `hit`: m's interior_texture where the ray comes
  // from the surface's inside (POV-Ray's rule, Shape::seen_from_inside), else m.
  std::uint32_t material_seen(std::uint32_t m, bool from_inside) const {
    return from_inside ? scene_.material_inside[m] : m;
  }
  bool meets_inside(const Ray& ray, const Hit& hit) const {
    const std::uint32_t m = hit.shape->attributes.material;
    return scene_.interior_textures && scene_.material_inside[m] != m && seen_from_inside(ray, hit);
  }

  // The uv point, asked of the shape once per hit, and for a shape whose parts have their
  // own materials (a mesh's texture_list, a blob's component textures) the part's — or, for a
  // texture per vertex or overlapping blob components, each lit on its own and the colours
  // blended by the weights (as a texture_map blends its entries; POV-Ray's blend, checked
  // against its renders). A surface seen from inside
  // shows its interior_texture (each part's: an object's interior_texture replaces its
  // parts' textures there).
  [[gnu::noinline]] Color shade_surface_extras(const Ray& ray, const Hit& hit, const HitFrame& frame,
                                               const RayState& state, const KnownShadows* known) {
    const Vec3 uv = scene_.uv_mapping ? hit.shape->uv_point(ray, hit) : frame.p;
    const bool from_inside = meets_inside(ray, hit);
    auto texture = [&](std::uint32_t m) -> const Texture& { return scene_.materials[material_seen(m, from_inside)]; };
    if (!hit.shape->attributes.part_materials)
      return shade_with<true>(ray, hit, frame, state, texture(hit.shape->attributes.material), known, uv);
    const Shape::PartMaterials parts = hit.shape->part_materials(ray, hit);
    if (parts.count == 1) return shade_with<true>(ray, hit, frame, state, texture(parts.material[0]), known, uv);
    Color sum(0.0);
    double shares = 0;  // (alpha output) the parts' background shares, weighted as their colours
    for (int k = 0; k < parts.count; ++k) {
      if (!(parts.weight[k] > 0)) continue;
      RayState part_state = state;
      part_state.weight *= parts.weight[k];
      sum += parts.weight[k] * shade_with<true>(ray, hit, frame, part_state, texture(parts.material[k]), known, uv);
      shares += parts.weight[k] * share_;
    }
    share_ = shares;
    return sum;
  }

  // The pigment a shadow ray sees where it crosses `hit` (the part's, blended for a texture
  // per vertex; the interior_texture's where it meets the surface from inside), at the uv
  // point where the pigment is uv-mapped.
  ColorFT shadow_pigment(const Ray& ray, const Hit& hit) const {
    const Vec3 p = ray.at(hit.t);
    const bool from_inside = meets_inside(ray, hit);
    auto at = [&](std::uint32_t m) {
      const Texture& texture = scene_.materials[material_seen(m, from_inside)];
      return texture.pigment.uv_mapping ? texture.pigment.at(hit.shape->uv_point(ray, hit)) : texture.pigment.at(p);
    };
    if (!hit.shape->attributes.part_materials) return at(hit.shape->attributes.material);
    const Shape::PartMaterials parts = hit.shape->part_materials(ray, hit);
    ColorFT sum{Color(0.0)};
    sum.filter = sum.transmit = 0;
    for (int k = 0; k < parts.count; ++k) {
      const ColorFT c = at(parts.material[k]);
      sum.rgb += parts.weight[k] * c.rgb;
      sum.filter += parts.weight[k] * c.filter;
      sum.transmit += parts.weight[k] * c.transmit;
    }
    return sum;
  }

  // The colour c seen at ray.at(t) (t = ∞: the ray left the scene) as the scene's rainbows
  // and then its fogs show it over the ray's segment (POV-Ray's order: a fog in front of a
  // rainbow dims it) — unless the ray is inside a non-hollow object, where POV-Ray has no
  // fog. Each ray of the tree (camera, reflected, refracted) is fogged over its own segment;
  // shadow rays are not (POV-Ray's light reaches a surface unfogged). Out of line: scenes
  // without fog or rainbow pay one test per ray.
  [[gnu::noinline]] Color fogged(const Color& c, const Ray& ray, double t, const RayState& state) const {
    for (int i = 0; i < state.interiors.size; ++i) {
      const std::uint32_t id = state.interiors.ids[i];
      if (id >= scene_.interior_hollow.size() || !scene_.interior_hollow[id]) return c;  // (unknown: not hollow)
    }
    const double speed = length(ray.direction);
    const Vec3 dir = ray.direction / speed;
    const Color seen = scene_.rainbows.empty() ? c : apply_rainbows(scene_.rainbows, c, dir, t * speed, ray_seed(ray));
    return scene_.fogs.empty() ? seen : apply_fogs(scene_.fogs, seen, ray.origin, dir, t * speed);
  }

  // The colour c seen at ray.at(t) (t = ∞: the ray left the scene) through the media the
  // ray crosses on its way there: those of the interiors it is inside and the atmosphere —
  // none if one of those interiors is not hollow (POV-Ray computes no media inside solid
  // objects). Out of line: scenes without media pay one test of any_media per ray.
  // With `passed`, the media's transmittance over the segment goes there too (1 without media).
  [[gnu::noinline]] Color through_media(const Color& c, const Ray& ray, double t, const RayState& state,
                                        Color* passed = nullptr);

  // shade() with the hit's frame and the given texture (the object's, or an entry of its
  // texture_map); `known` (or null) answers some of the shadow rays.
  // `uv` is the hit's uv point, where kUvMapped says the scene has uv-mapped patterns (else
  // unused: the patterns take the hit point).
  // kLayered: the texture's lower layers have finishes of their own (Texture::lower_finishes);
  // the other instantiation, which every other texture takes, compiles their code out.
  // kPlain: a plain material in a plain-lit scene (Scene::plain_lighting; not with radiosity
  // or photons): the features such a material or scene lacks are compiled out, and a pigment
  // that filters or transmits here hands the hit to the general instantiation. The same
  // source and the same operations: the colour is the general path's, bit for bit.
  // kSimple (with kPlain): also the finish is simple and every light a point light
  // (Scene::plain_simple, Scene::point_lights_only), so the other kinds of light, fading,
  // area grids, crand, metallic and brilliance are compiled out as well.
  template <bool kUvMapped, bool kLayered = false, bool kPlain = false, bool kSimple = false>
  Color shade_with(const Ray& ray, const Hit& hit, const HitFrame& frame, const RayState& state,
                   const Texture& texture, const KnownShadows* known, const Vec3& uv);
  template <bool kUvMapped>
  Color shade_average(const Ray& ray, const Hit& hit, const HitFrame& frame, const RayState& state,
                      const Texture& texture, const KnownShadows* known, const Vec3& uv);

  // The light that passes along the segment from `from` to `to`: 0 behind an opaque
  // shadow caster, else the product of (rgb·filter + transmit) at every crossing of a
  // transmitting one. Shadow rays go straight (no refraction), as in POV-Ray, and do not see
  // what lies within shadow_tolerance of either end (render/shadow_ray.hpp): `distance`
  // is the segment's length, measured from the shaded point the caller knows (`from` lies
  // within a millionth of a unit of it), as the camera packets measure it.
  // `light` and `level` choose the ShadowHints entry.
  Color shadow_filter(const Vec3& from, const Vec3& to, double distance, std::size_t light, int level) {
    if (scene_.any_projected_through) [[unlikely]] {
      if (const Light& l = scene_.lights[light]; l.projected_through) return projected_shadow_filter(l, from, to, distance, light);
    }
    ++counters_.shadow;
    const Ray shadow_ray{from, to - from};  // the light sits at t = 1
    const ShadowInterval span = shadow_interval(distance);
    if (span.empty()) return Color(1.0);  // the light touches the point
    if (hints_ && light < ShadowHints::lights) {
      if (scene_.accel->occluded(shadow_ray, span.t_min, span.t_max, hints_->blocker[2 * light + (level > 1)]))
        return Color(0.0);
    } else if (scene_.accel->occluded(shadow_ray, span.t_min, span.t_max)) {
      return Color(0.0);
    }
    if (!scene_.filtered_shadows) return Color(1.0);
    return transmitted_light(shadow_ray, span, light);
  }

  // shadow_filter() for a light with projected_through, as POV-Ray 3.7's renders show it
  // (probes of a point light above a floor, a disc and small blockers between them): the
  // light reaches the point only when the segment from the point to the light crosses the
  // object (the line beyond either end does not count), and then only what lies between the
  // point and the object's crossing nearest the point shadows it — blockers between the
  // object and the light, or inside the object (between two of its shells), cast no shadow
  // for this light. A shadowless light is still confined to the object (its other blockers
  // ignored). Out of line: only scenes with such a light call it.
  [[gnu::noinline]] Color projected_shadow_filter(const Light& light, const Vec3& from, const Vec3& to, double distance,
                                                  std::size_t index) {
    ++counters_.shadow;
    const Ray shadow_ray{from, to - from};  // the light at t = 1
    const std::optional<Hit> crossing = light.projected_through->intersect(shadow_ray, 0.0, 1.0);
    if (!crossing) return Color(0.0);
    if (light.shadowless) return Color(1.0);
    ShadowInterval span = shadow_interval(distance);
    span.t_max = std::min(span.t_max, crossing->t);
    if (span.empty()) return Color(1.0);
    if (scene_.accel->occluded(shadow_ray, span.t_min, span.t_max)) return Color(0.0);
    if (!scene_.filtered_shadows) return Color(1.0);
    return transmitted_light(shadow_ray, span, index);
  }

  // shadow_filter() for a ray whose opaque test a packet answered ahead.
  Color known_shadow_filter(const KnownShadows& known, const Vec3& from, const Vec3& to, double distance,
                            std::size_t light) {
    ++counters_.shadow;
    if (known.blocked >> light & 1u) return Color(0.0);
    if (!scene_.filtered_shadows) return Color(1.0);
    const ShadowInterval span = shadow_interval(distance);
    return span.empty() ? Color(1.0) : transmitted_light(Ray{from, to - from}, span, light);
  }

  // shadow_filter() past its opaque test (kept out of line: most scenes have nothing
  // transparent, and the shadow test is inlined into the light loop).
  struct Entry {
    std::uint32_t interior;
    double t;
  };
  [[gnu::noinline]] Color transmitted_light(const Ray& shadow_ray, const ShadowInterval& span, std::size_t light) {
    Color filter(1.0);
    // Where the ray entered hollow objects with media: their extinction dims it between
    // entry (or its start, inside) and exit (or the light, inside) — POV-Ray's containers of
    // absorbing or scattering media always cast shadows.
    std::array<Entry, InteriorStack::capacity> media_entries;
    int media_entered = 0;
    const double speed = length(shadow_ray.direction);
    auto through = [&](std::uint32_t id, double t0, double t1) {
      filter *= media_transmittance(media_of(id).view(), shadow_ray.at(t0), shadow_ray.direction / speed, (t1 - t0) * speed,
                                    ray_seed(shadow_ray));
    };
    // Where the ray entered the fading interiors it is inside (POV-Ray fades shadow rays
    // too, over the distance travelled inside; one that starts inside counts from t = 0).
    std::array<Entry, InteriorStack::capacity> entries;
    int entered = 0;
    std::array<std::uint32_t, InteriorStack::capacity> entered_targets;  // photon-refracting objects, media_shadow_
    int targets_entered = 0;
    scene_.accel->for_each_transmitting_hit(shadow_ray, span.t_min, span.t_max, [&](const Hit& h) {
      // A no_shadow part of a CSG object that lets light through is reported with its
      // object's crossings; it does not touch shadow rays (POV-Ray's no_shadow).
      if (!h.shape->attributes.casts_shadow) [[unlikely]]
        return true;
      // With photons, a target that refracts this light's photons casts a full shadow: the
      // light it lets through arrives as photons (POV-Ray's rule; its shadow of a glass ball
      // is black but for the caustic, and filtered as without photons where the ball is no
      // target or the light's refraction is off). A no_image target is not met by photons
      // (photon_shooting.hpp), so it filters shadow rays as without photons: POV-Ray 3.7
      // shows its ordinary shadow there, neither a black one nor a caustic.
      // For media samples (media_shadow_) the rule is another: only an object with photons
      // refraction on (a target or not) that the sample lies inside — one the ray leaves
      // before it entered it — shadows fully; any other lets the light through filtered, as
      // without photons. POV-Ray's renders: a spotlight through a refracting target ball
      // inside a fog box whose photons refraction is off lights the fog behind the ball as
      // if the ball were no target; a fog box with refraction on, target or not, gets the
      // light by its photons alone, with or without a refracting ball in front of it (where
      // any photon is stored: the renderer drops a map that holds none).
      constexpr std::uint8_t refracting_target = photon_flags::refraction | photon_flags::target;
      const std::uint8_t needed = media_shadow_ ? photon_flags::refraction : refracting_target;
      if (photons_ && (h.shape->attributes.photons & needed) == needed && !(h.shape->attributes.hidden_from & 1) &&
          light < scene_.lights.size() && scene_.lights[light].photon_refraction) [[unlikely]] {
        if (!media_shadow_) {
          filter = Color(0.0);
          return false;
        }
        const std::uint32_t target = scene_.material_interior[h.shape->attributes.material];
        if (dot(surface_normal(shadow_ray, h), shadow_ray.direction) > 0) {  // leaving it
          bool entered_here = false;
          for (int i = 0; i < targets_entered; ++i) entered_here |= entered_targets[i] == target;
          if (!entered_here) {
            filter = Color(0.0);
            return false;
          }
        } else if (targets_entered < InteriorStack::capacity) {
          entered_targets[targets_entered++] = target;
        }
      }
      const std::uint32_t material = h.shape->attributes.material;
      const ColorFT c = scene_.uv_or_part_materials
                            ? shadow_pigment(shadow_ray, h)
                            : scene_.materials[material].pigment.at(shadow_ray.at(h.t));
      filter *= c.rgb * c.filter + Color(c.transmit);
      const std::uint32_t id = scene_.material_interior[material];
      const Interior& interior = scene_.interiors[id];
      if (interior.caustics > 0) filter *= faked_caustics(shadow_ray, h, interior.caustics);
      if (scene_.any_media && !interior.media.empty() && scene_.interior_hollow[id]) [[unlikely]] {
        if (dot(surface_normal(shadow_ray, h), shadow_ray.direction) > 0) {  // leaving it
          double t0 = 0;
          for (int i = media_entered - 1; i >= 0; --i)
            if (media_entries[i].interior == id) {
              t0 = media_entries[i].t;
              media_entries[i] = media_entries[--media_entered];
              break;
            }
          through(id, t0, h.t);
        } else if (media_entered < InteriorStack::capacity) {
          media_entries[media_entered++] = {id, h.t};
        }
      }
      if (interior.fade_power > 0 && interior.fade_distance != 0) {
        if (dot(surface_normal(shadow_ray, h), shadow_ray.direction) > 0) {  // leaving it
          double t0 = 0;
          for (int i = entered - 1; i >= 0; --i)
            if (entries[i].interior == id) {
              t0 = entries[i].t;
              entries[i] = entries[--entered];
              break;
            }
          filter *= interior_fade(interior, (h.t - t0) * length(shadow_ray.direction));
        } else if (entered < InteriorStack::capacity) {
          entries[entered++] = {id, h.t};
        }
      }
      return max_component(filter) > 0;
    });
    for (int i = 0; i < media_entered; ++i) through(media_entries[i].interior, media_entries[i].t, 1.0);
    // media_attenuation: the atmosphere and the fogs dim the light over the whole shadow ray
    // (POV-Ray's hollow1.pov lights its floor through 800 units of fog this way).
    if (scene_.attenuating_lights && light < scene_.lights.size() && scene_.lights[light].media_attenuation) [[unlikely]] {
      const Vec3 dir = shadow_ray.direction / speed;
      if (!scene_.atmosphere.empty())
        filter *= media_transmittance(atmosphere().view(), shadow_ray.origin, dir, speed, ray_seed(shadow_ray));
      for (const Fog& fog : scene_.fogs)
        filter *= std::max(fog_transmittance(fog, shadow_ray.origin, dir, speed), fog.colour.transmit);
    }
    return filter;
  }

  // POV-Ray's faked caustics at a shadow ray's crossing of a surface whose interior has
  // `caustics C`: the light passes 1 + |cos θ|^(45·C) times over, θ between the ray and
  // the normal as the texture's normal pattern tilts it — brightest where the light meets
  // the surface head on, up to twice as bright per crossing, four times behind a ball.
  // (Fitted to POV-Ray's 16-bit renders of a ball over a floor with caustics 0.5, 1 and 2,
  // within 10⁻³ of the light, for filtering and transmitting pigments alike; with a
  // gradient normal, 64.5 dB.)
  double faked_caustics(const Ray& shadow_ray, const Hit& h, double caustics) const {
    // Turned to face the ray's start before the normal pattern tilts it, as for shading (a
    // gradient normal brightens one crossing of a ball on one side and the other crossing
    // on the other in POV-Ray's renders).
    Vec3 n = surface_normal(shadow_ray, h);
    if (dot(n, shadow_ray.direction) > 0) n = -n;
    const Texture& texture = texture_of(h);
    if (texture.normal.active())
      n = texture.normal.perturb(n, texture.normal.uv_mapping ? h.shape->uv_point(shadow_ray, h) : shadow_ray.at(h.t));
    const double cos_theta = std::abs(dot(n, shadow_ray.direction)) / length(shadow_ray.direction);
    return 1 + std::pow(std::min(cos_theta, 1.0), 45 * caustics);
  }

  // For a scene with dispersion: a band of light (state.spectral_band) takes the band's
  // iors of the interiors on both sides; white light that crosses a dispersive interior's
  // surface is split (returns true, the iors left nominal).
  [[gnu::noinline]] bool band_iors(const RayState& state, std::uint32_t interior, bool leaving, double& ior_from,
                                   double& ior_to) const {
    const auto [from, to] = interiors_across(state.interiors, interior, leaving);
    auto disperses = [&](std::int64_t id) { return id >= 0 && scene_.interiors[id].disperses(); };
    if (state.spectral_band == 0) return disperses(from) || disperses(to);
    const double x = spectral_position(state.spectral_band);
    if (disperses(from)) ior_from = dispersed_ior(ior_from, scene_.interiors[from].dispersion, x);
    if (disperses(to)) ior_to = dispersed_ior(ior_to, scene_.interiors[to].dispersion, x);
    return false;
  }

  // White light through a surface of a dispersive interior, as POV-Ray 3.7 (measured,
  // render/dispersion.hpp): N bands, N the dispersion_samples of the dispersive side (the
  // one entered if both are), each refracted at its own iors and traced as its own ray tree
  // (a band that meets total internal reflection is reflected, unfiltered as plain light
  // is), tinted with the band's colour; the tints sum to near-white. Each band is traced with
  // the whole ray's weight, and at the same trace level where its iors happen to be equal.
  [[gnu::noinline]] Color dispersed_transmission(const HitFrame& frame, const Vec3& n, const RayState& state,
                                                 const InteriorStack& beyond, std::uint32_t interior, bool leaving,
                                                 double weight, const Color& filtered, const Vec3& mirrored) {
    const auto [from, to] = interiors_across(state.interiors, interior, leaving);
    auto ior_of = [&](std::int64_t id) { return id >= 0 ? scene_.interiors[id].ior : 1.0; };
    auto dispersion_of = [&](std::int64_t id) { return id >= 0 ? scene_.interiors[id].dispersion : 1.0; };
    const std::int64_t dispersive = to >= 0 && scene_.interiors[to].disperses() ? to : from;
    const int bands = scene_.interiors[dispersive].dispersion_samples;
    const bool deeper = state.level < scene_.max_trace_level;
    const Vec3& p = frame.p;
    const Vec3& d = frame.d;
    Color sum(0.0);
    double shares = 0;  // (alpha output) the bands' background shares, weighted by their hues
    for (int k = 0; k < bands; ++k) {
      const std::uint16_t band = spectral_band(k, bands);
      const double x = spectral_position(band);
      const double eta =
          dispersed_ior(ior_of(from), dispersion_of(from), x) / dispersed_ior(ior_of(to), dispersion_of(to), x);
      Color c;
      if (eta == 1.0) {
        ++counters_.transmitted;
        const RayState next{state.level, weight, beyond, state.reflected, state.radiosity_depth, band};
        c = filtered * trace(Ray{offset_from_surface(p, refracted_start_side(d, frame.n, frame.smooth)), d}, next);
        shares += greyscale(dispersion_hue(k, bands) * filtered) * share_;
      } else if (!deeper) {
        continue;
      } else if (const std::optional<Vec3> dir = refract_direction(d, refraction_normal(d, n), eta)) {
        ++counters_.transmitted;
        const RayState next{state.level + 1, weight, beyond, state.reflected, state.radiosity_depth, band};
        c = filtered * trace(Ray{offset_from_surface(p, refracted_start_side(*dir, frame.n, frame.smooth)), *dir}, next);
        shares += greyscale(dispersion_hue(k, bands) * filtered) * share_;
      } else {
        ++counters_.reflected;
        const RayState next{state.level + 1, weight, state.interiors, true, state.radiosity_depth, band};
        c = trace(Ray{frame.smooth ? offset_from_surface(p, mirrored) : frame.from, mirrored}, next);
      }
      sum += dispersion_hue(k, bands) * c;
    }
    share_ = shares;
    return sum;
  }

  // The media of an interior, as pointers (at most media_capacity of them).
  static constexpr std::size_t media_capacity = 16;
  struct MediaList {
    std::array<const Media*, media_capacity> items;
    std::size_t size = 0;
    void add(const Media* m) {
      if (size < media_capacity) items[size++] = m;
    }
    std::span<const Media* const> view() const { return {items.data(), size}; }
  };
  MediaList atmosphere() const {
    MediaList list;
    for (const Media& m : scene_.atmosphere) list.add(&m);
    return list;
  }
  MediaList media_of(std::uint32_t id) const {
    MediaList list;
    for (const auto& m : scene_.interiors[id].media) list.add(m.get());
    return list;
  }

  // A hash of a ray: the seed of its media samples' jitter.
  static std::uint64_t ray_seed(const Ray& ray) {
    std::uint64_t h = mix64(std::bit_cast<std::uint64_t>(ray.origin.x));
    h = mix64(h ^ std::bit_cast<std::uint64_t>(ray.origin.y));
    h = mix64(h ^ std::bit_cast<std::uint64_t>(ray.origin.z));
    h = mix64(h ^ std::bit_cast<std::uint64_t>(ray.direction.x));
    h = mix64(h ^ std::bit_cast<std::uint64_t>(ray.direction.y));
    return mix64(h ^ std::bit_cast<std::uint64_t>(ray.direction.z));
  }

  // An area light's axes as seen from p: as written, or with `orient` turned to face p —
  // a parallel or cylinder light's to face along its axis, the way its light comes (measured:
  // a slanted parallel light's shadows 49.7 → 59.4 dB, as close as without orient, a
  // cylinder's 60.9 → 63.5) — both as long as the first (as POV-Ray 3.7 does).
  static void area_axes(const Light& light, const Vec3& p, Vec3& a1, Vec3& a2) {
    a1 = light.area_axis1;
    a2 = light.area_axis2;
    if (!light.orient) return;
    const bool parallel = light.kind == LightKind::parallel || light.kind == LightKind::cylinder;
    const Vec3 toward = parallel ? -light.axis : normalize(light.position - p);
    Vec3 side = cross(toward, a2);
    if (length_squared(side) == 0) side = cross(toward, a1);
    if (length_squared(side) > 0) {
      const Vec3 u = normalize(side);
      a1 = u * length(light.area_axis1);
      a2 = normalize(cross(toward, u)) * length(light.area_axis1);
    }
  }
  // Where lightlet (u, v) of light `index` sits relative to the grid's centre, for the point
  // p (jitter depends on p and the lightlet only; `circular` maps the square onto a disc).
  static Vec3 lightlet_offset(const Light& light, std::size_t index, const Vec3& a1, const Vec3& a2, int u, int v,
                              const Vec3& p) {
    const int n1 = light.size1, n2 = light.size2;
    double su = n1 > 1 ? double(u) / (n1 - 1) - 0.5 : 0.0;
    double sv = n2 > 1 ? double(v) / (n2 - 1) - 0.5 : 0.0;
    if (light.jitter) {
      const std::uint64_t sample = (std::uint64_t(index) << 40) ^ (std::uint64_t(u) << 20) ^ std::uint64_t(v);
      if (n1 > 1) su += jitter_offset(p, 2 * sample) / (n1 - 1);
      if (n2 > 1) sv += jitter_offset(p, 2 * sample + 1) / (n2 - 1);
    }
    if (light.circular) square_to_disc(su, sv);
    return a1 * su + a2 * sv;
  }

  // The way from p to the lightlet at `offset` from an area light's centre, and how far the
  // shadow ray runs. For a point light or spotlight, straight to the lightlet. A parallel or
  // cylinder light's lightlet is a parallel light of its own, whose rays run along the line
  // from point_at to the lightlet, so its shadow ray ends on the plane through the lightlet
  // across that line (POV-Ray 3.7's rule, measured: balls off the axis of slanted 6×6
  // parallel and 4×4 cylinder lights, 63.8 and 96.3 dB; with the lightlet taken as a point,
  // as solidray did, the penumbras slid away from the axis, 45.2 and 57.1 dB, and 29.4 dB
  // seen from above under a vertical light). A point beyond that plane (distance ≤ 0) is
  // lit along the same line, unshadowed, as by the light's centre.
  struct LightletWay {
    Vec3 end;        // where the shadow ray ends
    Vec3 direction;  // unit, towards the light
    double distance;
  };
  static LightletWay lightlet_way(const Light& light, const Vec3& offset, const Vec3& p) {
    const Vec3 lightlet = light.position + offset;
    if (light.kind != LightKind::parallel && light.kind != LightKind::cylinder) {
      const double d = length(lightlet - p);
      return {lightlet, (lightlet - p) / d, d};
    }
    const Vec3 along = normalize(lightlet - light.point_at);
    const double d = dot(lightlet - p, along);
    return {p + along * d, along, d};
  }

  // The share of an area light that reaches `from`: POV-Ray's adaptive grid of lightlets.
  // Out of line: inlined into shade_with it costs every point light's shading (measured,
  // golf ball +1.8 % instructions once projected_through made the compiler inline it).
  [[gnu::noinline]] Color area_shadow(const Light& light, std::size_t index, int level, const Vec3& p, const Vec3& from) {
    Vec3 a1, a2;
    area_axes(light, p, a1, a2);
    return area_light_mean(light.size1, light.size2, light.adaptive, [&](int u, int v) {
      const LightletWay way = lightlet_way(light, lightlet_offset(light, index, a1, a2, u, v, p), p);
      if (!(way.distance > 0)) return Color(1.0);  // a parallel light's, beyond its plane
      return shadow_filter(from, way.end, way.distance, index, level);
    });
  }

  // The light radiosity brings to a surface at p (radiosity.hpp): pigment × diffuse ×
  // brightness × the gathered irradiance, `n` the normal its hemisphere is around.
  // Out of line: scenes without radiosity never call it.
  [[gnu::noinline]] Color radiosity_light(const Vec3& p, const Vec3& n, const Color& surface, const Finish& finish,
                                          const RayState& state);
  // `result` (the ambient and emission terms) with radiosity's and the photons' light.
  // Out of line: scenes without either never call it.
  [[gnu::noinline]] Color indirect_light(Color result, const Vec3& p, const Vec3& n, const Vec3& geometric_n,
                                         const Color& surface, const Finish& finish, const Shape& shape,
                                         const RayState& state) {
    if (radiosity_) {
      // Radiosity replaces the ambient term (kept only for scenes older than 3.7, as POV-Ray).
      if (scene_.language_version >= 3.7) result = surface * finish.emission;
      result += radiosity_light(p, radiosity_->settings->normal ? n : geometric_n, surface, finish, state);
    }
    // The photons' light, lit as the lights' diffuse light is (render/photon_map.hpp).
    if (photons_ && finish.diffuse > 0 && (shape.attributes.photons & photon_flags::collect) && max_component(surface) > 0)
      result += photon_light(p, n, surface, finish);
    return result;
  }
  // surface × diffuse × the photons' light at p (render/photon_map.hpp).
  [[gnu::noinline]] Color photon_light(const Vec3& p, const Vec3& n, const Color& surface, const Finish& finish) const {
    return surface * finish.diffuse * photon_irradiance(photons_->map, photons_->gather, p, n, finish.brilliance);
  }
  // A new irradiance sample at (p, n) for bounce `depth`: `count` gathering rays.
  IrradianceSample gather(const Vec3& p, const Vec3& n, const RayState& state);

  class ScatteredLights;

  const Scene& scene_;
  RayCounters& counters_;
  ShadowHints* hints_;  // null: no hints
  const RadiosityPass* radiosity_;  // null: the constant ambient term (no radiosity, or no pass)
  IrradianceCache* new_samples_;  // a pretrace grid point's or a final-pass tile's own samples
  const PhotonLighting* photons_;  // null: no photons
  bool media_shadow_ = false;      // shadow_filter is asked for a media sample (ScatteredLights)
  bool indirect_;                  // radiosity_ or photons_
  bool plain_;                     // Scene::plain_lighting, and not indirect_: plain materials shade plainly
  bool point_lit_;                 // plain_ and Scene::point_lights_only: simple finishes shade kSimple
  bool alpha_ = false;             // carry_background_shares()
  double share_ = 0;               // background_share()
};

Color Tracer::radiosity_light(const Vec3& p, const Vec3& n, const Color& surface, const Finish& finish,
                              const RayState& state) {
  const RadiositySettings& settings = *radiosity_->settings;
  const int depth = state.radiosity_depth;
  if (depth >= settings.recursion_limit || !(finish.diffuse > 0) || !(max_component(surface) > 0)) return Color(0.0);
  // The cache as the earlier passes left it, and this grid point's (pretrace) or tile's own
  // samples.
  const double error_bound = depth_error_bound(radiosity_->error_bound, depth);
  IrradianceEstimate estimate = radiosity_->cache->lookup(p, n, depth, error_bound);
  if (new_samples_) new_samples_->lookup_into(estimate, p, n, depth, error_bound);
  Color e;
  if (radiosity_->pretrace ? estimate.count >= std::max(1, settings.nearest_count >> depth) : estimate.count > 0) {
    e = estimate.mean();
  } else {
    const IrradianceSample sample = gather(p, n, state);
    if (new_samples_) new_samples_->add(std::span(&sample, 1));
    e = sample.e;
  }
  return surface * (finish.diffuse * settings.brightness) * grayed(e, settings.gray_threshold);
}

IrradianceSample Tracer::gather(const Vec3& p, const Vec3& n, const RayState& state) {
  const RadiositySettings& settings = *radiosity_->settings;
  const int depth = state.radiosity_depth;
  // Gathering rays continue the ray tree one level deeper (max_trace_level bounds what they
  // reflect), inside the same interiors, in the next bounce's tree.
  RayState next{state.level + 1, state.weight, state.interiors, state.reflected, std::uint8_t(depth + 1),
                state.spectral_band};
  const double angle = sample_rotation(p, depth);
  const Vec3 from = offset_from_surface(p, n);
  Color sum;
  double inverse_distances = 0;
  const std::vector<Vec3>& directions = radiosity_->directions[std::size_t(depth)];
  for (const Vec3& d : directions) {
    ++counters_.radiosity;
    const Ray ray{from, hemisphere_direction(d, n, angle)};
    std::optional<Hit> hit = scene_.accel->closest_hit(ray, 0.0, infinity);
    // no_radiosity objects: gathering rays go on past them (at most 64 of their surfaces).
    for (int skipped = 0; hit && !hit->shape->attributes.seen_by_radiosity; ++skipped)
      hit = skipped < 64 ? scene_.accel->closest_hit(ray, hit->t, infinity) : std::nullopt;
    sum += capped_sample(shade_found(ray, hit, next), settings.max_sample);
    if (hit) inverse_distances += 1.0 / hit->t;  // the directions are unit vectors
  }
  const double count = double(directions.size());
  const double eye_distance = length(p - radiosity_->eye);
  const double harmonic = inverse_distances > 0 ? count / inverse_distances : infinity;
  const double radius = std::clamp(harmonic, std::max(settings.minimum_reuse * eye_distance, 1e-9),
                                   std::max(settings.maximum_reuse * eye_distance, 2e-9));
  return {p, n, sum * (1.0 / count), radius, depth};
}

// The lights as media samples see them: a light's colour, dimmed by its spotlight or
// cylinder beam, its fade and what lies between (shadow rays as a surface's), towards each
// point. Lights with media_interaction off add nothing.
class Tracer::ScatteredLights final : public MediaLights {
 public:
  ScatteredLights(Tracer& tracer, int level) : tracer_(tracer), level_(level) {}
  std::size_t count() const override { return tracer_.scene_.lights.size(); }
  Color incoming(std::size_t i, const Vec3& p, Vec3& to_light) override {
    const Light& light = tracer_.scene_.lights[i];
    if (!light.media_interaction) return Color(0.0);
    double distance;
    Vec3 target;
    if (light.kind == LightKind::parallel || light.kind == LightKind::cylinder) {
      to_light = -light.axis;
      distance = dot(light.position - p, to_light);
      if (!(distance > 0)) return Color(0.0);
      target = p + to_light * distance;
    } else {
      const Vec3 v = light.position - p;
      distance = length(v);
      if (!(distance > 0)) return Color(0.0);
      to_light = v / distance;
      target = light.position;
    }
    Color intensity = light.color;
    if (light.kind == LightKind::spotlight) {
      const double k = spotlight_factor(light, -to_light);
      if (!(k > 0)) return Color(0.0);
      intensity *= k;
    } else if (light.kind == LightKind::cylinder) {
      const Vec3 from_light = p - light.position;
      const double along = dot(from_light, light.axis);
      const double k = cylinder_factor(light, along, length(from_light - light.axis * along));
      if (!(k > 0)) return Color(0.0);
      intensity *= k;
    }
    if (light.fade_power > 0) intensity *= light_fade(light, distance);
    if (!light.shadowless || light.projected_through) {
      tracer_.media_shadow_ = true;  // refracting photon targets shadow media samples their own way
      intensity *= tracer_.shadow_filter(p, target, distance, i, level_);
      tracer_.media_shadow_ = false;
    }
    return intensity;
  }
  // A spotlight whose cone (of at most 90°) meets the ray only at cuts lights a piece either
  // everywhere or nowhere: nowhere when the piece's middle lies outside the cone, as
  // spotlight_factor() measures it. Lights with media_interaction off are dark everywhere.
  bool dark(std::size_t i, const Vec3& p) const override {
    const Light& light = tracer_.scene_.lights[i];
    if (!light.media_interaction) return true;
    if (i >= 64 || !(beams_cut_ >> i & 1)) return false;
    const Vec3 v = light.position - p;
    const double distance = length(v);
    return distance > 0 && !(dot(light.axis, -(v / distance)) > light.cos_falloff);
  }
  // The spotlights (among the first 64 lights) whose boundaries along the ray are all cuts.
  void set_beams_cut(std::uint64_t lights) { beams_cut_ = lights; }
  bool has_photons() const override { return tracer_.photons_ && tracer_.photons_->media_map.size() > 0; }
  Color photon_light(const Vec3& p, const Vec3& dir, const Media& m) override {
    const PhotonLighting& photons = *tracer_.photons_;
    return media_photon_light(photons.media_map, photons.media_gather, p, dir, [&m](double c) {
      return media_phase(m.scattering_type, m.eccentricity, c);
    });
  }

 private:
  Tracer& tracer_;
  int level_;
  std::uint64_t beams_cut_ = 0;
};

Color Tracer::through_media(const Color& c, const Ray& ray, double t, const RayState& state, Color* passed) {
  MediaList media;
  bool outside_solids = true;
  for (int i = 0; i < state.interiors.size; ++i) {
    const std::uint32_t id = state.interiors.ids[i];
    if (id >= scene_.interior_hollow.size() || !scene_.interior_hollow[id]) {
      outside_solids = false;
      break;
    }
    bool seen = false;  // a CSG's children share their interior: count its media once
    for (int j = 0; j < i; ++j) seen |= state.interiors.ids[j] == id;
    if (!seen)
      for (const auto& m : scene_.interiors[id].media) media.add(m.get());
  }
  if (!outside_solids) return c;
  for (const Media& m : scene_.atmosphere) media.add(&m);
  if (media.size == 0) return c;
  const double speed = length(ray.direction);
  const double distance = std::isinf(t) ? media_endless_length : t * speed;
  ScatteredLights lights(*this, state.level);
  const Vec3 dir = ray.direction / speed;
  // Cut the segment where it crosses the beams of spotlights and cylinder lights that
  // scattering media scatter (render/media.hpp).
  std::array<double, 64> cuts;
  std::size_t n = 0;
  bool scatters = false;
  for (std::size_t i = 0; i < media.size; ++i) scatters |= media.items[i]->scatters();
  std::uint64_t beams_cut = 0;
  if (scatters)
    for (std::size_t i = 0; i < scene_.lights.size(); ++i) {
      const Light& light = scene_.lights[i];
      if (!light.media_interaction || n + 2 > cuts.size()) continue;
      double at[2];
      const int k = light_boundaries(light, ray.origin, dir, distance, at);
      for (int j = 0; j < k; ++j) cuts[n++] = at[j];
      if (i < 64 && light.kind == LightKind::spotlight && light.cos_falloff >= 0) beams_cut |= std::uint64_t{1} << i;
    }
  lights.set_beams_cut(beams_cut);
  const MediaSegment segment =
      integrate_media(media.view(), ray.origin, dir, distance, ray_seed(ray), &lights, std::span<const double>(cuts.data(), n));
  if (passed) *passed = segment.transmittance;
  return c * segment.transmittance + segment.added;
}

void Tracer::trace_camera_shadows(std::span<const Ray> rays, std::span<const std::optional<Hit>> hits,
                                  std::span<HitFrame> frames, std::span<KnownShadows> known) {
  const std::size_t n = std::min({rays.size(), hits.size(), frames.size(), known.size(), EmbreeScene::packet_size});
  std::uint32_t lit = 0;  // lanes with a hit
  for (std::size_t i = 0; i < n; ++i) {
    known[i] = KnownShadows{};
    if (!hits[i]) continue;
    frames[i] = frame_of(rays[i], *hits[i]);
    lit |= 1u << i;
  }
  if (!(lit & (lit - 1))) return;  // one lit lane (or none) gains nothing from a packet
  std::array<Ray, EmbreeScene::packet_size> shadow_rays;
  std::array<double, EmbreeScene::packet_size> t_min{}, t_max{};  // shadow_interval's, per lane
  const std::size_t light_count = std::min(scene_.lights.size(), KnownShadows::lights);
  for (std::size_t l = 0; l < light_count; ++l) {
    const Light& light = scene_.lights[l];
    if (light.kind != LightKind::point || light.shadowless || light.is_area() || light.projected_through) continue;
    // The lanes that face the light by the unperturbed normal (a perturbed one that turns
    // towards a light the surface faces away from asks the single-ray way).
    std::uint32_t lanes = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 to_light = light.position - frames[i].p;
      if (!(lit >> i & 1u) || !(dot(frames[i].n, to_light) > 0)) continue;
      const double distance = length(to_light);  // as shade_with's
      const Vec3 from = frames[i].smooth ? shadow_origin(frames[i], to_light / distance) : frames[i].from;
      shadow_rays[i] = Ray{from, light.position - from};  // as shadow_filter's
      const ShadowInterval span = shadow_interval(distance);
      if (span.empty()) continue;  // (shadow_filter answers it: lit)
      t_min[i] = span.t_min;
      t_max[i] = span.t_max;
      lanes |= 1u << i;
    }
    if (!lanes) continue;
    const Shape* no_hint = nullptr;
    const Shape*& blocker = hints_ && l < ShadowHints::lights ? hints_->blocker[2 * l] : no_hint;
    const std::uint32_t blocked = scene_.accel->occluded_lanes(shadow_rays, lanes, t_min, t_max, blocker);
    for (std::size_t i = 0; i < n; ++i) {
      if (!(lanes >> i & 1u)) continue;
      known[i].traced |= 1u << l;
      known[i].blocked |= (blocked >> i & 1u) << l;
    }
  }
}

// average texture_map { [w T] … }: as POV-Ray, every entry is lit on its own (pigment,
// finish, normal, reflection and refraction, each traced with its share of the ray's
// weight) and the colours are weighted, Σ wᵢ·Cᵢ / Σ wᵢ (compared with POV-Ray's renders).
template <bool kUvMapped>
[[gnu::noinline]] Color Tracer::shade_average(const Ray& ray, const Hit& hit, const HitFrame& frame,
                                              const RayState& state, const Texture& texture,
                                              const KnownShadows* known, const Vec3& uv) {
  double total = 0;
  for (const double w : texture.map_values) total += w;
  Color sum(0.0);
  double background = 0;  // (alpha output) the entries' background shares, weighted as their colours
  share_ = 0;
  if (total == 0) return sum;
  for (std::size_t i = 0; i < texture.map_textures.size(); ++i) {
    const double share = texture.map_values[i] / total;
    if (share == 0) continue;
    RayState entry = state;
    entry.weight *= std::abs(share);
    sum += share * shade_with<kUvMapped>(ray, hit, frame, entry, texture.map_textures[i], known, uv);
    background += share * share_;
  }
  share_ = background;
  return sum;
}

template <bool kUvMapped, bool kLayered, bool kPlain, bool kSimple>
Color Tracer::shade_with(const Ray& ray, const Hit& hit, const HitFrame& frame, const RayState& state,
                         const Texture& texture, const KnownShadows* known, const Vec3& uv) {
  if constexpr (!kLayered && !kPlain) {
    if (!texture.lower_finishes.empty()) [[unlikely]]
      return shade_with<kUvMapped, true>(ray, hit, frame, state, texture, known, uv);
  }
  const Shape& shape = *hit.shape;
  const std::uint32_t material = shape.attributes.material;
  const Vec3& p = frame.p;
  // Where the texture's patterns are evaluated: the hit point, or for a uv-mapped pattern
  // the surface's (u, v, 0).
  const Vec3& map_at = kUvMapped && texture.map_pattern.uv_mapping ? uv : p;
  const Vec3& normal_at = kUvMapped && texture.normal.uv_mapping ? uv : p;
  const Vec3& pigment_at = kUvMapped && texture.pigment.uv_mapping ? uv : p;
  if (!kPlain && texture.mapped()) {
    if (texture.map_pattern.kind == PatternKind::average) [[unlikely]]
      return shade_average<kUvMapped>(ray, hit, frame, state, texture, known, uv);
    // texture_map / list pattern of textures: as POV-Ray, each of the two entries around the
    // pattern value is lit on its own (pigment, finish, normal, reflection and refraction)
    // and the colours are blended by the pattern's weights. A nested map recurses.
    const Texture::Blend blend = texture.blend_at(map_at, frame.n);
    if (blend.t <= 0) return shade_with<kUvMapped>(ray, hit, frame, state, *blend.first, known, uv);
    if (blend.t >= 1) return shade_with<kUvMapped>(ray, hit, frame, state, *blend.second, known, uv);
    RayState first = state, second = state;
    first.weight *= 1 - blend.t;
    second.weight *= blend.t;
    if (alpha_) [[unlikely]] {
      // The entries' background shares blend as their colours (the first's is read before
      // the second is shaded).
      const Color a = shade_with<kUvMapped>(ray, hit, frame, first, *blend.first, known, uv);
      const double share_a = share_;
      const Color b = shade_with<kUvMapped>(ray, hit, frame, second, *blend.second, known, uv);
      share_ = (1 - blend.t) * share_a + blend.t * share_;
      return (1 - blend.t) * a + blend.t * b;
    }
    return (1 - blend.t) * shade_with<kUvMapped>(ray, hit, frame, first, *blend.first, known, uv) +
           blend.t * shade_with<kUvMapped>(ray, hit, frame, second, *blend.second, known, uv);
  }
  const Finish& finish = texture.finish;
  const Vec3& d = frame.d;
  // `normal { … }` tilts the shading normal; rays leave from the geometric surface.
  const Vec3& geometric_n = frame.n;
  Vec3 n = geometric_n;
  if (texture.normal.active()) n = texture.normal.perturb(n, normal_at);

  const ColorFT pigment = texture.pigment.at(pigment_at, n);
  // POV-Ray 3.7: the share of light the surface itself scatters; the rest is filtered or
  // transmitted (older scenes weight the filter by the brightest channel).
  const double att = scene_.language_version >= 3.7
                         ? 1.0 - pigment.filter - pigment.transmit
                         : 1.0 - (pigment.filter * max_component(pigment.rgb) + pigment.transmit);
  Color surface = pigment.rgb * att;
  Color filtered = pigment.rgb * pigment.filter + Color(pigment.transmit);
  // The plain path shades opaque points only: then nothing is transmitted (filtered is 0, or
  // NaN where the colour is, either way below any bailout ≥ 0).
  if constexpr (kPlain)
    if (!(pigment.filter == 0 && pigment.transmit == 0))
      return shade_with<kUvMapped>(ray, hit, frame, state, texture, known, uv);

  // A layered texture whose lower layers have finishes of their own (settle_layer_finishes).
  std::optional<LowerLayers> lower_layers;
  if constexpr (kLayered) lower_layers.emplace(lower_layers_at<kUvMapped>(texture, pigment_at, p, uv, n, geometric_n));
  const std::size_t lower_count = kLayered ? lower_layers->count : 0;

  // The ior stack: a ray that is inside this object's interior leaves it, else enters.
  // `beyond`, the stack past the surface, is built only for a transmitted ray (below).
  // (The plain path, which neither reflects nor transmits, needs none of it.)
  const std::uint32_t interior = kPlain ? 0 : scene_.material_interior[material];
  const InteriorStack& inside = state.interiors;
  const bool leaving = !kPlain && inside.contains(interior);
  double ior_from = 1, ior_to = 1;
  if constexpr (!kPlain) iors_across(scene_, inside, interior, leaving, ior_from, ior_to);
  // Dispersion: a band of light refracts at its band's iors; white light that crosses into
  // or out of a dispersive interior is split into bands (dispersed_transmission, below).
  // A Fresnel reflection takes the nominal iors also for a band: POV-Ray's renders of a
  // dispersive prism with `reflection { 0.05, 1 fresnel }` match so (46.8 dB; 31.4 dB with
  // the band's iors), as they do only with the band's iors for the refraction itself.
  bool splits = false;
  const double nominal_ratio = ior_to / ior_from;
  // Fresnel's ratio: the nominal one, except leaving the innermost of nested interiors
  // (fresnel_ior_ratio: POV-Ray reflects nothing back inside there).
  const double fresnel_ratio = kPlain ? 1.0 : fresnel_ior_ratio(inside, interior, leaving, ior_from, ior_to);
  if (!kPlain && scene_.any_dispersion) [[unlikely]]
    splits = band_iors(state, interior, leaving, ior_from, ior_to);
  const double cos_i = std::min(1.0, -dot(d, n));

  // The share of the mirror ray this surface adds at this angle.
  bool reflects = !kPlain && finish.reflects();
  for (std::size_t k = 0; k < lower_count; ++k) reflects = reflects || lower_layers->layer[k].finish->reflects();
  Color refl(0.0);
  if (reflects) {
    refl = mirror_share(finish, cos_i, fresnel_ratio);
    if (finish.reflection_metallic > 0) refl *= metallic_tint(finish.reflection_metallic, cos_i, pigment.rgb);
    if (finish.conserve_energy) {
      // What is reflected is not also transmitted.
      const Color keep(std::max(0.0, 1 - refl.r), std::max(0.0, 1 - refl.g), std::max(0.0, 1 - refl.b));
      filtered *= keep;
    }
  }

  Color result = surface * finish.ambient * scene_.ambient_light + surface * finish.emission;
  for (std::size_t k = 0; k < lower_count; ++k) {
    const LowerLayer& layer = lower_layers->layer[k];
    result += layer.surface * ((layer.finish->ambient - finish.ambient) * scene_.ambient_light +
                               (layer.finish->emission - finish.emission));
  }
  if (!kPlain && indirect_) [[unlikely]]  // one test for both on the common path
    result = indirect_light(result, p, n, geometric_n, surface, finish, shape, state);
  // Subsurface light transport replaces the per-light diffuse term (render/subsurface.hpp).
  const bool subsurface = !kPlain && scene_.any_subsurface && finish.subsurface && !leaving;
  if (subsurface) [[unlikely]]
    result += subsurface_diffusion(scene_, shape, p, geometric_n, surface, finish, nominal_ratio);
  const double front_diffuse = subsurface ? 0.0 : finish.diffuse;
  const Vec3& from = frame.from;  // where mirror rays leave (shadow rays: shadow_origin)
  const Vec3 reflected = d - 2.0 * dot(d, n) * n;  // the mirror direction of the eye ray
  // Per light, but the same for all: the Blinn exponent (the light count, read once, as
  // the loop's stores could alias it for the compiler).
  const double specular_exponent = finish.specular > 0 ? 1.0 / finish.roughness : 0.0;
  const std::size_t light_count = scene_.lights.size();
  // How light from the unit direction l falls on the surface, n_dot_l = n·l on entry: false
  // where it lights nothing here, else n_dot_l becomes the cosine it lights with.
  // A light behind the surface lights it only when double_illuminate: then, as POV-Ray
  // does (measured on discs), the diffuse term takes |n·l| and the highlights their usual
  // formulas with the normal the ray sees (phong's r·l is the same for ±n; specular's n·h
  // is not turned round), and the shadow ray leaves on the light's side (a thin box still
  // shadows its own far face, as in POV-Ray).
  // Without double_illuminate, a finish with `diffuse Front, Back` takes Back·(−n·l)^b from
  // such a light instead: the light that comes through a thin sheet (POV-Ray 3.7, measured:
  // diffuse only, the pigment's colour, brilliance applies, the same shadow ray; with
  // double_illuminate the front amount alone, never both).
  // backlit: from behind (the shadow ray leaves on the light's side); through: lit by the
  // backside amount; top_lit false: a layered texture's top layer faces away from a light
  // that a lower layer's normal faces, and the light is followed for the lower layers only.
  auto faces = [&](const Vec3& l, double& n_dot_l, bool& backlit, bool& through, bool& top_lit)
                   __attribute__((always_inline)) -> bool {
    backlit = through = false;
    top_lit = true;
    if (!(n_dot_l > 1e-10)) [[unlikely]] {
      if (shape.attributes.double_illuminate && n_dot_l < -1e-10) {
        backlit = true;
        n_dot_l = -n_dot_l;
      } else if (n_dot_l < -1e-10 && (finish.diffuse_back != 0 || (kLayered && lower_layers->any_diffuse_back))) {
        backlit = through = true;
        n_dot_l = -n_dot_l;
      } else if constexpr (kLayered) {
        bool any = false;
        for (std::size_t k = 0; k < lower_count && !any; ++k) any = dot(lower_layers->layer[k].n, l) > 1e-10;
        if (!any) return false;
        top_lit = false;
      } else {
        return false;
      }
    }
    return true;
  };

  // What light i adds from the unit direction l, its colour `intensity` already dimmed by
  // the cone, the fade and the shadow (n_dot_l, through and top_lit as `faces` left them):
  // diffuse light and highlights.
  auto add_light = [&](std::size_t i, const Light& light, const Vec3& l, double n_dot_l, Color intensity,
                       bool through, bool top_lit) __attribute__((always_inline)) {
    double diffuse = (through ? finish.diffuse_back : front_diffuse) *
                     (kSimple || finish.brilliance == 1.0 ? n_dot_l : std::pow(n_dot_l, finish.brilliance));
    if (!kSimple && finish.crand > 0) {
      // crand: grain, the diffuse light of each light darkened by up to crand. POV-Ray draws
      // the amount at random; here it comes from a hash of the point and the light.
      const double u = jitter_offset(p, (std::uint64_t(i) << 8) ^ 0x63ull) + 0.5;
      diffuse = std::max(0.0, diffuse - finish.crand * u);
    }
    // Iridescence (render/iridescence.hpp), the film's thickness per light.
    if (!kPlain && finish.irid != 0) [[unlikely]]
      intensity *= irid_factor(finish, irid_thickness_at(finish, p), n_dot_l, cos_i, scene_.irid_wavelength);
    if constexpr (kLayered) {
      // The composite Σ sᵢ lit by the top's finish and normal, corrected per layer to its own
      // finish at its own normal's angle (the top's share is taken back where the top faces
      // away; a double_illuminate layer takes |n·l| like the top, and under backside light
      // each layer takes its backside amount at its own normal turned round).
      if (top_lit) result += diffuse * surface * intensity;
      const double top_amount = through ? finish.diffuse_back : front_diffuse;
      const double top_share =
          top_lit ? top_amount * (finish.brilliance == 1.0 ? n_dot_l : std::pow(n_dot_l, finish.brilliance)) : 0.0;
      for (std::size_t k = 0; k < lower_count; ++k) {
        const LowerLayer& layer = lower_layers->layer[k];
        const Finish& own = *layer.finish;
        double own_n_dot_l = dot(layer.n, l);
        if (through) own_n_dot_l = -own_n_dot_l;
        else if (shape.attributes.double_illuminate) own_n_dot_l = std::abs(own_n_dot_l);
        const double own_amount = through ? own.diffuse_back : own.diffuse;
        const double own_share =
            own_n_dot_l > 1e-10 ? own_amount * (own.brilliance == 1.0 ? own_n_dot_l : std::pow(own_n_dot_l, own.brilliance))
                                : 0.0;
        result += (own_share - top_share) * layer.surface * intensity;
      }
    } else {
      result += diffuse * surface * intensity;
    }
    if (light.shadowless || through) return;  // fill lights and backside light make no highlights

    // Highlights are the light's colour, tinted towards the pigment by `metallic`.
    const Color highlight =
        !kSimple && finish.metallic > 0 ? intensity * metallic_tint(finish.metallic, n_dot_l, pigment.rgb) : intensity;
    if (finish.phong > 0 && (!kLayered || top_lit)) {
      const double r_dot_l = dot(reflected, l);
      if (r_dot_l > 0) result += finish.phong * highlight_power(r_dot_l, finish.phong_size) * highlight;
    }
    if (finish.specular > 0 && (!kLayered || top_lit)) {
      const Vec3 h = normalize(l - d);  // Blinn's half vector between the light and the eye
      const double n_dot_h = dot(n, h);
      if (n_dot_h > 0) result += finish.specular * highlight_power(n_dot_h, specular_exponent) * highlight;
    }
    for (std::size_t k = 0; k < lower_count; ++k) {
      // A lower layer's highlights at its own normal: its mirror of the eye ray, its n·h.
      const LowerLayer& layer = lower_layers->layer[k];
      const Finish& own = *layer.finish;
      if (!(own.phong > 0) && !(own.specular > 0)) continue;
      double own_n_dot_l = dot(layer.n, l);
      if (shape.attributes.double_illuminate) own_n_dot_l = std::abs(own_n_dot_l);
      if (!(own_n_dot_l > 1e-10)) continue;
      const Color tinted =
          layer.above * (own.metallic > 0 ? intensity * metallic_tint(own.metallic, own_n_dot_l, layer.rgb) : intensity);
      if (own.phong > 0) {
        const double r_dot_l = dot(d - 2.0 * dot(d, layer.n) * layer.n, l);
        if (r_dot_l > 0) result += own.phong * highlight_power(r_dot_l, own.phong_size) * tinted;
      }
      if (own.specular > 0) {
        const double n_dot_h = dot(layer.n, normalize(l - d));
        if (n_dot_h > 0) result += own.specular * highlight_power(n_dot_h, 1.0 / own.roughness) * tinted;
      }
    }
  };

  for (std::size_t i = 0; i < light_count; ++i) {
    const Light& light = scene_.lights[i];
    if (!kPlain && scene_.any_light_groups && !light.reaches(shape.attributes)) [[unlikely]]
      continue;  // another light_group's light, or a global one the group does not take
    Vec3 l;
    double distance;
    Vec3 target;  // where the shadow ray ends
    if (!kSimple && (light.kind == LightKind::parallel || light.kind == LightKind::cylinder)) {
      // Parallel rays along the axis; the shadow ray ends on the plane through the light.
      l = -light.axis;
      distance = dot(light.position - p, l);
      target = p + l * distance;
    } else {
      const Vec3 to_light = light.position - p;
      distance = length(to_light);
      l = to_light / distance;
      target = light.position;
    }
    if (!kPlain && light.area_illumination && state.radiosity_depth == 0) [[unlikely]] {
      // area_illumination: each lightlet lights the point from its own direction and
      // distance (POV-Ray 3.7, measured): the light adds the grid's shadow share (sampled as
      // for any area light) × the mean over all size1·size2 lightlets, equally weighted
      // whatever `adaptive` sampled, of what a light of colour/count there adds — its own
      // cosine, highlights, spotlight cone and fade. A lightlet behind the surface adds
      // nothing, also where the centre faces it, and the others light the point where the
      // centre is behind it. Parallel and cylinder lights' lightlets are parallel lights
      // of their own (lightlet_way), and their beam is the centre's.
      // Radiosity's gathering rays still see a point at the centre (below).
      double centre_n_dot_l = dot(n, l);
      bool backlit, through, top_lit;
      faces(l, centre_n_dot_l, backlit, through, top_lit);  // only for the shadow ray's side
      Color intensity = light.color * (1.0 / (light.size1 * light.size2));
      if (light.kind == LightKind::cylinder) {
        const Vec3 from_light = p - light.position;
        const double along = dot(from_light, light.axis);
        const double k = cylinder_factor(light, along, length(from_light - light.axis * along));
        if (!(k > 0)) continue;
        intensity *= k;
      }
      if ((!light.shadowless || light.projected_through) &&
          !((light.kind == LightKind::parallel || light.kind == LightKind::cylinder) && distance <= 0)) {
        const Vec3 from = backlit ? offset_from_surface(p, l) : shadow_origin(frame, l);
        const Color passed = area_shadow(light, i, state.level, p, from);
        if (max_component(passed) <= 0) continue;
        intensity *= passed;
      }
      Vec3 a1, a2;
      area_axes(light, p, a1, a2);
      for (int v = 0; v < light.size2; ++v) {
        for (int u = 0; u < light.size1; ++u) {
          const LightletWay way = lightlet_way(light, lightlet_offset(light, i, a1, a2, u, v, p), p);
          const Vec3& li = way.direction;
          const double lightlet_distance = way.distance;
          double n_dot_li = dot(n, li);
          if (!faces(li, n_dot_li, backlit, through, top_lit)) continue;
          Color lightlet = intensity;
          if (light.kind == LightKind::spotlight) lightlet *= spotlight_factor(light, -li);
          if (light.fade_power > 0) lightlet *= light_fade(light, lightlet_distance);
          if (max_component(lightlet) > 0) add_light(i, light, li, n_dot_li, lightlet, through, top_lit);
        }
      }
      continue;
    }
    double n_dot_l = dot(n, l);
    bool backlit, through, top_lit;
    if (!faces(l, n_dot_l, backlit, through, top_lit)) continue;

    Color intensity = light.color;
    if (!kSimple && light.kind == LightKind::spotlight) {
      const double k = spotlight_factor(light, -l);
      if (!(k > 0)) continue;
      intensity *= k;
    } else if (!kSimple && light.kind == LightKind::cylinder) {
      const Vec3 from_light = p - light.position;
      const double along = dot(from_light, light.axis);
      const double k = cylinder_factor(light, along, length(from_light - light.axis * along));
      if (!(k > 0)) continue;
      intensity *= k;
    }
    if (!kSimple && light.fade_power > 0) intensity *= light_fade(light, distance);
    if ((!light.shadowless || (!kSimple && light.projected_through)) &&
        (kSimple || !((light.kind == LightKind::parallel || light.kind == LightKind::cylinder) && distance <= 0))) {
      const Vec3 from = backlit ? offset_from_surface(p, l) : shadow_origin(frame, l);
      // Radiosity's gathering rays see an area light as a point light at its centre, as
      // POV-Ray's do (its shadow-ray counts show one test per light there, not the grid's).
      const Color passed = !kSimple && light.is_area() && state.radiosity_depth == 0 ? area_shadow(light, i, state.level, p, from)
                           : known && i < KnownShadows::lights && (known->traced >> i & 1u)
                               ? known_shadow_filter(*known, from, target, distance, i)
                               : shadow_filter(from, target, distance, i, state.level);
      if (max_component(passed) <= 0) continue;
      intensity *= passed;
    }

    add_light(i, light, l, n_dot_l, intensity, through, top_lit);
  }
  if constexpr (kPlain) {  // neither mirror nor transmitted rays (see above)
    share_ = 0;
    return result;
  }

  // A negative transmit (POV-Ray's "transmit -1" trick) subtracts what lies behind: the
  // ray is traced for the size of its share, whatever its sign.
  const Color filtered_size(std::abs(filtered.r), std::abs(filtered.g), std::abs(filtered.b));
  const bool transmits = greyscale(filtered_size) > scene_.adc_bailout;
  // The surface's background share (alpha output) is its transmitted ray's, dimmed by the
  // greyscale of `filtered`; 0 where no ray goes on straight or refracted.
  if (!reflects && !transmits) {
    share_ = 0;
    return result;
  }

  const bool deeper = state.level < scene_.max_trace_level;

  // Where the mirror rays of the top layer go: found only where one is traced.
  auto mirrored = [&] { return mirror_direction(d, n, geometric_n); };
  auto trace_mirror = [&](double weight, const Vec3& direction) {
    ++counters_.reflected;
    RayState next{state.level + 1, weight, state.interiors, true, state.radiosity_depth, state.spectral_band};
    // A smooth surface's mirror ray may head through the true surface (POV-Ray traces it on
    // as it is): it leaves on the side it heads to.
    return trace(Ray{frame.smooth ? offset_from_surface(p, direction) : from, direction}, next);
  };

  // The refracted direction, found before the mirror ray: at total internal reflection
  // POV-Ray traces the one mirror ray of the refraction (below) and not the finish's
  // reflection as well — its statistics count one reflected ray per refracted one plus
  // one per total internal reflection, and a glass box with `reflection 0.3` or
  // `reflection { 0, 1 fresnel }` renders the same only so (both mirror rays, each
  // doubling at every bounce inside the glass, made glasschess.pov 85 times as many
  // reflected rays as POV-Ray's and 18 dB off).
  const double eta = ior_from / ior_to;
  std::optional<Vec3> refracted;
  bool total_internal = false;
  if (transmits && deeper && eta != 1.0 && state.weight * max_component(filtered_size) >= scene_.adc_bailout) {
    refracted = refract_direction(d, refraction_normal(d, n), eta);
    total_internal = !refracted;
  }

  if (reflects && deeper && !total_internal) {
    // POV-Ray weighs a falloff-variable mirror ray by the strongest reflection the finish
    // can give, not by this angle's (checked against its renders); a Fresnel one by its own.
    auto mirror_weight = [&](const Finish& f, const Color& share) {
      return state.weight * (f.reflection_fresnel ? max_component(share)
                                                  : std::max(max_component(f.reflection_max), max_component(f.reflection_min)));
    };
    auto exponentiated = [](Color c, double exponent) {
      if (exponent == 1.0) return c;
      const double e = 1.0 / exponent;
      return Color(std::pow(std::max(c.r, 0.0), e), std::pow(std::max(c.g, 0.0), e), std::pow(std::max(c.b, 0.0), e));
    };
    const double weight = mirror_weight(finish, refl);
    if constexpr (!kLayered) {
      if (weight >= scene_.adc_bailout) {
        Color c = trace_mirror(weight, mirrored());
        if (finish.reflection_exponent != 1.0) c = exponentiated(c, finish.reflection_exponent);
        result += refl * c;
      }
    } else {
      // A layered texture: each reflecting layer adds its own mirror ray, at its own normal's
      // angle, where that ray would pass the bailout weighted by the layers above
      // (LowerLayer). The layers whose normal is the top's share one ray with the top,
      // traced with the strongest of their weights; a layer with a normal of its own
      // traces its own.
      std::array<Color, max_lower_layers> shares;
      std::uint32_t passing = 0;
      double strongest = weight >= scene_.adc_bailout ? weight : 0.0;
      for (std::size_t k = 0; k < lower_count; ++k) {
        const LowerLayer& layer = lower_layers->layer[k];
        const Finish& own = *layer.finish;
        if (!own.reflects()) continue;
        const bool own_ray = layer.n != n;
        const double own_cos_i = own_ray ? std::min(1.0, -dot(d, layer.n)) : cos_i;
        shares[k] = mirror_share(own, own_cos_i, fresnel_ratio);
        if (own.reflection_metallic > 0) shares[k] *= metallic_tint(own.reflection_metallic, own_cos_i, layer.rgb);
        const double w = mirror_weight(own, shares[k]);
        if (w * greyscale(layer.above) < scene_.adc_bailout) continue;
        if (own_ray) {
          const Color c = trace_mirror(w, mirror_direction(d, layer.n, geometric_n));
          result += shares[k] * exponentiated(c, own.reflection_exponent);
          continue;
        }
        passing |= 1u << k;
        strongest = std::max(strongest, w);
      }
      if (strongest > 0) {
        const Color c = trace_mirror(strongest, mirrored());
        if (weight >= scene_.adc_bailout) result += refl * exponentiated(c, finish.reflection_exponent);
        for (std::size_t k = 0; k < lower_count; ++k)
          if (passing >> k & 1u) result += shares[k] * exponentiated(c, lower_layers->layer[k].finish->reflection_exponent);
      }
    }
  }

  if (transmits) {
    const double weight = state.weight * max_component(filtered_size);
    share_ = 0;
    if (weight < scene_.adc_bailout) return result;
    InteriorStack beyond = inside;
    if (leaving)
      beyond.remove(interior);
    else
      beyond.push(interior);
    // The fade of the interior the ray leaves, over this ray's path inside it (from its
    // start to here), dims the light it carries out — and only that: POV-Ray 3.7 (measured,
    // tests/scenes/fade_inside.pov) fades neither what the surfaces met inside add
    // themselves (the inner side's highlights, ambient and mirror rays) nor an object inside
    // the faded one, whose own colour comes through undimmed. A total internal reflection
    // takes the place of the light that would have left, and is faded as that would have
    // been (measured: tests/scenes/fade_nested.pov), so a path reflected totally inside is
    // faded over its whole length, segment by segment, where the finish's mirror ray is not.
    const Color fade = leaving ? interior_exit_fade(scene_.interiors[interior], hit.t * length(ray.direction)) : Color(1.0);
    if (splits) [[unlikely]]
      return result + fade * dispersed_transmission(frame, n, state, beyond, interior, leaving, weight, filtered, mirrored());
    if (eta == 1.0) {
      // Straight on, and at the same trace level (POV-Ray counts only bends).
      ++counters_.transmitted;
      RayState next{state.level, weight, beyond, state.reflected, state.radiosity_depth, state.spectral_band};
      result += fade * filtered * trace(Ray{offset_from_surface(p, refracted_start_side(d, geometric_n, frame.smooth)), d}, next);
      if (alpha_) share_ *= greyscale(fade * filtered);
    } else if (deeper) {
      if (refracted) {
        const Vec3& dir = *refracted;
        ++counters_.transmitted;
        RayState next{state.level + 1, weight, beyond, state.reflected, state.radiosity_depth, state.spectral_band};
        result += fade * filtered * trace(Ray{offset_from_surface(p, refracted_start_side(dir, geometric_n, frame.smooth)), dir}, next);
        if (alpha_) share_ *= greyscale(fade * filtered);
      } else {
        result += fade * trace_mirror(weight, mirrored());  // total internal reflection: faded, not filtered
        share_ = 0;
      }
    }
    return result;
  }
  share_ = 0;
  return result;
}

}  // namespace


Color shade_hit(const Scene& scene, const Ray& ray, const Hit& hit, RayCounters& counters, const RayState& state) {
  return Tracer(scene, counters).shade(ray, hit, state);
}

// A camera ray's state, built once: RayState{} is some 80 bytes to clear per ray.
constexpr RayState camera_ray_state{};

// The state camera rays start in when the camera is inside objects: inside their interiors
// (Scene::camera_interiors). Other scenes use camera_ray_state.
[[gnu::noinline]] RayState inside_camera_state(const Scene& scene) {
  RayState state;
  for (const std::uint32_t id : scene.camera_interiors) state.interiors.push(id);
  return state;
}

Color trace(const Scene& scene, const Ray& ray, RayCounters& counters, ShadowHints* hints, IndirectLighting radiosity,
            double* background_share) {
  ++counters.camera;
  Tracer tracer(scene, counters, hints, radiosity);
  if (background_share) [[unlikely]] {
    tracer.carry_background_shares();
    const Color c = tracer.trace(ray, scene.camera_interiors.empty() ? camera_ray_state : inside_camera_state(scene));
    *background_share = tracer.background_share();
    return c;
  }
  if (!scene.camera_interiors.empty()) [[unlikely]]
    return tracer.trace(ray, inside_camera_state(scene));
  return tracer.trace(ray, camera_ray_state);
}

Color trace_found(const Scene& scene, const Ray& ray, const std::optional<Hit>& hit, RayCounters& counters,
                  ShadowHints* hints) {
  ++counters.camera;
  Tracer tracer(scene, counters, hints);
  if (!scene.camera_interiors.empty()) [[unlikely]]
    return tracer.shade_found(ray, hit, inside_camera_state(scene));
  return tracer.shade_found(ray, hit, camera_ray_state);
}

void trace_found_packet(const Scene& scene, std::span<const Ray> rays, std::span<const std::optional<Hit>> hits,
                        std::span<Color> colours, RayCounters& counters, ShadowHints* hints, IndirectLighting radiosity,
                        std::span<double> background_shares) {
  const std::size_t n = std::min({rays.size(), hits.size(), colours.size(), EmbreeScene::packet_size});
  std::array<HitFrame, EmbreeScene::packet_size> frames;
  std::array<KnownShadows, EmbreeScene::packet_size> known;
  Tracer tracer(scene, counters, hints, radiosity);
  tracer.trace_camera_shadows(rays.first(n), hits.first(n), std::span(frames.data(), n), std::span(known.data(), n));
  if (!background_shares.empty()) [[unlikely]] {
    tracer.carry_background_shares();
    const RayState state = scene.camera_interiors.empty() ? camera_ray_state : inside_camera_state(scene);
    for (std::size_t i = 0; i < n && i < background_shares.size(); ++i) {
      ++counters.camera;
      colours[i] = tracer.shade_found<true>(rays[i], hits[i], state, &frames[i], &known[i]);
      background_shares[i] = tracer.background_share();
    }
    return;
  }
  if (!scene.camera_interiors.empty()) [[unlikely]] {
    const RayState state = inside_camera_state(scene);
    for (std::size_t i = 0; i < n; ++i) {
      ++counters.camera;
      colours[i] = tracer.shade_found(rays[i], hits[i], state, &frames[i], &known[i]);
    }
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    ++counters.camera;
    colours[i] = tracer.shade_found(rays[i], hits[i], camera_ray_state, &frames[i], &known[i]);
  }
}

}  // namespace solidray
