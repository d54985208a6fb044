#include "geometry/nurbs_patch.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "core/error.hpp"

namespace solidray {

namespace {

constexpr int kMaxOrder = NurbsPatch::kMaxDegree + 1;

bool finite(const Vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// The Bernstein basis of degree n and its derivative at t (n ≤ kMaxDegree).
void bernstein(int n, double t, double b[kMaxOrder], double db[kMaxOrder]) {
  // Build B^(n-1) by the recurrence B_i^k = (1−t)·B_i^(k−1) + t·B_(i−1)^(k−1), then the
  // derivative n·(B_(i−1)^(n−1) − B_i^(n−1)) and the last step to B^n.
  const double s = 1 - t;
  b[0] = 1;
  for (int k = 1; k < n; ++k) {
    b[k] = t * b[k - 1];
    for (int i = k - 1; i > 0; --i) b[i] = s * b[i] + t * b[i - 1];
    b[0] *= s;
  }
  for (int i = 0; i <= n; ++i) db[i] = n * ((i > 0 ? b[i - 1] : 0.0) - (i < n ? b[i] : 0.0));
  b[n] = t * b[n - 1];
  for (int i = n - 1; i > 0; --i) b[i] = s * b[i] + t * b[i - 1];
  b[0] *= s;
}

constexpr std::size_t node_offset(int level) { return static_cast<std::size_t>(((1 << (2 * level)) - 1) / 3); }

// The distinct knots of [knots[degree], knots[count]]: the edges of the Bézier pieces.
std::vector<double> breaks_of(const std::vector<double>& knots, int degree, int count) {
  std::vector<double> b;
  for (int i = degree; i <= count; ++i)
    if (b.empty() || knots[static_cast<std::size_t>(i)] > b.back()) b.push_back(knots[static_cast<std::size_t>(i)]);
  return b;
}

}  // namespace

std::string nurbs_problem(const NurbsSurface& s) {
  for (const auto& [degree, count, knots, name] :
       {std::tuple{s.u_degree, s.u_count, &s.u_knots, "u"}, std::tuple{s.v_degree, s.v_count, &s.v_knots, "v"}}) {
    if (degree < 1 || degree > NurbsPatch::kMaxDegree)
      return fmt::format("the {} degree must be 1 to {}, not {}", name, NurbsPatch::kMaxDegree, degree);
    if (count < degree + 1)
      return fmt::format("a degree {} surface needs at least {} control points in {}, not {}", degree, degree + 1, name,
                         count);
    const std::size_t want = static_cast<std::size_t>(count + degree + 1);
    if (knots->size() != want)
      return fmt::format("the {} knot vector needs {} knots ({} points + degree {} + 1), not {}", name, want, count,
                         degree, knots->size());
    for (std::size_t i = 0; i < knots->size(); ++i) {
      if (!std::isfinite((*knots)[i])) return fmt::format("{} knot {} is not finite", name, i + 1);
      if (i > 0 && (*knots)[i] < (*knots)[i - 1])
        return fmt::format("the {} knots must not decrease (knot {} is less than knot {})", name, i + 1, i);
    }
    if (!((*knots)[static_cast<std::size_t>(degree)] < (*knots)[static_cast<std::size_t>(count)]))
      return fmt::format("the {} parameter range [knot {}, knot {}] is empty", name, degree + 1, count + 1);
  }
  const std::size_t want = static_cast<std::size_t>(s.u_count) * static_cast<std::size_t>(s.v_count);
  if (s.points.size() != want)
    return fmt::format("a {} × {} surface needs {} control points, not {}", s.u_count, s.v_count, want,
                       s.points.size());
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    if (!finite(s.points[i].p)) return fmt::format("control point {} is not finite", i + 1);
    if (!(s.points[i].w > 0) || !std::isfinite(s.points[i].w))
      return fmt::format("the weight of control point {} must be positive and finite", i + 1);
    if (!finite(s.points[i].w * s.points[i].p))  // the homogeneous point the code works with
      return fmt::format("control point {} times its weight is too large", i + 1);
  }
  const std::size_t pieces = (breaks_of(s.u_knots, s.u_degree, s.u_count).size() - 1) *
                             (breaks_of(s.v_knots, s.v_degree, s.v_count).size() - 1);
  if (pieces > static_cast<std::size_t>(NurbsPatch::kMaxPieces))
    return fmt::format("the surface has {} Bézier pieces (knot spans in u × in v); at most {} are supported", pieces,
                       NurbsPatch::kMaxPieces);
  return {};
}

namespace {

template <class H>
struct Curves {  // several curves over one knot vector: curve c, point i at points[c][i]
  std::vector<double> knots;
  std::vector<std::vector<H>> points;
};

// Boehm's knot insertion, repeated until every knot of the parameter range [knots[p], knots[n]]
// has multiplicity ≥ p. Then on each span [U_i, U_(i+1)] of the range (U_i < U_(i+1)) both ends
// have multiplicity ≥ p, so only the p + 1 basis functions of points i − p … i are non-zero
// there and they are the Bernstein polynomials of the span: those points are its Bézier net.
// The control points are homogeneous, so this is exact for rational curves too.
template <class H>
void insert_to_bezier(Curves<H>& curves, int p) {
  std::vector<double>& U = curves.knots;
  const int n0 = static_cast<int>(curves.points.front().size());
  const double u_hi = U[static_cast<std::size_t>(n0)];
  for (double a : breaks_of(U, p, n0)) {
    for (;;) {
      const auto multiplicity = std::count(U.begin(), U.end(), a);
      if (multiplicity >= p) break;
      const int n = static_cast<int>(curves.points.front().size());
      // The span k that receives a: U_k ≤ a < U_(k+1) inside the range, U_k < a ≤ U_(k+1) at its
      // end; either way p ≤ k ≤ n − 1 and every U_(i+p) − U_i below is positive.
      int k;
      if (a < u_hi) {
        k = static_cast<int>(std::upper_bound(U.begin(), U.end(), a) - U.begin()) - 1;
      } else {
        k = static_cast<int>(std::lower_bound(U.begin(), U.end(), a) - U.begin()) - 1;
      }
      k = std::clamp(k, p, n - 1);
      for (auto& pts : curves.points) {
        std::vector<H> q(static_cast<std::size_t>(n + 1));
        for (int i = 0; i <= k - p; ++i) q[static_cast<std::size_t>(i)] = pts[static_cast<std::size_t>(i)];
        for (int i = k - p + 1; i <= k; ++i) {
          const double alpha = (a - U[static_cast<std::size_t>(i)]) /
                               (U[static_cast<std::size_t>(i + p)] - U[static_cast<std::size_t>(i)]);
          q[static_cast<std::size_t>(i)] =
              pts[static_cast<std::size_t>(i)] * alpha + pts[static_cast<std::size_t>(i - 1)] * (1 - alpha);
        }
        for (int i = k + 1; i <= n; ++i) q[static_cast<std::size_t>(i)] = pts[static_cast<std::size_t>(i - 1)];
        pts = std::move(q);
      }
      U.insert(U.begin() + k + 1, a);
    }
  }
}

// The first point of each Bézier span's net (i − p for span i), in order of the spans.
std::vector<int> span_starts(const std::vector<double>& U, int p, int n) {
  std::vector<int> starts;
  for (int i = p; i < n; ++i)
    if (U[static_cast<std::size_t>(i)] < U[static_cast<std::size_t>(i + 1)]) starts.push_back(i - p);
  return starts;
}

struct H4 {  // homogeneous point with the arithmetic insert_to_bezier needs
  double x, y, z, w;
  H4 operator*(double s) const { return {x * s, y * s, z * s, w * s}; }
  H4 operator+(const H4& b) const { return {x + b.x, y + b.y, z + b.z, w + b.w}; }
};

}  // namespace

struct NurbsPatch::Best {
  double t;
  int piece = 0;
  double s = 0, t_param = 0;
  bool found = false;
  int splits_left = kSplitBudget;
};

NurbsPatch::NurbsPatch(const NurbsSurface& surface, const Transform& world_from_object, bool inverted)
    : TransformedShape(world_from_object, inverted) {
  if (const std::string problem = nurbs_problem(surface); !problem.empty()) throw InputError("nurbs_patch: " + problem);
  p_ = surface.u_degree;
  q_ = surface.v_degree;
  stride_ = (p_ + 1) * (q_ + 1);
  const int nu = surface.u_count, nv = surface.v_count;
  u_min_ = surface.u_knots[static_cast<std::size_t>(p_)];
  u_max_ = surface.u_knots[static_cast<std::size_t>(nu)];
  v_min_ = surface.v_knots[static_cast<std::size_t>(q_)];
  v_max_ = surface.v_knots[static_cast<std::size_t>(nv)];
  u_breaks_ = breaks_of(surface.u_knots, p_, nu);
  v_breaks_ = breaks_of(surface.v_knots, q_, nv);

  // Knot insertion in u on every v-row, then in v on every column of the result.
  Curves<H4> rows{surface.u_knots, {}};
  for (int j = 0; j < nv; ++j) {
    std::vector<H4> row;
    for (int i = 0; i < nu; ++i) {
      const WeightedPoint& c = surface.points[static_cast<std::size_t>(j * nu + i)];
      row.push_back({c.w * c.p.x, c.w * c.p.y, c.w * c.p.z, c.w});
    }
    rows.points.push_back(std::move(row));
  }
  insert_to_bezier(rows, p_);
  const int nu2 = static_cast<int>(rows.points.front().size());
  Curves<H4> columns{surface.v_knots, {}};
  for (int i = 0; i < nu2; ++i) {
    std::vector<H4> column;
    for (int j = 0; j < nv; ++j)
      column.push_back(rows.points[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)]);
    columns.points.push_back(std::move(column));
  }
  insert_to_bezier(columns, q_);
  const int nv2 = static_cast<int>(columns.points.front().size());
  const std::vector<int> u_starts = span_starts(rows.knots, p_, nu2), v_starts = span_starts(columns.knots, q_, nv2);
  pieces_u_ = static_cast<int>(u_starts.size());
  pieces_v_ = static_cast<int>(v_starts.size());
  const int pieces = pieces_u_ * pieces_v_;
  levels_ = pieces <= 4 ? 3 : pieces <= 64 ? 2 : pieces <= 1024 ? 1 : 0;
  while ((1 << piece_bits_) < pieces) ++piece_bits_;
  coord_bits_ = std::min(15, (31 - piece_bits_) / 2);

  Bounds3 all;
  for (const auto& column : columns.points)
    for (const H4& h : column) all.grow(Vec3(h.x / h.w, h.y / h.w, h.z / h.w));
  scale_ = std::max(1e-300, max_component(all.hi - all.lo));

  const std::size_t leaves_per_piece = std::size_t{1} << (2 * levels_);
  const std::size_t boxes_per_piece = node_offset(levels_ + 1);
  control_.resize(static_cast<std::size_t>(pieces) * static_cast<std::size_t>(stride_));
  leaves_.resize(static_cast<std::size_t>(pieces) * leaves_per_piece * static_cast<std::size_t>(stride_));
  boxes_.resize(static_cast<std::size_t>(pieces) * boxes_per_piece);
  for (int a = 0; a < pieces_u_; ++a)
    for (int b = 0; b < pieces_v_; ++b) {
      const std::size_t index = static_cast<std::size_t>(a * pieces_v_ + b);
      Piece piece{index * static_cast<std::size_t>(stride_),
                  u_breaks_[static_cast<std::size_t>(a)],
                  u_breaks_[static_cast<std::size_t>(a + 1)],
                  v_breaks_[static_cast<std::size_t>(b)],
                  v_breaks_[static_cast<std::size_t>(b + 1)],
                  index * boxes_per_piece,
                  index * leaves_per_piece * static_cast<std::size_t>(stride_)};
      Homogeneous* net = &control_[piece.first_control];
      for (int j = 0; j <= q_; ++j)
        for (int i = 0; i <= p_; ++i) {
          const H4& h = columns.points[static_cast<std::size_t>(u_starts[static_cast<std::size_t>(a)] + i)]
                                      [static_cast<std::size_t>(v_starts[static_cast<std::size_t>(b)] + j)];
          net[j * (p_ + 1) + i] = {Vec3(h.x, h.y, h.z), h.w};
        }
      // The quadtree, depth first: each node's net splits into its four children's.
      struct Item {
        std::vector<Homogeneous> c;
        int level, ca, cb;
      };
      std::vector<Item> stack;
      stack.push_back({std::vector<Homogeneous>(net, net + stride_), 0, 0, 0});
      while (!stack.empty()) {
        Item item = std::move(stack.back());
        stack.pop_back();
        const int side = 1 << item.level;
        boxes_[piece.first_box + node_offset(item.level) + static_cast<std::size_t>(item.ca * side + item.cb)] =
            hull_box(item.c.data());
        if (item.level == levels_) {
          std::copy(
              item.c.begin(), item.c.end(),
              leaves_.begin() + static_cast<std::ptrdiff_t>(
                                    piece.first_leaf + static_cast<std::size_t>((item.ca * side + item.cb) * stride_)));
          continue;
        }
        std::vector<Homogeneous> quarters(4 * static_cast<std::size_t>(stride_));
        split(item.c.data(), quarters.data());
        for (int k = 0; k < 4; ++k)
          stack.push_back(
              {std::vector<Homogeneous>(quarters.begin() + k * stride_, quarters.begin() + (k + 1) * stride_),
               item.level + 1, 2 * item.ca + k / 2, 2 * item.cb + k % 2});
      }
      pieces_.push_back(piece);
    }
  tree_.resize(1);
  build_tree(0, 0, pieces_u_, 0, pieces_v_);
}

Bounds3 NurbsPatch::hull_box(const Homogeneous* c) const {
  Bounds3 b;
  for (int k = 0; k < stride_; ++k) b.grow(c[k].wp / c[k].w);
  const double pad = 1e-9 * scale_;  // so that a slab test's rounding never loses the surface
  b.lo = b.lo - Vec3(pad);
  b.hi = b.hi + Vec3(pad);
  return b;
}

// The four quarters of a net (de Casteljau at ½ in s on every row, then in t on every column of
// both halves): quarter 2·ds + dt covers s-half ds and t-half dt.
void NurbsPatch::split(const Homogeneous* c, Homogeneous* quarters) const {
  auto split_curve = [](const Homogeneous* in, int first, int stride, int n, Homogeneous* lo, Homogeneous* hi) {
    Homogeneous work[kMaxOrder];
    for (int k = 0; k <= n; ++k) work[k] = in[first + k * stride];
    for (int level = 0; level <= n; ++level) {
      lo[first + level * stride] = work[0];
      hi[first + (n - level) * stride] = work[n - level];
      for (int k = 0; k < n - level; ++k)
        work[k] = {0.5 * (work[k].wp + work[k + 1].wp), 0.5 * (work[k].w + work[k + 1].w)};
    }
  };
  Homogeneous halves[2][kMaxOrder * kMaxOrder];
  const int row = p_ + 1;
  for (int j = 0; j <= q_; ++j) split_curve(c, j * row, 1, p_, halves[0], halves[1]);
  for (int ds = 0; ds < 2; ++ds)
    for (int i = 0; i <= p_; ++i)
      split_curve(halves[ds], i, row, q_, quarters + (2 * ds) * stride_, quarters + (2 * ds + 1) * stride_);
}

void NurbsPatch::build_tree(std::size_t node, int i0, int i1, int j0, int j1) {
  if (i1 - i0 == 1 && j1 - j0 == 1) {
    const int piece = i0 * pieces_v_ + j0;
    const Piece& pc = pieces_[static_cast<std::size_t>(piece)];
    tree_[node] = {boxes_[pc.first_box], piece, true};
    return;
  }
  const std::size_t first = tree_.size();
  tree_.resize(first + 2);
  if (i1 - i0 >= j1 - j0) {
    const int mid = (i0 + i1) / 2;
    build_tree(first, i0, mid, j0, j1);
    build_tree(first + 1, mid, i1, j0, j1);
  } else {
    const int mid = (j0 + j1) / 2;
    build_tree(first, i0, i1, j0, mid);
    build_tree(first + 1, i0, i1, mid, j1);
  }
  Bounds3 box = tree_[first].box;
  box.grow(tree_[first + 1].box);
  tree_[node] = {box, static_cast<int>(first), false};
}

Bounds3 NurbsPatch::bounds() const {
  if (inverted()) return Bounds3::infinite();
  return world_from_object().bounds(tree_.front().box);
}

void NurbsPatch::evaluate_piece(const Homogeneous* c, double s, double t, Vec3& p, Vec3& ds, Vec3& dt) const {
  double bs[kMaxOrder], dbs[kMaxOrder], bt[kMaxOrder], dbt[kMaxOrder];
  bernstein(p_, s, bs, dbs);
  bernstein(q_, t, bt, dbt);
  // The homogeneous surface A(s, t) = (w·S, w) and its derivatives.
  Vec3 a(0, 0, 0), a_s(0, 0, 0), a_t(0, 0, 0);
  double w = 0, w_s = 0, w_t = 0;
  for (int j = 0; j <= q_; ++j) {
    Vec3 along(0, 0, 0), along_s(0, 0, 0);
    double w_along = 0, w_along_s = 0;
    for (int i = 0; i <= p_; ++i) {
      const Homogeneous& h = c[j * (p_ + 1) + i];
      along += bs[i] * h.wp;
      along_s += dbs[i] * h.wp;
      w_along += bs[i] * h.w;
      w_along_s += dbs[i] * h.w;
    }
    a += bt[j] * along;
    a_s += bt[j] * along_s;
    a_t += dbt[j] * along;
    w += bt[j] * w_along;
    w_s += bt[j] * w_along_s;
    w_t += dbt[j] * w_along;
  }
  // S = A / w, so S_s = (A_s − S·w_s) / w (and the same in t).
  p = a / w;
  ds = (a_s - w_s * p) / w;
  dt = (a_t - w_t * p) / w;
}

void NurbsPatch::evaluate(double u, double v, Vec3& p, Vec3& dp_du, Vec3& dp_dv) const {
  u = std::clamp(u, u_min_, u_max_);
  v = std::clamp(v, v_min_, v_max_);
  const int a =
      std::clamp(static_cast<int>(std::upper_bound(u_breaks_.begin(), u_breaks_.end(), u) - u_breaks_.begin()) - 1, 0,
                 pieces_u_ - 1);
  const int b =
      std::clamp(static_cast<int>(std::upper_bound(v_breaks_.begin(), v_breaks_.end(), v) - v_breaks_.begin()) - 1, 0,
                 pieces_v_ - 1);
  const Piece& piece = pieces_[static_cast<std::size_t>(a * pieces_v_ + b)];
  const double su = piece.u1 - piece.u0, sv = piece.v1 - piece.v0;
  evaluate_piece(&control_[piece.first_control], (u - piece.u0) / su, (v - piece.v0) / sv, p, dp_du, dp_dv);
  dp_du /= su;
  dp_dv /= sv;
}

Vec3 NurbsPatch::point(double u, double v) const {
  Vec3 p, du, dv;
  evaluate(u, v, p, du, dv);
  return p;
}

bool NurbsPatch::newton(const Homogeneous* c, const RayPlanes& planes, double& s, double& t) const {
  const auto piece = [this, c](double a, double b, Vec3& p, Vec3& pa, Vec3& pb) { evaluate_piece(c, a, b, p, pa, pb); };
  return newton_on_ray_planes(planes, 1e-11 * scale_, piece, s, t);
}

void NurbsPatch::solve_piece(int piece, const Homogeneous* c, double s0, double t0, double size, int refine,
                             const RayPlanes& planes, Best& best) const {
  const Homogeneous* net = &control_[pieces_[static_cast<std::size_t>(piece)].first_control];
  constexpr double eps = 1e-9;
  // Newton from (s, t); a root inside this leaf (and the piece) is returned in (s, t).
  auto root_from = [&](double& s, double& t) {
    return newton(net, planes, s, t) && s >= s0 - eps && s <= s0 + size + eps && t >= t0 - eps &&
           t <= t0 + size + eps && s >= -eps && s <= 1 + eps && t >= -eps && t <= 1 + eps;
  };
  auto keep_root = [&](double s, double t) {
    s = std::clamp(s, 0.0, 1.0);
    t = std::clamp(t, 0.0, 1.0);
    Vec3 p, ps, pt;
    evaluate_piece(net, s, t, p, ps, pt);
    const Ray& r = planes.ray;
    const double ray_t = dot(p - r.origin, r.direction) / dot(r.direction, r.direction);
    if (ray_t > planes.t_min && ray_t < best.t) best = {ray_t, piece, s, t, true};
  };
  double s = s0 + 0.5 * size, t = t0 + 0.5 * size;
  if (root_from(s, t)) {
    Vec3 p, ps, pt;
    evaluate_piece(net, std::clamp(s, 0.0, 1.0), std::clamp(t, 0.0, 1.0), p, ps, pt);
    // The Newton system's Jacobian determinant is d·(S_s × S_t) (d = n1 × n2, the ray's
    // direction). Where it changes sign across the leaf, the leaf holds a silhouette and may
    // hold two roots (a grazing ray enters and leaves in it), and Newton may have found the far
    // one: split instead while there are levels left, and at the last level also start Newton
    // from the leaf's corners and keep the nearest root. The leaf's corners and the root stand
    // in for the whole leaf; at a corner of a rational Bézier net the tangents point along the
    // edges of the net's corner (by positive factors), so no evaluation is needed there.
    const Vec3 d = cross(planes.n1, planes.n2);
    const bool front = dot(d, cross(ps, pt)) > 0;
    const int row = p_ + 1;
    auto at = [&](int i, int j) { return c[j * row + i].wp / c[j * row + i].w; };
    // Corner (i, j) with its neighbours along s and t (di, dj: +1 or −1 into the net).
    const int corners[4][4] = {{0, 0, 1, 1}, {p_, 0, -1, 1}, {0, q_, 1, -1}, {p_, q_, -1, -1}};
    bool silhouette = false;
    for (const auto& k : corners) {
      const Vec3 corner = at(k[0], k[1]);
      const Vec3 along_s = (at(k[0] + k[2], k[1]) - corner) * k[2];
      const Vec3 along_t = (at(k[0], k[1] + k[3]) - corner) * k[3];
      const double side = dot(d, cross(along_s, along_t));
      if (side != 0 && (side > 0) != front) silhouette = true;
    }
    if (!silhouette || refine == 0 || best.splits_left <= 0) {
      keep_root(s, t);
      if (!silhouette) return;
    }
  }
  if (refine == 0 || best.splits_left <= 0) {
    // The last level, and Newton from the centre found no root here or one beside a
    // silhouette (it may have gone to the other of two close roots): start from the corners too.
    for (int k = 0; k < 4; ++k) {
      double cs = s0 + (k / 2) * size, ct = t0 + (k % 2) * size;
      if (root_from(cs, ct)) keep_root(cs, ct);
    }
    return;
  }
  Homogeneous quarters[4 * kMaxOrder * kMaxOrder];
  --best.splits_left;
  split(c, quarters);
  const double half = 0.5 * size;
  for (int k = 0; k < 4; ++k) {
    double t_enter = planes.t_min, t_exit = best.t;
    if (!hull_box(quarters + k * stride_).clip(planes.ray, t_enter, t_exit)) continue;
    solve_piece(piece, quarters + k * stride_, s0 + (k / 2) * half, t0 + (k % 2) * half, half, refine - 1, planes,
                best);
  }
}

void NurbsPatch::intersect_piece(int piece, const RayPlanes& planes, Best& best) const {
  const Piece& pc = pieces_[static_cast<std::size_t>(piece)];
  const int n = 1 << levels_;
  struct Node {
    int level, a, b;
  };
  Node stack[4 * 3 + 4];
  int top = 0;
  stack[top++] = {0, 0, 0};
  while (top > 0) {
    const Node node = stack[--top];
    const int side = 1 << node.level;
    double t0 = planes.t_min, t1 = best.t;
    if (!boxes_[pc.first_box + node_offset(node.level) + static_cast<std::size_t>(node.a * side + node.b)].clip(
            planes.ray, t0, t1))
      continue;
    if (node.level == levels_) {
      solve_piece(piece, &leaves_[pc.first_leaf + static_cast<std::size_t>((node.a * n + node.b) * stride_)],
                  node.a / double(n), node.b / double(n), 1.0 / n, kRefineLevels + (3 - levels_), planes, best);
      continue;
    }
    for (int q = 0; q < 4; ++q) stack[top++] = {node.level + 1, 2 * node.a + q / 2, 2 * node.b + q % 2};
  }
}

std::optional<Hit> NurbsPatch::intersect(const Ray& ray, double t_min, double t_max) const {
  const Ray r = object_ray(ray);
  const double len2 = dot(r.direction, r.direction);
  if (!(len2 > 0)) return std::nullopt;
  {
    double t0 = t_min, t1 = t_max;
    if (!tree_.front().box.clip(r, t0, t1)) return std::nullopt;  // most misses end here
  }
  const Vec3 d = r.direction * (1 / std::sqrt(len2));
  const RayPlanes planes = RayPlanes::through(r, d, t_min);
  Best best{t_max};
  std::size_t stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const std::size_t index = stack[--top];
    const TreeNode& node = tree_[index];
    double t0 = t_min, t1 = best.t;
    if (index != 0 && !node.box.clip(r, t0, t1)) continue;
    if (node.leaf) {
      intersect_piece(node.first, planes, best);
      continue;
    }
    stack[top++] = static_cast<std::size_t>(node.first);
    stack[top++] = static_cast<std::size_t>(node.first + 1);
  }
  if (best.splits_left <= 0) [[unlikely]]
    over_budget_.fetch_add(1, std::memory_order_relaxed);
  if (!best.found) return std::nullopt;
  const double top_value = (1 << coord_bits_) - 1;
  const auto qs = static_cast<std::int32_t>(std::lround(best.s * top_value));
  const auto qt = static_cast<std::int32_t>(std::lround(best.t_param * top_value));
  return Hit{best.t, this, (best.piece << (2 * coord_bits_)) | (qs << coord_bits_) | qt};
}

Vec3 NurbsPatch::object_normal(const Vec3& p, std::int32_t part) const {
  const std::int32_t mask = (1 << coord_bits_) - 1;
  const int piece = std::clamp(part >> (2 * coord_bits_), 0, piece_count() - 1);
  const Homogeneous* net = &control_[pieces_[static_cast<std::size_t>(piece)].first_control];
  // (s, t) from the hit, refined by Gauss–Newton on |S(s, t) − p|² (the start is within
  // 2^−coord_bits of the answer).
  double s = ((part >> coord_bits_) & mask) / double(mask), t = (part & mask) / double(mask);
  Vec3 q, ps, pt;
  for (int iteration = 0; iteration < 6; ++iteration) {
    evaluate_piece(net, s, t, q, ps, pt);
    const Vec3 r = p - q;
    const double a = dot(ps, ps), b = dot(ps, pt), c = dot(pt, pt);
    const double det = a * c - b * b;
    if (!(det > 0)) break;
    const double rs = dot(ps, r), rt = dot(pt, r);
    s = std::clamp(s + (c * rs - b * rt) / det, 0.0, 1.0);
    t = std::clamp(t + (a * rt - b * rs) / det, 0.0, 1.0);
  }
  evaluate_piece(net, s, t, q, ps, pt);
  Vec3 n = cross(ps, pt);
  if (length_squared(n) > 1e-30 * scale_ * scale_ * scale_ * scale_) return n;
  // A degenerate point (a collapsed edge, as at the pole of a sphere made of patches): the
  // limit of the normal from just inside the piece.
  const double h = 1e-6;
  evaluate_piece(net, std::clamp(s, h, 1 - h), std::clamp(t, h, 1 - h), q, ps, pt);
  n = cross(ps, pt);
  return length_squared(n) > 0 ? n : Vec3(0, 1, 0);
}

}  // namespace solidray
