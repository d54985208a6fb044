#pragma once

#include <vector>

#include "core/transform.hpp"
#include "geometry/shape.hpp"

namespace solidray {

// POV-Ray's blob: the surface where the summed field of its components equals the
// threshold T, the solid where the field is above it. A component of strength S and radius
// R adds S·(1 − d²/R²)² where its distance d is below R, nothing beyond: d is the distance
// to a sphere component's centre, or to a cylinder component's axis segment (so its ends
// are hemispheres). Negative strengths carve. Each component may be moved by transforms of
// its own (its field is then that of its untransformed self at the inverse point). Checked
// against POV-Ray's trace() on single, merged, cylindrical, scaled and negative components.
//
// Exact, as POV-Ray's: along a ray every component's field is a quartic in t on the interval
// where the ray is within its reach (a cylinder's on up to three pieces: the caps and the
// body, split where the ray crosses the planes at the axis' ends). The interval ends cut the
// ray into pieces on which the sum is one quartic; each piece's sum − T is solved (closed
// form, or Sturm sequences with `sturm`) in a variable local to the piece, with the origin
// moved to its start and the direction normalised, so the roots are O(1). The normal is
// −∇(field).
//
// Components may have textures of their own (set_component_materials). POV-Ray 3.7 then
// shades the point with each texture the point is within reach of, and blends the colours
// by the components' shares |S·(1 − d²/R²)²| of the field there (negative components count
// by their magnitude; components without a texture bring the blob's own). Measured on
// 16-bit renders of overlapping red/blue/green spheres with ambient-only finishes: the
// colour follows these weights to within 0.003 (linear), and a diffuse-only part is lit on
// its own before the blend (not one blended finish). part_materials() gives them.
class Blob final : public TransformedShape {
 public:
  struct Component {
    bool cylinder = false;
    Vec3 a{0, 0, 0};  // the centre, or the axis' first end
    Vec3 b{0, 0, 0};  // the axis' second end (cylinders)
    double radius = 1;
    double strength = 1;
    Transform placement;  // blob space from the component's own
  };

  // The threshold must be positive and every radius positive; a cylinder's ends must differ.
  Blob(std::vector<Component> components, double threshold, bool sturm, const Transform& world_from_object = {},
       bool inverted = false);

  Bounds3 bounds() const override;
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;

  // The components' materials, one per component in order: own_material for a component
  // without a texture of its own (it shows attributes.material, the blob's). The builder sets
  // them together with attributes.part_materials.
  static constexpr std::uint32_t own_material = ~std::uint32_t(0);
  void set_component_materials(std::vector<std::uint32_t> materials) { materials_ = std::move(materials); }
  // The materials at the hit, weighted by the components' shares of the field there
  // (|strength × falloff| of each component within reach, the shares of components with the
  // same material summed). Where more than PartMaterials::capacity materials meet, the
  // largest shares are kept and renormalised.
  PartMaterials part_materials(const Ray& ray, const Hit& hit) const override;

 protected:
  Vec3 object_normal(const Vec3& p, std::int32_t part) const override;
  bool object_inside(const Vec3& p) const override;
  void object_spans(const Ray& object_ray, SpanList& out) const override;

 private:
  struct Prepared {
    Component c;
    bool moved = false;  // placement is not the identity
    Vec3 axis_unit;      // cylinders: (b − a)/|b − a|
    double length = 0;   // cylinders: |b − a|
  };
  // One component's signed term S·(1 − d²/R²)² of the field at a blob-space point (0 out of reach).
  static double contribution(const Prepared& p, const Vec3& point);
  // The summed field at a blob-space point, and its gradient.
  double field(const Vec3& p) const;
  Vec3 field_gradient(const Vec3& p) const;
  // Every crossing of the surface along the blob-space ray, ascending; returns how many.
  void crossings(const Ray& r, std::vector<double>& t) const;

  std::vector<Prepared> parts_;
  std::vector<std::uint32_t> materials_;  // per component (set_component_materials); empty: none
  double threshold_;
  bool sturm_;
};

}  // namespace solidray
