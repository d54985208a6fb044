#include "geometry/sphere_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/polynomial_roots.hpp"
#include "core/roots.hpp"

namespace solidray {

namespace {

// Polynomials here are written lowest degree first: p[0] + p[1]·s + … + p[n]·sⁿ.
double evaluate(const double* p, int n, double s) {
  double v = p[n];
  for (int j = n - 1; j >= 0; --j) v = v * s + p[j];
  return v;
}

// The distinct roots in (0, 1) of p (degree ≤ n), ascending. Leading coefficients that are
// rounding noise next to the largest are dropped first (a b_spline through evenly spaced
// collinear points is straight: its cubic terms are 1e-17, not 0), since a Sturm sequence
// started from such a coefficient is meaningless.
int roots_in_unit_interval(const double* p, int n, double* roots) {
  double largest = 0;
  for (int j = 0; j <= n; ++j) largest = std::max(largest, std::abs(p[j]));
  while (n > 0 && std::abs(p[n]) <= 1e-12 * largest) --n;
  if (n < 1) return 0;
  int kept = 0;
  if (n <= 2) {
    // A straight segment's polynomials are quadratics: the closed form (a double root counts once).
    double q[2];
    int k = solve_quadratic(n == 2 ? p[2] : 0, p[1], p[0], q);
    // A double root whose discriminant rounds below 0 is still reported, at the vertex: a
    // constant-radius segment's stationary polynomial is a perfect square, and losing its
    // root loses the ray's entry point (an extra candidate or cut costs nothing: callers
    // evaluate candidates and test the sign between cuts).
    if (k == 0 && n == 2) {
      q[0] = -p[1] / (2 * p[2]);
      k = 1;
    }
    for (int i = 0; i < k; ++i)
      if (q[i] > 0 && q[i] < 1 && (kept == 0 || q[i] > roots[kept - 1])) roots[kept++] = q[i];
    return kept;
  }
  double high_first[kMaxSturmDegree + 1];
  for (int j = 0; j <= n; ++j) high_first[j] = p[n - j];
  int k = solve_polynomial_sturm(high_first, n, 0, 1, roots);
  // Keep the open interval: the ends are examined by the callers anyway.
  for (int i = 0; i < k; ++i)
    if (roots[i] > 0 && roots[i] < 1) roots[kept++] = roots[i];
  return kept;
}

// The signs p takes on [0, 1], bounded by its Bernstein coefficients (p lies within their
// range there): −1 if p ≤ 0 throughout, +1 if p > 0 throughout, 0 when undecided.
int sign_on_unit_interval(const double* p, int n) {
  // b_k = Σ_(j ≤ k) C(k, j)/C(n, j)·p_j.
  static constexpr double binomial[7][7] = {{1}, {1, 1}, {1, 2, 1}, {1, 3, 3, 1}, {1, 4, 6, 4, 1},
                                            {1, 5, 10, 10, 5, 1}, {1, 6, 15, 20, 15, 6, 1}};
  bool all_positive = true, all_nonpositive = true;
  for (int k = 0; k <= n; ++k) {
    double b = 0;
    for (int j = 0; j <= k; ++j) b += binomial[k][j] / binomial[n][j] * p[j];
    all_positive = all_positive && b > 0;
    all_nonpositive = all_nonpositive && b <= 0;
  }
  return all_nonpositive ? -1 : all_positive ? 1 : 0;
}

}  // namespace

SphereSweep::SphereSweep(Kind kind, const std::vector<Sphere>& spheres, const Transform& world_from_object,
                         bool inverted)
    : TransformedShape(world_from_object, inverted) {
  const int n = static_cast<int>(spheres.size());
  if (n < minimum_spheres(kind))
    throw InputError(kind == Kind::linear_spline ? "a linear_spline sphere_sweep needs at least 2 spheres"
                                                 : "a b_spline or cubic_spline sphere_sweep needs at least 4 spheres");
  // The spline's coefficients, applied alike to the centre and the radius (a 4-D spline).
  auto add = [&](const double w[4][4], int first, int degree) {
    Segment seg{};
    seg.degree = degree;
    for (int j = 0; j < 4; ++j) {
      Vec3 c{0, 0, 0};
      double r = 0;
      for (int i = 0; i < 4 && first + i < n; ++i) {
        c = c + w[j][i] * spheres[static_cast<std::size_t>(first + i)].centre;
        r += w[j][i] * spheres[static_cast<std::size_t>(first + i)].radius;
      }
      seg.c[j] = c;
      seg.r[j] = r;
    }
    // Bernstein control points of the cubic (a straight segment's, degree-elevated): the
    // curve lies in their convex hull and |r(s)| is at most the largest |radius| among them.
    const Vec3 b[4] = {seg.c[0], seg.c[0] + seg.c[1] / 3, seg.c[0] + (2 * seg.c[1] + seg.c[2]) / 3,
                       seg.c[0] + seg.c[1] + seg.c[2] + seg.c[3]};
    const double rb[4] = {seg.r[0], seg.r[0] + seg.r[1] / 3, seg.r[0] + (2 * seg.r[1] + seg.r[2]) / 3,
                          seg.r[0] + seg.r[1] + seg.r[2] + seg.r[3]};
    double r_max = 0;
    for (double r : rb) r_max = std::max(r_max, std::abs(r));
    for (const Vec3& p : b) {
      seg.box.grow(p - Vec3(r_max));
      seg.box.grow(p + Vec3(r_max));
    }
    seg.centre = seg.box.centre();
    double far = 0;
    for (const Vec3& p : b) far = std::max(far, length(p - seg.centre));
    seg.reach = far + r_max;
    box_.grow(seg.box);
    segments_.push_back(seg);
  };
  if (kind == Kind::linear_spline) {
    // c(s) = P_i + s·(P_(i+1) − P_i).
    static constexpr double w[4][4] = {{1, 0, 0, 0}, {-1, 1, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}};
    for (int i = 0; i + 1 < n; ++i) add(w, i, 1);
  } else if (kind == Kind::b_spline) {
    // The uniform cubic B-spline: (1−s)³/6, (3s³ − 6s² + 4)/6, (−3s³ + 3s² + 3s + 1)/6, s³/6.
    static constexpr double w[4][4] = {{1.0 / 6, 4.0 / 6, 1.0 / 6, 0},
                                       {-0.5, 0, 0.5, 0},
                                       {0.5, -1, 0.5, 0},
                                       {-1.0 / 6, 0.5, -0.5, 1.0 / 6}};
    for (int i = 0; i + 3 < n; ++i) add(w, i, 3);
  } else {
    // Catmull–Rom: through P_(i+1) at s = 0 and P_(i+2) at s = 1, tangents (P_(i+2) − P_i)/2
    // and (P_(i+3) − P_(i+1))/2.
    static constexpr double w[4][4] = {{0, 1, 0, 0}, {-0.5, 0, 0.5, 0}, {1, -2.5, 2, -0.5}, {-0.5, 1.5, -1.5, 0.5}};
    for (int i = 0; i + 3 < n; ++i) add(w, i, 3);
  }
  build_hierarchy();
}

void SphereSweep::build_hierarchy() {
  constexpr std::size_t kLeafSize = 4;
  if (segments_.size() <= 2 * kLeafSize) return;
  std::vector<std::int32_t> order(segments_.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::int32_t>(i);
  build_node(order, 0, static_cast<std::int32_t>(order.size()));
  // The segments in the hierarchy's order, so that a leaf's are consecutive (a hit's part is
  // an index into this order).
  std::vector<Segment> sorted;
  sorted.reserve(segments_.size());
  for (std::int32_t i : order) sorted.push_back(segments_[static_cast<std::size_t>(i)]);
  segments_ = std::move(sorted);
}

std::int32_t SphereSweep::build_node(std::vector<std::int32_t>& order, std::int32_t first, std::int32_t count) {
  const std::int32_t index = static_cast<std::int32_t>(nodes_.size());
  nodes_.emplace_back();
  Bounds3 box, centres;
  for (std::int32_t i = first; i < first + count; ++i) {
    const Segment& s = segments_[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])];
    box.grow(s.box);
    centres.grow(s.centre);
  }
  nodes_[static_cast<std::size_t>(index)].box = box;
  if (count <= 4) {
    nodes_[static_cast<std::size_t>(index)].first = first;
    nodes_[static_cast<std::size_t>(index)].count = count;
    return index;
  }
  // Median split along the widest spread of the segments' centres.
  const Vec3 extent = centres.hi - centres.lo;
  const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
  const std::int32_t half = count / 2;
  std::nth_element(order.begin() + first, order.begin() + first + half, order.begin() + first + count,
                   [&](std::int32_t a, std::int32_t b) {
                     const double ca = segments_[static_cast<std::size_t>(a)].centre[axis];
                     const double cb = segments_[static_cast<std::size_t>(b)].centre[axis];
                     return ca < cb || (ca == cb && a < b);
                   });
  build_node(order, first, half);
  const std::int32_t right = build_node(order, first + half, count - half);
  nodes_[static_cast<std::size_t>(index)].right = right;
  return index;
}

Vec3 SphereSweep::centre_at(const Segment& seg, double s) {
  return ((seg.c[3] * s + seg.c[2]) * s + seg.c[1]) * s + seg.c[0];
}

double SphereSweep::radius_at(const Segment& seg, double s) {
  return ((seg.r[3] * s + seg.r[2]) * s + seg.r[1]) * s + seg.r[0];
}

Bounds3 SphereSweep::bounds() const {
  if (inverted()) return Bounds3::infinite();
  return world_from_object().bounds(box_);
}

int SphereSweep::segment_intervals(const Segment& seg, const Vec3& base, const Vec3& u, double lo[], double hi[]) {
  const int n = seg.degree;
  // a(s) = u·(c(s) − base); w(s) = (c(s) − base) − a(s)·u, the part across the ray.
  double a[4];
  Vec3 w[4];
  for (int j = 0; j <= n; ++j) {
    const Vec3 e = j == 0 ? seg.c[0] - base : seg.c[j];
    a[j] = dot(u, e);
    w[j] = e - a[j] * u;
  }
  // D(s) = r(s)² − |w(s)|²: ball s meets the ray where D ≥ 0, over τ ∈ a ± √D.
  double D[7] = {0, 0, 0, 0, 0, 0, 0};
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) D[i + j] += seg.r[i] * seg.r[j] - dot(w[i], w[j]);
  const int dn = 2 * n;
  // No ball of the segment meets the ray where D's Bernstein bound is ≤ 0 (most rays that
  // pass the bounding sphere); where it is > 0 throughout, D has no roots to find.
  const int sign = sign_on_unit_interval(D, dn);
  if (sign < 0) return 0;
  double cuts[kMaxSturmDegree + 2];
  int m = 0;
  cuts[m++] = 0;
  if (sign == 0) m += roots_in_unit_interval(D, dn, cuts + 1);
  cuts[m++] = 1;
  // The stationary points of a ∓ √D: 4a′²D − D′² = 0 (degree 4n − 2).
  double ad[3] = {0, 0, 0}, Dd[6] = {0, 0, 0, 0, 0, 0};
  for (int j = 1; j <= n; ++j) ad[j - 1] = j * a[j];
  for (int j = 1; j <= dn; ++j) Dd[j - 1] = j * D[j];
  double ad2[5] = {0, 0, 0, 0, 0};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) ad2[i + j] += ad[i] * ad[j];
  const int pn = 4 * n - 2;
  double P[11] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  for (int i = 0; i <= 2 * n - 2; ++i)
    for (int j = 0; j <= dn; ++j) P[i + j] += 4 * ad2[i] * D[j];
  for (int i = 0; i < dn; ++i)
    for (int j = 0; j < dn; ++j) P[i + j] -= Dd[i] * Dd[j];
  double stationary[kMaxSturmDegree];
  const int ns = roots_in_unit_interval(P, pn, stationary);

  int count = 0, next_stationary = 0;
  bool open = false;
  double cur_lo = 0, cur_hi = 0;
  auto consider = [&](double s) {
    const double av = evaluate(a, n, s), root = std::sqrt(std::max(0.0, evaluate(D, dn, s)));
    cur_lo = std::min(cur_lo, av - root);
    cur_hi = std::max(cur_hi, av + root);
  };
  for (int k = 0; k + 1 < m; ++k) {
    const double s0 = cuts[k], s1 = cuts[k + 1];
    const bool positive = evaluate(D, dn, 0.5 * (s0 + s1)) > 0;
    while (next_stationary < ns && stationary[next_stationary] < s0) ++next_stationary;
    if (!positive) {
      if (open && count < kMaxIntervals) {
        lo[count] = cur_lo;
        hi[count] = cur_hi;
        ++count;
      }
      open = false;
      continue;
    }
    if (!open) {
      open = true;
      cur_lo = std::numeric_limits<double>::infinity();
      cur_hi = -std::numeric_limits<double>::infinity();
      consider(s0);
    }
    // Inside a stretch where the balls meet the ray: the extremes of a ∓ √D are at its ends
    // or at stationary points (adjacent positive pieces, split by a double root of D, join).
    for (int i = next_stationary; i < ns && stationary[i] <= s1; ++i) consider(stationary[i]);
    consider(s1);
  }
  if (open && count < kMaxIntervals) {
    lo[count] = cur_lo;
    hi[count] = cur_hi;
    ++count;
  }
  // A stretch that only touches the ray (D = 0 at a single s) yields an empty interval.
  int kept = 0;
  for (int i = 0; i < count; ++i)
    if (hi[i] > lo[i]) {
      lo[kept] = lo[i];
      hi[kept] = hi[i];
      ++kept;
    }
  return kept;
}

void SphereSweep::object_spans(const Ray& r, SpanList& out) const {
  const double speed = length(r.direction);
  if (!(speed > 0)) return;
  const Vec3 u = r.direction / speed;
  struct Interval {
    double lo, hi;
    std::int32_t part;
  };
  thread_local std::vector<Interval> found;
  found.clear();
  auto visit = [&](std::size_t k) {
    const Segment& seg = segments_[k];
    // Measure τ from the ray's closest approach to the segment's bounding sphere, so that the
    // polynomials' coefficients are O(segment size) wherever the ray starts.
    const Vec3 oc = seg.centre - r.origin;
    const double along = dot(oc, u);
    const Vec3 across = oc - along * u;
    if (dot(across, across) > seg.reach * seg.reach) return;
    double lo[kMaxIntervals], hi[kMaxIntervals];
    const int n = segment_intervals(seg, r.origin + along * u, u, lo, hi);
    for (int i = 0; i < n; ++i)
      found.push_back({(along + lo[i]) / speed, (along + hi[i]) / speed, static_cast<std::int32_t>(k)});
  };
  if (nodes_.empty()) {
    for (std::size_t k = 0; k < segments_.size(); ++k) visit(k);
  } else {
    // Depth-first through the boxes the whole line meets (spans are not clipped to t ≥ 0).
    std::int32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const std::int32_t index = stack[--top];
      const Node& node = nodes_[static_cast<std::size_t>(index)];
      double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
      if (!node.box.clip(r, t0, t1)) continue;
      if (node.count > 0) {
        for (std::int32_t k = node.first; k < node.first + node.count; ++k) visit(static_cast<std::size_t>(k));
      } else {
        stack[top++] = node.right;
        stack[top++] = index + 1;
      }
    }
  }
  if (found.empty()) return;
  // The union of the segments' intervals.
  std::sort(found.begin(), found.end(), [](const Interval& x, const Interval& y) { return x.lo < y.lo; });
  Span cur{{found[0].lo, this, found[0].part}, {found[0].hi, this, found[0].part}};
  for (std::size_t i = 1; i < found.size(); ++i) {
    const Interval& f = found[i];
    if (f.lo <= cur.exit.t) {
      if (f.hi > cur.exit.t) cur.exit = {f.hi, this, f.part};
    } else {
      out.push_back(cur);
      cur = {{f.lo, this, f.part}, {f.hi, this, f.part}};
    }
  }
  out.push_back(cur);
}

std::optional<Hit> SphereSweep::intersect(const Ray& ray, double t_min, double t_max) const {
  thread_local SpanList spans;
  spans.clear();
  object_spans(object_ray(ray), spans);
  for (const Span& s : spans)
    for (const SpanEnd* e : {&s.enter, &s.exit})
      if (e->t > t_min && e->t < t_max) return Hit{e->t, this, e->part};
  return std::nullopt;
}

double SphereSweep::nearest_parameter(const Segment& seg, const Vec3& p, double& q_min) {
  // q(s) = |c(s) − p|² − r(s)², degree 2n; its minimum on [0, 1] is at an end or a root of q′.
  const int n = seg.degree, qn = 2 * n;
  double q[7] = {0, 0, 0, 0, 0, 0, 0};
  for (int i = 0; i <= n; ++i) {
    const Vec3 ei = i == 0 ? seg.c[0] - p : seg.c[i];
    for (int j = 0; j <= n; ++j) {
      const Vec3 ej = j == 0 ? seg.c[0] - p : seg.c[j];
      q[i + j] += dot(ei, ej) - seg.r[i] * seg.r[j];
    }
  }
  double dq[6] = {0, 0, 0, 0, 0, 0};
  for (int j = 1; j <= qn; ++j) dq[j - 1] = j * q[j];
  double roots[kMaxSturmDegree];
  const int k = roots_in_unit_interval(dq, qn - 1, roots);
  double best_s = 0;
  q_min = evaluate(q, qn, 0);
  auto consider = [&](double s) {
    const double v = evaluate(q, qn, s);
    if (v < q_min) {
      q_min = v;
      best_s = s;
    }
  };
  for (int i = 0; i < k; ++i) consider(roots[i]);
  consider(1);
  return best_s;
}

Vec3 SphereSweep::object_normal(const Vec3& p, std::int32_t part) const {
  const Segment& seg = segments_[static_cast<std::size_t>(std::clamp<std::int32_t>(part, 0, static_cast<std::int32_t>(segments_.size()) - 1))];
  double q_min;
  const double s = nearest_parameter(seg, p, q_min);
  const Vec3 n = p - centre_at(seg, s);
  // A point at the centre of a ball of radius 0 has no direction; any will do.
  return length_squared(n) > 0 ? n : Vec3(0, 1, 0);
}

bool SphereSweep::object_inside(const Vec3& p) const {
  for (const Segment& seg : segments_) {
    if (!seg.box.contains(p)) continue;
    double q_min;
    nearest_parameter(seg, p, q_min);
    if (q_min < 0) return true;
  }
  return false;
}

}  // namespace solidray
