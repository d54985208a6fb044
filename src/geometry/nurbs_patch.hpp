#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "geometry/ray_planes.hpp"
#include "geometry/shape.hpp"

namespace solidray {

// A control point of a rational surface: the position and its weight (> 0).
struct WeightedPoint {
  Vec3 p;
  double w = 1;
};

// The definition of a NURBS (non-uniform rational B-spline) surface, as written in the scene:
//   S(u, v) = Σ_ij N_i,p(u)·N_j,q(v)·w_ij·P_ij / Σ_ij N_i,p(u)·N_j,q(v)·w_ij
// with B-spline bases N of degree p in u and q in v over the knot vectors. Control point
// (i, j), i along u and j along v, is points[j·u_count + i] (v-row by v-row, as a
// bicubic_patch's rows). The surface is defined on [u_knots[p], u_knots[u_count]] ×
// [v_knots[q], v_knots[v_count]]: clamped or not, only that range is drawn.
struct NurbsSurface {
  int u_degree = 3, v_degree = 3;
  int u_count = 0, v_count = 0;
  std::vector<double> u_knots, v_knots;  // u_count + u_degree + 1 and v_count + v_degree + 1 values
  std::vector<WeightedPoint> points;     // u_count · v_count
};

// What is wrong with a surface definition (a plain sentence), or empty when it is valid:
// degrees 1..kMaxDegree, at least degree + 1 points per direction, knot vectors of the right
// length, finite and non-decreasing with a non-empty parameter range, finite points, finite
// positive weights, and not more than kMaxPieces Bézier pieces.
std::string nurbs_problem(const NurbsSurface& s);

// nurbs_patch { degree <p, q> size <n, m> u_knots { … } v_knots { … } points { … } }: a solidray
// extension (POV-Ray has no NURBS), intersected exactly like BicubicPatch:
//   1. At construction the surface is cut into rational Bézier pieces by knot insertion
//      (Boehm's algorithm, in homogeneous coordinates (w·x, w·y, w·z, w): every knot inside
//      the parameter range is inserted until it has multiplicity degree, after which the
//      control points of each knot span are that span's Bézier control net).
//   2. Each piece is split (de Casteljau, still homogeneous) into a quadtree of sub-pieces,
//      a few levels deep; each node keeps the box of its projected control points
//      (x/w, y/w, z/w), which bounds its piece of the surface: with positive weights a
//      rational Bézier surface lies in the convex hull of its projected control points.
//      A binary tree of boxes over the grid of pieces sits on top.
//   3. A ray walks the trees through the boxes it crosses; in each leaf Newton's method solves
//      the ray written as two planes, n1·S(s, t) = n1·o and n2·S(s, t) = n2·o, from the leaf's
//      centre, with the rational derivatives S_s = (A_s − S·w_s) / w. A leaf where Newton does
//      not converge inside it is split further at query time (kRefineLevels more levels),
//      at most kSplitBudget times a query (see there).
// Hit::part holds the piece and its local (s, t), quantised; normal() refines (s, t) to the hit
// point (Gauss–Newton) and returns ∂S/∂u × ∂S/∂v (the renderer shades the side the ray sees).
//
// Not a solid, as bicubic_patch: inside() is false (true when inverted), spans() empty.
class NurbsPatch final : public TransformedShape {
 public:
  static constexpr int kMaxDegree = 7;
  static constexpr int kMaxPieces = 4096;  // Bézier pieces: 12 bits of Hit::part
  static constexpr int kRefineLevels = 5;
  // The query-time splits one ray may make in all. A ray costs 1.5–1.8 splits on average in
  // tests/scenes/nurbs_quadrics.pov and scenes/nurbs.pov, at most 369 (a grazing ray, 640×480);
  // a patch with one control point far out (a typo: 1e12 for 1) has every sub-net's hull
  // reach it, so every ray used to split every leaf of the pieces it touches to the last level
  // — 10³–10⁵ splits, up to near a second a ray. Past the budget a leaf is solved as at the last
  // level (Newton from its centre and corners, no further split).
  static constexpr int kSplitBudget = 1024;

  // Throws InputError (with nurbs_problem's sentence) when the definition is invalid.
  explicit NurbsPatch(const NurbsSurface& surface, const Transform& world_from_object = {}, bool inverted = false);

  Bounds3 bounds() const override;
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;

  // The surface point and its partial derivatives at (u, v) of the knot vectors' parameter
  // range (clamped to it), in object space.
  void evaluate(double u, double v, Vec3& p, Vec3& dp_du, Vec3& dp_dv) const;
  Vec3 point(double u, double v) const;
  // How many intersect() queries so far used up kSplitBudget (0 for any patch measured but a
  // broken one; the tests read it).
  std::uint64_t queries_over_budget() const { return over_budget_.load(std::memory_order_relaxed); }
  double u_min() const { return u_min_; }
  double u_max() const { return u_max_; }
  double v_min() const { return v_min_; }
  double v_max() const { return v_max_; }
  int piece_count() const { return static_cast<int>(pieces_.size()); }

 protected:
  Vec3 object_normal(const Vec3& p, std::int32_t part) const override;
  bool object_inside(const Vec3&) const override { return false; }
  void object_spans(const Ray&, SpanList&) const override {}

 private:
  struct Homogeneous {  // (w·x, w·y, w·z, w)
    Vec3 wp;
    double w;
  };
  struct Best;
  // One rational Bézier piece: its control net (homogeneous, (p+1)·(q+1) values from
  // control_[first_control], index j·(p+1) + i), its parameter rectangle, and its quadtree.
  struct Piece {
    std::size_t first_control;
    double u0, u1, v0, v1;
    std::size_t first_box;   // levels_ + 1 levels of boxes, level L cell (a, b) at offset(L) + a·2^L + b
    std::size_t first_leaf;  // 4^levels_ leaves' control nets, each (p+1)·(q+1) values
  };
  struct TreeNode {  // over the grid of pieces: a box, then two children or one piece
    Bounds3 box;
    int first;  // inner: the first child (the second is first + 1); leaf: the piece
    bool leaf;
  };

  // At local (s, t) ∈ [0, 1]² of a piece's net: the point and its derivatives along s and t.
  void evaluate_piece(const Homogeneous* control, double s, double t, Vec3& p, Vec3& ds, Vec3& dt) const;
  bool newton(const Homogeneous* control, const RayPlanes& planes, double& s, double& t) const;
  // The leaf (or refined sub-piece) with net c covering [s0, s0 + size] × [t0, t0 + size] of `piece`.
  void solve_piece(int piece, const Homogeneous* c, double s0, double t0, double size, int refine,
                   const RayPlanes& planes, Best& best) const;
  void intersect_piece(int piece, const RayPlanes& planes, Best& best) const;
  // Fills tree_[node] for the pieces [i0, i1) × [j0, j1) (span indices in u and v).
  void build_tree(std::size_t node, int i0, int i1, int j0, int j1);
  Bounds3 hull_box(const Homogeneous* c) const;
  void split(const Homogeneous* c, Homogeneous* quarters) const;

  int p_ = 3, q_ = 3;  // degrees in u and v
  int stride_ = 16;    // (p+1)·(q+1): the size of one control net
  int levels_ = 3;     // quadtree depth per piece (fewer when there are many pieces)
  int pieces_u_ = 0, pieces_v_ = 0;
  int piece_bits_ = 0, coord_bits_ = 15;  // Hit::part: piece << 2·coord_bits | s << coord_bits | t
  double u_min_ = 0, u_max_ = 1, v_min_ = 0, v_max_ = 1;
  std::vector<double> u_breaks_, v_breaks_;  // the distinct knots of the range: piece edges
  std::vector<Homogeneous> control_;         // every piece's Bézier net
  std::vector<Homogeneous> leaves_;          // every piece's leaf nets
  std::vector<Bounds3> boxes_;
  std::vector<Piece> pieces_;  // a·pieces_v_ + b for the a-th span in u and the b-th in v
  std::vector<TreeNode> tree_;
  double scale_ = 1;  // the control points' extent: the convergence tolerance's unit
  mutable std::atomic<std::uint64_t> over_budget_{0};  // touched only by queries over budget
};

}  // namespace solidray
