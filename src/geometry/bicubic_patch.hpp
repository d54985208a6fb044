#pragma once

#include <array>
#include <vector>

#include "geometry/ray_planes.hpp"
#include "geometry/shape.hpp"

namespace solidray {

// bicubic_patch { type 0|1 [flatness f] [u_steps n] [v_steps m] [accuracy a] <P1> … <P16> }:
// the bicubic Bézier surface P(u, v) = Σ_ij B_i(u)·B_j(v)·P[j][i], u, v ∈ [0, 1], whose
// control points come row by row (P[0][0] = P1, P[0][3] = P4, P[3][3] = P16: the corners it
// passes through), in object space, placed by world_from_object.
//
// Intersected exactly, not through a tessellation (POV-Ray tessellates into 2^u_steps ×
// 2^v_steps pieces; its type/flatness/u_steps/v_steps/accuracy are accepted and ignored,
// so silhouettes differ slightly from a coarse POV-Ray tessellation):
//   1. At construction the patch is split (de Casteljau) into a quadtree of sub-patches,
//      kLevels deep; each node keeps the box of its control points, which bounds its piece
//      of the surface (the convex hull property).
//   2. A ray walks the quadtree through the boxes it crosses. In each leaf it meets, Newton's
//      method solves the ray written as the intersection of two planes,
//      n1·P(u, v) = n1·o, n2·P(u, v) = n2·o (n1, n2 ⟂ the ray), from the leaf's centre.
//   3. A leaf whose Newton iteration does not converge inside it (a fold, a grazing ray) is
//      split further at query time (up to kRefineLevels more levels) and each sub-piece whose
//      box the ray crosses gets its own Newton start.
// The nearest root within (t_min, t_max) wins. Its (u, v), quantised to 15 bits each, travel
// in Hit::part; normal() refines them to the hit point (Gauss–Newton) and returns
// ∂P/∂u × ∂P/∂v (the renderer shades the side the ray sees).
//
// Not a solid: inside() is false (true when inverted) and spans() empty (the whole line when
// inverted), as for a triangle — POV-Ray's patches have no inside either.
class BicubicPatch final : public TransformedShape {
 public:
  static constexpr int kLevels = 3;        // 8 × 8 leaves
  static constexpr int kRefineLevels = 4;  // down to 128 × 128 where Newton needs it

  // 16 control points, row by row. Throws InputError if any is not finite.
  explicit BicubicPatch(const std::array<Vec3, 16>& control_points, const Transform& world_from_object = {},
                        bool inverted = false);

  Bounds3 bounds() const override;
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;

  // The surface point and its partial derivatives at (u, v), in object space.
  void evaluate(double u, double v, Vec3& p, Vec3& dp_du, Vec3& dp_dv) const;
  Vec3 point(double u, double v) const;
  // The uv of the corners (0, 0), (1, 0), (1, 1), (0, 1) for uv_mapping (uv_vectors).
  void set_uv_corners(const std::array<Vec3, 4>& corners) { uv_corners_ = corners; }

 protected:
  Vec3 object_normal(const Vec3& p, std::int32_t part) const override;
  bool object_inside(const Vec3&) const override { return false; }
  void object_spans(const Ray&, SpanList&) const override {}
  bool object_uv(const Vec3& p, std::int32_t part, Vec3& uv) const override;

 private:
  using Control = std::array<Vec3, 16>;
  struct Best;

  // The leaf (or refined piece) covering [u0, u0 + size] × [v0, v0 + size].
  void solve_piece(const Control& c, double u0, double v0, double size, int refine, const Ray& r,
                   const RayPlanes& planes, Best& best) const;
  bool newton(const RayPlanes& planes, double& u, double& v) const;
  // The patch parameters of the object-space hit point p of part `part`.
  void parameters_at(const Vec3& p, std::int32_t part, double& u, double& v) const;

  Control control_;
  // Quadtree boxes in level order: level L, cell (a, b) at ((4^L − 1) / 3) + a·2^L + b,
  // a along u and b along v.
  std::vector<Bounds3> boxes_;
  std::vector<Control> leaves_;  // the leaves' control points, indexed a·2^kLevels + b
  std::array<Vec3, 4> uv_corners_{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{0, 1, 0}};
  double scale_ = 1;             // the control points' extent: the convergence tolerance's unit
};

}  // namespace solidray
