#pragma once

#include <array>
#include <memory>
#include <vector>

#include "core/bounds3.hpp"
#include "core/function_program.hpp"
#include "geometry/ray_planes.hpp"
#include "geometry/shape.hpp"

namespace solidray {

// POV-Ray's parametric surface: the points S(u, v) = (fx(u, v), fy(u, v), fz(u, v)) of
// three compiled functions (called with x = u, y = v, z = 0, as POV-Ray does) over the
// rectangle [u1, u2] × [v1, v2], kept where they lie inside the container (a box or a
// sphere). A shell, not a solid: inside() is false (true when inverted), as for a patch.
//
// Intersected by the method the ray casting notes give for patches, not by POV-Ray's
// subdivision to `accuracy` (which hits a small box of the surface, not the surface):
//   1. At construction the rectangle, mapped to s, t ∈ [0, 1], is split into a quadtree
//      kLevels deep; each leaf's box holds the surface sampled on a 5 × 5 grid over the leaf
//      (which holds the samples' bilinear interpolant), grown by a curvature margin: half
//      the samples' largest second difference, four times the (δ²/8)·|S''| a smooth surface
//      can stray from that interpolant between samples δ apart. Inner nodes hold their
//      children's boxes. (POV-Ray's max_gradient is read and not used for these bounds.)
//   2. A ray walks the quadtree through the boxes it crosses; in each leaf Newton's method
//      (the ray as two planes; derivatives by central differences) starts from the leaf's
//      centre, and where it does not converge inside the leaf the leaf is split further at
//      query time (kRefineLevels more, boxes from 3 × 3 samples) with a start in each piece.
//   3. The nearest root inside the container wins. Its (s, t), quantised to 15 bits each,
//      travel in Hit::part; normal() refines them (Gauss–Newton) and returns Su × Sv.
// Functions wilder than the samples show (a spike between two samples) can be missed, as
// POV-Ray misses them under a too small max_gradient.
class Parametric final : public TransformedShape {
 public:
  struct Settings {
    std::array<std::shared_ptr<const FunctionProgram>, 3> functions;  // x, y, z of (u, v)
    double u1 = 0, v1 = 0, u2 = 1, v2 = 1;
    bool sphere_container = false;
    Vec3 box_lo{-1, -1, -1}, box_hi{1, 1, 1};  // POV-Ray's default container
    Vec3 centre{0, 0, 0};
    double radius = 1;
    double max_gradient = 1;  // read and not used (the bounds come from the samples)
    double accuracy = 0.001;  // read; the roots are found to 10⁻¹⁰ of the surface's size
  };
  static constexpr int kLevels = 5;        // 32 × 32 leaves
  static constexpr int kRefineLevels = 4;  // down to 512 × 512 where Newton needs it

  // Throws InputError when the range is empty or the functions give no finite point.
  explicit Parametric(Settings settings, const Transform& world_from_object = {}, bool inverted = false);

  Bounds3 bounds() const override;
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;

  // S and its partial derivatives along s and t (the normalised parameters), object space.
  void evaluate(double s, double t, Vec3& p, Vec3& ps, Vec3& pt) const;
  Vec3 point(double s, double t) const;

 protected:
  Vec3 object_normal(const Vec3& p, std::int32_t part) const override;
  bool object_inside(const Vec3&) const override { return false; }
  void object_spans(const Ray&, SpanList&) const override {}
  bool object_uv(const Vec3& p, std::int32_t part, Vec3& uv) const override;

 private:
  struct Best;
  bool in_container(const Vec3& p) const;
  // The box of the piece [s0, s0 + size] × [t0, t0 + size] from n × n samples, grown by the margin.
  Bounds3 piece_box(double s0, double t0, double size, int n) const;
  void solve_piece(double s0, double t0, double size, int refine, const Ray& r, const RayPlanes& planes,
                   Best& best) const;
  void parameters_at(const Vec3& p, std::int32_t part, double& s, double& t) const;

  Settings s_;
  // Quadtree boxes in level order: level L, cell (a, b) at ((4^L − 1) / 3) + a·2^L + b.
  std::vector<Bounds3> boxes_;
  Bounds3 container_box_;
  double scale_ = 1;  // the surface's extent: the tolerances' unit
};

}  // namespace solidray
