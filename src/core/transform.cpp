#include "core/transform.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace solidray {

Matrix4 Matrix4::identity() {
  Matrix4 r;
  for (int i = 0; i < 4; ++i) r.m[i][i] = 1;
  return r;
}

Matrix4 Matrix4::from_povray_rows(const std::array<double, 12>& v) {
  // Row k of POV-Ray's 4×3 matrix is (v[3k], v[3k+1], v[3k+2]); with row vectors,
  // x' = Σ_k p_k·M[k][0], so column j of ours is row j of POV-Ray's, transposed.
  Matrix4 r = identity();
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 3; ++col) r.m[col][row] = v[3 * row + col];
  return r;
}

Matrix4 Matrix4::operator*(const Matrix4& b) const {
  Matrix4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += m[i][k] * b.m[k][j];
      r.m[i][j] = s;
    }
  return r;
}

Matrix4 Matrix4::transposed() const {
  Matrix4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r.m[i][j] = m[j][i];
  return r;
}

double Matrix4::determinant3() const {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

Matrix4 Matrix4::inverse() const {
  // Affine inverse: [A t; 0 1]⁻¹ = [A⁻¹ −A⁻¹t; 0 1], with A⁻¹ by cofactors.
  const double det = determinant3();
  const double inv_det = 1.0 / det;
  Matrix4 r = identity();
  r.m[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) * inv_det;
  r.m[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) * inv_det;
  r.m[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) * inv_det;
  r.m[1][0] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) * inv_det;
  r.m[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) * inv_det;
  r.m[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) * inv_det;
  r.m[2][0] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) * inv_det;
  r.m[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) * inv_det;
  r.m[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) * inv_det;
  for (int i = 0; i < 3; ++i)
    r.m[i][3] = -(r.m[i][0] * m[0][3] + r.m[i][1] * m[1][3] + r.m[i][2] * m[2][3]);
  return r;
}

Transform Transform::translate(const Vec3& d) {
  Matrix4 m = Matrix4::identity(), inv = Matrix4::identity();
  for (int i = 0; i < 3; ++i) {
    m.m[i][3] = d[i];
    inv.m[i][3] = -d[i];
  }
  return Transform(m, inv);
}

Transform Transform::scale(const Vec3& s) {
  Matrix4 m = Matrix4::identity(), inv = Matrix4::identity();
  for (int i = 0; i < 3; ++i) {
    m.m[i][i] = s[i];
    inv.m[i][i] = 1.0 / s[i];
  }
  return Transform(m, inv);
}

namespace {
// Rotation by `degrees` about coordinate axis `axis`. With (i, j) the other two axes in
// cyclic order, i' = i·cos − j·sin and j' = i·sin + j·cos; for y this gives
// x' = x·cos + z·sin, z' = −x·sin + z·cos, POV-Ray's left-handed positive sense.
Transform axis_rotation(int axis, double degrees) {
  if (degrees == 0) return {};
  const double rad = degrees * std::numbers::pi / 180.0;
  double c = std::cos(rad), s = std::sin(rad);
  // Exact values for quarter turns keep axis-aligned scenes exactly axis-aligned.
  if (std::fmod(degrees, 90.0) == 0) {
    c = std::round(c);
    s = std::round(s);
  }
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  Matrix4 m = Matrix4::identity();
  m.m[i][i] = c;
  m.m[i][j] = -s;
  m.m[j][i] = s;
  m.m[j][j] = c;
  return Transform(m, m.transposed());
}
}  // namespace

Transform Transform::rotate_degrees(const Vec3& angles) {
  return axis_rotation(0, angles.x).then(axis_rotation(1, angles.y)).then(axis_rotation(2, angles.z));
}

Transform Transform::axis_rotate_degrees(const Vec3& axis, double degrees) {
  // Rodrigues' formula; with column vectors and our matrices this turns with the same
  // sense as rotate_degrees does about a coordinate axis.
  const Vec3 a = normalize(axis);
  const double rad = degrees * std::numbers::pi / 180.0;
  const double c = std::cos(rad), s = std::sin(rad), t = 1 - c;
  Matrix4 m = Matrix4::identity();
  m.m[0][0] = t * a.x * a.x + c;
  m.m[0][1] = t * a.x * a.y - s * a.z;
  m.m[0][2] = t * a.x * a.z + s * a.y;
  m.m[1][0] = t * a.x * a.y + s * a.z;
  m.m[1][1] = t * a.y * a.y + c;
  m.m[1][2] = t * a.y * a.z - s * a.x;
  m.m[2][0] = t * a.x * a.z - s * a.y;
  m.m[2][1] = t * a.y * a.z + s * a.x;
  m.m[2][2] = t * a.z * a.z + c;
  return Transform(m, m.transposed());
}

Bounds3 Transform::round_bounds(const Vec3& centre, double radius, bool x, bool y, bool z) const {
  const bool flagged[3] = {x, y, z};
  const Vec3 c = point(centre);
  Vec3 half;
  for (int j = 0; j < 3; ++j) {
    double sum = 0;
    for (int k = 0; k < 3; ++k)
      if (flagged[k]) sum += m_.m[j][k] * m_.m[j][k];
    half[j] = std::abs(radius) * std::sqrt(sum);
  }
  return {c - half, c + half};
}

Bounds3 Transform::bounds(const Bounds3& b) const {
  if (b.empty()) return b;
  if (b.is_finite()) {
    Bounds3 r;
    for (int i = 0; i < 8; ++i) r.grow(point(b.corner(i)));
    return r;
  }
  // A box unbounded along some axes (an infinite cylinder, a half-space): world coordinate
  // j is t_j + Σ_k m_jk·x_k, so its lower end is t_j + Σ_k min(m_jk·lo_k, m_jk·hi_k) and its
  // upper end the same with max (the same box as the eight corners give). A lower end sums
  // only finite terms and −∞, an upper end finite terms and +∞, so neither can be NaN; a
  // term with m_jk = 0 contributes nothing, also when x_k is unbounded (0·∞ is skipped).
  Bounds3 r;
  for (int j = 0; j < 3; ++j) {
    r.lo[j] = r.hi[j] = m_.m[j][3];
    for (int k = 0; k < 3; ++k) {
      const double a = m_.m[j][k];
      if (a == 0) continue;
      r.lo[j] += std::min(a * b.lo[k], a * b.hi[k]);
      r.hi[j] += std::max(a * b.lo[k], a * b.hi[k]);
    }
  }
  return r;
}

}  // namespace solidray
