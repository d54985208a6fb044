#pragma once

// media_photon_light (photon_map.hpp): the density estimate of media photons in a sphere.

#include <algorithm>
#include <cmath>

namespace solidray {

template <class Phase>
Color media_photon_light(const PhotonMap& map, const PhotonGather& gather, const Vec3& p, const Vec3& dir,
                         Phase&& phase) {
  if (map.size() == 0) return Color(0.0);
  PhotonMap::Neighbours found;
  double farthest_squared;
  const int count = map.nearest(p, gather.radius, gather.gather_max, found, farthest_squared);
  if (count == 0) return Color(0.0);
  const double r2 = count >= gather.gather_max ? farthest_squared : gather.radius * gather.radius;
  if (!(r2 > 0)) return Color(0.0);
  // Summed in index order: the same sum for any order the search found them in.
  std::sort(found.begin(), found.begin() + count,
            [](const PhotonNeighbour& a, const PhotonNeighbour& b) { return a.index < b.index; });
  const std::span<const Photon> photons = map.photons();
  Color sum(0.0);
  for (int i = 0; i < count; ++i) {
    const Photon& ph = photons[found[std::size_t(i)].index];
    const double c = -(dir.x * ph.direction[0] + dir.y * ph.direction[1] + dir.z * ph.direction[2]);
    sum += phase(c) * Color(ph.power[0], ph.power[1], ph.power[2]);
  }
  return sum * (1.0 / (4.0 / 3.0 * M_PI * r2 * std::sqrt(r2)));
}

}  // namespace solidray
