#pragma once

// The photon map: where photons landed after a bounce off or through a target
// (render/photon_shooting.hpp), in a balanced kd-tree built once, and the density estimate
// that turns them into light at a shaded point.
//
// What a photon carries. `power` is light per unit of surface, summed over the photons
// around a point and divided by the disc they were gathered from: a photon stands for the
// patch of surface A = Ω·L²/cos θ that its share Ω of the light's directions would cover
// after a path of length L were the beam not focused (θ between the photon and the surface
// normal where it landed), and power = colour·A. A uniform field of such photons therefore
// gives back the light's own colour: what POV-Ray's photons show — a flat mirror lights a
// ceiling 15 units from the light's image with the light's full colour (POV-Ray's lights do
// not fade with distance), measured within 0.5 %. A lens that halves the patches doubles the
// light there.
//
// The estimate at a point p with normal n, for a finish's diffuse d and brilliance b:
//     E = d · Σ power_k · max(0, n·(−dir_k))^b / (π r²)
// over the (at most gather_max) nearest photons within the gather radius — each photon lit
// like a light from the way it came, as POV-Ray's (its photon light follows cos^brilliance
// of the photons' direction: measured 0.648 of the centre at cos θ = 0.87 with brilliance 3;
// cos³ = 0.662). r is the distance of the farthest photon taken when gather_max were found,
// else the search radius (a flat filter). Where fewer than gather_min lie within the radius
// it is doubled, up to twice, keeping an expansion only if it raises the density by less
// than expand_thresholds' share or found fewer than its expand_min (POV-Ray's rule).

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/color.hpp"
#include "core/vec3.hpp"

namespace solidray {

struct Photon {
  float position[3];
  float direction[3];     // the unit direction it travelled in
  float power[3];         // colour × the patch it stands for (above)
  std::uint8_t axis = 0;  // the kd-tree's split axis at this photon (set by PhotonMap)
};

// The photons found around a point: the index of each and its squared distance, the
// farthest first (a max-heap on the distance) while the search runs.
struct PhotonNeighbour {
  float distance_squared;
  std::uint32_t index;
};

class PhotonMap {
 public:
  // The most photons one estimate gathers (gather_max is clamped to it): the search's heap
  // lives on the caller's stack.
  static constexpr int max_gather = 1024;
  using Neighbours = std::array<PhotonNeighbour, max_gather>;

  PhotonMap() = default;
  // Takes the photons (their order is kept until the tree is built; building depends only
  // on it) and builds the tree.
  explicit PhotonMap(std::vector<Photon> photons);

  std::size_t size() const { return photons_.size(); }
  std::span<const Photon> photons() const { return photons_; }

  // The at most `count` (≤ max_gather) photons nearest to p within `radius`, into `out`
  // (unordered); returns how many. `farthest_squared` is the squared distance of the
  // farthest one found (0 when none).
  int nearest(const Vec3& p, double radius, int count, Neighbours& out, double& farthest_squared) const;

  // Every photon within `radius` of p, by index, in no particular order (for tests).
  std::vector<std::uint32_t> within(const Vec3& p, double radius) const;

 private:
  // The tree is the array itself: the photons of [lo, hi) have their median on the split
  // axis at (lo + hi) / 2, the lower half before it and the upper half after.
  void build(std::size_t lo, std::size_t hi);
  std::vector<Photon> photons_;
};

// The settings one estimate reads (from PhotonSettings and the map's derived radius).
struct PhotonGather {
  double radius = 1;  // the search radius
  int gather_min = 20, gather_max = 100;
  double expand_increase = 0.2;
  int expand_min = 40;
};

// E above without d: Σ power_k · max(0, n·(−dir_k))^brilliance / (π r²) at p.
Color photon_irradiance(const PhotonMap& map, const PhotonGather& gather, const Vec3& p, const Vec3& n,
                        double brilliance);

// The light media photons (photon_shooting.hpp) scatter towards the eye at p, seen along the
// unit `dir` (the ray's direction, away from the eye), before the medium's scattering colour:
//     S = Σ power_k · phase(−dir_k·dir) / (4/3 π r³)
// over the (at most gather_max) nearest photons within the radius, r the farthest one's
// distance when gather_max were found, else the radius (no expansion: a beam's edge is sharp).
// `phase(cos θ)` is media_phase's for the medium (render/media.hpp).
template <class Phase>
Color media_photon_light(const PhotonMap& map, const PhotonGather& gather, const Vec3& p, const Vec3& dir,
                         Phase&& phase);

}  // namespace solidray

#include "render/photon_map_media.ipp"  // IWYU pragma: keep
