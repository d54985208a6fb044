#pragma once

#include "geometry/shape.hpp"

namespace solidray {

// sphere { <centre>, radius }: the unit sphere |p|² = 1 in object space, placed by
// world_from_object = (scale radius, translate centre, then the object's transforms).
class Sphere final : public TransformedShape {
 public:
  Sphere(const Vec3& centre, double radius, const Transform& world_from_object = {}, bool inverted = false);

  Bounds3 bounds() const override;
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;
  Vec3 normal(const Ray& ray, const Hit& hit) const override;
  void spans(const Ray& ray, SpanList& out) const override;

 protected:
  Vec3 object_normal(const Vec3& p, std::int32_t part) const override;
  bool object_inside(const Vec3& p) const override;
  void object_spans(const Ray& object_ray, SpanList& out) const override;
  bool object_uv(const Vec3& p, std::int32_t part, Vec3& uv) const override;

 private:
  // Both roots of the unit-sphere quadratic for an object-space ray; false if it misses.
  static bool roots(const Ray& r, double& t0, double& t1);

  // When object space is world space scaled and shifted only (a sphere without rotation
  // or non-uniform scale: nearly all of them), the inverse transform is p ↦ k·p + b and
  // intersect(), spans() and normal() apply just that: the same operations the full matrix
  // does once its zero entries drop out, so the same bits, for a third of the instructions.
  // (A dropped term 0·y can only decide the sign of a sum that is zero; every later use of
  // such a coordinate multiplies it or adds it to others, where ±0 give the same result.)
  // A turned sphere (the transform a similarity: rotations, mirrors and a uniform scale)
  // is still the sphere of centre c and radius 1/k, and a sphere does not see a turn, so
  // it takes the same path with b = −k·c: t is the same, the object space unturned.
  bool uniform_ = false;
  double inv_scale_ = 1;
  Vec3 inv_offset_;
};

}  // namespace solidray
