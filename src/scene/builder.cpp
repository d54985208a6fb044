#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <set>

#include "core/error.hpp"
#include <fmt/format.h>

#include "geometry/bicubic_patch.hpp"
#include "geometry/nurbs_patch.hpp"
#include "geometry/box.hpp"
#include "geometry/bounded.hpp"
#include "geometry/clipped.hpp"
#include "geometry/cone.hpp"
#include "geometry/csg.hpp"
#include "geometry/cylinder.hpp"
#include "geometry/disc.hpp"
#include "geometry/mesh.hpp"
#include "geometry/plane.hpp"
#include "geometry/poly.hpp"
#include "geometry/quadric.hpp"
#include "geometry/sphere.hpp"
#include "geometry/superellipsoid.hpp"
#include "geometry/blob.hpp"
#include "geometry/isosurface.hpp"
#include "geometry/julia_fractal.hpp"
#include "geometry/lathe.hpp"
#include "geometry/height_field.hpp"
#include "geometry/polygon.hpp"
#include "geometry/prism.hpp"
#include "geometry/text.hpp"
#include "geometry/lemon.hpp"
#include "geometry/ovus.hpp"
#include "geometry/sor.hpp"
#include "geometry/sphere_sweep.hpp"
#include "geometry/torus.hpp"
#include "geometry/triangle.hpp"
#include "scene/photon_target_flag.hpp"
#include "scene/pov_reach.hpp"
#include "scene/scene.hpp"

namespace solidray {

double OutputEncoding::encode(double v) const {
  if (!gamma_correct) return v;
  const double linear = working_gamma == 1.0 ? v : std::pow(v, working_gamma);
  if (file_gamma > 0) return std::pow(linear, 1.0 / file_gamma);
  // The sRGB transfer function (POV-Ray 3.7's default File_Gamma).
  return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

namespace {

// Overloaded lambdas for std::visit over PrimitiveDesc.
template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
// (Spelled out: clang 14, which builds the fuzzer, does not deduce aggregates' arguments.)
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

// Whether POV-Ray 3.7 keeps an object's bounded_by (its default Remove_Bounds on). It
// drops the bound of every other object with "Unnecessary bounding object removed", also
// where the bound is smaller than the object and would cut it: measured on 26 kinds of
// object bounded by a box that halves them — spheres, boxes, planes, quadrics, isosurfaces,
// blobs, meshes, julia fractals, patches … are drawn whole; unions, merges,
// intersections, differences (also through object { }), text and polys are cut.
bool keeps_bounds(const PrimitiveDesc& primitive) {
  return std::holds_alternative<CsgDesc>(primitive) || std::holds_alternative<TextDesc>(primitive) ||
         std::holds_alternative<PolyDesc>(primitive);
}

// Builds the shapes of a scene description, depth first. Each object's transform and
// texture are relative to its parent; `parent_world` maps the parent's space to the world.
// A child without a texture takes its nearest textured ancestor's, already in world space.
class ShapeBuilder {
 public:
  explicit ShapeBuilder(Scene& scene) : scene_(scene) {}
  std::set<const MeshData*> warned_meshes_;  // one degenerate-triangle warning per shared mesh
  bool warned_hidden_part_ = false;           // no_image / no_reflection inside CSG: one warning
  int depth_ = 0;                              // of the object being built (build())

  // A texture in world space that objects use, and an id for it (none: the default texture).
  struct TextureRef {
    static constexpr std::uint32_t none = ~std::uint32_t(0);
    const Texture* texture = nullptr;
    std::uint32_t id = none;
  };

  // `interior`: the parent's interior index, or none for a top-level object.
  std::unique_ptr<Shape> build(const ObjectDesc& object, const Transform& parent_world, TextureRef inherited,
                               bool no_shadow, std::optional<std::uint32_t> interior = std::nullopt) {
    const Transform world = object.world_from_object.then(parent_world);
    struct Depth {
      int& d;
      explicit Depth(int& depth) : d(++depth) {}
      ~Depth() { --d; }
    } depth(depth_);  // 1 for a top-level object; its parts, clips and bounds are deeper
    const std::size_t transmitting_before = transmitting_uses_;
    const std::optional<std::uint32_t> parent_interior = interior_;
    const bool parent_hollow = hollow_;
    hollow_ = hollow_ || object.hollow;  // a CSG's children are hollow with it
    const bool parent_no_radiosity = no_radiosity_;
    no_radiosity_ = no_radiosity_ || object.no_radiosity;
    const std::optional<ObjectPhotons> parent_photons = photons_;
    if (object.photons) photons_ = object.photons;
    const std::uint32_t parent_target = photon_target_;
    if (object.photons && object.photons->target) photon_target_ = scene_.photon_target_ids++;
    const bool parent_double_illuminate = double_illuminate_;
    double_illuminate_ = double_illuminate_ || object.double_illuminate;
    // An object's own interior, else its parent's; every top-level object has one of its
    // own, so that a ray's ior stack can tell the objects apart.
    if (object.interior || !interior) {
      if (object.interior && !(object.interior->ior > 0))
        throw InputError(object.loc, "interior ior must be positive");
      scene_.interiors.push_back(object.interior.value_or(Interior{}));
      transform_media(scene_.interiors.back().media, parent_world);  // like the texture, below
      scene_.interior_hollow.push_back(hollow_);
      scene_.any_dispersion |= scene_.interiors.back().disperses();
      if (!scene_.interiors.back().media.empty()) {
        if (hollow_)
          scene_.any_media = true;
        else
          scene_.warnings.push_back(format_diagnostic(object.loc, "warning",
                                                      "media in an object that is not hollow does not show (as in "
                                                      "POV-Ray); write `hollow` in the object to see it"));
      }
      interior_ = static_cast<std::uint32_t>(scene_.interiors.size() - 1);
    } else {
      interior_ = interior;
    }
    // The object's own texture in world space lives here while its primitives are built
    // (their materials copy it); its id, never reused, keys the materials made from it.
    std::optional<Texture> own;
    TextureRef texture = inherited;
    if (object.texture) {
      own = *object.texture;
      own->move_with_object(parent_world);
      texture = {&*own, next_texture_id_++};
    }
    // The interior_texture is inherited on its own, as the texture is (a CSG's children
    // without one show their parent's).
    const TextureRef parent_inside = inside_texture_;
    std::optional<Texture> own_inside;
    if (object.interior_texture) {
      own_inside = *object.interior_texture;
      own_inside->move_with_object(parent_world);
      inside_texture_ = {&*own_inside, next_texture_id_++};
    }
    // no_shadow inside CSG, as POV-Ray 3.7 renders it: a union's no_shadow part (at any depth
    // of unions) casts no shadow while the rest of the union does; the parts of a merge,
    // intersection or difference, and the unions inside those, cast the whole object's
    // shadow whatever they say (parts_shadow_as_whole_).
    const bool shadowless_part = object.no_shadow && !no_shadow && !parts_shadow_as_whole_ && interior.has_value();
    no_shadow = no_shadow || (object.no_shadow && !parts_shadow_as_whole_);
    std::unique_ptr<Shape> shape;
    ancestors_.push_back(&object);
    try {
      shape = build_primitive(object, world, texture, no_shadow);
    } catch (const InputError& e) {
      if (e.loc().valid()) throw;
      throw InputError(object.loc, e.what());  // a shape's own check: report it at the object
    }
    ancestors_.pop_back();
    if (!object.clipped_by.empty()) {
      std::vector<std::unique_ptr<Shape>> clips;
      for (const ObjectDesc& clip : object.clipped_by)
        clips.push_back(build(clip, world, texture, no_shadow, interior_));
      shape = std::make_unique<Clipped>(std::move(shape), std::move(clips));
    }
    if (!object.bounded_by.empty()) shape = bound(std::move(shape), object, world, texture, no_shadow);
    shape->attributes.casts_shadow = !no_shadow;
    shape->attributes.seen_by_radiosity = !no_radiosity_;
    shape->attributes.photons = photon_flags_of(photons_, no_shadow);
    shape->attributes.photon_target = photon_target_;
    if (object.photons && object.photons->target) {
      // Photons are shot at the sphere around the object's world box (an infinite object's
      // cannot be aimed at: warned, not a target).
      const Bounds3 b = shape->bounds();
      if (b.is_finite())
        scene_.photon_targets.push_back({(b.lo + b.hi) * 0.5, 0.5 * length(b.hi - b.lo),
                                         object.photons->spacing_multiplier, photon_target_,
                                         scene_.photon_target_ids - 1});
      else
        scene_.warnings.push_back(format_diagnostic(object.loc, "warning",
                                                    "photons are not shot at an infinite object; it is no photon target"));
    }
    shape->attributes.double_illuminate = double_illuminate_;
    shape->attributes.light_groups = object.light_groups;
    shape->attributes.global_lights = object.global_lights;
    if (!interior) {
      shape->attributes.hidden_from = object.hidden_from;  // a top-level object: its own Embree geometry
    } else if (object.hidden_from != 0 && !warned_hidden_part_) {
      warned_hidden_part_ = true;
      scene_.warnings.push_back(format_diagnostic(
          object.loc, "warning",
          "no_image and no_reflection on a part of a CSG object are not supported yet (on a whole object they "
          "are); ignored"));
    }
    // The unions around a shadowless part let light through where the part stands: their
    // shadow rays take the crossing walk (the renderer's transmitted_light), which skips it.
    if (shadowless_part) {
      ++transmitting_uses_;
      scene_.shadowless_parts = true;
    }
    // Some primitive below this object has a material that may let light through.
    if (transmitting_uses_ > transmitting_before) shape->attributes.transmits_light = true;
    interior_ = parent_interior;
    inside_texture_ = parent_inside;
    hollow_ = parent_hollow;
    no_radiosity_ = parent_no_radiosity;
    photons_ = parent_photons;
    photon_target_ = parent_target;
    double_illuminate_ = parent_double_illuminate;
    return shape;
  }

 // Whether a top-level object's bound culls the rays that miss its box: POV-Ray's automatic
  // bounding, which does that, is used in scenes of two objects or more (measured: a ball
  // bounded by a smaller box is whole alone, beside a light; cut to the box's outline beside
  // another ball, a union or a plane). A bounded part of a CSG object is culled so always
  // (a union's part also when the union is alone, an intersection's part too).
  bool box_culling = false;

 private:
  // bounded_by on a built shape (Bounded): the exact test where POV-Ray keeps the bound, the
  // box test on a part, and on a top-level object when box_culling; the shape itself when
  // neither applies.
  std::unique_ptr<Shape> bound(std::unique_ptr<Shape> shape, const ObjectDesc& object, const Transform& world,
                               TextureRef texture, bool no_shadow) {
    std::vector<std::unique_ptr<Shape>> bounds;
    for (const ObjectDesc& b : object.bounded_by) bounds.push_back(build(b, world, texture, no_shadow, interior_));
    std::optional<Bounds3> box;
    if (box_culling || depth_ > 1) {
      // The bounds' common box, which POV-Ray makes the object's box, also where it is larger
      // than the object's own in some direction (measured: a ball bounded by a box longer
      // than the ball along z shows the outline of the whole box).
      Bounds3 b = Bounds3::infinite();
      for (const auto& bound : bounds) {
        const Bounds3 c = bound->bounds();
        b = {max(b.lo, c.lo), min(b.hi, c.hi)};
      }
      if (!b.is_infinite()) box = b.empty() ? Bounds3{} : b;
    }
    // A union POV-Ray splits among the scene's objects loses its bound: measured, a union of
    // two balls bounded by a box that halves them is cut alone, whole beside another object
    // (POV-Ray warns "CSG union unnecessarily bounded"), and cut again with split_union off
    // or with an infinite child (a plane), which keep it whole for the automatic bounding.
    if (const auto* u = std::get_if<CsgDesc>(&object.primitive);
        u && box_culling && depth_ == 1 && u->kind == CsgDesc::Kind::union_ && !u->light_group && u->split_union &&
        shape->bounds().is_finite())
      return shape;
    if (!keeps_bounds(object.primitive)) bounds.clear();
    if (bounds.empty() && !box) return shape;
    return std::make_unique<Bounded>(std::move(shape), std::move(bounds), box);
  }

  std::unique_ptr<Shape> build_primitive(const ObjectDesc& object, const Transform& world, TextureRef texture,
                                         bool no_shadow) {
    const bool inv = object.inverse;
    auto primitive = [&](std::unique_ptr<Shape> shape) {
      // The primitive carries the material: a hit reports the primitive, even inside CSG.
      shape->attributes.material = material(texture);
      shape->attributes.light_groups = object.light_groups;
      shape->attributes.global_lights = object.global_lights;
      shape->attributes.double_illuminate = double_illuminate_;  // also under a clipped_by wrapper
      shape->attributes.photon_target = photon_target_;
      const double reach = pov_reach(object.primitive);
      shape->reach_squared = reach * reach;
      return shape;
    };
    auto positive = [&](double v, const char* what) {
      if (!(v > 0)) throw InputError(object.loc, fmt::format("{} must be positive", what));
    };
    return std::visit(
        Overloaded{
            [&](const SphereDesc& s) {
              positive(s.radius, "sphere radius");
              return primitive(std::make_unique<Sphere>(s.centre, s.radius, world, inv));
            },
            [&](const PlaneDesc& p) {
              if (length_squared(p.normal) == 0) throw InputError(object.loc, "plane normal must not be zero");
              return primitive(std::make_unique<Plane>(p.normal, p.distance, world, inv));
            },
            [&](const BoxDesc& b) { return primitive(std::make_unique<Box>(b.corner1, b.corner2, world, inv)); },
            [&](const CylinderDesc& c) {
              positive(c.radius, "cylinder radius");
              if (c.base == c.cap) throw InputError(object.loc, "cylinder base and cap points are the same");
              return primitive(std::make_unique<Cylinder>(c.base, c.cap, c.radius, c.open, world, inv));
            },
            [&](const ConeDesc& c) {
              if (c.base == c.cap) throw InputError(object.loc, "cone base and cap points are the same");
              if (c.base_radius < 0 || c.cap_radius < 0 || (c.base_radius == 0 && c.cap_radius == 0))
                throw InputError(object.loc, "cone radii must not be negative, nor both zero");
              return primitive(std::make_unique<Cone>(c.base, c.base_radius, c.cap, c.cap_radius, c.open, world, inv));
            },
            [&](const DiscDesc& d) {
              positive(d.radius, "disc radius");
              if (length_squared(d.normal) == 0) throw InputError(object.loc, "disc normal must not be zero");
              return primitive(std::make_unique<Disc>(d.centre, d.normal, d.radius, d.hole_radius, world, inv));
            },
            [&](const QuadricDesc& q) {
              Matrix4 m;
              for (int r = 0; r < 4; ++r)
                for (int c = 0; c < 4; ++c) m.m[r][c] = q.q[4 * r + c];
              return primitive(std::make_unique<Quadric>(m, world, inv));
            },
            [&](const TorusDesc& t) {
              positive(t.major, "torus major radius");
              positive(t.minor, "torus minor radius");
              return primitive(std::make_unique<Torus>(t.major, t.minor, t.sturm, world, inv));
            },
            [&](const SuperellipsoidDesc& s) {
              return primitive(std::make_unique<Superellipsoid>(s.e, s.n, world, inv));
            },
            [&](const BlobDesc& b) -> std::unique_ptr<Shape> {
              if (b.components.empty()) throw InputError(object.loc, "a blob needs at least one component");
              std::unique_ptr<Blob> blob;
              try {
                blob = std::make_unique<Blob>(b.components, b.threshold, b.sturm, world, inv);
              } catch (const InputError& e) {
                throw InputError(object.loc, e.what());
              }
              if (!b.textures.empty()) {
                // Components with textures of their own: each a material, in world space as
                // the blob's texture is; the others show the blob's (Blob::own_material).
                std::vector<std::uint32_t> materials(b.components.size(), Blob::own_material);
                for (std::size_t k = 0; k < b.textures.size(); ++k) {
                  if (!b.textures[k]) continue;
                  Texture placed = *b.textures[k];
                  placed.move_with_object(world);
                  materials[k] = material({&placed, next_texture_id_++});
                }
                blob->set_component_materials(std::move(materials));
                blob->attributes.part_materials = true;
                scene_.uv_or_part_materials = true;
              }
              return primitive(std::move(blob));
            },
            [&](const LatheDesc& d) { return primitive(std::make_unique<Lathe>(d.segments, world, inv)); },
            [&](const PrismDesc& d) -> std::unique_ptr<Shape> {
              try {
                return primitive(std::make_unique<Prism>(d.segments, d.height1, d.height2, d.conic, d.open, world, inv));
              } catch (const InputError& e) {
                throw InputError(object.loc, e.what());
              }
            },
            [&](const TextDesc& d) -> std::unique_ptr<Shape> {
              try {
                return primitive(std::make_unique<Text>(d.glyphs, d.thickness, world, inv));
              } catch (const InputError& e) {
                throw InputError(object.loc, e.what());
              }
            },
            [&](const SorDesc& d) -> std::unique_ptr<Shape> {
              try {
                return primitive(std::make_unique<Sor>(d.points, d.open, d.sturm, world, inv));
              } catch (const InputError& e) {
                throw InputError(object.loc, e.what());
              }
            },
            [&](const LemonDesc& d) -> std::unique_ptr<Shape> {
              try {
                auto lemon = std::make_unique<Lemon>(d.base, d.base_radius, d.cap, d.cap_radius, d.inner_radius,
                                                     d.open, world, inv);
                // POV-Ray 3.7.1's rule: too small an inner radius is replaced by the smallest, with a warning.
                if (lemon->used_minimal_radius())
                  scene_.warnings.push_back(format_diagnostic(
                      object.loc, "warning",
                      fmt::format("the lemon's inner radius {:g} is too small; its smallest value {:.6g} is used",
                                  d.inner_radius, lemon->inner_radius())));
                return primitive(std::move(lemon));
              } catch (const InputError& e) {
                throw InputError(object.loc, e.what());
              }
            },
            [&](const OvusDesc& d) {
              positive(d.bottom_radius, "ovus bottom radius");
              positive(d.top_radius, "ovus top radius");
              return primitive(std::make_unique<Ovus>(d.bottom_radius, d.top_radius, world, inv));
            },
            [&](const SphereSweepDesc& d) -> std::unique_ptr<Shape> {
              try {
                return primitive(std::make_unique<SphereSweep>(d.kind, d.spheres, world, inv));
              } catch (const InputError& e) {
                throw InputError(object.loc, e.what());
              }
            },
            [&](const IsosurfaceDesc& i) { return primitive(std::make_unique<Isosurface>(i.settings, world, inv)); },
            [&](const JuliaFractalDesc& j) -> std::unique_ptr<Shape> {
              try {
                return primitive(std::make_unique<JuliaFractal>(j.settings, world, inv));
              } catch (const std::invalid_argument& e) {
                throw InputError(object.loc, e.what());
              }
            },
            [&](const PolyDesc& p) { return primitive(std::make_unique<Poly>(p.order, p.coefficients, p.sturm, world, inv)); },
            [&](const PolygonDesc& d) -> std::unique_ptr<Shape> {
              std::unique_ptr<Polygon> polygon;
              try {
                polygon = std::make_unique<Polygon>(d.loops, world, inv);
              } catch (const InputError& e) {
                throw InputError(object.loc, e.what());
              }
              if (polygon->degenerate())
                scene_.warnings.push_back(format_diagnostic(
                    object.loc, "warning", "degenerate polygon (its points lie on one line): it is never seen"));
              return primitive(std::move(polygon));
            },
            [&](const HeightFieldDesc& h) -> std::unique_ptr<Shape> {
              if (!h.data) throw InputError(object.loc, "a height_field needs its samples");
              return primitive(std::make_unique<HeightField>(h.data, world, inv));
            },
            [&](const TriangleDesc& t) {
              auto triangle = make_triangle(t, world, inv);
              if (!t.smooth) static_cast<Triangle&>(*triangle).set_outside(pov_outside(t, object));
              if (const auto& tri = static_cast<const Triangle&>(*triangle); tri.degenerate())
                scene_.warnings.push_back(format_diagnostic(
                    object.loc, "warning",
                    tri.unoriented_normals()
                        ? "degenerate smooth_triangle (its vertex normals do not all point to one side of it): it is never seen"
                        : "degenerate triangle (its corners lie on one line): it is never seen"));
              return primitive(std::move(triangle));
            },
            [&](const CopyOnWrite<BicubicPatchDesc>& b) {
              auto patch = std::make_unique<BicubicPatch>(b->points, world, inv);
              patch->set_uv_corners(b->uv_corners);
              return primitive(std::move(patch));
            },
            [&](const CopyOnWrite<ParametricDesc>& p) {
              return primitive(std::make_unique<Parametric>(p->settings, world, inv));
            },
            [&](const NurbsPatchDesc& n) { return primitive(std::make_unique<NurbsPatch>(n.surface, world, inv)); },
            [&](const MeshDesc& m) -> std::unique_ptr<Shape> {
              // The buffers are shared with every other object made from the same declared
              // mesh; the accel layer draws it as native Embree triangles, one instance each.
              if (!m.data || m.data->triangle_count() == 0)
                throw InputError(object.loc, "a mesh needs at least one triangle");
              if (m.degenerate > 0 && warned_meshes_.insert(m.data.get()).second)
                scene_.warnings.push_back(format_diagnostic(
                    object.loc, "warning", fmt::format("{} degenerate triangle(s) of this mesh dropped", m.degenerate)));
              auto mesh = std::make_unique<Mesh>(m.data, world, inv);
              if (m.textures && !m.data->texture_indices.empty()) {
                // texture_list (or the textures of single triangles): each entry is a
                // material of its own, in world space as the object's texture is.
                std::vector<std::uint32_t> materials;
                for (const Texture& entry : *m.textures) {
                  Texture placed = entry;
                  placed.move_with_object(world);
                  materials.push_back(material({&placed, next_texture_id_++}));
                }
                mesh->set_texture_materials(std::move(materials));
                mesh->attributes.part_materials = true;
                scene_.uv_or_part_materials = true;
              }
              auto shape = primitive(std::move(mesh));
              return shape;
            },
            [&](const CsgDesc& c) -> std::unique_ptr<Shape> {
              if (c.children.empty()) throw InputError(object.loc, "a CSG object needs at least one object inside");
              std::vector<std::unique_ptr<Shape>> children;
              const bool parent_as_whole = parts_shadow_as_whole_;
              parts_shadow_as_whole_ = parts_shadow_as_whole_ || c.kind != CsgDesc::Kind::union_;
              for (const ObjectDesc& child : c.children)
                children.push_back(build(child, world, texture, no_shadow, interior_));
              parts_shadow_as_whole_ = parent_as_whole;
              auto csg = std::make_unique<Csg>(csg_operation(c.kind), std::move(children), inv);
              if (csg->bounds().empty())
                scene_.warnings.push_back(format_diagnostic(
                    object.loc, "warning", "this intersection is empty: the bounding boxes of its objects do not overlap"));
              return csg;
            },
        },
        object.primitive);
  }

  // A lone flat triangle's outside in world space (TriangleDesc::outside): its own
  // transformations are in t.outside already; each CSG object around it that has
  // transformations of its own counts as one more step (its transformations composed, a
  // difference from POV-Ray only where they mirror and then move it: pov_triangle_outside_after
  // re-orders the corners between steps). Zero while nothing transformed it.
  Vec3 pov_outside(const TriangleDesc& t, const ObjectDesc& object) const {
    Vec3 outside = t.outside;
    Transform to_here = object.world_from_object;  // object space to the current level's space
    for (std::size_t i = ancestors_.size() - 1; i-- > 0;) {
      const ObjectDesc& parent = *ancestors_[i];
      if (parent.transformed)
        outside = pov_triangle_outside_after(to_here.point(t.a), to_here.point(t.b), to_here.point(t.c),
                                             parent.world_from_object);
      else if (outside != Vec3(0, 0, 0))
        outside = parent.world_from_object.normal(outside);  // (an identity)
      to_here = to_here.then(parent.world_from_object);
    }
    return outside;
  }

  static std::unique_ptr<Shape> make_triangle(const TriangleDesc& t, const Transform& world, bool inv) {
    if (t.smooth) return std::make_unique<Triangle>(t.a, t.na, t.b, t.nb, t.c, t.nc, world, inv);
    return std::make_unique<Triangle>(t.a, t.b, t.c, world, inv);
  }

  static CsgOperation csg_operation(CsgDesc::Kind kind) {
    switch (kind) {
      case CsgDesc::Kind::union_: return CsgOperation::union_;
      case CsgDesc::Kind::merge: return CsgOperation::merge;
      case CsgDesc::Kind::intersection: return CsgOperation::intersection;
      case CsgDesc::Kind::difference: return CsgOperation::difference;
    }
    return CsgOperation::union_;
  }

  // The material of a primitive with this texture (and the current interior_texture) inside
  // the current interior: one per (texture, interior_texture, interior), so that the 300
  // dimples of a golf ball, which inherit the ball's texture, share one (1.2 KB each, and
  // their page faults, were most of a build). An interior_texture is a material of its own
  // that material_inside points to.
  std::uint32_t material(TextureRef texture) {
    const std::tuple key{texture.id, inside_texture_.id, interior_.value_or(0)};
    auto [it, added] = materials_by_texture_.try_emplace(key, 0);
    if (added) {
      it->second = add_material(texture.texture ? *texture.texture : Texture{});
      if (inside_texture_.texture) {
        const std::uint32_t inside = add_material(*inside_texture_.texture);
        scene_.material_inside[it->second] = inside;
        scene_.interior_textures = scene_.uv_or_part_materials = true;
      }
    }
    const std::uint32_t inside = scene_.material_inside[it->second];
    if (scene_.materials[it->second].pigment.can_transmit() || scene_.materials[inside].pigment.can_transmit())
      ++transmitting_uses_;
    return it->second;
  }
  // A subsurface finish on the texture or any texture_map / checker entry below it.
  static bool has_subsurface(const Texture& texture) {
    if (texture.finish.subsurface) return true;
    return std::any_of(texture.map_textures.begin(), texture.map_textures.end(), has_subsurface);
  }
  std::uint32_t add_material(const Texture& texture) {
    const auto index = static_cast<std::uint32_t>(scene_.materials.size());
    scene_.materials.push_back(texture);
    settle_layer_finishes(scene_.materials.back());
    scene_.material_interior.push_back(interior_.value_or(0));
    scene_.material_inside.push_back(index);
    if (texture.pigment.can_transmit()) scene_.any_transparent = true;
    if (has_subsurface(texture)) scene_.any_subsurface = true;
    if (uses_uv_mapping(texture)) scene_.uv_mapping = scene_.uv_or_part_materials = true;
    return index;
  }

  Scene& scene_;
  std::uint32_t next_texture_id_ = 0;
  std::map<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>, std::uint32_t> materials_by_texture_;
  std::vector<const ObjectDesc*> ancestors_;  // the object being built and those around it, outermost first
  TextureRef inside_texture_;  // the interior_texture of the object being built (or inherited)
  std::size_t transmitting_uses_ = 0;  // materials handed out that may let light through
  std::optional<std::uint32_t> interior_;  // the interior of the object being built
  bool hollow_ = false;                    // the object being built, or an ancestor, is hollow
  // The photon flags of a shape: its (or its nearest ancestor's) photons block; no_shadow
  // objects let photons pass unless the block says pass_through off (POV-Ray's rule).
  static std::uint8_t photon_flags_of(const std::optional<ObjectPhotons>& p, bool no_shadow) {
    namespace f = photon_flags;
    if (!p) return no_shadow ? f::collect | f::pass_through : f::default_flags;
    std::uint8_t flags = 0;
    if (p->collect) flags |= f::collect;
    if (p->reflection) flags |= f::reflection;
    if (p->refraction) flags |= f::refraction;
    if (p->pass_through.value_or(no_shadow)) flags |= f::pass_through;
    if (p->target) flags |= f::target;
    return flags;
  }
  std::uint32_t photon_target_ = ObjectAttributes::no_photon_target;  // the innermost target being built
  std::optional<ObjectPhotons> photons_;  // the photons block of the object being built, or an ancestor's
  bool double_illuminate_ = false;          // the object being built, or an ancestor, is double_illuminate
  bool no_radiosity_ = false;              // the object being built, or an ancestor, is no_radiosity
  bool parts_shadow_as_whole_ = false;     // inside a merge, intersection or difference (see build)
};

OutputEncoding output_encoding(const SceneDescription& desc, std::vector<std::string>& warnings) {
  // POV-Ray 3.7: assumed_gamma G means a film value v stands for v^G, written sRGB-encoded.
  // Without it, a 3.7 scene assumes 1.0 (and POV-Ray warns); an older scene writes linear values.
  if (desc.assumed_gamma) return {true, *desc.assumed_gamma};
  if (desc.language_version >= 3.7) {
    warnings.push_back(format_diagnostic({}, "warning", "assumed_gamma not given; 1.0 assumed as POV-Ray 3.7 does"));
    return {true, 1.0};
  }
  return {false, 1.0};
}

Light build_light(const LightDesc& l) {
  constexpr double degrees = 3.14159265358979323846 / 180;
  Light light;
  light.position = l.position;
  light.color = l.color;
  light.shadowless = l.shadowless;
  light.light_group = l.light_group;
  light.media_interaction = l.media_interaction;
  light.media_attenuation = l.media_attenuation;
  light.photon_reflection = l.photon_reflection;
  light.photon_refraction = l.photon_refraction;
  light.kind = l.kind;
  if (l.kind != LightKind::point) {
    if (length_squared(l.point_at - l.position) == 0)
      throw InputError(l.loc, "light point_at is the same point as its position");
    light.axis = normalize(l.point_at - l.position);
    light.point_at = l.point_at;
  }
  light.cos_radius = std::cos(l.radius * degrees);
  light.cos_falloff = std::cos(l.falloff * degrees);
  light.tightness = l.tightness;
  light.beam_radius = l.radius;
  light.beam_falloff = l.falloff;
  light.fade_distance = l.fade_distance;
  light.fade_power = l.fade_power;
  if (l.area) {
    const AreaLightDesc& a = *l.area;
    if (a.size1 < 1 || a.size2 < 1) throw InputError(l.loc, "area_light sample counts must be at least 1");
    light.area_axis1 = a.axis1;
    light.area_axis2 = a.axis2;
    light.size1 = a.size1;
    light.size2 = a.size2;
    light.adaptive = a.adaptive;
    light.jitter = a.jitter;
    // POV-Ray 3.7 makes an oriented area light circular and sizes both of its turned axes
    // by the first ("Orient can only be used with circular area lights", "Only the length
    // of the first axis will be used"; its renders agree).
    light.circular = a.circular || a.orient;
    light.orient = a.orient;
    light.area_illumination = l.area_illumination && light.is_area();
  }
  return light;
}

// The scene's fogs, after its shapes and camera. POV-Ray shows no fog at all when the
// camera is inside a non-hollow object (a ray inside such an object is not fogged, and
// every ray starts at the camera): then the fogs are dropped, with a warning, as solidray
// does not follow the rays out of that object.
void build_fogs(const SceneDescription& desc, Scene& scene) {
  if (desc.fogs.empty()) return;
  if (scene.camera_in_solid) {
    scene.warnings.push_back(format_diagnostic(*scene.camera_in_solid, "warning",
                                               "the camera is inside this object, which is not hollow: fog does not "
                                               "show (as in POV-Ray); write `hollow` in the object to see it"));
    return;
  }
  for (const FogDesc& f : desc.fogs) {
    if (!(f.distance > 0)) throw InputError(f.loc, "fog distance must be positive");
    Fog fog;
    fog.ground = f.type == 2;
    fog.distance = f.distance;
    fog.colour = f.colour;
    // Only the transformations' linear part turns `up`; its length does not matter.
    const Vec3 up = f.world_from_fog.vector(f.up);
    if (!(length_squared(up) > 0)) throw InputError(f.loc, "fog up must not be the zero vector");
    fog.up = normalize(up);
    fog.offset = f.offset;
    fog.alt = f.alt;
    fog.turbulence = f.turbulence;
    fog.turb_depth = f.turb_depth;
    scene.fogs.push_back(fog);
  }
}

// The scene's rainbows, with the fogs' rule for a camera inside a non-hollow object.
void build_rainbows(const SceneDescription& desc, Scene& scene) {
  if (desc.rainbows.empty()) return;
  if (scene.camera_in_solid) {
    scene.warnings.push_back(format_diagnostic(*scene.camera_in_solid, "warning",
                                               "the camera is inside this object, which is not hollow: rainbows do not "
                                               "show (as fog does not, in POV-Ray); write `hollow` in the object to see "
                                               "them"));
    return;
  }
  for (const RainbowDesc& d : desc.rainbows) {
    Rainbow r;
    r.direction = normalize(d.direction);
    r.start = d.angle - d.width / 2;
    r.width = d.width;
    r.distance = d.distance;
    r.jitter = d.jitter;
    r.half_arc = d.arc_angle / 2;
    r.half_falloff = d.falloff_angle / 2;
    r.colours = d.colours;
    // The arc is placed by `up` taken perpendicular to the direction; a full circle needs none.
    const Vec3 up = d.up - r.direction * dot(d.up, r.direction);
    if (length_squared(up) > 1e-24 * length_squared(d.up)) {
      r.up = normalize(up);
    } else if (r.half_falloff < 180) {
      throw InputError(d.loc, "rainbow up must not be parallel to its direction when arc_angle or falloff_angle "
                              "leaves out part of the circle");
    }
    scene.rainbows.push_back(std::move(r));
  }
}

// The atmospheric media. POV-Ray computes no media at all, in objects or outside them, when
// the camera is inside a non-hollow object (as for fog, builder's build_fogs).
void build_media(const SceneDescription& desc, Scene& scene) {
  scene.atmosphere = desc.media;
  if (!scene.atmosphere.empty()) scene.any_media = true;
  if (!scene.any_media) return;
  if (scene.camera_in_solid) {
    scene.warnings.push_back(format_diagnostic(*scene.camera_in_solid, "warning",
                                               "the camera is inside this object, which is not hollow: media do not "
                                               "show (as in POV-Ray); write `hollow` in the object to see them"));
    scene.atmosphere.clear();
    scene.any_media = false;
  }
}

// The surface by which a ray from inside `shape` first leaves an interior it did not enter on
// the way (a union keeps its children's inner surfaces, so the ray may cross whole children
// first), and that interior; none if the ray leaves nothing (a half-space it runs along, or
// more than 64 crossings). Crossings are matched by interior, not by primitive: a ray may
// enter a CSG part through one primitive (a difference's cut face, a plane) and leave it
// through another (advanced/abyss.pov's submarine inside its hollow sphere of media).
std::optional<std::pair<double, std::uint32_t>> leaving_interior(const Scene& scene, const Shape& shape,
                                                                 const Ray& ray) {
  std::vector<std::uint32_t> entered;
  double t = 0;
  for (int crossings = 0; crossings < 64; ++crossings) {
    const auto hit = shape.intersect(ray, t, std::numeric_limits<double>::infinity());
    if (!hit) return std::nullopt;
    const std::uint32_t interior = scene.material_interior[hit->shape->attributes.material];
    if (!(dot(surface_normal(ray, *hit), ray.direction) > 0)) {
      entered.push_back(interior);
    } else if (const auto it = std::find(entered.begin(), entered.end(), interior); it != entered.end()) {
      entered.erase(it);
    } else {
      return std::pair{hit->t, interior};
    }
    t = std::nextafter(hit->t, std::numeric_limits<double>::infinity());
  }
  return std::nullopt;
}

// The objects the camera is inside. POV-Ray starts its camera rays inside each of them, so
// that a ray leaves the object where it meets its surface: a camera inside a hollow sphere
// of media sees the media, one under water sees the surface from below (Snell's window).
// An object's interior is that of the part a ray from the eye leaves first (a CSG's parts
// share their parent's unless they have their own), and the objects that ray leaves later
// are the outer ones (pushed first). Other camera rays leave the eye too, except for
// cameras other than perspective ones, whose rays start elsewhere: those keep the eye's
// interiors. Before the fogs and media: whether those show depends on these interiors.
void build_camera_interiors(const SceneDescription& desc, Scene& scene) {
  const Vec3 eye = scene.camera.eye;
  struct Found {
    double t;  // where the view ray leaves the object (∞: found along an axis)
    std::uint32_t interior;
    std::size_t object;
  };
  std::vector<Found> found;
  for (std::size_t i = 0; i < scene.shapes.size(); ++i) {
    const Shape& shape = *scene.shapes[i];
    if (!shape.inside(eye)) continue;
    // Along the view, or any axis where that ray never meets the surface (a half-space).
    for (const Vec3& d : {scene.camera.view, Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(1, 0, 0), Vec3(-1, 0, 0),
                          Vec3(0, 0, 1), Vec3(0, 0, -1)}) {
      if (!(length_squared(d) > 0)) continue;
      if (const auto leaving = leaving_interior(scene, shape, Ray{eye, d})) {
        found.push_back({d == scene.camera.view ? leaving->first : std::numeric_limits<double>::infinity(),
                         leaving->second, i});
        break;
      }
    }
  }
  std::stable_sort(found.begin(), found.end(), [](const Found& a, const Found& b) { return a.t > b.t; });
  for (const Found& f : found) {
    scene.camera_interiors.push_back(f.interior);
    if (!scene.interior_hollow[f.interior] && !scene.camera_in_solid) scene.camera_in_solid = desc.objects[f.object].loc;
  }
}

// Which materials and lights the plain shading path can take (Scene::plain_lighting).
void settle_plain_shading(Scene& scene) {
  scene.plain_lighting = !scene.any_light_groups && scene.adc_bailout >= 0 &&
                         std::none_of(scene.lights.begin(), scene.lights.end(),
                                      [](const Light& l) { return l.area_illumination; });
  scene.point_lights_only = std::all_of(scene.lights.begin(), scene.lights.end(), [](const Light& l) {
    return l.kind == LightKind::point && !(l.fade_power > 0) && !l.is_area() && !l.projected_through;
  });
  scene.plain_materials.resize(scene.materials.size());
  for (std::size_t m = 0; m < scene.materials.size(); ++m) {
    const Texture& t = scene.materials[m];
    const Finish& f = t.finish;
    const bool plain = t.lower_finishes.empty() && !t.mapped() && !f.reflects() && f.irid == 0 && !f.subsurface;
    const bool simple = !(f.crand > 0) && !(f.metallic > 0) && f.brilliance == 1.0;
    scene.plain_materials[m] = plain ? (simple ? Scene::plain_simple : Scene::plain) : 0;
  }
}

}  // namespace

std::unique_ptr<Shape> build_object_shape(const ObjectDesc& object) {
  Scene scratch;  // the materials the shape's primitives are given: not needed for geometry
  ShapeBuilder builder(scratch);
  return builder.build(object, Transform{}, {}, false);
}

Scene build_scene(const SceneDescription& desc) {
  Scene scene;
  scene.warnings = desc.warnings;
  CameraDesc camera = desc.camera.value_or(CameraDesc{});
  // The projections solidray draws check their angle as POV-Ray does: the spherical one's
  // two angles lie in (0, 360]; the fisheye, ultra_wide_angle and cylinder ones take any
  // angle that is not negative (a super-fisheye's 360° and more); the panoramic and omnimax
  // ones ignore it, but a negative one is an error there too (POV-Ray's "Negative viewing
  // angle"). A mesh_camera takes no angle (the parser refuses one written after it); one
  // written before it is not used.
  const bool spherical = camera.type == "spherical";
  const bool sweeps_angle = camera.type == "fisheye" || camera.type == "ultra_wide_angle" || camera.type == "cylinder";
  const bool drawn_projection = spherical || sweeps_angle || camera.type == "panoramic" || camera.type == "omnimax";
  if (spherical && camera.angle && !(*camera.angle > 0 && *camera.angle <= 360))
    throw InputError(camera.loc, "a spherical camera's angle must be above 0 and at most 360 degrees");
  if (spherical && camera.angle2 && !(*camera.angle2 > 0 && *camera.angle2 <= 360))
    throw InputError(camera.loc, "a spherical camera's vertical angle must be above 0 and at most 360 degrees");
  if (drawn_projection && !spherical && camera.angle && *camera.angle < 0)
    throw InputError(camera.loc, fmt::format("a {} camera's angle must not be negative", *camera.type));
  if (camera.type && !drawn_projection && camera.angle && !(*camera.angle > 0 && *camera.angle < 180))
    camera.angle.reset();
  if (length_squared(camera.direction) == 0) throw InputError(camera.loc, "camera direction must not be zero");
  if (camera.look_at && length_squared(*camera.look_at - camera.location) == 0)
    throw InputError(camera.loc, "camera look_at is the same point as its location");
  if (!drawn_projection && camera.angle && !(*camera.angle > 0 && *camera.angle < 180))
    throw InputError(camera.loc, "camera angle must be between 0 and 180 degrees");
  // vertical_angle (solidray's extension; POV-Ray 3.7 has no such keyword): a perspective
  // camera's vertical field of view, a spherical camera's vertical angle (as `angle H, V`'s
  // V, which wins when both are written); the other projections have no vertical angle that
  // up's length could carry, so it is ignored there with a warning.
  if (camera.vertical_angle) {
    const Projection projection = projection_of(camera);
    if (projection == Projection::perspective) {
      if (!(*camera.vertical_angle > 0 && *camera.vertical_angle < 180))
        throw InputError(camera.loc, "camera vertical_angle must be between 0 and 180 degrees");
    } else if (projection == Projection::spherical) {
      if (!(*camera.vertical_angle > 0 && *camera.vertical_angle <= 360))
        throw InputError(camera.loc, "a spherical camera's vertical_angle must be above 0 and at most 360 degrees");
    } else {
      scene.warnings.push_back(format_diagnostic(
          camera.loc, "warning",
          fmt::format("vertical_angle is used by perspective and spherical cameras only; this {} camera ignores it",
                      camera.orthographic ? "orthographic" : camera.type.value_or("perspective"))));
    }
  }
  scene.camera = camera_from_povray(camera);
  if (scene.camera.projection == Projection::mesh && camera.normal && camera.normal->active())
    scene.warnings.push_back(format_diagnostic(camera.loc, "warning", "a mesh_camera's rays are not perturbed by the "
                                                                      "camera's normal; it is ignored"));
  if (camera.bokeh && scene.camera.focal_blur.enabled && !scene.camera.focal_blur.bokeh)
    scene.warnings.push_back(format_diagnostic(camera.bokeh_loc, "warning",
                                               "the bokeh's pigment is black all over the unit square; the lens is "
                                               "the disc"));
  if (camera.aperture != 0 && camera.blur_samples_max > 0 && !scene.camera.focal_blur.enabled)
    scene.warnings.push_back(format_diagnostic(camera.loc, "warning",
                                               fmt::format("focal blur is drawn for perspective cameras only; this {} "
                                                           "camera is drawn sharp",
                                                           camera.orthographic ? "orthographic" : camera.type.value_or("perspective"))));

  for (const LightDesc& l : desc.lights) {
    scene.lights.push_back(build_light(l));
    scene.any_light_groups |= l.light_group != 0;
    // Its textures and interior do nothing (POV-Ray strips them): only its geometry is built.
    if (!l.projected_through.empty()) {
      scene.lights.back().projected_through = build_object_shape(l.projected_through.front());
      scene.any_projected_through = true;
    }
  }

  // At least one material per object (a CSG's children add theirs): reserved, because a
  // material is ~1.2 KB and growing the vector by doubling moves them all and faults in
  // twice the memory (fresh pages cost ~10 µs each on the VM measured).
  scene.shapes.reserve(desc.objects.size());
  scene.materials.reserve(desc.objects.size());
  scene.material_inside.reserve(desc.objects.size());
  scene.material_interior.reserve(desc.objects.size());
  ShapeBuilder builder(scene);
  builder.box_culling = desc.objects.size() >= 2;
  for (const ObjectDesc& object : desc.objects) {
    auto shape = builder.build(object, Transform{}, {}, false);
    (shape->bounds().is_finite() ? scene.finite_objects : scene.infinite_objects) += 1;
    scene.shapes.push_back(std::move(shape));
  }

  scene.background = desc.background;
  if (desc.sky_sphere)
    for (Pigment pigment : desc.sky_sphere->pigments) {
      pigment.world_from_pattern = pigment.world_from_pattern.then(desc.sky_sphere->world_from_sky);
      scene.sky.push_back(std::move(pigment));
    }
  // A mesh camera's rays start all over the scene (mesh_camera.hpp): they start outside
  // every object, as if the camera were nowhere inside one.
  if (scene.camera.projection != Projection::mesh) build_camera_interiors(desc, scene);
  build_fogs(desc, scene);
  build_rainbows(desc, scene);
  scene.fog_or_rainbow = !scene.fogs.empty() || !scene.rainbows.empty();
  build_media(desc, scene);
  if (!scene.atmosphere.empty() || !scene.fogs.empty())
    for (const Light& light : scene.lights) scene.attenuating_lights |= light.media_attenuation;
  scene.filtered_shadows = scene.any_transparent || scene.any_media || scene.attenuating_lights || scene.shadowless_parts;
  scene.ambient_light = desc.ambient_light;
  scene.irid_wavelength = desc.irid_wavelength;
  scene.radiosity = desc.radiosity;
  scene.photons = desc.photons;
  scene.subsurface = desc.subsurface;
  scene.max_trace_level = desc.max_trace_level;
  scene.adc_bailout = desc.adc_bailout;
  scene.language_version = desc.language_version;
  scene.encoding = output_encoding(desc, scene.warnings);
  settle_plain_shading(scene);

  std::vector<const Shape*> shapes;
  for (const auto& s : scene.shapes) shapes.push_back(s.get());
  scene.accel = std::make_unique<EmbreeScene>(std::move(shapes));
  return scene;
}

}  // namespace solidray
