#include "geometry/superellipsoid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/small_sort.hpp"

namespace solidray {

namespace {

constexpr double smallest_exponent = 1e-3;
constexpr double cube_pad = 1e-9;     // the chord is clipped to the cube grown by this
constexpr int samples_per_piece = 16;  // non-convex shapes: sign changes searched at these
constexpr int max_crossings = 128;

}  // namespace

Superellipsoid::Superellipsoid(double e, double n, const Transform& world_from_object, bool inverted)
    : TransformedShape(world_from_object, inverted) {
  if (!(e > 0) || !(n > 0) || !std::isfinite(e) || !std::isfinite(n))
    throw InputError("superellipsoid: both exponents must be positive");
  e = std::max(e, smallest_exponent);
  n = std::max(n, smallest_exponent);
  a_ = 2 / e;
  c_ = 2 / n;
  c_over_a_ = e / n;
  convex_ = e <= 2 && n <= 2;
}

Bounds3 Superellipsoid::bounds() const {
  if (inverted()) return Bounds3::infinite();
  return world_from_object().bounds(Bounds3{Vec3(-1), Vec3(1)});
}

double Superellipsoid::level(const Vec3& p) const {
  const double s = std::pow(std::abs(p.x), a_) + std::pow(std::abs(p.y), a_);
  return std::pow(s, c_over_a_) + std::pow(std::abs(p.z), c_) - 1;
}

bool Superellipsoid::object_inside(const Vec3& p) const { return level(p) <= 0; }

Vec3 Superellipsoid::object_normal(const Vec3& p, std::int32_t) const {
  // ∂/∂x of (|x|^a + |y|^a)^(c/a) is c·s^(c/a − 1)·|x|^(a − 1)·sign(x), s = |x|^a + |y|^a;
  // ∂/∂z of |z|^c is c·|z|^(c − 1)·sign(z). The common factor c is dropped.
  const double ax = std::abs(p.x), ay = std::abs(p.y), az = std::abs(p.z);
  const double s = std::pow(ax, a_) + std::pow(ay, a_);
  Vec3 g(0);
  if (s > 0) {
    const double k = std::pow(s, c_over_a_ - 1);
    if (ax > 0) g.x = std::copysign(k * std::pow(ax, a_ - 1), p.x);
    if (ay > 0) g.y = std::copysign(k * std::pow(ay, a_ - 1), p.y);
  }
  if (az > 0) g.z = std::copysign(std::pow(az, c_ - 1), p.z);
  const double len2 = length_squared(g);
  if (len2 > 0 && std::isfinite(len2)) return g;
  // A cusp (or a gradient beyond range): the axis the point lies farthest along.
  if (ax >= ay && ax >= az) return {std::copysign(1.0, p.x), 0, 0};
  if (ay >= az) return {0, std::copysign(1.0, p.y), 0};
  return {0, 0, std::copysign(1.0, p.z)};
}

double Superellipsoid::crossing(const Ray& r, double lo, double f_lo, double hi, double f_hi) const {
  // Regula falsi, Illinois variant (the end that stays has its value halved), with a
  // bisection whenever the bracket does not shrink by half in a step: the root to the last
  // bits in ~10–20 evaluations.
  int side = 0;
  for (int i = 0; i < 200; ++i) {
    const double width = hi - lo;
    double t = (f_hi != f_lo) ? hi - f_hi * width / (f_hi - f_lo) : 0.5 * (lo + hi);
    if (!(t > lo && t < hi)) t = 0.5 * (lo + hi);
    if (!(t > lo && t < hi)) break;  // no double between the ends
    const double f = level(r.at(t));
    if (f == 0) return t;
    if ((f < 0) == (f_lo < 0)) {
      lo = t;
      f_lo = f;
      if (side == -1) f_hi *= 0.5;
      side = -1;
    } else {
      hi = t;
      f_hi = f;
      if (side == 1) f_lo *= 0.5;
      side = 1;
    }
    if (hi - lo > 0.5 * width) {  // slow progress: bisect once
      const double m = 0.5 * (lo + hi);
      if (!(m > lo && m < hi)) break;
      const double fm = level(r.at(m));
      if (fm == 0) return m;
      if ((fm < 0) == (f_lo < 0)) {
        lo = m;
        f_lo = fm;
      } else {
        hi = m;
        f_hi = fm;
      }
      side = 0;
    }
  }
  return 0.5 * (lo + hi);
}

bool Superellipsoid::norm_along(const Ray& r, double t, double& h, double& dh) const {
  // h = (s^(c/a) + |z|^c)^(1/c), s = |x|^a + |y|^a; its gradient is
  // h^(1−c)·(s^(c/a−1)·|x|^(a−1)·sign x, s^(c/a−1)·|y|^(a−1)·sign y, |z|^(c−1)·sign z), each
  // lower power the higher one divided by its base (five pow calls in all).
  const Vec3 p = r.at(t);
  const double ax = std::abs(p.x), ay = std::abs(p.y), az = std::abs(p.z);
  const double px = std::pow(ax, a_), py = std::pow(ay, a_), pz = std::pow(az, c_);
  const double s = px + py;
  const double ps = std::pow(s, c_over_a_);
  const double sum = ps + pz;
  h = std::pow(sum, 1 / c_);
  if (!(sum > 0)) return false;  // the centre: no gradient
  const double k = h / sum;      // h^(1−c)
  const double kxy = s > 0 ? k * ps / s : 0;
  const Vec3 g(ax > 0 ? std::copysign(kxy * px / ax, p.x) : 0, ay > 0 ? std::copysign(kxy * py / ay, p.y) : 0,
               az > 0 ? std::copysign(k * pz / az, p.z) : 0);
  dh = dot(g, r.direction);
  return std::isfinite(h) && std::isfinite(dh);
}

int Superellipsoid::newton_crossings(const Ray& r, double t0, double t1, double* t, bool entry_only) const {
  // h is convex along the ray, so Newton's method on h − 1 from an end of the chord, where
  // h ≥ 1, moves monotonically towards the nearest root without passing it (the tangent
  // lies below h). It ends in a miss as soon as h is not falling any more (the minimum is
  // passed: h > 1 everywhere on that side) or the tangent's root lies beyond the far end
  // (h ≥ the tangent > 0 up to there). Returns 0 or 2, or −1 where it cannot decide (a
  // gradient out of range): the caller then brackets. With entry_only, only the first
  // root is looked for, and 1 is returned when it is found.
  double ends[2];
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? 1.0 : -1.0;  // the direction Newton walks in t
    const double far = side == 0 ? t1 : t0;
    double x = side == 0 ? t0 : t1;
    bool done = false;
    for (int i = 0; i < 60 && !done; ++i) {
      double h, dh;
      if (!norm_along(r, x, h, dh)) return -1;
      const double g = h - 1;
      if (g <= 0) {
        done = true;  // the chord's end itself is in the solid (it touches the cube)
        break;
      }
      const double slope = sign * dh;  // < 0 while h falls in the walking direction
      if (!(slope < 0)) return 0;
      const double next = x - sign * g / slope;
      const double step = std::abs(next - x);
      if (side == 0 ? !(next < far) : !(next > far)) return 0;
      x = next;
      if (step <= 4 * std::numeric_limits<double>::epsilon() * (std::abs(x) + std::abs(t1 - t0))) done = true;
    }
    if (!done) return -1;
    ends[side] = x;
    if (entry_only) {
      t[0] = x;
      return 1;
    }
  }
  if (!(ends[0] <= ends[1])) return -1;
  t[0] = ends[0];
  t[1] = ends[1];
  return 2;
}

bool Superellipsoid::inside_point(const Ray& r, double lo, double hi, double& m, double& fm) const {
  // Golden sections towards the lowest level (exact for a quasi-convex level, a local
  // search otherwise), until a point inside turns up or the bracket is a billionth of the
  // segment (a graze).
  constexpr double g = 0.6180339887498949;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f_x1 = level(r.at(x1)), f_x2 = level(r.at(x2));
  const double stop = 1e-9 * (hi - lo);
  while (!(f_x1 < 0) && !(f_x2 < 0) && hi - lo > stop) {
    if (f_x1 < f_x2) {
      hi = x2, x2 = x1, f_x2 = f_x1;
      x1 = hi - g * (hi - lo), f_x1 = level(r.at(x1));
    } else {
      lo = x1, x1 = x2, f_x1 = f_x2;
      x2 = lo + g * (hi - lo), f_x2 = level(r.at(x2));
    }
  }
  if (!(f_x1 < 0) && !(f_x2 < 0)) return false;
  m = f_x1 < f_x2 ? x1 : x2;
  fm = std::min(f_x1, f_x2);
  return true;
}

bool Superellipsoid::chord(const Ray& r, double& t0, double& t1) {
  t0 = -std::numeric_limits<double>::infinity();
  t1 = std::numeric_limits<double>::infinity();
  return Bounds3{Vec3(-1 - cube_pad), Vec3(1 + cube_pad)}.clip(r, t0, t1) && t0 < t1 && std::isfinite(t0) &&
         std::isfinite(t1);  // (infinite for a zero direction)
}

int Superellipsoid::crossings(const Ray& r, double* t) const {
  double t0, t1;
  if (!chord(r, t0, t1)) return 0;
  if (convex_) {
    const int n = newton_crossings(r, t0, t1, t, false);
    if (n >= 0) return n;
  }
  int count = 0;
  const double f0 = level(r.at(t0)), f1 = level(r.at(t1));
  if (convex_) {
    // Where Newton could not decide: one interval at most; find a point inside by golden
    // sections of the quasi-convex level, or stop once the bracket is a billionth of the
    // chord (a graze).
    double m = 0, fm = 0;
    bool found = false;
    if (f0 < 0) {
      m = t0, fm = f0, found = true;
    } else if (f1 < 0) {
      m = t1, fm = f1, found = true;
    } else {
      found = inside_point(r, t0, t1, m, fm);
    }
    if (!found) return 0;
    t[count++] = f0 < 0 ? t0 : crossing(r, t0, f0, m, fm);
    t[count++] = f1 < 0 ? t1 : crossing(r, m, fm, t1, f1);
    return count;
  }
  // A star: pieces between the planes x = 0, y = 0, z = 0, x = y and x = −y, each sampled.
  double cuts[7];
  int n_cuts = 0;
  auto cut = [&](double num, double den) {  // where num + t·den = 0
    if (den == 0) return;
    const double s = -num / den;
    if (s > t0 && s < t1) cuts[n_cuts++] = s;
  };
  cut(r.origin.x, r.direction.x);
  cut(r.origin.y, r.direction.y);
  cut(r.origin.z, r.direction.z);
  cut(r.origin.x - r.origin.y, r.direction.x - r.direction.y);
  cut(r.origin.x + r.origin.y, r.direction.x + r.direction.y);
  sort_small(cuts, cuts + n_cuts);
  double piece_lo = t0, f_piece_lo = f0;
  for (int k = 0; k <= n_cuts && count + 2 <= max_crossings; ++k) {
    const double piece_hi = k < n_cuts ? cuts[k] : t1;
    if (!(piece_hi > piece_lo)) continue;
    double ts[samples_per_piece + 1], fs[samples_per_piece + 1];
    ts[0] = piece_lo, fs[0] = f_piece_lo;
    for (int i = 1; i <= samples_per_piece; ++i) {
      ts[i] = i == samples_per_piece ? piece_hi : piece_lo + (piece_hi - piece_lo) * i / samples_per_piece;
      fs[i] = i == samples_per_piece && k == n_cuts ? f1 : level(r.at(ts[i]));
    }
    for (int i = 1; i <= samples_per_piece && count + 2 <= max_crossings; ++i) {
      if ((fs[i] < 0) != (fs[i - 1] < 0)) {
        t[count++] = crossing(r, ts[i - 1], fs[i - 1], ts[i], fs[i]);
      } else if (i < samples_per_piece && fs[i] > 0 && fs[i] < fs[i - 1] && fs[i] <= fs[i + 1] && fs[i + 1] > 0) {
        // The level dips between samples without going below zero there: a sliver of
        // solid may lie in the dip.
        double m, fm;
        if (inside_point(r, ts[i - 1], ts[i + 1], m, fm)) {
          t[count++] = crossing(r, ts[i - 1], fs[i - 1], m, fm);
          t[count++] = crossing(r, m, fm, ts[i + 1], fs[i + 1]);
          ++i;  // [ts[i], ts[i + 1]] is done
        }
      }
    }
    piece_lo = piece_hi, f_piece_lo = fs[samples_per_piece];
  }
  return count;
}

int Superellipsoid::solid_spans(const Ray& r, double* enter, double* exit) const {
  double t[max_crossings];
  const int n = crossings(r, t);
  // Consecutive crossings bound a span where the level between them is negative (the
  // ends of the chord lie outside, so crossings come in pairs; a midpoint test keeps a
  // pair lost to rounding from turning the bookkeeping inside out).
  int count = 0;
  for (int i = 0; i + 1 < n; ++i) {
    if (!(t[i] < t[i + 1])) continue;
    if (level(r.at(0.5 * (t[i] + t[i + 1]))) < 0) {
      enter[count] = t[i];
      exit[count++] = t[i + 1];
      ++i;
    }
  }
  return count;
}

void Superellipsoid::object_spans(const Ray& r, SpanList& out) const {
  double enter[max_crossings / 2], exit[max_crossings / 2];
  const int n = solid_spans(r, enter, exit);
  for (int i = 0; i < n; ++i) out.push_back({{enter[i], this, 0}, {exit[i], this, 0}});
}

std::optional<Hit> Superellipsoid::intersect(const Ray& ray, double t_min, double t_max) const {
  const Ray r = object_ray(ray);
  // A camera ray needs only the entry: Newton from the near end of the chord alone.
  double t0, t1, entry;
  if (convex_ && chord(r, t0, t1) && t0 > t_min) {
    const int n = newton_crossings(r, t0, t1, &entry, true);
    if (n == 0) return std::nullopt;
    if (n == 1 && entry > t_min && entry < t_max) return Hit{entry, this, 0};
    if (n == 1 && entry >= t_max) return std::nullopt;
  }
  double enter[max_crossings / 2], exit[max_crossings / 2];
  const int n = solid_spans(r, enter, exit);
  for (int i = 0; i < n; ++i)
    for (const double t : {enter[i], exit[i]})
      if (t > t_min && t < t_max) return Hit{t, this, 0};
  return std::nullopt;
}

}  // namespace solidray
