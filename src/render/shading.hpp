#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "core/color.hpp"
#include "core/ray.hpp"
#include "geometry/shape.hpp"
#include "render/radiosity.hpp"
#include "render/ray_counters.hpp"
#include "scene/scene.hpp"

namespace solidray {

// The interiors a ray travels inside, innermost last (ids index Scene::interiors). Deeper
// nesting than the capacity is ignored (the ray is then treated as outside the extra ones).
struct InteriorStack {
  static constexpr int capacity = 16;
  std::array<std::uint32_t, capacity> ids{};
  int size = 0;

  bool contains(std::uint32_t id) const {
    for (int i = 0; i < size; ++i)
      if (ids[i] == id) return true;
    return false;
  }
  void push(std::uint32_t id) {
    if (size < capacity) ids[size++] = id;
  }
  void remove(std::uint32_t id) {
    for (int i = size - 1; i >= 0; --i)
      if (ids[i] == id) {
        for (int j = i; j + 1 < size; ++j) ids[j] = ids[j + 1];
        --size;
        return;
      }
  }
};

// The interiors on the two sides of a surface of `interior` that a ray inside `inside`
// crosses (`leaving` it, else entering), as (from, to) indices, -1 for none (the
// atmosphere: ior 1, no dispersion): leaving takes out the innermost entry of `interior`,
// so the ray comes out into the one below it if that entry was the top, else into the top.
inline std::pair<std::int64_t, std::int64_t> interiors_across(const InteriorStack& inside, std::uint32_t interior,
                                                              bool leaving) {
  auto at = [&](int depth) -> std::int64_t { return depth > 0 ? std::int64_t(inside.ids[depth - 1]) : -1; };
  if (leaving) return {interior, inside.ids[inside.size - 1] == interior ? at(inside.size - 1) : at(inside.size)};
  return {at(inside.size), interior};
}


// Where a ray sits in the ray tree: POV-Ray's trace level (the camera ray is level 1), its
// weight (the most it can still add to the pixel), and the interiors it is inside.
struct RayState {
  int level = 1;
  double weight = 1.0;
  InteriorStack interiors;
  bool reflected = false;  // after a reflection: no_reflection objects are hidden, no_image ones seen
  // 0 in the camera's ray tree; k in the tree of a k-th bounce's radiosity gathering ray
  // (recursion_limit ≤ 20; a byte that sits in the padding after `reflected`).
  std::uint8_t radiosity_depth = 0;
  // 0: white light. Else the ray is one band of light a dispersive refraction split off
  // (render/dispersion.hpp), and this is the band's centre x ∈ (0, 1) in the spectrum
  // (violet to red) as x·2¹⁶: it refracts at that band's ior in every dispersive interior
  // it meets, without splitting again. In the padding after radiosity_depth.
  std::uint16_t spectral_band = 0;
};

struct PhotonLighting;

// The light a trace adds beyond its lights' direct light. Radiosity (render/radiosity.hpp):
// the pass (only for a scene with radiosity), and where the samples a pretrace grid point
// or a final-pass tile makes go; without a pass a scene is shaded with its constant ambient
// term. Photons (render/photon_shooting.hpp): the scene's photon map, gathered at every
// diffuse surface with collect on; none for a scene without photons.
struct IndirectLighting {
  const RadiosityPass* pass = nullptr;
  IrradianceCache* new_samples = nullptr;
  const PhotonLighting* photons = nullptr;
};

// What a render thread keeps from one shadow ray to the next: for each light (the first
// `lights` of the scene), the shape that blocked the last shadow ray towards it, which
// EmbreeScene::occluded tries first for the next — neighbouring pixels' shadows mostly fall
// from the same shape. Camera-level and deeper rays keep apart hints (a mirror's shadow
// rays go elsewhere). The hints change only the time a shadow test takes, never its
// answer, so images are the same for any thread count and tile order. For one scene only:
// the shapes are that scene's.
struct ShadowHints {
  static constexpr std::size_t lights = 16;
  std::array<const Shape*, 2 * lights> blocker{};  // [2·light + (ray deeper than the camera's)]
};

// The colour seen along a camera ray: the shaded nearest hit, or the background. `hints`,
// if given, is the calling thread's own (see ShadowHints). With `background_share` (alpha
// output, +UA) the background the ray sees adds no colour (the result is premultiplied) and
// the share of the result that is background — the ray's transmittance to it through
// transmitting and refracting surfaces, fades, media and fog — goes there (POV-Ray 3.7's
// rule, measured; shading.cpp, Tracer::background_share, has it).
Color trace(const Scene& scene, const Ray& ray, RayCounters& counters, ShadowHints* hints = nullptr,
            IndirectLighting radiosity = {}, double* background_share = nullptr);
// trace() for a camera ray whose nearest hit (closest_hit(ray, 0, ∞)) is already known, as a
// packet query finds it for several rays at once.
Color trace_found(const Scene& scene, const Ray& ray, const std::optional<Hit>& hit, RayCounters& counters,
                  ShadowHints* hints = nullptr);

// trace_found() for the lanes of a camera packet (up to EmbreeScene::packet_size): colours[i]
// is trace_found(scene, rays[i], hits[i], …). The lanes' shadow rays towards each point
// light are traced first as one packet per light (EmbreeScene::occluded_lanes), which pays
// for neighbouring pixels; the colours are the same bits as trace_found()'s. With
// background_shares (one per lane), the lanes are traced for alpha output as trace() with a
// background_share is, their shares going there.
void trace_found_packet(const Scene& scene, std::span<const Ray> rays, std::span<const std::optional<Hit>> hits,
                        std::span<Color> colours, RayCounters& counters, ShadowHints* hints,
                        IndirectLighting radiosity = {}, std::span<double> background_shares = {});

// POV-Ray 3.7's shading at a hit: ambient, emission and per light diffuse with brilliance,
// Phong and Blinn highlights (metallic), shadows (tinted by transparent blockers), then
// reflection and transmission/refraction traced recursively up to max_trace_level.
Color shade_hit(const Scene& scene, const Ray& ray, const Hit& hit, RayCounters& counters,
                const RayState& state = RayState{});

// Where a ray leaving a surface point should start so that it cannot find the surface it
// leaves: `p` moved off the surface along `side` (the unit normal on the side the new ray
// goes), by a distance relative to the magnitude of p's coordinates.
Vec3 offset_from_surface(const Vec3& p, const Vec3& side);

}  // namespace solidray
