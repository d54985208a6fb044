#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>

#include "core/bounds3.hpp"
#include "core/ray.hpp"
#include "core/span.hpp"
#include "core/transform.hpp"

namespace solidray {

// The winner of a nearest-hit query: enough to compute the surface details afterwards.
// Traversal keeps only t, the shape and a few bytes of shape-private data (`part`);
// normal() and the texture are evaluated once, for the hit that wins.
// `shape` is always the primitive that was hit (its attributes give the material), also
// when the hit comes from a CSG tree; `flip` says that the primitive is a subtracted or
// inverted operand there, so the solid's outward normal is −shape->normal(): use
// surface_normal() below.
struct Hit {
  double t = 0;
  const Shape* shape = nullptr;
  std::int32_t part = 0;
  bool flip = false;
};

// The photon flags of a shape (ObjectAttributes::photons), as bits: what an object's
// photons { … } block says (scene/photon_settings.hpp).
namespace photon_flags {
constexpr std::uint8_t collect = 1;       // photons that arrive after a bounce are stored here
constexpr std::uint8_t reflection = 2;    // photons bounce off the surface
constexpr std::uint8_t refraction = 4;    // photons pass into and out of the surface
constexpr std::uint8_t pass_through = 8;  // photons go through it unchanged (16: target, scene/photon_target_flag.hpp)
constexpr std::uint8_t default_flags = collect;
}  // namespace photon_flags

// Per-object attributes the renderer needs and geometry carries unchanged.
struct ObjectAttributes {
  std::uint32_t material = 0;  // index into the built scene's materials
  bool casts_shadow = true;    // false for `no_shadow`
  // Rays that do not see the object: bit 1 camera rays and what they refract into
  // (`no_image`), bit 2 rays after a reflection (`no_reflection`); EmbreeScene's kinds.
  std::uint8_t hidden_from = 0;
  // Some part may let light through (filter/transmit): shadow rays then look at each
  // crossing instead of stopping at the first (EmbreeScene::occluded skips such shapes).
  bool transmits_light = false;
  // The shading normal is interpolated (smooth_triangle, a mesh with normals, a smooth
  // height_field): it may point to the other side of the true surface than a light it faces,
  // so shadow rays leave towards the light (see the renderer's shade_with).
  bool smooth_normals = false;
  // The material differs from part to part (Shape::part_materials); `material` is then the
  // object's own texture, which shadow rays and the albedo output use.
  bool part_materials = false;
  // false for `no_radiosity` (on the object or an ancestor): radiosity's gathering rays pass
  // through it (the renderer skips its hits; Embree's masks are not involved).
  bool seen_by_radiosity = true;
  std::uint8_t photons = photon_flags::default_flags;  // photon_flags bits
  // The innermost photons { target } object the shape is part of (itself or a CSG around
  // it), numbered in the order the builder enters them (Scene::PhotonTarget::first_id), or
  // no_photon_target. Photon shooting keeps a photon aimed at a target only where it meets
  // that target first (render/photon_shooting.cpp).
  static constexpr std::uint32_t no_photon_target = ~std::uint32_t(0);
  std::uint32_t photon_target = no_photon_target;
  // `double_illuminate` (on the object or an ancestor): lights behind the surface the ray
  // sees light it too, as if the normal turned to face them (see the renderer's shade_with).
  bool double_illuminate = false;
  // light_group: the groups whose lights reach the object, and whether global lights do
  // (ObjectDesc::light_groups; Light::reaches).
  std::uint64_t light_groups = 0;
  bool global_lights = true;
};

// A solid or surface in world space. Every primitive implements the same five queries.
// Shapes are immutable after construction and safe to query from many threads.
class Shape {
 public:
  virtual ~Shape() = default;

  // World-space bounding box; Bounds3::infinite() for unbounded shapes (planes).
  virtual Bounds3 bounds() const = 0;
  // A box holding every span of the solid, which is what CSG culls its operands by. The
  // same as bounds() except where the inside reaches beyond the surface: a disc's inside is
  // the whole half-space behind it, its bounds() only the annulus that can be hit.
  virtual Bounds3 solid_bounds() const { return bounds(); }
  // A box holding the part of the solid that lies in `box` (which may be unbounded along
  // some axes): what an intersection knows of a child from its other children's boxes. By
  // default solid_bounds() ∩ box; a shape unbounded on its own may do better (a hyperboloid
  // between two planes is finite across them, quadric.hpp).
  virtual Bounds3 solid_bounds_within(const Bounds3& box) const { return overlap(solid_bounds(), box); }
  // Nearest surface crossing with t in (t_min, t_max), if any.
  virtual std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const = 0;
  // Every crossing, as the ordered spans where the ray is inside the solid (appended to
  // `out`). A span may begin at −∞ or end at +∞; spans are not clipped to any interval.
  virtual void spans(const Ray& ray, SpanList& out) const = 0;
  // Unit outward world-space normal (the gradient of f) at ray.at(hit.t).
  virtual Vec3 normal(const Ray& ray, const Hit& hit) const = 0;
  // Whether a world-space point is inside the solid.
  virtual bool inside(const Vec3& p) const = 0;
  // A world-space normal on the side POV-Ray calls the outside of the surface at the hit
  // (not necessarily unit): where a ray coming from that side sees the texture and one going
  // towards it the interior_texture (seen_from_inside). normal() for solids and most open
  // surfaces; triangles, meshes and polygons orient theirs as POV-Ray does.
  virtual Vec3 outside_normal(const Ray& ray, const Hit& hit) const { return normal(ray, hit); }
  // The surface coordinates at the hit as the point (u, v, 0) where a `uv_mapping` pattern is
  // evaluated; asked only for the hit that wins, and only when some texture is uv-mapped.
  // Shapes without a parametrisation give what POV-Ray 3.7 gives for them: the world hit
  // point's x and y (measured: a uv-mapped gradient x on a cylinder follows world x).
  virtual Vec3 uv_point(const Ray& ray, const Hit& hit) const {
    const Vec3 p = ray.at(hit.t);
    return {p.x, p.y, 0};
  }
  // The materials of the part that was hit, for shapes whose parts have their own (a mesh's
  // texture_list, a blob's component textures; attributes.part_materials says so): up to
  // `capacity` materials with weights summing to 1 (a triangle with a texture per vertex: its
  // barycentric coordinates; a blob: its components' shares of the field, Blob's comment).
  struct PartMaterials {
    static constexpr int capacity = 8;
    std::uint32_t material[capacity] = {};
    double weight[capacity] = {1};
    int count = 0;
  };
  virtual PartMaterials part_materials(const Ray& /*ray*/, const Hit& /*hit*/) const {
    PartMaterials m;
    m.material[0] = attributes.material;
    m.count = 1;
    return m;
  }

  ObjectAttributes attributes;
  // How far from a ray's start (in world units, along the ray) the surface can be hit,
  // squared: POV-Ray 3.7 drops the crossings of most of its primitives beyond
  // pov_max_distance, and of some (box, poly, height_field, isosurface, …) none (∞).
  // intersect() and spans() ignore it; the queries that see the scene as POV-Ray does apply
  // it through beyond_reach(). Set by the scene builder, per kind of primitive.
  double reach_squared = std::numeric_limits<double>::infinity();
};

// POV-Ray 3.7's maximum intersection distance (measured: a unit sphere is hit from
// 1e7 − ε and missed from 1e7, a plane still hit at exactly 1e7).
constexpr double pov_max_distance = 1e7;
// The reach of primitives that POV-Ray still hits at exactly pov_max_distance (planes,
// triangles, meshes, polygons): `t < reach` keeps t = 1e7.
inline const double pov_max_distance_inclusive = std::nextafter(pov_max_distance, 2 * pov_max_distance);

// Whether the crossing at `t` lies at or beyond the reach (squared) from the ray's start:
// compared squared, so a query pays no square root, and only for the hits it finds.
inline bool beyond_reach(double reach_squared, const Ray& ray, double t) {
  return t * t * length_squared(ray.direction) >= reach_squared;
}

// shape.intersect(ray, t_min, t_max) without the crossings that lie beyond the reach of the
// primitive they belong to. A composite shape's hit names its primitive; one beyond that
// primitive's reach is dropped and the search goes on past it (POV-Ray drops the
// primitive's far roots and keeps its operands' nearer ones, so a box behind a far sphere in
// a union still shows). The nearest crossing of the shape itself beyond its own reach ends
// the search: every later one is farther still.
inline std::optional<Hit> intersect_within_reach(const Shape& shape, const Ray& ray, double t_min, double t_max) {
  std::optional<Hit> hit = shape.intersect(ray, t_min, t_max);
  while (hit && beyond_reach(hit->shape->reach_squared, ray, hit->t)) [[unlikely]] {
    if (hit->shape == &shape || beyond_reach(shape.reach_squared, ray, hit->t)) return std::nullopt;
    hit = shape.intersect(ray, hit->t, t_max);
  }
  return hit;
}

// The outward normal of the solid whose hit this is: hit.shape's normal, flipped if hit.flip.
inline Vec3 surface_normal(const Ray& ray, const Hit& hit) {
  const Vec3 n = hit.shape->normal(ray, hit);
  return hit.flip ? -n : n;
}

// Whether the ray meets the surface at the hit from its inside (travelling along the
// outside normal): where POV-Ray shows an object's interior_texture. The CSG flip of a
// subtracted part counts, as it does for the normal.
inline bool seen_from_inside(const Ray& ray, const Hit& hit) {
  const double along = dot(hit.shape->outside_normal(ray, hit), ray.direction);
  return hit.flip ? along < 0 : along > 0;
}

// The nearest end of one solid span [enter, exit] that lies on a surface of `shape` (ends with
// a negative part, such as an open cylinder's missing cap, bound the solid but are not
// surfaces) with t in (t_min, t_max). For primitives whose solid is a single span per ray.
inline std::optional<Hit> nearest_surface_end(const Shape* shape, const SpanEnd& enter, const SpanEnd& exit,
                                              double t_min, double t_max) {
  for (const SpanEnd* e : {&enter, &exit})
    if (e->part >= 0 && e->t > t_min && e->t < t_max) return Hit{e->t, shape, e->part};
  return std::nullopt;
}

// Base for primitives defined in a canonical object space (unit sphere, plane) and placed
// by an affine transform. Rays go into object space with their direction unnormalised,
// so the object-space t equals the world-space t; normals come back by the inverse
// transpose. `inverted` (POV-Ray's `inverse`) swaps inside and outside.
class TransformedShape : public Shape {
 public:
  TransformedShape(const Transform& world_from_object, bool inverted)
      : world_from_object_(world_from_object), inverted_(inverted) {}

  // Overridden only by shapes that compute exactly these operations more cheaply.
  Vec3 normal(const Ray& ray, const Hit& hit) const override {
    const Vec3 n = world_from_object_.normal(object_normal(object_ray(ray).at(hit.t), hit.part));
    return normalize(inverted_ ? -n : n);
  }
  bool inside(const Vec3& p) const final { return object_inside(world_from_object_.inverse_point(p)) != inverted_; }
  void spans(const Ray& ray, SpanList& out) const override;
  // uv lives in object space: the object-space hit point's object_uv(), else Shape's fallback.
  Vec3 uv_point(const Ray& ray, const Hit& hit) const override {
    Vec3 uv{0, 0, 0};
    if (object_uv(object_ray(ray).at(hit.t), hit.part, uv)) return uv;
    return Shape::uv_point(ray, hit);
  }

  const Transform& world_from_object() const { return world_from_object_; }
  bool inverted() const { return inverted_; }

 protected:
  Ray object_ray(const Ray& ray) const { return world_from_object_.inverse_ray(ray); }
  // The object-space gradient of f at p (not necessarily unit), outward.
  virtual Vec3 object_normal(const Vec3& p, std::int32_t part) const = 0;
  virtual bool object_inside(const Vec3& p) const = 0;
  // Spans of the solid before inversion, in object space (t is shared with world space).
  virtual void object_spans(const Ray& object_ray, SpanList& out) const = 0;
  // The surface coordinates (u, v, 0) at the object-space point p of part `part`, for shapes
  // that POV-Ray 3.7 uv-maps; false for the others.
  virtual bool object_uv(const Vec3& /*p*/, std::int32_t /*part*/, Vec3& /*uv*/) const { return false; }

 private:
  Transform world_from_object_;
  bool inverted_;
};

}  // namespace solidray
