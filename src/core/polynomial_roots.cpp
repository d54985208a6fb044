#include "core/polynomial_roots.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "core/roots.hpp"

namespace solidray {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// p(t) and p'(t) by Horner's rule, c[0] the leading coefficient of a degree-n polynomial.
inline void evaluate(const double* c, int n, double t, double& p, double& dp) {
  p = c[0];
  dp = 0;
  for (int i = 1; i <= n; ++i) {
    dp = dp * t + p;
    p = p * t + c[i];
  }
}

inline double evaluate(const double* c, int n, double t) {
  double p = c[0];
  for (int i = 1; i <= n; ++i) p = p * t + c[i];
  return p;
}

// A few Newton steps on the original polynomial, each kept only if it makes |p| smaller:
// the closed forms lose digits to cancellation (a small root next to large ones, the
// depression shift), and one or two steps from a close start give them back. Keeping only
// improving steps means a root never wanders off to a neighbour. A root where |p| is
// already at the rounding level of evaluating p (about Σ|c_i|·|x|^i·ε) costs one
// evaluation and no step: the common case for well-scaled quartics such as the torus's.
inline void polish(const double* c, int n, double& x) {
  double p = c[0], magnitude = std::abs(c[0]);
  const double ax = std::abs(x);
  for (int i = 1; i <= n; ++i) {
    p = p * x + c[i];
    magnitude = magnitude * ax + std::abs(c[i]);
  }
  const double noise = 2 * n * std::numeric_limits<double>::epsilon() * magnitude;
  if (!(std::abs(p) > noise)) return;  // the common case: no derivative needed
  double dp;
  evaluate(c, n, x, p, dp);
  for (int k = 0; k < 4 && std::abs(p) > noise && dp != 0; ++k) {
    const double next = x - p / dp;
    double p_next, dp_next;
    evaluate(c, n, next, p_next, dp_next);
    if (!(std::abs(p_next) < std::abs(p))) break;
    x = next;
    p = p_next;
    dp = dp_next;
  }
}

// solve_quadratic(1, b, c, roots) inlined (same formulas, so the same roots): the quartic
// calls it twice per ray and the call itself is a measurable part of a torus hit.
inline int monic_quadratic(double b, double c, double roots[2]) {
  const double disc = b * b - 4 * c;
  if (disc < 0) return 0;
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  const double r0 = q, r1 = q != 0 ? c / q : r0;
  roots[0] = std::min(r0, r1);
  roots[1] = std::max(r0, r1);
  return 2;
}

// The real cube root, for non-negative v: glibc's cbrt costs about 20 ns, most of a
// torus hit's resolvent. A bit-level first guess (exponent divided by three, about 5 %
// off) and three Halley steps (cubic convergence: 1e-4, 1e-12, full precision).
inline double cube_root(double v) {
  if (!(v > 0) || !std::isfinite(v)) return std::cbrt(v);  // 0, subnormal-free cases, inf, NaN
  std::uint64_t bits = std::bit_cast<std::uint64_t>(v);
  bits = bits / 3 + 0x2a9f7893782da1ceULL;
  double x = std::bit_cast<double>(bits);
  for (int k = 0; k < 3; ++k) {
    const double x3 = x * x * x;
    x *= (x3 + 2 * v) / (2 * x3 + v);
  }
  return x;
}

// The largest real root of t³ + a·t² + b·t + d (which always has one), Newton-polished:
// what the quartic needs from its resolvent, for one cosine or one cube root instead of
// all three roots.
double largest_monic_cubic_root(double a, double b, double d) {
  // Products with rounded reciprocals instead of divisions (each division is ~15 cycles on
  // the torus's critical path); the Newton polish below absorbs the last-bit differences.
  const double a3 = a * (1.0 / 3);
  const double Q = (a * a - 3 * b) * (1.0 / 9);
  const double R = (a * (2 * a * a - 9 * b) + 27 * d) * (1.0 / 54);
  const double Q3 = Q * Q * Q, R2 = R * R;
  double x;
  if (R2 < Q3) {
    // Of −2√Q·cos((θ + 2πk)/3), θ ∈ [0, π], k = 1 has the most negative cosine.
    const double sq = std::sqrt(Q);
    const double theta = std::acos(std::clamp(R / (sq * Q), -1.0, 1.0));
    x = -2 * sq * std::cos((theta + 2 * std::numbers::pi) / 3) - a3;
  } else {
    const double A = -std::copysign(cube_root(std::abs(R) + std::sqrt(R2 - Q3)), R);
    x = A + (A != 0 ? Q / A : 0) - a3;
  }
  const double c[4] = {1, a, b, d};
  polish(c, 3, x);
  return x;
}

}  // namespace

int solve_cubic(const double c[4], double roots[3]) {
  if (c[0] == 0) return solve_quadratic(c[1], c[2], c[3], roots);
  const double a = c[1] / c[0], b = c[2] / c[0], d = c[3] / c[0];
  const double a3 = a / 3;
  // With t = x − a/3 the cubic is x³ − 3Q·x + 2R = 0 (depressed); Q³ − R² decides the number
  // of real roots.
  const double Q = (a * a - 3 * b) / 9;
  const double R = (a * (2 * a * a - 9 * b) + 27 * d) / 54;
  const double Q3 = Q * Q * Q, R2 = R * R;
  int n;
  if (R2 < Q3) {
    // Three real roots: x = −2√Q·cos((θ + 2πk)/3) with cos θ = R/√Q³.
    const double sq = std::sqrt(Q);
    const double theta = std::acos(std::clamp(R / (sq * Q), -1.0, 1.0));
    constexpr double two_pi = 2 * std::numbers::pi;
    roots[0] = -2 * sq * std::cos(theta / 3) - a3;
    roots[1] = -2 * sq * std::cos((theta + two_pi) / 3) - a3;
    roots[2] = -2 * sq * std::cos((theta - two_pi) / 3) - a3;
    n = 3;
  } else {
    // One real root A + B (Cardano, with the sign chosen so |R| and √(R² − Q³) add).
    const double A = -std::copysign(cube_root(std::abs(R) + std::sqrt(R2 - Q3)), R);
    const double B = A != 0 ? Q / A : 0;
    roots[0] = A + B - a3;
    n = 1;
    // The other two are −(A+B)/2 − a/3 ± i·(√3/2)(A − B). For a double root R² − Q³ is zero
    // up to rounding, whose square root still moves A and B apart by about √ε relative: a
    // pair closer than that is the double real root.
    if (std::abs(A - B) <= 1e-7 * (std::abs(A) + std::abs(B))) {
      roots[1] = roots[2] = -0.5 * (A + B) - a3;
      n = 3;
    }
  }
  for (int i = 0; i < n; ++i) polish(c, 3, roots[i]);
  std::sort(roots, roots + n);
  return n;
}

int solve_quartic(const double c[5], double roots[4]) {
  if (c[0] == 0) return solve_cubic(c + 1, roots);
  // Callers that form a monic quartic (the torus) skip four divisions.
  const bool monic_input = c[0] == 1;
  const double a = monic_input ? c[1] : c[1] / c[0], b = monic_input ? c[2] : c[2] / c[0],
               cc = monic_input ? c[3] : c[3] / c[0], d = monic_input ? c[4] : c[4] / c[0];
  const double monic[5] = {1, a, b, cc, d};
  // Depressed quartic in x = t + a/4:  x⁴ + p·x² + q·x + r = 0.
  const double a2 = a * a;
  const double p = b - 0.375 * a2;
  const double q = cc - 0.5 * a * b + 0.125 * a2 * a;
  const double r = d - 0.25 * a * cc + 0.0625 * a2 * b - 0.01171875 * a2 * a2;
  // Descartes: x⁴ + p·x² + q·x + r = (x² + u·x + v)(x² − u·x + w) with v + w = p + u²,
  // w − v = q/u, v·w = r, where z = u² is a root of the resolvent cubic
  //   z³ + 2p·z² + (p² − 4r)·z − q² = 0.
  // The resolvent is −q² ≤ 0 at z = 0 and grows without bound, so its largest root is
  // ≥ 0; that root gives the best-conditioned real factorisation.
  const double z = largest_monic_cubic_root(2 * p, p * p - 4 * r, -q * q);
  double x[4];
  int n = 0;
  if (z > 0) {
    const double u = std::sqrt(z);
    // Two ways to v and w. (a) From w − v = q/u: exact relations, but q/u is 0/0-like when
    // z is tiny (q ≈ 0) and z carries only the cubic's absolute error. One of v, w then
    // also suffers cancellation when s1 ≈ ±s2; it is taken from v·w = r instead.
    const double s1 = 0.5 * (p + z), s2 = 0.5 * q / u;
    double v = s1 - s2, w = s1 + s2;
    if (std::abs(v) > std::abs(w)) {
      if (v != 0) w = r / v;
    } else if (w != 0) {
      v = r / w;
    }
    // (b) v, w as the roots of y² − (p + z)·y + r (from v + w and v·w), ordered by the sign
    // of q = u(w − v): good exactly when (a) is not. Tried only when (a) visibly fails to
    // reproduce the depressed quartic (smaller errors are the Newton polish's job), and
    // kept if it does better.
    auto residual = [&](double v_, double w_) {
      return std::abs(v_ + w_ - z - p) + std::abs(u * (w_ - v_) - q) + std::abs(v_ * w_ - r);
    };
    const double residual_a = residual(v, w);
    double y[2];
    if (residual_a > 1e-9 * (std::abs(p) + z + std::abs(q) + std::abs(r)) && solve_quadratic(1, -(p + z), r, y) == 2) {
      const double vb = q >= 0 ? y[0] : y[1], wb = q >= 0 ? y[1] : y[0];
      if (residual(vb, wb) < residual_a) {
        v = vb;
        w = wb;
      }
    }
    n += monic_quadratic(u, v, x + n);
    n += monic_quadratic(-u, w, x + n);
  } else {
    // u = 0 (q = 0): the biquadratic (x² + v)(x² + w) with v + w = p, v·w = r.
    double y[2];
    if (solve_quadratic(1, -p, r, y) == 2) {
      for (double v : y)
        if (v <= 0) {
          const double s = std::sqrt(-v);
          x[n++] = -s;
          x[n++] = s;
        }
    }
  }
  const double shift = 0.25 * a;
  for (int i = 0; i < n; ++i) {
    roots[i] = x[i] - shift;
    polish(monic, 4, roots[i]);
  }
  // n is 0, 2 or 4: a sorting network of min/max pairs instead of std::sort, whose
  // data-dependent branches mispredict about half the time on rays (the roots arrive as two
  // ascending pairs, in either order and possibly interleaved).
  auto order = [](double& lo, double& hi) {
    const double l = std::min(lo, hi), h = std::max(lo, hi);
    lo = l;
    hi = h;
  };
  if (n == 4) {
    order(roots[0], roots[1]);
    order(roots[2], roots[3]);
    order(roots[0], roots[2]);
    order(roots[1], roots[3]);
    order(roots[1], roots[2]);
  } else if (n == 2) {
    order(roots[0], roots[1]);
  } else {
    std::sort(roots, roots + n);
  }
  return n;
}

namespace {

// p(t) and p'(t) of a quartic by Estrin's scheme: the same operation count as Horner's rule
// but three dependent multiply-adds deep instead of four (and p' two instead of four), which
// is what a Newton iteration waits on.
inline void evaluate4(const double* c, double t, double& p, double& dp) {
  const double t2 = t * t;
  p = (c[0] * t2 + (c[1] * t + c[2])) * t2 + (c[3] * t + c[4]);
  dp = (4 * c[0] * t + 3 * c[1]) * t2 + (2 * c[2] * t + c[3]);
}

// Whether Newton's iterate x + step is the root to rounding, so that no evaluation is spent
// on confirming it. Its error is about K·step² with K = p''/(2p') near the root, and K is
// estimated by step/previous² from the last two steps (quadratic convergence); `tol` is the
// absolute floor (near a double root convergence is only linear and K's estimate grows).
inline bool converged(double step, double previous, double tol) {
  return step <= tol || step * step * step <= 1e-6 * tol * previous * previous;
}

}  // namespace

// Why the Newton iterations below cannot step over a root. Let g = σ·f with σ chosen so that
// g > 0 where the search stands (σ = sign f(lo)), and [p, q] a piece on which g'' keeps one
// sign.
//  • g convex (g'' ≥ 0), g(x) > 0: the tangent at x lies below g, so where the tangent is
//    positive so is g. A step x − g/g' with g' < 0 lands at the tangent's zero, which is at
//    or before g's first root past x; g > 0 on everything stepped over. With g' ≥ 0 the
//    tangent, and so g, stays positive up to q: no root on [x, q]. The iterates increase
//    towards the first root; if they reach past q there is none on the piece.
//  • g concave (g'' ≤ 0), g(p) > 0: g lies above its chord, so g(q) > 0 means no root on
//    [p, q]. Otherwise there is exactly one, and Newton from q (g(q) ≤ 0, g'(q) < 0 by the
//    chord) stays at or after it, since the tangent now lies above g, and decreases onto it.
// In rounded arithmetic g may change sign a few ulps early at a root: the iteration stops
// there, at the root to rounding. It also stops, without evaluating g at the new iterate,
// when that iterate's estimated error is below rounding (converged(): quadratic
// convergence, or a step under 1e-10 of the interval). The budget (64 steps) only matters
// for near-double roots, where Newton converges linearly; the caller then falls back.
int first_quartic_root(const double c[5], double lo, double hi, double& root) {
  if (c[0] == 0 || !(lo <= hi) || !std::isfinite(lo) || !std::isfinite(hi)) return -1;
  double f, df;
  evaluate4(c, lo, f, df);
  if (f == 0) {
    root = lo;
    return 1;
  }
  if (!std::isfinite(f)) return -1;
  // g = σf, with σ = ±1 folded into the coefficients (exactly: a sign flip rounds alike).
  const double sigma = f > 0 ? 1 : -1;
  const double g[5] = {sigma * c[0], sigma * c[1], sigma * c[2], sigma * c[3], sigma * c[4]};
  // Inflection points: f''/2 = 6c0·t² + 3c1·t + c2 (the stable form of the quadratic).
  double split[2];
  int n_split = 0;
  {
    const double A = 6 * c[0], B = 3 * c[1], C = c[2];
    const double disc = B * B - 4 * A * C;
    if (disc > 0) {
      const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
      split[0] = std::min(q / A, C / q);
      split[1] = std::max(q / A, C / q);
      n_split = 2;
    }
  }
  // g is convex on the outer pieces when g's leading coefficient is positive, and on the
  // middle one otherwise.
  const bool outer_convex = g[0] > 0;
  const double tol = 1e-10 * (hi - lo);
  // Invariant: gx = g(x) > 0, dgx = g'(x), and g has no root on [lo, x).
  double x = lo, gx = sigma * f, dgx = sigma * df;
  int budget = 64;
  for (int piece = 0; piece <= n_split; ++piece) {
    const double q = piece < n_split ? std::min(split[piece], hi) : hi;
    if (q <= x) continue;  // the piece ends before the search point
    const bool convex = (piece == 1) != outer_convex;
    if (convex) {
      double previous = 0;  // no previous step yet: only the floor
      // Until g rises (no root from x to q) or the next step would pass q (none either).
      while (dgx < 0) {
        const double step = -gx / dgx;  // positive
        const double next = x + step;
        if (!(next < q)) break;
        if (converged(step, previous, tol)) {
          root = next;
          return 1;
        }
        x = next;
        previous = step;
        evaluate4(g, x, gx, dgx);
        if (!(gx > 0)) {  // at the root to rounding
          root = x;
          return 1;
        }
        if (--budget == 0) return -1;
      }
      x = q;
      evaluate4(g, q, gx, dgx);
      if (!(gx > 0)) {  // a root at q to rounding (a crossing exactly at the piece's end)
        if (!std::isfinite(gx)) return -1;
        root = q;
        return 1;
      }
    } else {
      double gy, dgy;
      evaluate4(g, q, gy, dgy);
      if (gy > 0) {  // above the chord: no root on the piece
        x = q;
        gx = gy;
        dgx = dgy;
        continue;
      }
      if (!(gy < 0)) {  // zero (the root is q) or not finite
        if (gy != 0) return -1;
        root = q;
        return 1;
      }
      double y = q, previous = 0;  // g(y) < 0: Newton leftwards onto the piece's one root
      for (;;) {
        if (!(dgy < 0)) return -1;  // only by rounding
        const double step = gy / dgy;  // positive
        const double next = y - step;
        if (!(next > x)) return -1;  // only by rounding
        if (converged(step, previous, tol)) {
          root = next;
          return 1;
        }
        y = next;
        previous = step;
        evaluate4(g, y, gy, dgy);
        if (!(gy < 0)) {  // at the root to rounding
          root = y;
          return 1;
        }
        if (--budget == 0) return -1;
      }
    }
  }
  return 0;
}

namespace {

// One member of a Sturm sequence: degree n, c[0] the leading coefficient.
struct SturmPolynomial {
  int n = -1;
  double c[kMaxSturmDegree + 1];
};

struct SturmSequence {
  SturmPolynomial s[kMaxSturmDegree + 1];
  int count = 0;

  // Sign changes along the sequence at t (zeros skipped). The number of distinct real
  // roots in (a, b] is changes(a) − changes(b).
  int changes(double t) const {
    int result = 0;
    double previous = 0;
    for (int k = 0; k < count; ++k) {
      const double v = evaluate(s[k].c, s[k].n, t);
      if (v == 0) continue;
      if (previous != 0 && (v < 0) != (previous < 0)) ++result;
      previous = v;
    }
    return result;
  }
};

// Scales a polynomial so that its largest coefficient has magnitude 1 (a positive factor,
// so the signs the Sturm count reads are unchanged) and drops leading coefficients no
// larger than `noise` (absolute: the rounding error of the division that produced them).
// Returns false when nothing but noise is left (a zero remainder).
bool normalise(SturmPolynomial& p, double noise) {
  int lead = 0;
  while (lead <= p.n && std::abs(p.c[lead]) <= noise) ++lead;
  if (lead > p.n) return false;
  double largest = 0;
  for (int i = lead; i <= p.n; ++i) largest = std::max(largest, std::abs(p.c[i]));
  const double scale = 1 / largest;
  for (int i = lead; i <= p.n; ++i) p.c[i - lead] = p.c[i] * scale;
  p.n -= lead;
  return true;
}

void build_sturm_sequence(const double* coeffs, int degree, SturmSequence& seq) {
  SturmPolynomial& p0 = seq.s[0];
  p0.n = degree;
  std::copy(coeffs, coeffs + degree + 1, p0.c);
  normalise(p0, 0);
  SturmPolynomial& p1 = seq.s[1];
  p1.n = p0.n - 1;
  for (int i = 0; i <= p1.n; ++i) p1.c[i] = p0.c[i] * (p0.n - i);
  normalise(p1, 0);
  seq.count = 2;
  while (seq.s[seq.count - 1].n > 0) {
    const SturmPolynomial& a = seq.s[seq.count - 2];
    const SturmPolynomial& b = seq.s[seq.count - 1];
    double rem[kMaxSturmDegree + 1];
    std::copy(a.c, a.c + a.n + 1, rem);
    // The largest magnitude met in the division bounds its rounding error; a remainder
    // coefficient within a few ulps of it is zero (the exact sequence ends there: a
    // multiple root). A fixed relative threshold would instead end the sequence early on
    // two close but distinct roots, whose last remainders are genuinely small.
    double magnitude = 1;  // the dividend is normalised
    for (int i = 0; i <= a.n - b.n; ++i) {
      const double f = rem[i] / b.c[0];
      for (int j = 0; j <= b.n; ++j) {
        const double term = f * b.c[j];
        magnitude = std::max(magnitude, std::abs(term));
        rem[i + j] -= term;
      }
    }
    SturmPolynomial& next = seq.s[seq.count];
    next.n = b.n - 1;
    for (int i = 0; i <= next.n; ++i) next.c[i] = -rem[a.n - b.n + 1 + i];  // the negated remainder
    if (!normalise(next, 32 * std::numeric_limits<double>::epsilon() * magnitude)) break;
    ++seq.count;
  }
}

// The single root of p in (a, b], whose Sturm count is one there.
double refine_root(const SturmSequence& seq, double a, double b) {
  const SturmPolynomial& p = seq.s[0];
  const double pa = evaluate(p.c, p.n, a), pb = evaluate(p.c, p.n, b);
  if (pb == 0) return b;
  if ((pa < 0) != (pb < 0) && pa != 0) {
    // A sign change brackets the root: Newton steps, replaced by bisection whenever they
    // would leave the bracket, which shrinks every step.
    const bool a_negative = pa < 0;
    double x = 0.5 * (a + b);
    for (int k = 0; k < 100; ++k) {
      double px, dpx;
      evaluate(p.c, p.n, x, px, dpx);
      if (px == 0) return x;
      if ((px < 0) == a_negative)
        a = x;
      else
        b = x;
      double next = dpx != 0 ? x - px / dpx : 0.5 * (a + b);
      if (!(next > a && next < b)) next = 0.5 * (a + b);
      if (std::abs(next - x) <= 4 * std::numeric_limits<double>::epsilon() * std::abs(x) || b - a == 0) return next;
      x = next;
    }
    return x;
  }
  // No sign change: a root of even multiplicity. Bisect on the Sturm count instead.
  int va = seq.changes(a);
  for (int k = 0; k < 200 && b - a > 4 * std::numeric_limits<double>::epsilon() * std::max(std::abs(a), std::abs(b));
       ++k) {
    const double m = 0.5 * (a + b);
    if (m <= a || m >= b) break;
    const int vm = seq.changes(m);
    if (va - vm >= 1)
      b = m;
    else {
      a = m;
      va = vm;
    }
  }
  return 0.5 * (a + b);
}

// Finds the roots in (a, b] by bisection on the Sturm count, left half first so that the
// roots come out in ascending order.
void isolate_roots(const SturmSequence& seq, double a, double b, int va, int vb, int depth, double* roots, int& n,
                   int capacity) {
  const int count = va - vb;
  if (count <= 0 || n >= capacity) return;
  if (count == 1) {
    roots[n++] = refine_root(seq, a, b);
    return;
  }
  const double m = 0.5 * (a + b);
  if (depth > 200 || m <= a || m >= b || b - a <= 1e-12 * std::max({1.0, std::abs(a), std::abs(b)})) {
    for (int k = 0; k < count && n < capacity; ++k) roots[n++] = m;  // a cluster below resolution
    return;
  }
  const int vm = seq.changes(m);
  isolate_roots(seq, a, m, va, vm, depth + 1, roots, n, capacity);
  isolate_roots(seq, m, b, vm, vb, depth + 1, roots, n, capacity);
}

}  // namespace

int solve_polynomial_sturm(const double* coeffs, int degree, double t_min, double t_max, double* roots) {
  // Leading zeros lower the degree.
  while (degree > 0 && coeffs[0] == 0) {
    ++coeffs;
    --degree;
  }
  if (degree < 1 || degree > kMaxSturmDegree || !(t_min <= t_max)) return 0;
  // Cauchy's bound: every root satisfies |t| < 1 + max |c_i / c_0|.
  double bound = 0;
  for (int i = 1; i <= degree; ++i) bound = std::max(bound, std::abs(coeffs[i] / coeffs[0]));
  bound = 1 + bound;
  const double lo = std::max(t_min, -bound), hi = std::min(t_max, bound);
  if (!(lo <= hi)) return 0;
  SturmSequence seq;
  build_sturm_sequence(coeffs, degree, seq);
  int n = 0;
  // The count covers (lo, hi]; a root exactly at lo is added by hand (tested on the
  // caller's coefficients, which the normalised sequence may no longer hit exactly), and
  // not again if rounding also put it into the count.
  const bool root_at_lo = evaluate(coeffs, degree, lo) == 0;
  if (root_at_lo) roots[n++] = lo;
  isolate_roots(seq, lo, hi, seq.changes(lo), seq.changes(hi), 0, roots, n, degree);
  if (root_at_lo && n > 1 && roots[1] - lo <= 1e-12 * std::max(1.0, std::abs(lo))) {
    std::copy(roots + 2, roots + n, roots + 1);
    --n;
  }
  return n;
}

int quadratic_nonpositive_intervals(double a, double b, double c, double lo[2], double hi[2]) {
  if (a == 0) {
    if (b == 0) {
      if (!(c <= 0)) return 0;
      lo[0] = -inf;
      hi[0] = inf;
      return 1;
    }
    const double t = -c / b;
    lo[0] = b > 0 ? -inf : t;
    hi[0] = b > 0 ? t : inf;
    return 1;
  }
  double t[2];
  const int n = solve_quadratic(a, b, c, t);
  if (a > 0) {
    if (n < 2 || !(t[0] < t[1])) return 0;
    lo[0] = t[0];
    hi[0] = t[1];
    return 1;
  }
  if (n < 2 || !(t[0] < t[1])) {  // a < 0 with no crossing: ≤ 0 everywhere
    lo[0] = -inf;
    hi[0] = inf;
    return 1;
  }
  lo[0] = -inf;
  hi[0] = t[0];
  lo[1] = t[1];
  hi[1] = inf;
  return 2;
}

}  // namespace solidray
