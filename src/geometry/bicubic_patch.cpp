#include "geometry/bicubic_patch.hpp"
#include "geometry/surface_uv.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace solidray {

namespace {

// The cubic Bernstein basis and its derivative at t.
void bernstein(double t, double b[4], double db[4]) {
  const double s = 1 - t;
  b[0] = s * s * s;
  b[1] = 3 * t * s * s;
  b[2] = 3 * t * t * s;
  b[3] = t * t * t;
  db[0] = -3 * s * s;
  db[1] = 3 * s * s - 6 * t * s;
  db[2] = 6 * t * s - 3 * t * t;
  db[3] = 3 * t * t;
}

// de Casteljau at ½ on the four points c[first], c[first + stride], …: the two halves.
void split_curve(const Vec3* c, int first, int stride, Vec3* lo, Vec3* hi) {
  const Vec3 p0 = c[first], p1 = c[first + stride], p2 = c[first + 2 * stride], p3 = c[first + 3 * stride];
  const Vec3 a = 0.5 * (p0 + p1), b = 0.5 * (p1 + p2), d = 0.5 * (p2 + p3);
  const Vec3 ab = 0.5 * (a + b), bd = 0.5 * (b + d);
  const Vec3 mid = 0.5 * (ab + bd);
  lo[first] = p0;
  lo[first + stride] = a;
  lo[first + 2 * stride] = ab;
  lo[first + 3 * stride] = mid;
  hi[first] = mid;
  hi[first + stride] = bd;
  hi[first + 2 * stride] = d;
  hi[first + 3 * stride] = p3;
}

using Control = std::array<Vec3, 16>;

// The four quarters of a patch (control index 4·row + column, the row along v): quarter
// 2·du + dv covers u-half du and v-half dv.
void split_patch(const Control& c, Control quarters[4]) {
  Control u_half[2];
  for (int row = 0; row < 4; ++row) split_curve(c.data(), 4 * row, 1, u_half[0].data(), u_half[1].data());
  for (int du = 0; du < 2; ++du)
    for (int col = 0; col < 4; ++col)
      split_curve(u_half[du].data(), col, 4, quarters[2 * du].data(), quarters[2 * du + 1].data());
}

Bounds3 hull_box(const Control& c, double pad) {
  Bounds3 b;
  for (const Vec3& p : c) b.grow(p);
  b.lo = b.lo - Vec3(pad);
  b.hi = b.hi + Vec3(pad);
  return b;
}

constexpr int node_offset(int level) { return ((1 << (2 * level)) - 1) / 3; }

}  // namespace

struct BicubicPatch::Best {
  double t;
  double u = 0, v = 0;
  bool found = false;
};

BicubicPatch::BicubicPatch(const std::array<Vec3, 16>& control_points, const Transform& world_from_object,
                           bool inverted)
    : TransformedShape(world_from_object, inverted), control_(control_points) {
  for (const Vec3& p : control_)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw InputError("bicubic_patch: a control point is not finite");
  const Bounds3 all = hull_box(control_, 0);
  scale_ = std::max(1e-300, max_component(all.hi - all.lo));
  const double pad = 1e-9 * scale_;  // so that a slab test's rounding never loses the surface
  constexpr int n = 1 << kLevels;
  boxes_.resize(static_cast<std::size_t>(node_offset(kLevels + 1)));
  leaves_.resize(static_cast<std::size_t>(n * n));
  // Depth first: each node's control points split into its four children's.
  struct Item {
    Control c;
    int level, a, b;
  };
  std::vector<Item> stack{{control_, 0, 0, 0}};
  while (!stack.empty()) {
    const Item item = stack.back();
    stack.pop_back();
    const int side = 1 << item.level;
    boxes_[static_cast<std::size_t>(node_offset(item.level) + item.a * side + item.b)] = hull_box(item.c, pad);
    if (item.level == kLevels) {
      leaves_[static_cast<std::size_t>(item.a * n + item.b)] = item.c;
      continue;
    }
    Control quarters[4];
    split_patch(item.c, quarters);
    for (int q = 0; q < 4; ++q) stack.push_back({quarters[q], item.level + 1, 2 * item.a + q / 2, 2 * item.b + q % 2});
  }
}

Bounds3 BicubicPatch::bounds() const {
  if (inverted()) return Bounds3::infinite();
  return world_from_object().bounds(boxes_.front());
}

void BicubicPatch::evaluate(double u, double v, Vec3& p, Vec3& dp_du, Vec3& dp_dv) const {
  double bu[4], dbu[4], bv[4], dbv[4];
  bernstein(u, bu, dbu);
  bernstein(v, bv, dbv);
  p = dp_du = dp_dv = Vec3(0, 0, 0);
  for (int row = 0; row < 4; ++row) {
    Vec3 along{0, 0, 0}, along_du{0, 0, 0};
    for (int col = 0; col < 4; ++col) {
      along = along + bu[col] * control_[static_cast<std::size_t>(4 * row + col)];
      along_du = along_du + dbu[col] * control_[static_cast<std::size_t>(4 * row + col)];
    }
    p = p + bv[row] * along;
    dp_du = dp_du + bv[row] * along_du;
    dp_dv = dp_dv + dbv[row] * along;
  }
}

Vec3 BicubicPatch::point(double u, double v) const {
  Vec3 p, du, dv;
  evaluate(u, v, p, du, dv);
  return p;
}

bool BicubicPatch::newton(const RayPlanes& planes, double& u, double& v) const {
  const auto surface = [this](double a, double b, Vec3& p, Vec3& pa, Vec3& pb) { evaluate(a, b, p, pa, pb); };
  return newton_on_ray_planes(planes, 1e-11 * scale_, surface, u, v);
}

void BicubicPatch::solve_piece(const Control& c, double u0, double v0, double size, int refine, const Ray& r,
                               const RayPlanes& planes, Best& best) const {
  constexpr double eps = 1e-9;
  // Newton from (u, v); a root inside this piece (and the patch) is returned in (u, v).
  auto root_from = [&](double& u, double& v) {
    return newton(planes, u, v) && u >= u0 - eps && u <= u0 + size + eps && v >= v0 - eps && v <= v0 + size + eps &&
           u >= -eps && u <= 1 + eps && v >= -eps && v <= 1 + eps;
  };
  auto keep_root = [&](double u, double v) {
    u = std::clamp(u, 0.0, 1.0);
    v = std::clamp(v, 0.0, 1.0);
    const double t = dot(point(u, v) - r.origin, r.direction) / dot(r.direction, r.direction);
    if (t > planes.t_min && t < best.t) best = {t, u, v, true};
  };
  double u = u0 + 0.5 * size, v = v0 + 0.5 * size;
  if (root_from(u, v)) {
    Vec3 p, pu, pv;
    evaluate(std::clamp(u, 0.0, 1.0), std::clamp(v, 0.0, 1.0), p, pu, pv);
    // Newton's Jacobian determinant is d·(P_u × P_v) (d = n1 × n2, along the ray). If its sign
    // at a corner of the piece differs from the root's, the piece holds a silhouette and may
    // hold a second, nearer root (a grazing ray enters and leaves in it): split it while levels
    // are left, and at the last level also start Newton from the piece's corners and keep the
    // nearest root. At a Bézier net's corner the tangents run along the net's corner edges.
    const Vec3 d = cross(planes.n1, planes.n2);
    const bool front = dot(d, cross(pu, pv)) > 0;
    bool silhouette = false;
    const int corners[4][4] = {{0, 0, 1, 1}, {3, 0, -1, 1}, {0, 3, 1, -1}, {3, 3, -1, -1}};  // column, row, steps
    for (const auto& k : corners) {
      const Vec3 corner = c[static_cast<std::size_t>(4 * k[1] + k[0])];
      const Vec3 along_u = (c[static_cast<std::size_t>(4 * k[1] + k[0] + k[2])] - corner) * k[2];
      const Vec3 along_v = (c[static_cast<std::size_t>(4 * (k[1] + k[3]) + k[0])] - corner) * k[3];
      const double side = dot(d, cross(along_u, along_v));
      if (side != 0 && (side > 0) != front) silhouette = true;
    }
    if (!silhouette || refine == 0) {
      keep_root(u, v);
      if (!silhouette) return;
    }
  }
  if (refine == 0) {
    // The last level, and Newton from the centre found no root here or one beside a
    // silhouette (it may have gone to the other of two close roots): start from the corners too.
    for (int k = 0; k < 4; ++k) {
      double cu = u0 + (k / 2) * size, cv = v0 + (k % 2) * size;
      if (root_from(cu, cv)) keep_root(cu, cv);
    }
    return;
  }
  Control quarters[4];
  split_patch(c, quarters);
  const double half = 0.5 * size;
  const double pad = 1e-9 * scale_;
  for (int q = 0; q < 4; ++q) {
    double t0 = planes.t_min, t1 = best.t;
    if (!hull_box(quarters[q], pad).clip(r, t0, t1)) continue;
    solve_piece(quarters[q], u0 + (q / 2) * half, v0 + (q % 2) * half, half, refine - 1, r, planes, best);
  }
}

std::optional<Hit> BicubicPatch::intersect(const Ray& ray, double t_min, double t_max) const {
  const Ray r = object_ray(ray);
  const double len2 = dot(r.direction, r.direction);
  if (!(len2 > 0)) return std::nullopt;
  {
    double t0 = t_min, t1 = t_max;
    if (!boxes_.front().clip(r, t0, t1)) return std::nullopt;
  }
  const Vec3 d = r.direction * (1 / std::sqrt(len2));
  const RayPlanes planes = RayPlanes::through(r, d, t_min);
  Best best{t_max};

  constexpr int n = 1 << kLevels;
  struct Node {
    int level, a, b;
  };
  Node stack[4 * kLevels + 4];
  int top = 0;
  stack[top++] = {0, 0, 0};
  while (top > 0) {
    const Node node = stack[--top];
    const int side = 1 << node.level;
    double t0 = t_min, t1 = best.t;
    if (!boxes_[static_cast<std::size_t>(node_offset(node.level) + node.a * side + node.b)].clip(r, t0, t1)) continue;
    if (node.level == kLevels) {
      solve_piece(leaves_[static_cast<std::size_t>(node.a * n + node.b)], node.a / double(n), node.b / double(n),
                  1.0 / n, kRefineLevels, r, planes, best);
      continue;
    }
    for (int q = 0; q < 4; ++q) stack[top++] = {node.level + 1, 2 * node.a + q / 2, 2 * node.b + q % 2};
  }
  if (!best.found) return std::nullopt;
  return Hit{best.t, this, encode_parameters(best.u, best.v)};
}

void BicubicPatch::parameters_at(const Vec3& p, std::int32_t part, double& u, double& v) const {
  refine_parameters([this](double a, double b, Vec3& q, Vec3& qa, Vec3& qb) { evaluate(a, b, q, qa, qb); }, p, part, u,
                    v);
}

// POV-Ray 3.7: the patch's own parameters (u along a row of control points, v across the
// rows), mapped bilinearly onto the corners' uv_vectors (default <0,0> <1,0> <1,1> <0,1>).
bool BicubicPatch::object_uv(const Vec3& p, std::int32_t part, Vec3& uv) const {
  double u, v;
  parameters_at(p, part, u, v);
  uv = bilinear_uv(uv_corners_.data(), u, v);
  return true;
}

Vec3 BicubicPatch::object_normal(const Vec3& p, std::int32_t part) const {
  double u, v;
  parameters_at(p, part, u, v);
  Vec3 q, pu, pv;
  evaluate(u, v, q, pu, pv);
  Vec3 n = cross(pu, pv);
  if (length_squared(n) > 1e-30 * scale_ * scale_ * scale_ * scale_) return n;
  // A degenerate point (a collapsed edge: one derivative vanishes): the limit of the normal
  // from just inside the patch.
  const double h = 1e-6;
  evaluate(std::clamp(u, h, 1 - h), std::clamp(v, h, 1 - h), q, pu, pv);
  n = cross(pu, pv);
  return length_squared(n) > 0 ? n : Vec3(0, 1, 0);
}

}  // namespace solidray
