#include "render/radiosity.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include "core/mix64.hpp"

namespace solidray {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

}  // namespace

double reuse_error(const IrradianceSample& s, const Vec3& p, const Vec3& n) {
  const double cos_n = dot(n, s.n);
  if (!(cos_n > 0)) return infinity;  // the sample faces away: it gathered another hemisphere
  const Vec3 offset = p - s.p;
  if (dot(offset, n + s.n) < -0.1 * s.radius) return infinity;  // in front of p: (·)/2 < −0.05 R
  return std::sqrt(length_squared(offset)) / s.radius + std::sqrt(std::max(0.0, 1.0 - cos_n));
}

void IrradianceEstimate::add(const IrradianceSample& s, double error, double error_bound) {
  if (!(error < error_bound)) return;
  // 1/ε − 1/a, with ε floored so that a lookup at the sample's own point stays finite.
  const double w = 1.0 / std::max(error, 1e-6) - 1.0 / error_bound;
  e += s.e * w;
  weight += w;
  ++count;
}

void IrradianceCache::add(std::span<const IrradianceSample> samples) {
  for (const IrradianceSample& s : samples) {
    const auto index = static_cast<std::uint32_t>(samples_.size());
    samples_.push_back(s);
    if (bounces_.size() <= std::size_t(s.depth)) bounces_.resize(std::size_t(s.depth) + 1);
    bounces_[std::size_t(s.depth)].entries.push_back({s.p, s.radius * s.radius, index});
  }
  for (Bounce& bounce : bounces_)
    if (bounce.entries.size() - bounce.built > 16) build(bounce);
}

void IrradianceCache::build(Bounce& bounce) {
  // The leaf order is rebuilt from the insertion order each time, so the tree depends only
  // on the samples.
  std::sort(bounce.entries.begin(), bounce.entries.end(),
            [](const Entry& a, const Entry& b) { return a.index < b.index; });
  bounce.nodes.clear();
  bounce.nodes.reserve(2 * bounce.entries.size() / leaf_size + 1);
  bounce.nodes.emplace_back();
  build_node(bounce, 0, 0, bounce.entries.size());
  bounce.built = bounce.entries.size();
}

void IrradianceCache::build_node(Bounce& bounce, std::uint32_t node, std::size_t begin, std::size_t end) {
  Vec3 lo(infinity, infinity, infinity), hi(-infinity, -infinity, -infinity);
  Vec3 centre_lo = lo, centre_hi = hi;
  for (std::size_t k = begin; k < end; ++k) {
    const Entry& e = bounce.entries[k];
    // The sphere of influence, ρ = the cache's bound at this bounce × R, grown by 10⁻⁹
    // (far above the rounding of the tests) so that no box test drops a sample add() takes.
    const double r = depth_error_bound(error_bound_, samples_[e.index].depth) * samples_[e.index].radius * (1 + 1e-9);
    lo = min(lo, e.p - Vec3(r, r, r));
    hi = max(hi, e.p + Vec3(r, r, r));
    centre_lo = min(centre_lo, e.p);
    centre_hi = max(centre_hi, e.p);
  }
  bounce.nodes[node].lo = lo;
  bounce.nodes[node].hi = hi;
  if (end - begin <= leaf_size) {
    bounce.nodes[node].first = std::uint32_t(begin);
    bounce.nodes[node].count = std::uint32_t(end - begin);
    return;
  }
  // Split at the median along the centres' longest axis (ties by insertion order).
  const Vec3 extent = centre_hi - centre_lo;
  const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
  const std::size_t middle = begin + (end - begin) / 2;
  std::nth_element(bounce.entries.begin() + std::ptrdiff_t(begin), bounce.entries.begin() + std::ptrdiff_t(middle),
                   bounce.entries.begin() + std::ptrdiff_t(end), [axis](const Entry& a, const Entry& b) {
                     return a.p[axis] < b.p[axis] || (a.p[axis] == b.p[axis] && a.index < b.index);
                   });
  const auto children = static_cast<std::uint32_t>(bounce.nodes.size());
  bounce.nodes.emplace_back();
  bounce.nodes.emplace_back();
  bounce.nodes[node].first = children;
  build_node(bounce, children, begin, middle);
  build_node(bounce, children + 1, middle, end);
}

void IrradianceCache::lookup_into(IrradianceEstimate& estimate, const Vec3& p, const Vec3& n, int depth,
                                  double error_bound) const {
  if (depth < 0 || std::size_t(depth) >= bounces_.size()) return;
  const Bounce& bounce = bounces_[std::size_t(depth)];
  // A sample farther than error_bound·Rᵢ from p cannot serve it (εᵢ ≥ |p − pᵢ|/Rᵢ): it is
  // passed over before reuse_error()'s square roots. The margin of 10⁻⁹ is far above the
  // test's rounding, so that it never drops a sample that IrradianceEstimate::add() takes.
  const double reach_squared = error_bound * error_bound * (1 + 1e-9);
  auto visit = [&](const Entry& e) {
    if (!(length_squared(p - e.p) < reach_squared * e.radius_squared)) return;
    const IrradianceSample& s = samples_[e.index];
    estimate.add(s, reuse_error(s, p, n), error_bound);
  };
  if (!bounce.nodes.empty()) {
    // Depth first, first child first: a fixed order. The tree is balanced (median
    // splits), so its depth is about log₂(N/leaf_size) and 64 entries are plenty.
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& node = bounce.nodes[stack[--top]];
      if (!(p.x >= node.lo.x && p.x <= node.hi.x && p.y >= node.lo.y && p.y <= node.hi.y && p.z >= node.lo.z &&
            p.z <= node.hi.z))
        continue;
      if (node.count > 0) {
        for (std::uint32_t k = node.first; k < node.first + node.count; ++k) visit(bounce.entries[k]);
      } else {
        stack[top++] = node.first + 1;
        stack[top++] = node.first;
      }
    }
  }
  for (std::size_t k = bounce.built; k < bounce.entries.size(); ++k) visit(bounce.entries[k]);
}

std::vector<Vec3> cosine_directions(int count) {
  // Vogel's spiral: point k at radius √((k + ½)/N) and angle k·golden angle covers the disc
  // evenly for any N; Malley's method lifts a uniform disc to a cosine-weighted hemisphere.
  const double golden_angle = M_PI * (3.0 - std::sqrt(5.0));
  std::vector<Vec3> directions;
  directions.reserve(std::size_t(std::max(count, 0)));
  for (int k = 0; k < count; ++k) {
    const double r2 = (k + 0.5) / count;
    const double r = std::sqrt(r2), phi = k * golden_angle;
    directions.push_back({r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0, 1.0 - r2))});
  }
  return directions;
}

Vec3 hemisphere_direction(const Vec3& d, const Vec3& n, double angle) {
  // A tangent frame from n alone (Duff et al.'s branchless orthonormal basis).
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z), b = n.x * n.y * a;
  const Vec3 t{1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x};
  const Vec3 u{b, sign + n.y * n.y * a, -n.y};
  const double c = std::cos(angle), s = std::sin(angle);
  const double x = c * d.x - s * d.y, y = s * d.x + c * d.y;
  return t * x + u * y + n * d.z;
}

double sample_rotation(const Vec3& p, int depth) {
  std::uint64_t h = mix64(std::bit_cast<std::uint64_t>(p.x));
  h = mix64(h ^ std::bit_cast<std::uint64_t>(p.y));
  h = mix64(h ^ std::bit_cast<std::uint64_t>(p.z));
  h = mix64(h ^ std::uint64_t(depth));
  return static_cast<double>(h >> 11) * 0x1.0p-53 * (2 * M_PI);
}

Color grayed(const Color& e, double gray_threshold) {
  if (gray_threshold <= 0) return e;
  return e * (1 - gray_threshold) + Color(greyscale(e) * gray_threshold);
}

Color capped_sample(const Color& c, double max_sample) {
  if (max_sample <= 0) return c;
  const double m = max_component(c);
  return m > max_sample ? c * (max_sample / m) : c;
}

}  // namespace solidray
