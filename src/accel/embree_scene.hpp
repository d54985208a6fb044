#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/bounds3.hpp"
#include "geometry/shape.hpp"

namespace solidray {

// The top-level acceleration structure: an Embree scene whose user geometry delegates to
// Shape. Bounded shapes live in Embree's BVH; unbounded ones (planes) are few and are
// tested directly. The shapes must outlive this object. Queries are thread-safe.
class EmbreeScene {
 public:
  explicit EmbreeScene(std::vector<const Shape*> shapes);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  // Nearest hit with t in (t_min, t_max).
  std::optional<Hit> closest_hit(const Ray& ray, double t_min, double t_max) const;
  // Whether a shadow-casting shape is hit with t in (t_min, t_max).
  bool occluded(const Ray& ray, double t_min, double t_max) const;

  const Bounds3& finite_bounds() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace solidray
