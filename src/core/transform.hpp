#pragma once

#include <array>

#include "core/bounds3.hpp"
#include "core/ray.hpp"
#include "core/vec3.hpp"

namespace solidray {

// A 4×4 affine matrix acting on column vectors: p' = M·p. (POV-Ray writes points as row
// vectors, p' = p·M; its `matrix` keyword is converted by transposing, see from_povray_rows.)
struct Matrix4 {
  std::array<std::array<double, 4>, 4> m{};

  static Matrix4 identity();
  // POV-Ray's `matrix <m00,m01,m02, m10,m11,m12, m20,m21,m22, m30,m31,m32>`:
  // x' = m00·x + m10·y + m20·z + m30, likewise for y' and z'.
  static Matrix4 from_povray_rows(const std::array<double, 12>& v);

  Matrix4 operator*(const Matrix4& b) const;
  bool operator==(const Matrix4&) const = default;
  Matrix4 transposed() const;
  // Inverse of the affine matrix; the caller guarantees it is invertible (det ≠ 0).
  Matrix4 inverse() const;
  double determinant3() const;  // of the linear 3×3 part
};

// An affine transform with its inverse cached. Named by the frames it maps between:
// a `Transform world_from_object` maps object-space points into world space.
class Transform {
 public:
  Transform() : m_(Matrix4::identity()), inv_(Matrix4::identity()) {}
  explicit Transform(const Matrix4& m) : m_(m), inv_(m.inverse()) {}
  Transform(const Matrix4& m, const Matrix4& inv) : m_(m), inv_(inv) {}

  static Transform translate(const Vec3& d);
  static Transform scale(const Vec3& s);
  // POV-Ray's `rotate <a,b,c>` in degrees: about x first, then y, then z.
  static Transform rotate_degrees(const Vec3& angles);
  // Rotation about an arbitrary axis (left-handed positive sense, as `vaxis_rotate`).
  static Transform axis_rotate_degrees(const Vec3& axis, double degrees);

  const Matrix4& matrix() const { return m_; }
  const Matrix4& inverse_matrix() const { return inv_; }
  Transform inverse() const { return Transform(inv_, m_); }
  bool is_identity() const { return m_ == Matrix4::identity(); }

  // `then` is applied after this one: (a.then(b))(p) = b(a(p)). This is the order in
  // which POV-Ray applies transforms written one after another.
  Transform then(const Transform& b) const { return Transform(b.m_ * m_, inv_ * b.inv_); }

  Vec3 point(const Vec3& p) const { return apply_point(m_, p); }
  Vec3 vector(const Vec3& v) const { return apply_vector(m_, v); }
  // Normals transform by the inverse transpose; the result is not normalised.
  Vec3 normal(const Vec3& n) const { return apply_transposed_vector(inv_, n); }
  Vec3 inverse_point(const Vec3& p) const { return apply_point(inv_, p); }
  Vec3 inverse_vector(const Vec3& v) const { return apply_vector(inv_, v); }
  Ray inverse_ray(const Ray& r) const { return {inverse_point(r.origin), inverse_vector(r.direction)}; }
  Bounds3 bounds(const Bounds3& b) const;
  // The box around the image of the object-space disc or ball of radius `radius` centred
  // at `centre` that spans the object axes flagged in `axes` (a ball: all three; the end
  // of a cylinder along z: x and y). Over Σ_k x_k² ≤ r² (k flagged), world coordinate j
  // moves by Σ_k m_jk·x_k, whose largest value is r·|(m_jk)_k| (Cauchy–Schwarz): tight,
  // where the eight corners of the object box overshoot by up to √3 once it is rotated.
  // (Not grown: the square roots err by half an ulp, and the users of boxes pad them far
  // more, for the rounding of the shapes' roots.)
  Bounds3 round_bounds(const Vec3& centre, double radius, bool x, bool y, bool z) const;

 private:
  static Vec3 apply_point(const Matrix4& a, const Vec3& p) {
    return {a.m[0][0] * p.x + a.m[0][1] * p.y + a.m[0][2] * p.z + a.m[0][3],
            a.m[1][0] * p.x + a.m[1][1] * p.y + a.m[1][2] * p.z + a.m[1][3],
            a.m[2][0] * p.x + a.m[2][1] * p.y + a.m[2][2] * p.z + a.m[2][3]};
  }
  static Vec3 apply_vector(const Matrix4& a, const Vec3& v) {
    return {a.m[0][0] * v.x + a.m[0][1] * v.y + a.m[0][2] * v.z,
            a.m[1][0] * v.x + a.m[1][1] * v.y + a.m[1][2] * v.z,
            a.m[2][0] * v.x + a.m[2][1] * v.y + a.m[2][2] * v.z};
  }
  static Vec3 apply_transposed_vector(const Matrix4& a, const Vec3& v) {
    return {a.m[0][0] * v.x + a.m[1][0] * v.y + a.m[2][0] * v.z,
            a.m[0][1] * v.x + a.m[1][1] * v.y + a.m[2][1] * v.z,
            a.m[0][2] * v.x + a.m[1][2] * v.y + a.m[2][2] * v.z};
  }

  Matrix4 m_;
  Matrix4 inv_;
};

}  // namespace solidray
