#include "geometry/sphere.hpp"
#include "geometry/surface_uv.hpp"

#include <cmath>

namespace solidray {

Sphere::Sphere(const Vec3& centre, double radius, const Transform& world_from_object, bool inverted)
    : TransformedShape(Transform::scale(Vec3(radius)).then(Transform::translate(centre)).then(world_from_object),
                       inverted) {
  const auto& m = this->world_from_object().inverse_matrix().m;
  const double k = m[0][0];
  uniform_ = m[1][1] == k && m[2][2] == k && m[0][1] == 0 && m[0][2] == 0 && m[1][0] == 0 && m[1][2] == 0 &&
             m[2][0] == 0 && m[2][1] == 0;
  inv_scale_ = k;
  inv_offset_ = {m[0][3], m[1][3], m[2][3]};
  if (uniform_) return;
  // A similarity: the columns of the inverse's linear part L are orthogonal and of one
  // length k (LᵀL = k²·I, to 10⁻¹² — the rounding of the rotation's sines and cosines).
  double g[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) g[i][j] = m[0][i] * m[0][j] + m[1][i] * m[1][j] + m[2][i] * m[2][j];
  const double k2 = (g[0][0] + g[1][1] + g[2][2]) / 3;
  bool similar = k2 > 0 && std::isfinite(k2);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) similar = similar && std::abs(g[i][j] - (i == j ? k2 : 0)) <= 1e-12 * k2;
  if (!similar) return;
  uniform_ = true;
  inv_scale_ = std::sqrt(k2);
  inv_offset_ = -inv_scale_ * this->world_from_object().point(Vec3(0));
}

void Sphere::spans(const Ray& ray, SpanList& out) const {
  if (!uniform_ || inverted()) return TransformedShape::spans(ray, out);
  object_spans(Ray{inv_scale_ * ray.origin + inv_offset_, inv_scale_ * ray.direction}, out);
}

Bounds3 Sphere::bounds() const {
  if (inverted()) return Bounds3::infinite();
  return world_from_object().round_bounds(Vec3(0), 1, true, true, true);
}

bool Sphere::roots(const Ray& r, double& t0, double& t1) {
  // |o + t·d|² = 1  ⇔  a·t² + 2h·t + c = 0 with a = d·d, h = o·d, c = o·o − 1.
  // The discriminant h² − a·c is computed as a·(1 − |o − (h/a)·d|²) (Lagrange's identity):
  // o − (h/a)·d is the ray's closest point to the centre, so no large terms cancel for
  // far-away spheres or grazing rays.
  const double a = dot(r.direction, r.direction);
  const double h = dot(r.origin, r.direction);
  const Vec3 closest = r.origin - (h / a) * r.direction;
  const double disc = a * (1.0 - dot(closest, closest));
  if (disc < 0) return false;
  const double c = dot(r.origin, r.origin) - 1.0;
  // q has the sign of −h, so −h − sign(h)·√disc adds magnitudes; the other root is c/q.
  const double q = -(h + std::copysign(std::sqrt(disc), h));
  if (q == 0) {  // h == 0 and disc == 0: tangent at t = 0
    t0 = t1 = 0;
    return true;
  }
  t0 = q / a;
  t1 = c / q;
  if (t0 > t1) std::swap(t0, t1);
  return true;
}

std::optional<Hit> Sphere::intersect(const Ray& ray, double t_min, double t_max) const {
  double t0, t1;
  const Ray r = uniform_ ? Ray{inv_scale_ * ray.origin + inv_offset_, inv_scale_ * ray.direction} : object_ray(ray);
  if (!roots(r, t0, t1)) return std::nullopt;
  if (t0 > t_min && t0 < t_max) return Hit{t0, this, 0};
  if (t1 > t_min && t1 < t_max) return Hit{t1, this, 1};
  return std::nullopt;
}

Vec3 Sphere::normal(const Ray& ray, const Hit& hit) const {
  if (!uniform_) return TransformedShape::normal(ray, hit);
  // TransformedShape::normal with the inverse p ↦ k·p + b: the object-space point
  // (k·o + b) + t·(k·v) is the object normal, and the inverse transpose scales it by k.
  const Ray r{inv_scale_ * ray.origin + inv_offset_, inv_scale_ * ray.direction};
  const Vec3 n = inv_scale_ * r.at(hit.t);
  return normalize(inverted() ? -n : n);
}

void Sphere::object_spans(const Ray& r, SpanList& out) const {
  double t0, t1;
  if (!roots(r, t0, t1) || !(t0 < t1)) return;  // a tangent ray touches no volume
  out.push_back({{t0, this, 0}, {t1, this, 1}});
}

Vec3 Sphere::object_normal(const Vec3& p, std::int32_t) const { return p; }

bool Sphere::object_inside(const Vec3& p) const { return dot(p, p) <= 1.0; }

}  // namespace solidray

namespace solidray {

bool Sphere::object_uv(const Vec3& p, std::int32_t, Vec3& uv) const {
  uv = sphere_uv(p);
  return true;
}

}  // namespace solidray
