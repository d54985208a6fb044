#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "core/bounds3.hpp"
#include "core/ray.hpp"
#include "geometry/shape.hpp"

namespace solidray {

// One query a render made of an EmbreeScene, as a QueryRecorder sees it.
struct RecordedQuery {
  enum class Kind : std::uint8_t { closest, closest_transmitting, occluded, packet_lane, occluded_lane };
  Ray ray;
  double t_min = 0, t_max = 0;
  Kind kind = Kind::closest;
  // packet_lane, occluded_lane: the ray's place in its closest_hits or occluded_lanes packet
  // (a packet's lanes are recorded in order, those outside an occluded_lanes mask left out).
  std::uint8_t lane = 0;
  bool first_of_packet = false;  // occluded_lane: the first recorded lane of its packet
};

// Sees every query while it is set (EmbreeScene::record_queries): bench/embree-floor replays
// a render's queries through bare Embree, the traversal cost of exactly the render's rays.
// record() is called on the querying threads, concurrently.
class QueryRecorder {
 public:
  virtual ~QueryRecorder() = default;
  virtual void record(const RecordedQuery& query) = 0;
};

// The top-level acceleration structure: an Embree scene whose user geometry delegates to
// Shape, plus native triangles for meshes. Bounded shapes live in Embree's BVH; unbounded ones (planes) are few and are
// tested directly. The shapes must outlive this object. Queries are thread-safe.
class EmbreeScene {
 public:
  explicit EmbreeScene(std::vector<const Shape*> shapes);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  // Which shapes a closest-hit query considers.
  enum class HitFilter {
    all,
    // Shadow-casting shapes that may let light through (attributes.transmits_light): what
    // a shadow ray must look at one crossing after another once occluded() said no.
    transmitting_shadow_casters,
  };

  // The kind of ray a query stands for, against the objects some rays do not see
  // (ObjectAttributes::hidden_from: bit 1 no_image, bit 2 no_reflection): a camera ray or
  // one it refracts into, a ray after a reflection, any other (shadow rays: every object).
  static constexpr std::uint32_t camera_rays = 1, reflected_rays = 2, other_rays = 4;

  // Nearest hit with t in (t_min, t_max) among the shapes the filter admits and `seen_by`
  // sees.
  std::optional<Hit> closest_hit(const Ray& ray, double t_min, double t_max, HitFilter filter = HitFilter::all,
                                 std::uint32_t seen_by = other_rays) const;
  // closest_hit(rays[i], t_min, ∞) for up to packet_size rays at once, into hits[i]: Embree
  // traverses them as one packet, which pays for coherent rays (neighbouring camera rays).
  // The hits are the same as the single-ray query's.
  static constexpr std::size_t packet_size = 8;
  void closest_hits(std::span<const Ray> rays, double t_min, std::span<std::optional<Hit>> hits,
                    std::uint32_t seen_by = camera_rays) const;
  // Whether an opaque shadow-casting shape (casts_shadow and not transmits_light) is hit with
  // t in (t_min, t_max): the fast any-hit test.
  bool occluded(const Ray& ray, double t_min, double t_max) const;
  // occluded(), trying `blocker` first: a shape this scene's occluded() reported before,
  // for a neighbouring shadow ray (most are blocked by the same shape as their neighbour),
  // or null. On return `blocker` is the shape found to block this ray — null when nothing
  // does, or a native mesh. The answer is the same whatever `blocker` held; only the time
  // differs (one exact shape test instead of a traversal, when it still blocks).
  bool occluded(const Ray& ray, double t_min, double t_max, const Shape*& blocker) const;
  // occluded(rays[i], t_min[i], t_max[i], blocker) for each lane i whose bit is set in
  // `lanes` (up to packet_size rays), into bit i of the result: Embree traverses the lanes
  // that the shared `blocker` and the unbounded shapes leave open as one packet, which pays
  // for coherent shadow rays (neighbouring camera hits towards one light). Each lane has its
  // own interval (shadow rays ignore a fixed distance at either end, a different t on each).
  // Each answer is the single-ray query's. On return `blocker` is a shape that blocked a lane
  // (the hint for the next packet), or null.
  std::uint32_t occluded_lanes(std::span<const Ray> rays, std::uint32_t lanes, std::span<const double> t_min,
                               std::span<const double> t_max, const Shape*& blocker) const;

  // Calls visit(hit) for each crossing of a transmitting shadow caster with t in
  // (t_min, t_max), nearest first, until visit returns false. Each step is a closest-hit
  // query from just past the previous hit, so crossings of the same surface come once each.
  template <class Visit>
  void for_each_transmitting_hit(const Ray& ray, double t_min, double t_max, Visit&& visit) const {
    while (auto hit = closest_hit(ray, t_min, t_max, HitFilter::transmitting_shadow_casters)) {
      if (!visit(*hit)) return;
      t_min = next_t_min(ray, hit->t);
    }
  }

  // Starts (or, with nullptr, stops) handing every query to `recorder`; not while queries run.
  void record_queries(QueryRecorder* recorder);

  // A t just past `t` on `ray`: far enough that the same root is not found again.
  static double next_t_min(const Ray& ray, double t);

  const Bounds3& finite_bounds() const;
  // Meshes (geometry/mesh.hpp) are native Embree triangles: one Embree scene per shared
  // MeshData, instanced once per object that uses it.
  std::size_t native_mesh_count() const;
  std::size_t native_instance_count() const;
  // How many queries so far had a ray Embree cannot trace — a coordinate of origin or
  // direction beyond ±1.8·10¹⁸ in float, or not a number (a degenerate camera, a huge
  // scale): those rays miss every bounded shape (the unbounded ones are tested in double
  // as always). 0 for any sensible scene; the program warns when it is not.
  std::uint64_t untraceable_rays() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace solidray
