#pragma once

#include "geometry/shape.hpp"

namespace solidray {

// box { <corner1>, <corner2> }: the axis-aligned box between two opposite corners (sorted
// per axis, so any pair of opposite corners works, as in POV-Ray), in object space, placed
// by world_from_object (the object's transforms). A box that is flat along an axis (two
// equal corner coordinates, as in `box { <-1, -1, 0>, <1, 1, 0> }`) is drawn as POV-Ray draws
// it: a rectangle, hit where the ray crosses its plane, with a span of zero length in CSG.
class Box final : public TransformedShape {
 public:
  // Hit::part is the face: 0 −x, 1 +x, 2 −y, 3 +y, 4 −z, 5 +z (object space).
  enum Face : std::int32_t { kMinusX = 0, kPlusX, kMinusY, kPlusY, kMinusZ, kPlusZ };

  Box(const Vec3& corner1, const Vec3& corner2, const Transform& world_from_object = {}, bool inverted = false);

  Bounds3 bounds() const override;
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;

  const Vec3& lo() const { return lo_; }
  const Vec3& hi() const { return hi_; }

 protected:
  Vec3 object_normal(const Vec3& p, std::int32_t part) const override;
  bool object_inside(const Vec3& p) const override;
  void object_spans(const Ray& object_ray, SpanList& out) const override;
  bool object_uv(const Vec3& p, std::int32_t part, Vec3& uv) const override;

 private:
  // The slab method: the interval (t0, t1) where the object-space ray is inside all three
  // slabs, with the faces it enters and leaves by. False when the interval is empty.
  bool slabs(const Ray& r, double& t0, std::int32_t& face0, double& t1, std::int32_t& face1) const;

  Vec3 lo_, hi_;
  bool flat_;  // lo_[i] == hi_[i] on some axis
};

}  // namespace solidray
