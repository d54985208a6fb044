#include "geometry/triangle.hpp"

#include <cmath>

namespace solidray {

Triangle::Triangle(const Vec3& a, const Vec3& b, const Vec3& c, const Transform& world_from_object, bool inverted)
    : TransformedShape(world_from_object, inverted), a_(a), b_(b), c_(c) {
  prepare();
}

Triangle::Triangle(const Vec3& a, const Vec3& na, const Vec3& b, const Vec3& nb, const Vec3& c, const Vec3& nc,
                   const Transform& world_from_object, bool inverted)
    : TransformedShape(world_from_object, inverted), a_(a), b_(b), c_(c), na_(na), nb_(nb), nc_(nc), smooth_(true) {
  prepare();
  // POV-Ray 3.7 keeps the vertex normals as written (made unit) and drops a smooth triangle
  // whose vertex normals do not all point strictly to one side of its plane (a zero one
  // counts as neither) as degenerate: its interpolated normal could lie in the plane.
  attributes.smooth_normals = true;
  if (smooth_ && !degenerate_) {
    int front = 0, back = 0;
    for (Vec3* n : {&na_, &nb_, &nc_}) {
      const double side = dot(*n, face_normal_);
      front += side > 0;
      back += side < 0;
      if (length_squared(*n) > 0) *n = normalize(*n);
    }
    if (front != 3 && back != 3) {
      degenerate_ = true;
      unoriented_normals_ = true;
    }
  }
}

void Triangle::prepare() {
  e1_ = b_ - a_;
  e2_ = c_ - a_;
  face_normal_ = cross(e1_, e2_);
  d00_ = dot(e1_, e1_);
  d01_ = dot(e1_, e2_);
  d11_ = dot(e2_, e2_);
  const double denominator = d00_ * d11_ - d01_ * d01_;
  // Collinear points (relative to the edges' size) make a triangle without area.
  degenerate_ = !(length_squared(face_normal_) > 1e-24 * d00_ * d11_) || !(denominator > 0);
  inv_denominator_ = degenerate_ ? 0 : 1 / denominator;
  if (!degenerate_) face_normal_ = normalize(face_normal_);
}

Bounds3 Triangle::bounds() const {
  Bounds3 b;
  b.grow(a_);
  b.grow(b_);
  b.grow(c_);
  return world_from_object().bounds(b);
}

std::optional<Hit> Triangle::intersect(const Ray& ray, double t_min, double t_max) const {
  if (degenerate_) return std::nullopt;
  const Ray r = object_ray(ray);
  // Möller–Trumbore: solve o + t·d = a + u·e1 + v·e2 by Cramer's rule.
  const Vec3 p = cross(r.direction, e2_);
  const double det = dot(e1_, p);
  // Parallel to the plane (or in it): no crossing. The scale of det is |d|·|e1|·|e2|.
  if (!(std::abs(det) > 1e-14 * std::sqrt(length_squared(r.direction) * d00_ * d11_))) return std::nullopt;
  const double inv = 1 / det;
  const Vec3 s = r.origin - a_;
  const double u = dot(s, p) * inv;
  if (u < 0 || u > 1) return std::nullopt;
  const Vec3 q = cross(s, e1_);
  const double v = dot(r.direction, q) * inv;
  if (v < 0 || u + v > 1) return std::nullopt;
  const double t = dot(e2_, q) * inv;
  if (t > t_min && t < t_max) return Hit{t, this, 0};
  return std::nullopt;
}

Vec3 Triangle::barycentric(const Vec3& p) const {
  const Vec3 w = p - a_;
  const double d20 = dot(w, e1_), d21 = dot(w, e2_);
  const double v = (d11_ * d20 - d01_ * d21) * inv_denominator_;
  const double u = (d00_ * d21 - d01_ * d20) * inv_denominator_;
  return {1 - v - u, v, u};
}

Vec3 Triangle::object_normal(const Vec3& p, std::int32_t) const {
  if (!smooth_) return face_normal_;
  const Vec3 w = barycentric(p);
  const Vec3 n = w.x * na_ + w.y * nb_ + w.z * nc_;
  return length_squared(n) > 0 ? n : face_normal_;
}

Vec3 Triangle::outside_normal(const Ray& ray, const Hit& hit) const {
  // world_from_object().normal() is the inverse transpose, which gives the world corners'
  // (b − a) × (c − a) times the sign of the linear part's determinant.
  const Vec3 n = world_from_object().normal(object_normal(object_ray(ray).at(hit.t), hit.part));
  if (smooth_) return n;
  if (outside_ != Vec3(0, 0, 0)) return outside_;
  return world_from_object().matrix().determinant3() < 0 ? n : -n;
}

Vec3 pov_triangle_outside_after(const Vec3& a, const Vec3& b, const Vec3& c, const Transform& step) {
  Vec3 n = cross(b - a, c - a);
  const double x = std::abs(n.x), y = std::abs(n.y), z = std::abs(n.z);
  const int largest = x >= y && x >= z ? 0 : (y >= z ? 1 : 2);
  if ((largest == 1) != (n[largest] < 0)) n = -n;
  const Vec3 carried = step.normal(n);
  return step.matrix().determinant3() < 0 ? carried : -carried;
}

}  // namespace solidray
