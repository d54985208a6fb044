#pragma once

#include <memory>

#include "core/function_program.hpp"
#include "geometry/shape.hpp"

namespace solidray {

// POV-Ray's isosurface: the surface f(p) = threshold of a compiled function f of the
// object-space point, inside its container (a box or a sphere); the solid is where
// f(p) < threshold, cut by the container, whose faces close it where the solid reaches
// them (unless `open`: then they bound the solid but are no surface).
//
// Roots along a ray are found as POV-Ray promises to find them: given max_gradient G, a
// bound on |∇f|, g(t) = f(o + t·d) − threshold changes by at most L = G·|d| per unit of t,
// so no root lies closer than |g(t)|/L to t. The search steps by that distance (at least
// accuracy/|d|, so that a ray grazing the surface still moves on, and at least 10⁻⁵ of the
// container's chord, so that no ray takes more than 10⁵ steps), and a change of sign
// between two steps is narrowed by bisection to 10⁻¹¹ of the point's magnitude (far below
// `accuracy`, so that rays leaving the surface, offset by that much, start on the right
// side of it). Two roots closer than `accuracy`, or any root where G is too small for the
// function, may be missed — the holes POV-Ray warns about. The normal is f's gradient, by
// central differences.
class Isosurface final : public TransformedShape {
 public:
  struct Settings {
    std::shared_ptr<const FunctionProgram> function;  // of x, y, z
    bool sphere_container = false;
    Vec3 box_lo{-1, -1, -1}, box_hi{1, 1, 1};  // the container box (sphere_container false)
    Vec3 centre{0, 0, 0};                      // the container sphere
    double radius = 1;
    double threshold = 0;
    double accuracy = 0.001;
    double max_gradient = 1.1;
    bool open = false;
  };

  // The function must take three parameters; accuracy and max_gradient must be positive.
  Isosurface(Settings settings, const Transform& world_from_object = {}, bool inverted = false);

  Bounds3 bounds() const override;
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;

 protected:
  Vec3 object_normal(const Vec3& p, std::int32_t part) const override;
  bool object_inside(const Vec3& p) const override;
  void object_spans(const Ray& object_ray, SpanList& out) const override;

 private:
  // Parts: 0 the function's surface, 1 + 2·axis + side the container box's faces, 7 the
  // container sphere; negated (less one) for an open container, whose faces are no surface.
  static constexpr std::int32_t sphere_part = 7;

  double level(const Vec3& p) const { return (*s_.function)(p.x, p.y, p.z) - s_.threshold; }
  bool container_contains(const Vec3& p) const;
  // The ray's chord through the container, with the parts of its two ends; false if none.
  bool chord(const Ray& r, double& t0, double& t1, std::int32_t& part0, std::int32_t& part1) const;
  std::int32_t container_part(std::int32_t part) const { return s_.open ? -part - 1 : part; }
  // Walks [a, b] from a (level va there), calling crossed(t) at each change of sign until
  // it returns false; returns whether the walk ended inside the solid.
  template <class F>
  bool walk(const Ray& r, double a, double va, double b, F&& crossed) const;
  // The change of sign between lo (inside: lo_inside) and hi, narrowed.
  double narrow(const Ray& r, double lo, double hi, bool lo_inside) const;

  Settings s_;
};

}  // namespace solidray
