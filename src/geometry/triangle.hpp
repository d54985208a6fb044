#pragma once

#include "geometry/shape.hpp"

namespace solidray {

// triangle { a, b, c } and smooth_triangle { a, na, b, nb, c, nc }: a flat triangle in object
// space, placed by world_from_object. Intersected by Möller–Trumbore in double (edges and
// vertices count as hits, so a shared edge between two triangles never leaks a ray).
//
// A triangle is an open surface, not a solid. As in POV-Ray its inside test is always false
// (true when inverted), so spans() is empty (or the whole line when inverted): inside a
// union it shows (the union's nearest hit is any child's), inside an intersection or as the
// base of a difference it contributes nothing, and as a cutter it removes nothing — POV-Ray
// 3.7 behaves the same way.
//
// The normal of a flat triangle is (b − a) × (c − a) normalised. A smooth triangle
// interpolates its vertex normals barycentrically; Hit has no room for the barycentric
// coordinates, so normal() recomputes them from the hit point. The vertex normals are made
// unit but keep the side they were written on (the shading turns the normal to the ray).
// A degenerate triangle (its three points on one line, or a smooth one whose vertex normals
// do not all point strictly to one side of its plane) has no surface: it is never hit
// (POV-Ray drops it with a warning).
class Triangle final : public TransformedShape {
 public:
  Triangle(const Vec3& a, const Vec3& b, const Vec3& c, const Transform& world_from_object = {}, bool inverted = false);
  Triangle(const Vec3& a, const Vec3& na, const Vec3& b, const Vec3& nb, const Vec3& c, const Vec3& nc,
           const Transform& world_from_object = {}, bool inverted = false);

  Bounds3 bounds() const override;
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;

  bool smooth() const { return smooth_; }
  bool degenerate() const { return degenerate_; }
  // Degenerate because the vertex normals point to both sides of the plane (or lie in it).
  bool unoriented_normals() const { return unoriented_normals_; }
  // The barycentric weights (of a, b, c) of an object-space point on the triangle's plane.
  Vec3 barycentric(const Vec3& p) const;
  // POV-Ray keeps a triangle's corners in world space, and its outside (where the texture
  // rather than the interior_texture shows) is the side −(b − a) × (c − a) of the world
  // corners points to: opposite the face normal, and turned over by a mirroring transform;
  // `inverse` leaves it. A smooth triangle's outside is where its interpolated normal points.
  // (Measured with POV-Ray 3.7 on random triangles and cameras, mirrored and inverted ones.)
  Vec3 outside_normal(const Ray& ray, const Hit& hit) const override;
  // A flat triangle's outside in world space as POV-Ray's transformations left it (see
  // pov_triangle_outside_after); zero: −(b − a) × (c − a), for one never transformed.
  void set_outside(const Vec3& world_outside) { outside_ = world_outside; }

 protected:
  Vec3 object_normal(const Vec3& p, std::int32_t part) const override;
  bool object_inside(const Vec3&) const override { return false; }
  void object_spans(const Ray&, SpanList&) const override {}

 private:
  void prepare();

  Vec3 a_, b_, c_;
  Vec3 na_, nb_, nc_;
  Vec3 e1_, e2_;      // b − a, c − a
  Vec3 face_normal_;  // e1 × e2
  double d00_ = 0, d01_ = 0, d11_ = 0, inv_denominator_ = 0;
  bool smooth_ = false;
  bool degenerate_ = false;
  bool unoriented_normals_ = false;
  Vec3 outside_;  // world space; zero: from the corners' order
};

// POV-Ray's outside of a lone flat triangle (corners a, b, c) after one more transformation
// `step`, measured: an untransformed triangle's outside is −(b − a) × (c − a); every
// transformation written on it (an identity too) first puts the corners in a canonical
// order — the one whose n = (b − a) × (c − a) has its largest component (x, then y, then z
// on ties) positive for x and z, negative for y — and the outside becomes −n carried by the
// step (the corners' cross product after it: det(step) times the inverse transpose of n).
// So a translated triangle's outside does not depend on the corners' order, and a mirror
// turns it over (scale <-1, 1, 1> then translate 0 turns it back).
Vec3 pov_triangle_outside_after(const Vec3& a, const Vec3& b, const Vec3& c, const Transform& step);

}  // namespace solidray
