#pragma once

#include <array>
#include <complex>

#include "geometry/shape.hpp"

namespace solidray {

// POV-Ray's julia_fractal: a 3-D slice of a 4-D Julia set. A point h₀ of the slice is
// inside when the orbit h(n+1) = f(h(n)) + p stays bounded for max_iteration steps, f
// being a function of quaternions or of hypercomplex numbers. POV-Ray 3.7's rules, found by
// bisecting its inside() and trace() (the documentation gives neither the bounds nor the
// counts):
//
// - The slice: the object-space point (x, y, z) is the 4-D point (x, y, z, w) on the
//   hyperplane n̂·h = d, n̂ the slice normal made unit: w = (d − n̂x·x − n̂y·y − n̂z·z)/n̂w.
// - Quaternions (f = h² or h³): h is outside when one of h₀ … h(N−1) has |h|² > R², with
//   R = 1 + |p| (beyond R every orbit grows); the object is bounded by the 3-D sphere of
//   radius R about the origin.
// - Hypercomplex numbers: N − 1 steps, h outside when |h(k)|² > 16 after a step; bounded
//   by the sphere of radius 4. Hypercomplex numbers commute and split into two complex
//   numbers a = (x − w) + i(y + z), b = (x + w) + i(y − z), so f(h) is f applied to each.
//   As in POV-Ray 3.7, `cube` draws the `sqr` fractal for hypercomplex numbers.
// - Rays are sampled in steps of 1/precision (object-space length) from where they enter
//   the bounding sphere; the first change between two samples is bisected. Parts thinner
//   than a step can be stepped over — exactly those POV-Ray misses.
// - The normal is the gradient of |h(N)|² (N = max_iteration, one step past the last test
//   for quaternions, two for hypercomplex numbers) as a function of (x, y, z), by central
//   differences; on the bounding sphere itself it is radial.
class JuliaFractal final : public TransformedShape {
 public:
  enum class Algebra { quaternion, hypercomplex };
  // Quaternions take sqr and cube only; hypercomplex numbers all of them.
  enum class Function {
    sqr, cube, exp, reciprocal, sin, asin, sinh, asinh, cos, acos, cosh, acosh, tan, atan, tanh, atanh, ln, pwr
  };
  using Vec4 = std::array<double, 4>;

  struct Settings {
    Vec4 parameter{0, 0, 0, 0};
    Algebra algebra = Algebra::quaternion;
    Function function = Function::sqr;
    std::complex<double> exponent{1, 0};  // pwr's x + i·y
    int max_iteration = 20;
    double precision = 20;                 // samples per unit of length; at least 1
    Vec4 slice_normal{0, 0, 0, 1};         // its fourth component nonzero
    double slice_distance = 0;
  };

  // Throws std::invalid_argument for a zero slice normal or one with no fourth component,
  // a quaternion function other than sqr or cube, or max_iteration < 1.
  JuliaFractal(const Settings& settings, const Transform& world_from_object = {}, bool inverted = false);

  Bounds3 bounds() const override;
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;

  // The orbit test at an object-space point (exposed for tests).
  bool contains(const Vec3& p) const;
  // contains(p), and how far a ray along the unit object-space direction may step from p
  // (object-space length): POV-Ray 3.7's estimate for a point outside a quaternion fractal
  // or a hypercomplex sqr (or cube) one, else 0 (the walk's 1/precision).
  bool sample(const Vec3& p, const Vec3& direction, double& distance) const;

 protected:
  Vec3 object_normal(const Vec3& p, std::int32_t part) const override;
  bool object_inside(const Vec3& p) const override;
  void object_spans(const Ray& object_ray, SpanList& out) const override;

 private:
  static constexpr std::int32_t surface_part = 0, sphere_part = 1;

  Vec4 lift(const Vec3& p) const;  // the slice's 4-D point
  // Calls visit(step) with the function object h ↦ f(h) + p of this fractal's kind.
  template <class Visit>
  decltype(auto) with_step(Visit&& visit) const;
  // |h(N)|², N = max_iteration steps without escape tests (for the normal).
  double end_norm(const Vec3& p) const;
  // The ray's chord through the bounding sphere; false if none.
  bool chord(const Ray& r, double& t0, double& t1) const;
  // Samples [a, b] in steps of 1/precision from a, calling crossed(t, entering) at each
  // change between samples (bisected) until it returns false; returns whether the walk
  // ended inside.
  template <class F>
  bool walk(const Ray& r, double a, double b, F&& crossed) const;
  double narrow(const Ray& r, double lo, double hi, bool lo_inside) const;

  Settings s_;
  Vec4 slice_w_{0, 0, 0, 0};  // w = slice_w_[0]·x + [1]·y + [2]·z + [3]
  double radius_ = 1;         // the bounding sphere
  double bailout_ = 1;        // |h|² beyond which an orbit has escaped
};

}  // namespace solidray
