#include "geometry/operand_bvh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <set>

#include "geometry/box.hpp"

namespace solidray::csg_detail {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// The double slab test (as csg.hpp's clip_to_box), kept here as the test's own reference.
bool slab_clip(const Bounds3& b, const Vec3& origin, const Vec3& inv, double& t0, double& t1) {
  for (int i = 0; i < 3; ++i) {
    double near = (b.lo[i] - origin[i]) * inv[i], far = (b.hi[i] - origin[i]) * inv[i];
    if (near > far) std::swap(near, far);
    if (near > t0) t0 = near;
    if (far < t1) t1 = far;
    if (t0 > t1) return false;
  }
  return true;
}

// The exact question the float tree answers conservatively: does the segment [t0, t1] of
// the ray meet the operand's padded box? (Double slab test; ∓0 reciprocals give ±∞.)
bool meets(const Bounds3& box, const Ray& ray, double t0, double t1) {
  const Vec3 inv(1 / ray.direction.x, 1 / ray.direction.y, 1 / ray.direction.z);
  return slab_clip(padded(box), ray.origin, inv, t0, t1);
}

struct Scene {
  std::vector<std::unique_ptr<Shape>> shapes;
  std::vector<Operand> operands;
};

// n random boxes of sizes from `smallest` to `largest` around `centre` (spread `spread`).
Scene random_boxes(std::mt19937_64& rng, int n, const Vec3& centre, double spread, double smallest, double largest) {
  std::uniform_real_distribution<double> u(-1, 1), size(std::log(smallest), std::log(largest));
  Scene s;
  for (int i = 0; i < n; ++i) {
    const Vec3 c = centre + spread * Vec3(u(rng), u(rng), u(rng));
    const Vec3 h(std::exp(size(rng)), std::exp(size(rng)), std::exp(size(rng)));
    s.shapes.push_back(std::make_unique<Box>(c - h, c + h));
    s.operands.emplace_back(s.shapes.back().get());
  }
  return s;
}

// Rays that graze boxes: from a random origin through a corner, an edge or a face point of
// a random box, some of them parallel to an axis or with huge or tiny directions.
Ray grazing_ray(std::mt19937_64& rng, const Scene& s, const Vec3& centre, double distance) {
  std::uniform_real_distribution<double> u(-1, 1), unit(0, 1);
  const Bounds3 b = s.shapes[rng() % s.shapes.size()]->bounds();
  Vec3 target;
  for (int i = 0; i < 3; ++i) {
    const double pick = unit(rng);
    target[i] = pick < 0.3 ? b.lo[i] : pick < 0.6 ? b.hi[i] : b.lo[i] + unit(rng) * (b.hi[i] - b.lo[i]);
  }
  const Vec3 origin = centre + distance * Vec3(u(rng), u(rng), u(rng));
  Vec3 d = target - origin;
  if (rng() % 5 == 0) d[rng() % 3] = 0;  // parallel to a slab
  if (rng() % 7 == 0) d = d * 1e-200;
  if (rng() % 7 == 0) d = d * 1e200;
  return {origin, d};
}

void expect_visits_every_box_met(const Scene& s, const OperandBvh& bvh, const Ray& ray, double t0, double t1) {
  std::set<const Shape*> visited;
  bvh.visit(ray, t0, t1, [&](const Operand& o) { visited.insert(o.shape); });
  for (const auto& shape : s.shapes)
    if (meets(shape->solid_bounds(), ray, t0, t1)) {
      EXPECT_TRUE(visited.count(shape.get())) << "a box the segment meets was culled";
    }
}

// Whatever the frame, the box sizes and the ray, visit() never drops a box that the exact
// test keeps (the float test's pads cover its rounding), and it still culls.
TEST(OperandBvh, FloatTestNeverDropsABoxTheExactTestKeeps) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0, 1);
  struct Case {
    Vec3 centre;
    double spread, smallest, largest, distance;
  };
  for (const Case& c : {Case{{0, 0, 0}, 1, 0.01, 0.2, 5}, Case{{1e6, -2e6, 3e5}, 1, 1e-3, 0.1, 20},
                        Case{{0, 0, 0}, 1e-4, 1e-8, 1e-6, 1e-3}, Case{{5, 5, 5}, 100, 0.5, 30, 1000}}) {
    const Scene s = random_boxes(rng, 300, c.centre, c.spread, c.smallest, c.largest);
    const OperandBvh bvh(s.operands);
    std::size_t visited_total = 0, met_total = 0;
    for (int i = 0; i < 2500; ++i) {
      const Ray ray = grazing_ray(rng, s, c.centre, c.distance * c.spread);
      // Whole lines, half lines and short windows around the grazed box.
      const double scale = 1 / max_component(abs(ray.direction));
      const double a = unit(rng) * scale * c.distance, b = a + unit(rng) * scale * c.distance;
      for (auto [t0, t1] : {std::pair{-inf, inf}, std::pair{0.0, inf}, std::pair{a, b}}) {
        expect_visits_every_box_met(s, bvh, ray, t0, t1);
        bvh.visit(ray, t0, t1, [&](const Operand&) { ++visited_total; });
        for (const auto& shape : s.shapes) met_total += meets(shape->solid_bounds(), ray, t0, t1);
      }
    }
    if (::testing::Test::HasFailure()) return;
    // The float test is hardly looser than the exact one (its pad is 2⁻²⁰ of the reach:
    // ~2% more boxes where they are 10⁻⁸ wide at 10⁻⁴ from the origin).
    EXPECT_LT(static_cast<double>(visited_total), 1.05 * static_cast<double>(met_total) + 100);
  }
}

// nearest() offers every box the segment meets before the nearest hit, nearest first
// enough that the query's t_max can only fall; any_containing() finds every box holding p.
TEST(OperandBvh, NearestAndContainingAreConservative) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  const Scene s = random_boxes(rng, 200, {3, -1, 2}, 1, 0.02, 0.3);
  const OperandBvh bvh(s.operands);
  for (int i = 0; i < 3000; ++i) {
    const Ray ray = grazing_ray(rng, s, {3, -1, 2}, 4);
    // t_max is lowered to each offered box's entry: the nearest-first order must still
    // offer every box that the exact test says starts before the final t_max.
    double t_max = inf;
    std::set<const Shape*> offered;
    bvh.nearest(ray, 0, t_max, [&](const Operand& o, double& limit) {
      offered.insert(o.shape);
      double t0 = 0, t1 = limit;
      const Vec3 inv(1 / ray.direction.x, 1 / ray.direction.y, 1 / ray.direction.z);
      if (slab_clip(padded(o.shape->solid_bounds()), ray.origin, inv, t0, t1)) limit = std::max(t0, 0.0);
    });
    for (const auto& shape : s.shapes)
      if (meets(shape->solid_bounds(), ray, 0, t_max)) { EXPECT_TRUE(offered.count(shape.get())); }
    const Vec3 p = Vec3(3, -1, 2) + 1.2 * Vec3(u(rng), u(rng), u(rng));
    std::set<const Shape*> containing;
    bvh.any_containing(p, [&](const Operand& o) {
      containing.insert(o.shape);
      return false;
    });
    for (const auto& shape : s.shapes)
      if (padded(shape->solid_bounds()).contains(p)) { EXPECT_TRUE(containing.count(shape.get())); }
  }
}

TEST(OperandBvh, DegenerateRaysVisitEverything) {
  std::mt19937_64 rng(3);
  const Scene s = random_boxes(rng, 50, {0, 0, 0}, 1, 0.01, 0.1);
  const OperandBvh bvh(s.operands);
  for (const Ray& ray : {Ray{{1e31, 0, 0}, {-1, 0, 0}}, Ray{{0, 0, -5}, {0, 0, 0}}, Ray{{0, 0, -5}, {0, 0, inf}}}) {
    int n = 0;
    bvh.visit(ray, -inf, inf, [&](const Operand&) { ++n; });
    EXPECT_EQ(n, 50);
  }
  EXPECT_TRUE(OperandBvh(std::vector<Operand>{}).empty());
}

}  // namespace
}  // namespace solidray::csg_detail
