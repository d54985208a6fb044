#pragma once

// Radiosity: POV-Ray 3.7's diffuse interreflection, as an irradiance cache (Ward's method).
//
// What it computes. With radiosity on, a surface's constant ambient term
// (pigment × ambient × ambient_light) is replaced by
//     pigment × diffuse × brightness × E,
// E the irradiance gathered at the point: the cosine-weighted mean of the radiance that
// reaches it, E = (1/π) ∫ L(ω) cos θ dω (so a surface under a uniform sky of radiance L has
// E = L). Gathering rays see the full shading of what they hit — direct light, emission,
// reflections, and, up to recursion_limit bounces, that surface's own gathered light — or
// the sky. `ambient` itself is zero everywhere (POV-Ray 3.7: glowing objects use
// `emission`); for scenes older than #version 3.7 the ambient term is kept as well.
// gray_threshold g mixes E towards its grey: E' = g·grey(E) + (1 − g)·E (POV-Ray's
// greyscale weights). max_sample caps each gathering ray's brightness, keeping its hue.
//
// Samples. A new sample at p with normal n traces `count` rays (halved at each deeper
// bounce: bounce_count) in a fixed cosine-weighted
// low-discrepancy set of directions (a Vogel spiral on the unit disc lifted to the
// hemisphere: Malley's method), turned about n by an angle hashed from p, so neighbouring
// samples do not share their aliasing. Its E is the plain mean of the rays' radiance (the
// set is already cosine-distributed) and its reuse radius R the harmonic mean distance of
// what the rays hit, clamped to [minimum_reuse, maximum_reuse] × the distance from the eye.
//
// Reuse. A sample i serves a point p with normal n whose error
//     εᵢ = |p − pᵢ| / Rᵢ + √(1 − n·nᵢ)
// is below the error bound a, unless pᵢ lies in front of p (dot(p − pᵢ, (n + nᵢ)/2) <
// −0.05·Rᵢ: p is in a crevice the sample did not see). The estimate is the weighted mean
// Σ wᵢEᵢ / Σ wᵢ with wᵢ = 1/εᵢ − 1/a, Ward's weight shifted to reach 0 at the bound so that
// the interpolated light has no steps where a sample stops counting.
//
// Determinism (the image must not depend on the thread count). The cache is filled only in
// pretrace passes: pass k traces the camera rays through the centres of a grid of blocks of
// pretrace_start·2⁻ᵏ of the image (down to pretrace_end). A pass runs its grid points in
// fixed batches (1, 2, 4, … up to 64 points, in grid order): each point of a batch sees the
// cache as the earlier batches left it plus the samples it made itself, and a point with
// fewer than nearest_count samples (nearest_count/2ᵏ at bounce k, at least 1) within
// error_bound·low_error_factor makes a new one. The points of a batch run in parallel, each
// into its own list, and after the batch the lists are added in grid order. The final pass only reads the cache: where no sample is
// near enough it computes one for that point alone, and does not keep it. So every value
// depends only on the scene, the image size and the point, never on the schedule.
// A final-pass sample is kept for the rest of its tile (whose pixels run in a fixed order),
// for the same reason. Samples are kept per bounce (depth 0: seen from the camera tree;
// depth k: at the hits of the k-th bounce's gathering rays) and a lookup only uses samples
// of its own depth. Deeper bounces matter less to the picture: their error bound is
// 2^depth times the pass's (solidray's choice; it keeps recursion_limit 2–3 affordable).
// What a gathering ray hits is lit with each area light as with a point light at its centre,
// as POV-Ray does (render/shading.cpp).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "core/color.hpp"
#include "core/vec3.hpp"
#include "scene/radiosity_settings.hpp"

namespace solidray {

struct IrradianceSample {
  Vec3 p;        // where it was gathered
  Vec3 n;        // the unit normal of the hemisphere gathered
  Color e;       // the irradiance (before gray_threshold and brightness)
  double radius;  // the reuse radius R (> 0)
  int depth;     // the bounce it serves
};

// Ward's error of using `s` at (p, n): ∞ when it may not be used at all (behind it, or in
// front of p), else εᵢ above.
double reuse_error(const IrradianceSample& s, const Vec3& p, const Vec3& n);

// The weighted mean of the samples usable at a point, and how many there are.
struct IrradianceEstimate {
  Color e;
  double weight = 0;
  int count = 0;
  void add(const IrradianceSample& s, double error, double error_bound);
  Color mean() const { return weight > 0 ? e * (1.0 / weight) : Color(0.0); }
};

// The samples, in the order they were added, and per bounce a bounding volume hierarchy
// over their spheres of influence (radius ρᵢ = the cache's error bound at that bounce × Rᵢ:
// a sample farther than ρᵢ from p cannot serve it, as εᵢ ≥ |p − pᵢ|/Rᵢ). A lookup visits
// the boxes that hold p, so it reads about the samples that can serve it, whatever their
// radii (a grid of cells sized by ρ read hundreds per lookup where radii are large against
// the room). The samples added since the last build are searched one by one; the tree is
// rebuilt when add() leaves more than 16 of them (the pretrace adds its samples in batches,
// so the main cache is rebuilt once a batch; a tile's own few samples rarely need a tree).
// Every lookup visits the samples in an order fixed by the samples alone (the tree's
// leaves, then the rest as added), so its sums do not depend on threads. Read-only while a
// pass renders.
class IrradianceCache {
 public:
  explicit IrradianceCache(double error_bound = 1.0) : error_bound_(error_bound) {}
  // Appends samples (their order is kept) and indexes them.
  void add(std::span<const IrradianceSample> samples);
  // The samples of `depth` within `error_bound` (≤ the cache's) of (p, n).
  IrradianceEstimate lookup(const Vec3& p, const Vec3& n, int depth, double error_bound) const {
    IrradianceEstimate estimate;
    lookup_into(estimate, p, n, depth, error_bound);
    return estimate;
  }
  // lookup() adding to `estimate`.
  void lookup_into(IrradianceEstimate& estimate, const Vec3& p, const Vec3& n, int depth, double error_bound) const;
  std::size_t size() const { return samples_.size(); }
  std::span<const IrradianceSample> samples() const { return samples_; }

 private:
  // What a lookup reads of a sample before it knows the sample can serve: its point and
  // squared reuse radius, beside one another.
  struct Entry {
    Vec3 p;
    double radius_squared;  // Rᵢ²
    std::uint32_t index;    // in samples_
  };
  // A node of a bounce's tree: the box of its entries' spheres; a leaf holds `count`
  // entries from `first`, an inner node (count 0) its two children at `first` and first + 1.
  struct Node {
    Vec3 lo, hi;
    std::uint32_t first = 0, count = 0;
  };
  struct Bounce {
    std::vector<Entry> entries;  // the tree's entries in leaf order, then the newer ones as added
    std::vector<Node> nodes;     // nodes[0] the root (none while the tree is empty)
    std::size_t built = 0;       // entries[0, built) are in the tree
  };
  // Leaves of up to 32 samples: the spheres overlap much (every point lies in several), so
  // a deeper tree tests more boxes than it saves distance tests (radiosity/cornell's lookups
  // took 1.4× the time with leaves of 4).
  static constexpr std::size_t leaf_size = 32;
  void build(Bounce& bounce);
  void build_node(Bounce& bounce, std::uint32_t node, std::size_t begin, std::size_t end);
  double error_bound_;
  std::vector<IrradianceSample> samples_;
  std::vector<Bounce> bounces_;  // per depth
};

// `count` unit directions in the frame whose z axis is the normal, cosine-distributed and
// evenly spread (a Vogel spiral on the disc, lifted: z = √(1 − r²)).
std::vector<Vec3> cosine_directions(int count);

// Direction `d` of the set (cosine_directions) in the world, for the hemisphere around the
// unit normal `n`, turned about n by `angle` (radians).
Vec3 hemisphere_direction(const Vec3& d, const Vec3& n, double angle);

// The angle a sample at p turns its directions by: a hash of p's bits, in [0, 2π).
double sample_rotation(const Vec3& p, int depth);

// E after gray_threshold (E' above).
Color grayed(const Color& e, double gray_threshold);

// A gathering ray's radiance after max_sample (≤ 0: as it is): brightness (the largest
// channel) capped, hue kept.
Color capped_sample(const Color& c, double max_sample);

// The error bound of bounce `depth` in a pass whose bound is `error_bound`.
inline double depth_error_bound(double error_bound, int depth) { return std::ldexp(error_bound, std::min(depth, 20)); }

// The gathering rays of a sample of bounce `depth`: count, halved at each deeper bounce (as
// POV-Ray's statistics show it does), but not below 10 (or count, if less).
inline int bounce_count(int count, int depth) {
  return std::max(count >> std::min(depth, 30), std::min(count, 10));
}

// What tracing a pass needs to know about radiosity. The pretrace passes write new
// samples to a list of each grid point's (IndirectLighting), the final pass to a tile's.
struct RadiosityPass {
  const RadiositySettings* settings = nullptr;
  const IrradianceCache* cache = nullptr;
  // Per bounce: cosine_directions(bounce_count(settings->count, depth)).
  std::span<const std::vector<Vec3>> directions;
  double error_bound = 1.8;          // this pass's
  bool pretrace = false;
  Vec3 eye;                          // where reuse radii are measured from
};

}  // namespace solidray
