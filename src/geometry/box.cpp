#include "geometry/box.hpp"
#include "geometry/surface_uv.hpp"

#include <limits>

namespace solidray {

Box::Box(const Vec3& corner1, const Vec3& corner2, const Transform& world_from_object, bool inverted)
    : TransformedShape(world_from_object, inverted), lo_(min(corner1, corner2)), hi_(max(corner1, corner2)),
      flat_(lo_.x == hi_.x || lo_.y == hi_.y || lo_.z == hi_.z) {}

Bounds3 Box::bounds() const {
  if (inverted()) return Bounds3::infinite();
  return world_from_object().bounds(Bounds3{lo_, hi_});
}

bool Box::slabs(const Ray& r, double& t0, std::int32_t& face0, double& t1, std::int32_t& face1) const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  t0 = -inf;
  t1 = inf;
  face0 = face1 = 0;
  for (int i = 0; i < 3; ++i) {
    const double d = r.direction[i], o = r.origin[i];
    if (d == 0) {
      // Parallel to the slab: inside it for all t or for none (an origin exactly on a face
      // plane counts as inside, as the point test does).
      if (o < lo_[i] || o > hi_[i]) return false;
      continue;
    }
    const double inv = 1.0 / d;
    // Entering through the lower face when moving up the axis, through the upper otherwise.
    double near = (lo_[i] - o) * inv, far = (hi_[i] - o) * inv;
    std::int32_t near_face = 2 * i, far_face = 2 * i + 1;
    if (d < 0) {
      std::swap(near, far);
      std::swap(near_face, far_face);
    }
    if (near > t0) {
      t0 = near;
      face0 = near_face;
    }
    if (far < t1) {
      t1 = far;
      face1 = far_face;
    }
  }
  // Strictly: a ray along an edge or through a corner touches no volume. A flat box has
  // none either, yet POV-Ray draws it: there t0 == t1 exactly where the ray crosses its
  // plane inside the rectangle (the flat axis's near and far distances are one number).
  return t0 < t1 || (flat_ && t0 == t1);
}

std::optional<Hit> Box::intersect(const Ray& ray, double t_min, double t_max) const {
  double t0, t1;
  std::int32_t face0, face1;
  if (!slabs(object_ray(ray), t0, face0, t1, face1)) return std::nullopt;
  if (t0 > t_min && t0 < t_max) return Hit{t0, this, face0};
  if (t1 > t_min && t1 < t_max) return Hit{t1, this, face1};
  return std::nullopt;
}

void Box::object_spans(const Ray& r, SpanList& out) const {
  double t0, t1;
  std::int32_t face0, face1;
  if (slabs(r, t0, face0, t1, face1)) out.push_back({{t0, this, face0}, {t1, this, face1}});
}

Vec3 Box::object_normal(const Vec3&, std::int32_t part) const {
  Vec3 n;
  n[part / 2] = (part & 1) ? 1 : -1;
  return n;
}

bool Box::object_inside(const Vec3& p) const {
  return p.x >= lo_.x && p.x <= hi_.x && p.y >= lo_.y && p.y <= hi_.y && p.z >= lo_.z && p.z <= hi_.z;
}

}  // namespace solidray

namespace solidray {

bool Box::object_uv(const Vec3& p, std::int32_t part, Vec3& uv) const {
  uv = box_uv(p, lo_, hi_, part);
  return true;
}

}  // namespace solidray
