#include "render/photon_map.hpp"

#include <algorithm>
#include <cmath>

namespace solidray {

namespace {

// Farthest first: std::push_heap / pop_heap with this keep the farthest at the front.
bool nearer(const PhotonNeighbour& a, const PhotonNeighbour& b) {
  return a.distance_squared < b.distance_squared || (a.distance_squared == b.distance_squared && a.index < b.index);
}

struct Search {
  const Photon* photons;
  float p[3];
  float radius_squared;  // shrinks to the farthest kept once `count` are kept
  int count;
  int found = 0;
  PhotonMap::Neighbours* out;

  void visit(std::size_t lo, std::size_t hi) {
    while (lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      const Photon& ph = photons[mid];
      const float dx = p[0] - ph.position[0], dy = p[1] - ph.position[1], dz = p[2] - ph.position[2];
      const float d2 = dx * dx + dy * dy + dz * dz;
      if (d2 < radius_squared) keep(d2, std::uint32_t(mid));
      const float delta = p[ph.axis] - ph.position[ph.axis];
      // The side of the split p lies on first; the other only if the sphere reaches across.
      std::size_t near_lo = lo, near_hi = mid, far_lo = mid + 1, far_hi = hi;
      if (delta > 0) std::swap(near_lo, far_lo), std::swap(near_hi, far_hi);
      visit(near_lo, near_hi);
      if (!(delta * delta < radius_squared)) return;
      lo = far_lo;
      hi = far_hi;
    }
  }

  void keep(float d2, std::uint32_t index) {
    PhotonMap::Neighbours& heap = *out;
    if (found < count) {
      heap[std::size_t(found++)] = {d2, index};
      std::push_heap(heap.begin(), heap.begin() + found, nearer);
      if (found == count) radius_squared = heap[0].distance_squared;
      return;
    }
    const PhotonNeighbour candidate{d2, index};
    if (!nearer(candidate, heap[0])) return;
    std::pop_heap(heap.begin(), heap.begin() + found, nearer);
    heap[std::size_t(found - 1)] = candidate;
    std::push_heap(heap.begin(), heap.begin() + found, nearer);
    radius_squared = heap[0].distance_squared;
  }
};

}  // namespace

PhotonMap::PhotonMap(std::vector<Photon> photons) : photons_(std::move(photons)) { build(0, photons_.size()); }

void PhotonMap::build(std::size_t lo, std::size_t hi) {
  while (hi - lo > 1) {
    // Split on the axis where the photons spread widest, at their median (nth_element with
    // a total order — position, then the photons' order as shot — so the tree depends on
    // the photons alone).
    float min[3] = {photons_[lo].position[0], photons_[lo].position[1], photons_[lo].position[2]};
    float max[3] = {min[0], min[1], min[2]};
    for (std::size_t i = lo + 1; i < hi; ++i)
      for (int a = 0; a < 3; ++a) {
        min[a] = std::min(min[a], photons_[i].position[a]);
        max[a] = std::max(max[a], photons_[i].position[a]);
      }
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (max[a] - min[a] > max[axis] - min[axis]) axis = a;
    const std::size_t mid = lo + (hi - lo) / 2;
    std::nth_element(photons_.begin() + std::ptrdiff_t(lo), photons_.begin() + std::ptrdiff_t(mid),
                     photons_.begin() + std::ptrdiff_t(hi), [axis](const Photon& a, const Photon& b) {
                       if (a.position[axis] != b.position[axis]) return a.position[axis] < b.position[axis];
                       for (int k = 0; k < 3; ++k)
                         if (a.position[k] != b.position[k]) return a.position[k] < b.position[k];
                       return false;
                     });
    photons_[mid].axis = std::uint8_t(axis);
    build(lo, mid);
    lo = mid + 1;
  }
}

int PhotonMap::nearest(const Vec3& p, double radius, int count, Neighbours& out, double& farthest_squared) const {
  Search search{photons_.data(),
                {float(p.x), float(p.y), float(p.z)},
                float(radius * radius),
                std::clamp(count, 1, max_gather),
                0,
                &out};
  search.visit(0, photons_.size());
  farthest_squared = search.found > 0 ? out[0].distance_squared : 0.0;
  return search.found;
}

std::vector<std::uint32_t> PhotonMap::within(const Vec3& p, double radius) const {
  std::vector<std::uint32_t> found;
  const double r2 = radius * radius;
  for (std::size_t i = 0; i < photons_.size(); ++i) {
    const Photon& ph = photons_[i];
    const Vec3 d{p.x - ph.position[0], p.y - ph.position[1], p.z - ph.position[2]};
    if (length_squared(d) < r2) found.push_back(std::uint32_t(i));
  }
  return found;
}

Color photon_irradiance(const PhotonMap& map, const PhotonGather& gather, const Vec3& p, const Vec3& n,
                        double brilliance) {
  if (map.size() == 0) return Color(0.0);
  PhotonMap::Neighbours found;
  double radius = gather.radius, farthest_squared;
  int count = map.nearest(p, radius, gather.gather_max, found, farthest_squared);
  // The adaptive radius: too few photons, so look twice as far (twice at most), keeping the
  // wider search unless it raises the density by more than expand_increase with at least
  // expand_min photons found (a caustic's edge would then bleed outwards).
  for (int expansion = 0; expansion < 2 && count < gather.gather_min; ++expansion) {
    PhotonMap::Neighbours wider;
    double wider_farthest;
    const double wider_radius = 2 * radius;
    const int wider_count = map.nearest(p, wider_radius, gather.gather_max, wider, wider_farthest);
    const double old_density = count / (radius * radius);
    const double new_density = wider_count / (wider_radius * wider_radius);
    if (new_density > (1 + gather.expand_increase) * old_density && wider_count >= gather.expand_min) break;
    found = wider;
    count = wider_count;
    radius = wider_radius;
    farthest_squared = wider_farthest;
  }
  if (count == 0) return Color(0.0);
  const double r2 = count >= gather.gather_max ? farthest_squared : radius * radius;
  if (!(r2 > 0)) return Color(0.0);
  Color sum(0.0);
  // Summed in index order (the heap's order depends only on the map and p, but a fixed
  // order is plainer to reason about).
  std::sort(found.begin(), found.begin() + count,
            [](const PhotonNeighbour& a, const PhotonNeighbour& b) { return a.index < b.index; });
  const std::span<const Photon> photons = map.photons();
  for (int i = 0; i < count; ++i) {
    const Photon& ph = photons[found[std::size_t(i)].index];
    const double c = -(n.x * ph.direction[0] + n.y * ph.direction[1] + n.z * ph.direction[2]);
    if (!(c > 0)) continue;
    const double k = brilliance == 1.0 ? c : std::pow(c, brilliance);
    sum += k * Color(ph.power[0], ph.power[1], ph.power[2]);
  }
  return sum * (1.0 / (M_PI * r2));
}

}  // namespace solidray
