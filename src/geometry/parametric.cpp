#include "geometry/parametric.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.hpp"

namespace solidray {

namespace {

constexpr int node_offset(int level) { return ((1 << (2 * level)) - 1) / 3; }

// Central differences in the normalised parameters: a step far below a leaf of the finest
// refinement (1/512) and far above double rounding of values of order one.
constexpr double kStep = 1e-6;

}  // namespace

struct Parametric::Best {
  double t;                        // along the ray
  double s_param = 0, t_param = 0;  // the root's normalised parameters (s along u, t along v)
  bool found = false;
};

Parametric::Parametric(Settings settings, const Transform& world_from_object, bool inverted)
    : TransformedShape(world_from_object, inverted), s_(std::move(settings)) {
  for (const auto& f : s_.functions)
    if (!f) throw InputError("parametric: a function is missing");
  if (!(s_.u2 > s_.u1) || !(s_.v2 > s_.v1))
    throw InputError("parametric: the range <u1, v1>, <u2, v2> must have u2 > u1 and v2 > v1");
  if (s_.sphere_container) {
    container_box_ = {s_.centre - Vec3(s_.radius), s_.centre + Vec3(s_.radius)};
  } else {
    container_box_ = {min(s_.box_lo, s_.box_hi), max(s_.box_lo, s_.box_hi)};
  }
  // The leaves' boxes, then the inner nodes' as the union of their children's.
  constexpr int n = 1 << kLevels;
  boxes_.assign(static_cast<std::size_t>(node_offset(kLevels + 1)), Bounds3{});
  const double size = 1.0 / n;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      boxes_[static_cast<std::size_t>(node_offset(kLevels) + a * n + b)] = piece_box(a * size, b * size, size, 5);
  for (int level = kLevels - 1; level >= 0; --level) {
    const int side = 1 << level;
    for (int a = 0; a < side; ++a)
      for (int b = 0; b < side; ++b) {
        Bounds3 box;
        for (int q = 0; q < 4; ++q)
          box.grow(boxes_[static_cast<std::size_t>(node_offset(level + 1) + (2 * a + q / 2) * 2 * side + 2 * b + q % 2)]);
        boxes_[static_cast<std::size_t>(node_offset(level) + a * side + b)] = box;
      }
  }
  if (boxes_.front().empty()) throw InputError("parametric: the functions give no finite point over the range");
  const Vec3 extent = boxes_.front().hi - boxes_.front().lo;
  scale_ = std::max(1e-6, max_component(extent));
}

void Parametric::evaluate(double s, double t, Vec3& p, Vec3& ps, Vec3& pt) const {
  p = point(s, t);
  ps = (point(s + kStep, t) - point(s - kStep, t)) * (0.5 / kStep);
  pt = (point(s, t + kStep) - point(s, t - kStep)) * (0.5 / kStep);
}

Vec3 Parametric::point(double s, double t) const {
  const double u = s_.u1 + s * (s_.u2 - s_.u1), v = s_.v1 + t * (s_.v2 - s_.v1);
  return {(*s_.functions[0])(u, v, 0), (*s_.functions[1])(u, v, 0), (*s_.functions[2])(u, v, 0)};
}

bool Parametric::in_container(const Vec3& p) const {
  if (s_.sphere_container) return length_squared(p - s_.centre) <= s_.radius * s_.radius;
  return container_box_.contains(p);
}

Bounds3 Parametric::piece_box(double s0, double t0, double size, int n) const {
  // The box of n × n samples (the corners included), which holds the bilinear interpolant
  // of the samples, grown by how far a smooth surface can stray from that interpolant
  // between samples: (δ²/8)·|S''| for a spacing δ, estimated from the samples' second
  // differences (δ²·S'') — taken four times over, as the margin for functions that bend
  // more between samples than at them.
  Bounds3 box;
  Vec3 bend(0.0);
  std::array<Vec3, 9 * 9> grid;
  const auto at = [&](int i, int j) -> Vec3& { return grid[static_cast<std::size_t>(i * n + j)]; };
  const double step = size / (n - 1);
  bool all_finite = true;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Vec3 p = point(s0 + i * step, t0 + j * step);
      at(i, j) = p;
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        all_finite = false;
        continue;
      }
      box.grow(p);
    }
  if (box.empty()) return box;
  if (!all_finite) return Bounds3::infinite();  // a pole inside the piece: no bound from samples
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (i > 0 && i + 1 < n) bend = max(bend, abs(at(i - 1, j) - 2.0 * at(i, j) + at(i + 1, j)));
      if (j > 0 && j + 1 < n) bend = max(bend, abs(at(i, j - 1) - 2.0 * at(i, j) + at(i, j + 1)));
      if (i + 1 < n && j + 1 < n) bend = max(bend, abs(at(i, j) - at(i + 1, j) - at(i, j + 1) + at(i + 1, j + 1)));
    }
  const Vec3 pad = 0.5 * bend + Vec3(1e-9 * std::max(1.0, max_component(abs(box.lo)) + max_component(abs(box.hi))));
  return {box.lo - pad, box.hi + pad};
}

Bounds3 Parametric::bounds() const {
  if (inverted()) return Bounds3::infinite();
  Bounds3 b = boxes_.front();
  b.lo = max(b.lo, container_box_.lo);
  b.hi = min(b.hi, container_box_.hi);
  if (b.empty()) return b;
  return world_from_object().bounds(b);
}

void Parametric::solve_piece(double s0, double t0, double size, int refine, const Ray& r, const RayPlanes& planes,
                             Best& best) const {
  constexpr double eps = 1e-9;
  // Newton in the piece's own coordinates (a, b) ∈ [0, 1]², so that it gives up once it
  // strays half a piece beyond this one (the root it heads for is a neighbour's).
  const auto surface = [&](double a, double b, Vec3& p, Vec3& pa, Vec3& pb) {
    evaluate(s0 + a * size, t0 + b * size, p, pa, pb);
    pa = pa * size;
    pb = pb * size;
  };
  auto root_from = [&](double& s, double& t) {
    double a = (s - s0) / size, b = (t - t0) / size;
    if (!newton_on_ray_planes(planes, 1e-10 * scale_, surface, a, b)) return false;
    s = s0 + a * size;
    t = t0 + b * size;
    return s >= s0 - eps && s <= s0 + size + eps && t >= t0 - eps && t <= t0 + size + eps && s >= -eps &&
           s <= 1 + eps && t >= -eps && t <= 1 + eps;
  };
  auto keep_root = [&](double s, double t) {
    s = std::clamp(s, 0.0, 1.0);
    t = std::clamp(t, 0.0, 1.0);
    const Vec3 p = point(s, t);
    if (!in_container(p)) return;
    const double along = dot(p - r.origin, r.direction) / dot(r.direction, r.direction);
    if (along > planes.t_min && along < best.t) best = {along, s, t, true};
  };
  double s = s0 + 0.5 * size, t = t0 + 0.5 * size;
  if (root_from(s, t)) {
    // Newton's Jacobian determinant has the sign of d·(Ss × St) (d along the ray). A corner
    // of the piece where it differs from the root's marks a silhouette in the piece, which
    // may hold a second, nearer root: split it while levels are left, and at the last level
    // also start from the corners.
    Vec3 p, ps, pt;
    evaluate(std::clamp(s, 0.0, 1.0), std::clamp(t, 0.0, 1.0), p, ps, pt);
    const Vec3 d = cross(planes.n1, planes.n2);
    const bool front = dot(d, cross(ps, pt)) > 0;
    bool silhouette = false;
    for (int k = 0; k < 4 && !silhouette; ++k) {
      Vec3 q, qs, qt;
      evaluate(s0 + (k / 2) * size, t0 + (k % 2) * size, q, qs, qt);
      const double side = dot(d, cross(qs, qt));
      silhouette = side != 0 && (side > 0) != front;
    }
    if (!silhouette || refine == 0) {
      keep_root(s, t);
      if (!silhouette) return;
    }
  }
  if (refine == 0) {
    for (int k = 0; k < 4; ++k) {
      double cs = s0 + (k / 2) * size, ct = t0 + (k % 2) * size;
      if (root_from(cs, ct)) keep_root(cs, ct);
    }
    return;
  }
  const double half = 0.5 * size;
  for (int q = 0; q < 4; ++q) {
    const double qs = s0 + (q / 2) * half, qt = t0 + (q % 2) * half;
    double a = planes.t_min, b = best.t;
    const Bounds3 box = piece_box(qs, qt, half, 3);
    if (box.empty() || !box.clip(r, a, b)) continue;
    solve_piece(qs, qt, half, refine - 1, r, planes, best);
  }
}

std::optional<Hit> Parametric::intersect(const Ray& ray, double t_min, double t_max) const {
  const Ray r = object_ray(ray);
  const double len2 = dot(r.direction, r.direction);
  if (!(len2 > 0)) return std::nullopt;
  {
    double a = t_min, b = t_max;
    if (!container_box_.clip(r, a, b) || !boxes_.front().clip(r, a, b)) return std::nullopt;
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
    const Bounds3& box = boxes_[static_cast<std::size_t>(node_offset(node.level) + node.a * side + node.b)];
    double a = t_min, b = best.t;
    if (box.empty() || !box.clip(r, a, b)) continue;
    if (node.level == kLevels) {
      solve_piece(node.a / double(n), node.b / double(n), 1.0 / n, kRefineLevels, r, planes, best);
      continue;
    }
    for (int q = 0; q < 4; ++q) stack[top++] = {node.level + 1, 2 * node.a + q / 2, 2 * node.b + q % 2};
  }
  if (!best.found) return std::nullopt;
  return Hit{best.t, this, encode_parameters(best.s_param, best.t_param)};
}

void Parametric::parameters_at(const Vec3& p, std::int32_t part, double& s, double& t) const {
  refine_parameters([this](double a, double b, Vec3& q, Vec3& qa, Vec3& qb) { evaluate(a, b, q, qa, qb); }, p, part, s,
                    t);
}

bool Parametric::object_uv(const Vec3& p, std::int32_t part, Vec3& uv) const {
  double s, t;
  parameters_at(p, part, s, t);
  uv = {s_.u1 + s * (s_.u2 - s_.u1), s_.v1 + t * (s_.v2 - s_.v1), 0};
  return true;
}

Vec3 Parametric::object_normal(const Vec3& p, std::int32_t part) const {
  double s, t;
  parameters_at(p, part, s, t);
  Vec3 q, ps, pt;
  evaluate(s, t, q, ps, pt);
  Vec3 n = cross(ps, pt);
  if (length_squared(n) > 1e-24 * scale_ * scale_ * scale_ * scale_) return n;
  // A degenerate point (a pole, a collapsed edge): the normal from just beside it.
  const double h = 1e-4;
  evaluate(std::clamp(s, h, 1 - h), std::clamp(t, h, 1 - h), q, ps, pt);
  n = cross(ps, pt);
  return length_squared(n) > 0 ? n : Vec3(0, 1, 0);
}

}  // namespace solidray
